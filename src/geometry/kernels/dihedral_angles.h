#pragma once
// Edge dihedral angles from face normals and positions (any polygon).

#include "geometry/kernels/scale_safe.h"
#include "mesh/mesh_view.h"
#include "geometrycentral/utilities/vector3.h"
#include "utilities/vector_math.h"

#include <cmath>

namespace geometrycentral {
namespace surface {

// The halfedge whose face meets e.halfedge()'s face across e, or INVALID_IND where e is a
// boundary edge or a non-manifold one (three or more faces): there the angle is defined as 0.
inline size_t dihedralPartnerHalfedge(const MeshView& m, size_t e) {
  const size_t h = m.edgeHalfedge(e);
  if (m.edgeIsBoundary(e)) return INVALID_IND;
  const size_t s = m.twin(h);
  if (!m.implicitTwin && m.heSibling[s] != h) return INVALID_IND;
  return s;
}

// β = atan2(t·(N1 × N2), N1·N2) with t = unit(pTip − pTail) of e.halfedge(), N1 its face's
// normal, N2 the other face's: the signed turning angle, positive on convex edges (0 on flat
// ones, ±π on folded ones). Defined as 0 when it cannot be measured: a degenerate face (no
// normal) or a zero-length edge. t is scale-safe (edges of any length, scale_safe.h).
// The arguments are computed apart so that kernels can take the atan2 of a whole block at once
// (vector_math.h); an angle defined as 0 gets atan2(0, 1) = 0.
struct DihedralAngleTerms {
  double sine, cosine;
};
inline DihedralAngleTerms dihedralAngleTermsBetween(const Vector3& n1, const Vector3& n2, const Vector3& pTail,
                                                    const Vector3& pTip) {
  const Vector3 d = pTip - pTail;
  const double d2 = d.norm2(); // 0 also for a nonzero edge below ~1e-154: then d is measured rescaled
  if (!n1.isFinite() || !n2.isFinite() || !(d2 > 0. || (d2 == 0. && maxAbsComponent(d) > 0.))) return {0., 1.};
  const Vector3 t = unitScaleSafe(d);
  return {dot(t, cross(n1, n2)), dot(n1, n2)};
}
inline double dihedralAngleBetween(const Vector3& n1, const Vector3& n2, const Vector3& pTail, const Vector3& pTip) {
  const DihedralAngleTerms t = dihedralAngleTermsBetween(n1, n2, pTail, pTip);
  return atan2One(t.sine, t.cosine);
}

// Array indexed by raw edge index.
void dihedralAnglesFromFaceNormals(const MeshView& m, const Vector3* positions, const Vector3* faceNormals,
                                   double* dihedralAngles);

} // namespace surface
} // namespace geometrycentral
