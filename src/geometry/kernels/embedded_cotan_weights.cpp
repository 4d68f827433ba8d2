#include "geometry/kernels/embedded_cotan_weights.h"
#include "utilities/parallel_for.h"

namespace geometrycentral {
namespace surface {

void halfedgeCotanWeightsFromPositions(const MeshView& m, const Vector3* positions, double* halfedgeWeights) {
  MESHQ_PARALLEL_FOR(m.nFaces)
  for (size_t f = 0; f < m.nFaces; f++) {
    const size_t h0 = m.fHalfedge[f], h1 = m.heNext[h0], h2 = m.heNext[h1];
    const Vector3 &p0 = positions[m.tail(h0)], &p1 = positions[m.tail(h1)], &p2 = positions[m.tail(h2)];
    halfedgeWeights[h0] = halfCotanOpposite(p0, p1, p2);
    halfedgeWeights[h1] = halfCotanOpposite(p1, p2, p0);
    halfedgeWeights[h2] = halfCotanOpposite(p2, p0, p1);
  }
}

void edgeCotanWeightsFromPositions(const MeshView& m, const Vector3* positions, double* edgeWeights) {
  MESHQ_PARALLEL_FOR(m.nEdges)
  for (size_t e = 0; e < m.nEdges; e++) edgeWeights[e] = edgeCotanWeightAt(m, positions, e);
}

} // namespace surface
} // namespace geometrycentral
