// Per-edge sums over the faces around an edge.

#include "operators/edge_walks.h"
#include "utilities/parallel_for.h"

namespace geometrycentral {
namespace surface {

std::vector<double> edgeFaceAreaSums(const MeshView& m, const double* faceAreas) {
  std::vector<double> sums(m.nEdges);
  MESHQ_PARALLEL_FOR(m.nEdges)
  for (size_t e = 0; e < m.nEdges; e++) {
    double sum = 0;
    forEachInteriorHalfedgeOfEdge(m, e, [&](size_t h) { sum += faceAreas[m.heFace[h]]; });
    sums[e] = sum;
  }
  return sums;
}

} // namespace surface
} // namespace geometrycentral
