#pragma once
// Face and vertex normals from vertex positions (any polygon).

#include "geometry/kernels/scale_safe.h"
#include "mesh/mesh_view.h"
#include "geometrycentral/utilities/vector3.h"

namespace geometrycentral {
namespace surface {

// n_f = unit(Σ over the corners i of (p_{i+1} − p_i) × (p_{i+2} − p_i)), corners taken from
// f.halfedge(); a triangle uses its first corner only (all three give the same vector). For a quad
// the sum is 4× the vector area; from degree 5 on it is not parallel to the vector area in
// general. NaN when the sum vanishes (a degenerate face). Scale-safe: where |sum|² leaves the
// normal range (sides below ~1e-77 or above ~1e77), the sum is recomputed from the face's
// vectors rescaled by one power of two (scale_safe.h), which leaves the direction unchanged.
Vector3 faceNormalRescaled(const MeshView& m, const Vector3* p, size_t f);
inline Vector3 faceNormalAt(const MeshView& m, const Vector3* p, size_t f) {
  const size_t h0 = m.fHalfedge[f];
  const bool triangle = m.allTriangles || m.heNext[m.heNext[m.heNext[h0]]] == h0;
  Vector3 sum = Vector3::zero();
  size_t h = h0;
  do {
    const size_t hNext = m.heNext[h];
    const Vector3& pi = p[m.tail(h)];
    sum += cross(p[m.tail(hNext)] - pi, p[m.tip(hNext)] - pi);
    h = hNext;
  } while (!triangle && h != h0);
  const double n2 = sum.norm2();
  if (isNormalSquare(n2)) return sum / std::sqrt(n2); // = unit(sum)
  return faceNormalRescaled(m, p, f);
}

void faceNormalsFromPositions(const MeshView& m, const Vector3* positions, Vector3* faceNormals);

// N_v = unit(Σ over v's corners of θ_c n_f), angle-weighted. Faces whose normal is undefined
// (degenerate) are left out, so one zero-area face does not spoil its vertices' normals; N_v is
// NaN only when none of v's faces has a normal.
void vertexNormalsFromFaceNormals(const MeshView& m, const Vector3* faceNormals, const double* cornerAngles,
                                  Vector3* vertexNormals);

} // namespace surface
} // namespace geometrycentral
