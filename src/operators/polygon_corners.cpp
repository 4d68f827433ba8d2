// The corner table (see polygon_corners.h): one walk over the faces, then a counting sort of the
// corners by vertex.

#include "operators/polygon_corners.h"

#include <stdexcept>

namespace geometrycentral {
namespace surface {

PolygonCorners::PolygonCorners(const MeshView& m) : nVertices(m.nVertices), nFaces(m.nFaces) {
  if (m.nHalfedges >= (uint64_t(1) << 32)) {
    throw std::runtime_error("polygon operators: the mesh is too large for Eigen's 32-bit indices");
  }
  faceStart.resize(nFaces + 1);
  cornerFace.reserve(m.nHalfedges);
  cornerVertex.reserve(m.nHalfedges);
  cornerHalfedge.reserve(m.nHalfedges);
  for (size_t f = 0; f < nFaces; f++) {
    faceStart[f] = static_cast<uint32_t>(cornerVertex.size());
    size_t h = m.fHalfedge[f];
    do {
      cornerFace.push_back(static_cast<uint32_t>(f));
      cornerVertex.push_back(static_cast<uint32_t>(m.heVertex[h]));
      cornerHalfedge.push_back(static_cast<uint32_t>(h));
      h = m.heNext[h];
    } while (h != m.fHalfedge[f]);
  }
  faceStart[nFaces] = static_cast<uint32_t>(cornerVertex.size());

  vertexStart.assign(nVertices + 1, 0);
  for (uint32_t v : cornerVertex) vertexStart[v + 1]++;
  for (size_t v = 0; v < nVertices; v++) vertexStart[v + 1] += vertexStart[v];
  vertexCorners.resize(nCorners());
  std::vector<uint32_t> cursor(vertexStart.begin(), vertexStart.end() - 1);
  for (size_t c = 0; c < nCorners(); c++) vertexCorners[cursor[cornerVertex[c]]++] = static_cast<uint32_t>(c);
}

} // namespace surface
} // namespace geometrycentral
