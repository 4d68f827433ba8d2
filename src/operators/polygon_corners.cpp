// The corner table (see polygon_corners.h): the faces' degrees, their corners filled in parallel,
// then a counting sort of the corners by vertex. The arrays are fresh buffers: on a 1.5M-face mesh
// they are 60 MB, whose 4 KiB page faults would cost more than filling them.

#include "operators/polygon_corners.h"

#include <algorithm>
#include <stdexcept>

namespace geometrycentral {
namespace surface {


PolygonCorners::PolygonCorners(const MeshView& m)
    : nVertices(m.nVertices), nHalfedges(m.nHalfedges), nFaces(m.nFaces) {
  if (m.nHalfedges >= (uint64_t(1) << 32)) {
    throw std::runtime_error("polygon operators: the mesh is too large for Eigen's 32-bit indices");
  }
  allTriangles = m.allTriangles;
  if (allTriangles) {
    nCorners = 3 * nFaces;
  } else {
    faceStart = allocateFresh<uint32_t>(nFaces + 1);
    faceStart[0] = 0;
    for (size_t f = 0; f < nFaces; f++) faceStart[f + 1] = static_cast<uint32_t>(faceStart[f] + m.faceDegree(f));
    nCorners = faceStart[nFaces];
    cornerFace = allocateFresh<uint32_t>(nCorners);
  }

  cornerVertex = allocateFresh<uint32_t>(nCorners);
  cornerHalfedge = allocateFresh<uint32_t>(nCorners);
  MESHQ_PARALLEL_FOR(nFaces)
  for (size_t f = 0; f < nFaces; f++) {
    size_t h = m.fHalfedge[f];
    for (size_t c = first(f), end = c + degree(f); c < end; c++) {
      if (!allTriangles) cornerFace[c] = static_cast<uint32_t>(f);
      cornerVertex[c] = static_cast<uint32_t>(m.heVertex[h]);
      cornerHalfedge[c] = static_cast<uint32_t>(h);
      h = m.heNext[h];
    }
  }

  vertexStart = allocateFresh<uint32_t>(nVertices + 1);
  std::fill(vertexStart.get(), vertexStart.get() + nVertices + 1, 0u);
  for (size_t c = 0; c < nCorners; c++) vertexStart[cornerVertex[c] + 1]++;
  for (size_t v = 0; v < nVertices; v++) vertexStart[v + 1] += vertexStart[v];
  vertexCorners = allocateFresh<uint32_t>(nCorners);
  FreshBuffer<uint32_t> cursor = allocateFresh<uint32_t>(nVertices);
  std::copy(vertexStart.get(), vertexStart.get() + nVertices, cursor.get());
  for (size_t c = 0; c < nCorners; c++) vertexCorners[cursor[cornerVertex[c]]++] = static_cast<uint32_t>(c);
}

} // namespace surface
} // namespace geometrycentral
