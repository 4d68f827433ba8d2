#pragma once
// Edge lengths, face areas and corner angles computed from vertex positions (the embedded
// overrides of the intrinsic quantities; unlike those, areas and angles accept any polygon).
// The single-element formulas are shared with VertexPositionGeometry's immediate methods.

#include "geometry/kernels/scale_safe.h"
#include "mesh/mesh_view.h"
#include "geometrycentral/utilities/vector3.h"
#include "utilities/vector_math.h"

#include <cmath>

namespace geometrycentral {
namespace surface {

// ℓ_e = |p_tip − p_tail| of e.halfedge(), scale-safe (scale_safe.h).
inline double edgeLengthAt(const MeshView& m, const Vector3* p, size_t e) {
  size_t h = m.edgeHalfedge(e);
  return normScaleSafe(p[m.tip(h)] - p[m.tail(h)]);
}

// A_f = ½|Σ_i p_i × p_{i+1}|, the norm of the vector area. It is evaluated as the fan
// ½|Σ_{i=1}^{d−2} (p_i − p_0) × (p_{i+1} − p_0)|, which is the same vector for any polygon (planar
// or not) but does not lose digits when the face lies far from the origin. Scale-safe: where the
// squared norm of that vector leaves the normal range (sides below ~1e-77 or above ~1e77), the
// fan is recomputed from sides rescaled by a power of two (scale_safe.h), and the area scaled back.
double faceAreaRescaled(const MeshView& m, const Vector3* p, size_t f);
inline double faceAreaAt(const MeshView& m, const Vector3* p, size_t f) {
  const size_t h0 = m.fHalfedge[f];
  const size_t h1 = m.heNext[h0];
  const Vector3& p0 = p[m.tail(h0)];
  Vector3 doubleVectorArea;
  if (m.allTriangles) {
    doubleVectorArea = cross(p[m.tail(h1)] - p0, p[m.tip(h1)] - p0);
  } else {
    doubleVectorArea = Vector3::zero();
    for (size_t h = h1; m.heNext[h] != h0; h = m.heNext[h]) {
      doubleVectorArea += cross(p[m.tail(h)] - p0, p[m.tip(h)] - p0);
    }
  }
  const double n2 = doubleVectorArea.norm2();
  if (isNormalSquare(n2)) return 0.5 * std::sqrt(n2);
  return faceAreaRescaled(m, p, f);
}

// The interior angle θ ∈ [0, π] at pCorner between the sides towards pPrev and pNext, as
// atan2(|u × v|, u · v): accurate for needle and nearly flat corners, where the acos of a
// clamped dot product loses half the digits. A zero-length side gives 0. The two arguments are
// computed apart so that kernels can take the atan2 of a whole block at once (vector_math.h).
// Scale-safe: where |u × v|² leaves the normal range or u · v overflows (sides below ~1e-77 or
// above ~1e77, or a degenerate corner), u and v are each rescaled by a power of two and the terms
// recomputed; both terms then carry the same factor, which atan2 ignores (scale_safe.h).
struct CornerAngleTerms {
  double sine, cosine; // |u × v| and u · v, both scaled by |u| |v| (times a power of two)
};
CornerAngleTerms cornerAngleTermsRescaled(const Vector3& u, const Vector3& v);
inline CornerAngleTerms cornerAngleTermsBetween(const Vector3& pPrev, const Vector3& pCorner, const Vector3& pNext) {
  const Vector3 u = pNext - pCorner, v = pPrev - pCorner;
  const double n2 = cross(u, v).norm2(), d = dot(u, v);
  if (isNormalSquare(n2) && std::fabs(d) <= DBL_MAX) return {std::sqrt(n2), d};
  return cornerAngleTermsRescaled(u, v);
}
inline double cornerAngleBetween(const Vector3& pPrev, const Vector3& pCorner, const Vector3& pNext) {
  const CornerAngleTerms t = cornerAngleTermsBetween(pPrev, pCorner, pNext);
  return atan2One(t.sine, t.cosine);
}

// Fills the arrays indexed by raw edge / face / corner (= halfedge) index.
void edgeLengthsFromPositions(const MeshView& m, const Vector3* positions, double* edgeLengths);
void faceAreasFromPositions(const MeshView& m, const Vector3* positions, double* faceAreas);
// The corner of halfedge h sits at h's tail, between the previous and the next vertex of the face.
void cornerAnglesFromPositions(const MeshView& m, const Vector3* positions, double* cornerAngles);

} // namespace surface
} // namespace geometrycentral
