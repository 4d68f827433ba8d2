#include "geometry/kernels/embedded_cotan_weights.h"
#include "geometry/exterior_slots.h"
#include "mesh/triangle_gather.h"
#include "utilities/fresh_buffer.h"
#include "utilities/parallel_for.h"

namespace geometrycentral {
namespace surface {

void halfedgeCotanWeightsFromPositions(const MeshView& m, const Vector3* positions, double* halfedgeWeights) {
  forEachTriangle(m, [&](size_t, const TriangleCorners& c) {
    const Vector3 &p0 = positions[c.vertex[0]], &p1 = positions[c.vertex[1]], &p2 = positions[c.vertex[2]];
    halfedgeWeights[c.halfedge[0]] = halfCotanOpposite(p0, p1, p2);
    halfedgeWeights[c.halfedge[1]] = halfCotanOpposite(p1, p2, p0);
    halfedgeWeights[c.halfedge[2]] = halfCotanOpposite(p2, p0, p1);
  });
}

void edgeCotanWeightsFromPositions(const MeshView& m, const Vector3* positions, double* edgeWeights) {
  if (!m.implicitTwin) {
    MESHQ_PARALLEL_FOR(m.nEdges)
    for (size_t e = 0; e < m.nEdges; e++) edgeWeights[e] = edgeCotanWeightAt(m, positions, e);
    return;
  }
  // Manifold: edge e is halfedges 2e and 2e + 1. The halfedge weights are computed per face (three
  // position loads per face rather than four per edge) into a scratch array, exterior halfedges
  // 0, then added in pairs: w_2e + w_2e+1 is the same number in either order.
  FreshBuffer<double> halfedgeWeights = allocateFresh<double>(m.nHalfedges);
  halfedgeCotanWeightsFromPositions(m, positions, halfedgeWeights.get());
  zeroExteriorSlots(m, halfedgeWeights.get());
  edgeCotanWeightsFromHalfedgeWeights(m, halfedgeWeights.get(), edgeWeights);
}

void edgeCotanWeightsFromHalfedgeWeights(const MeshView& m, const double* halfedgeWeights, double* edgeWeights) {
  MESHQ_PARALLEL_FOR(m.nEdges)
  for (size_t e = 0; e < m.nEdges; e++) edgeWeights[e] = halfedgeWeights[2 * e] + halfedgeWeights[2 * e + 1];
}

} // namespace surface
} // namespace geometrycentral
