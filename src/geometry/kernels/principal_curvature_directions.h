#pragma once
// Principal curvature directions as 2-symmetric tangent fields (Vector2 read as complex numbers,
// the direction angle doubled), in the vertex and face frames of the intrinsic tangent spaces.

#include "mesh/mesh_view.h"
#include "geometrycentral/utilities/vector2.h"

namespace geometrycentral {
namespace surface {

// D = −¼ Σ β_e z_h² / ℓ_e = −¼ Σ ℓ_e β_e e^{2iφ_h}, over the halfedges h leaving the vertex (z_h =
// halfedgeVectorsInVertex) or the sides of the face (z_h = halfedgeVectorsInFace). Each edge is
// a crease bending across its own direction, so arg(D)/2 follows the maximum-curvature direction
// on convex regions (the circumferential direction on a cylinder), and |D| ≈ ½(κ_max − κ_min)·A.
// Edges with β = 0 add nothing (so zero-length edges do not give 0/0); an undefined z_h (a
// vertex without a tangent space) makes D undefined.
void vertexPrincipalDirectionsFromDihedralAngles(const MeshView& m, const double* edgeLengths,
                                                 const double* dihedralAngles, const Vector2* halfedgeVectorsInVertex,
                                                 Vector2* directions);
// Triangles only.
void facePrincipalDirectionsFromDihedralAngles(const MeshView& m, const double* edgeLengths,
                                               const double* dihedralAngles, const Vector2* halfedgeVectorsInFace,
                                               Vector2* directions);

} // namespace surface
} // namespace geometrycentral
