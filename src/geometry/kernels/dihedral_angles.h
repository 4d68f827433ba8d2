#pragma once
// Edge dihedral angles from face normals and positions (any polygon).

#include "mesh/mesh_view.h"
#include "geometrycentral/utilities/vector3.h"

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
// normal) or a zero-length edge.
inline double dihedralAngleBetween(const Vector3& n1, const Vector3& n2, const Vector3& pTail, const Vector3& pTip) {
  const Vector3 d = pTip - pTail;
  if (!n1.isFinite() || !n2.isFinite() || !(d.norm2() > 0.)) return 0.;
  const Vector3 t = unit(d);
  return std::atan2(dot(t, cross(n1, n2)), dot(n1, n2));
}

// Array indexed by raw edge index.
void dihedralAnglesFromFaceNormals(const MeshView& m, const Vector3* positions, const Vector3* faceNormals,
                                   double* dihedralAngles);

} // namespace surface
} // namespace geometrycentral
