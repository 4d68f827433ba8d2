#include "geometry/kernels/embedded_cotan_weights.h"

namespace geometrycentral {
namespace surface {

void halfedgeCotanWeightsFromPositions(const MeshView& m, const Vector3* positions, double* halfedgeWeights) {
#pragma omp parallel for schedule(static)
  for (size_t h = 0; h < m.nHalfedges; h++) {
    halfedgeWeights[h] = m.isInterior(h) ? halfedgeCotanWeightAt(m, positions, h) : 0.;
  }
}

void edgeCotanWeightsFromPositions(const MeshView& m, const Vector3* positions, double* edgeWeights) {
#pragma omp parallel for schedule(static)
  for (size_t e = 0; e < m.nEdges; e++) edgeWeights[e] = edgeCotanWeightAt(m, positions, e);
}

} // namespace surface
} // namespace geometrycentral
