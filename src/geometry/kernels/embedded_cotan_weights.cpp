#include "geometry/kernels/embedded_cotan_weights.h"
#include "utilities/parallel_for.h"

namespace geometrycentral {
namespace surface {

void halfedgeCotanWeightsFromPositions(const MeshView& m, const Vector3* positions, double* halfedgeWeights) {
  MESHQ_PARALLEL_FOR(m.nHalfedges)
  for (size_t h = 0; h < m.nHalfedges; h++) {
    halfedgeWeights[h] = m.isInterior(h) ? halfedgeCotanWeightAt(m, positions, h) : 0.;
  }
}

void edgeCotanWeightsFromPositions(const MeshView& m, const Vector3* positions, double* edgeWeights) {
  MESHQ_PARALLEL_FOR(m.nEdges)
  for (size_t e = 0; e < m.nEdges; e++) edgeWeights[e] = edgeCotanWeightAt(m, positions, e);
}

} // namespace surface
} // namespace geometrycentral
