// Per-edge sums over the faces around an edge.

#include "operators/edge_walks.h"

namespace geometrycentral {
namespace surface {

std::vector<double> edgeFaceAreaSums(const MeshView& m, const double* faceAreas) {
  std::vector<double> sums(m.nEdges);
#pragma omp parallel for schedule(static)
  for (size_t e = 0; e < m.nEdges; e++) {
    double sum = 0;
    forEachInteriorHalfedgeOfEdge(m, e, [&](size_t h) { sum += faceAreas[m.heFace[h]]; });
    sums[e] = sum;
  }
  return sums;
}

} // namespace surface
} // namespace geometrycentral
