#pragma once
// World-space tangent bases (X, Y) of the intrinsic face and vertex frames: a tangent vector
// (a, b) of the frame is a X + b Y in R³. Both are orthonormal with X × Y = the unit normal.

#include "mesh/mesh_view.h"
#include "geometrycentral/utilities/vector2.h"
#include "geometrycentral/utilities/vector3.h"

#include <array>

namespace geometrycentral {
namespace surface {

using TangentBasis3 = std::array<Vector3, 2>;

// Face frame (x-axis along f.halfedge(), the convention of halfedgeVectorsInFace): X = the unit
// projection of f.halfedge()'s vector onto the face plane, Y = n × X. Any polygon.
void faceTangentBasesFromPositions(const MeshView& m, const Vector3* positions, const Vector3* faceNormals,
                                   TangentBasis3* bases);

// Vertex frame (polar angle φ_h = arg z_h of halfedgeVectorsInVertex, 0 along v.halfedge()):
// each edge at v, projected onto the tangent plane of N_v and turned back by −φ about N_v,
// estimates X; X is the unit average, Y = N × X. So X ≈ the projection of v.halfedge(). The edges
// are the outgoing halfedges (on a manifold mesh the exterior one at a boundary vertex included,
// at φ ≈ π); a general mesh has no halfedge leaving v along the boundary edge that ends at v, so
// that edge is added with the angle one corner past its neighbour, z·e^{iθ̃}. The same edges with
// the same angles thus enter on both mesh kinds, and the basis is the manifold one, turned with
// the frame. The turn uses cos φ = x/|z|, sin φ = y/|z|, without trigonometric calls. Zero-length
// edges add nothing.
// A vertex without a frame (an undefined z_h: non-manifold or inconsistently oriented, general
// meshes only) gets N.buildTangentBasis() instead, the reference's construction on general meshes:
// t = (1, 0, 0), or (0, 1, 0) when |t·N| > 0.9; X = unit(t × N), Y = unit(N × X). It is orthonormal
// with X × Y = N, but not tied to any halfedge (z_h stays undefined there); NaN only if N is.
void vertexTangentBasesFromVertexVectors(const MeshView& m, const Vector3* positions, const Vector3* vertexNormals,
                                         const Vector2* halfedgeVectorsInVertex, const double* cornerScaledAngles,
                                         TangentBasis3* bases);

} // namespace surface
} // namespace geometrycentral
