#pragma once
// Cotan weights from vertex positions (triangles only; callers check with requireTriangular).
// Shared with VertexPositionGeometry's immediate methods.

#include "geometry/kernels/embedded_lengths_areas_angles.h"
#include "mesh/mesh_view.h"
#include "geometrycentral/utilities/vector3.h"

namespace geometrycentral {
namespace surface {

// Interior halfedge h = (i -> j) of triangle (i, j, k): w_h = ½ cot θ_k with
// cot θ_k = (p_i − p_k)·(p_j − p_k) / |(p_i − p_k) × (p_j − p_k)|, the corner angle's terms
// (scale-safe, see cornerAngleTermsBetween). Zero area gives ±inf (NaN when also degenerate in
// length), as the formula says.
inline double halfCotanOpposite(const Vector3& pi, const Vector3& pj, const Vector3& pk) {
  const CornerAngleTerms t = cornerAngleTermsBetween(pj, pk, pi); // u = pi − pk, v = pj − pk
  return 0.5 * t.cosine / t.sine;
}
inline double halfedgeCotanWeightAt(const MeshView& m, const Vector3* p, size_t h) {
  return halfCotanOpposite(p[m.tail(h)], p[m.tip(h)], p[m.tip(m.heNext[h])]);
}

// w_e = Σ w_h over the interior halfedges of e: two on an interior edge, one on a boundary edge,
// every sibling on a non-manifold edge.
inline double edgeCotanWeightAt(const MeshView& m, const Vector3* p, size_t e) {
  if (m.implicitTwin) {
    double w = 0.;
    for (size_t h : {2 * e, 2 * e + 1}) {
      if (m.isInterior(h)) w += halfedgeCotanWeightAt(m, p, h);
    }
    return w;
  }
  const size_t first = m.eHalfedge[e];
  double w = 0.;
  size_t h = first;
  do {
    w += halfedgeCotanWeightAt(m, p, h);
    h = m.heSibling[h];
  } while (h != first);
  return w;
}

// Arrays indexed by raw halfedge / edge index. halfedgeCotanWeightsFromPositions writes the interior
// halfedges only (face by face, each corner's position loaded once); exterior ones keep their value.
void halfedgeCotanWeightsFromPositions(const MeshView& m, const Vector3* positions, double* halfedgeWeights);
void edgeCotanWeightsFromPositions(const MeshView& m, const Vector3* positions, double* edgeWeights);
// Manifold meshes only (edge e is halfedges 2e and 2e + 1): edgeWeights[e] = w_2e + w_2e+1, the
// halfedge weights of halfedgeCotanWeightsFromPositions with 0 on exterior halfedges (the
// halfedgeCotanWeights quantity). edgeCotanWeightsFromPositions adds the same numbers in the same
// order, so both give the same bits.
void edgeCotanWeightsFromHalfedgeWeights(const MeshView& m, const double* halfedgeWeights, double* edgeWeights);

} // namespace surface
} // namespace geometrycentral
