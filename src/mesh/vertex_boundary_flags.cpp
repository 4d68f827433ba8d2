#include "mesh/vertex_boundary_flags.h"

namespace geometrycentral {
namespace surface {

std::vector<char> vertexBoundaryFlags(const MeshView& m) {
  std::vector<char> isBoundary(m.nVertices, 0);
  if (m.implicitTwin) {
    for (size_t b = 0; b < m.nBoundaryLoops; b++) {
      const size_t first = m.fHalfedge[m.nFaces + b];
      size_t h = first;
      do {
        isBoundary[m.tail(h)] = 1;
        h = m.heNext[h];
      } while (h != first);
    }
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
