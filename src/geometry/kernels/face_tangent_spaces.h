#pragma once
// Face tangent spaces from edge lengths: each triangle laid out in the plane with f.halfedge()
// along the x-axis, and the rotations that carry vectors across edges between those frames.
// Vector2 values are read as complex numbers.

#include "mesh/mesh_view.h"
#include "geometrycentral/utilities/vector2.h"

namespace geometrycentral {
namespace surface {

// halfedgeVector[h] = h as a vector in its face's frame (triangles). Vertices A, B, C of the face
// from f.halfedge() = AB: A = 0, B = (ℓ_AB, 0), C = (w, y) with height y = 2A_f/ℓ_AB and
// w = ℓ_CA cos A = (ℓ_AB² + ℓ_CA² − ℓ_BC²) / 2ℓ_AB, negative when the angle at A is obtuse.
// (The reference takes w = ±√max(0, ℓ_CA² − y²) with a sign test: the same number, but it loses
// half the digits when the angle at A is near 90°.) Then AB ↦ B, BC ↦ C − B, CA ↦ −C. Exterior
// halfedges get NaN.
void halfedgeVectorsInFaceFromLengths(const MeshView& m, const double* edgeLength, const double* faceArea,
                                      Vector2* halfedgeVector);

// transport[h] = the unit rotation taking vectors in h.face()'s frame to h.twin().face()'s frame.
// For an edge with a = e.halfedge(), b = twin(a) (the first sibling on a general mesh):
// r = unit(−z_b / z_a), transport[a] = r, transport[b] = r⁻¹ = r̄. The halfedges of a boundary edge
// get NaN; siblings beyond the first (non-manifold edges) are left as the caller filled them (NaN).
void transportAcrossHalfedgesFromFaceVectors(const MeshView& m, const Vector2* halfedgeVector, Vector2* transport);

} // namespace surface
} // namespace geometrycentral
