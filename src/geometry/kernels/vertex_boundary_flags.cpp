#include "geometry/kernels/vertex_boundary_flags.h"
#include "utilities/parallel_for.h"

namespace geometrycentral {
namespace surface {

std::vector<char> vertexBoundaryFlags(const MeshView& m) {
  std::vector<char> isBoundary(m.nVertices, 0);
  if (m.implicitTwin) {
    // A boundary vertex's v.halfedge() leaves it along the boundary, with its twin exterior.
    MESHQ_PARALLEL_FOR(m.nVertices)
    for (size_t v = 0; v < m.nVertices; v++) isBoundary[v] = !m.isInterior(m.twin(m.vHalfedge[v]));
  } else {
    // Both ends of every boundary edge; a serial scatter (each vertex may be marked several times).
    for (size_t h = 0; h < m.nHalfedges; h++) {
      if (m.heSibling[h] != h) continue;
      isBoundary[m.tail(h)] = 1;
      isBoundary[m.tip(h)] = 1;
    }
  }
  return isBoundary;
}

} // namespace surface
} // namespace geometrycentral
