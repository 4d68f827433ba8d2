#include "mesh/vertex_boundary_flags.h"

namespace geometrycentral {
namespace surface {

std::vector<char> vertexBoundaryFlags(const MeshView& m) {
  std::vector<char> isBoundary(m.nVertices, 0);
  if (m.implicitTwin) {
    forEachExteriorHalfedge(m, [&](size_t h) { isBoundary[m.tail(h)] = 1; });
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
