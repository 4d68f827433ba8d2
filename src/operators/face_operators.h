#pragma once
// F×F operators on the face–edge pattern (faces sharing an edge).

#include "mesh/mesh_view.h"
#include "geometrycentral/utilities/vector2.h"

#include <Eigen/SparseCore>

#include <complex>

namespace geometrycentral {
namespace surface {

// Connection Laplacian on tangent vectors in faces, with unit weights (as the reference, which
// marks the choice of weights as open): for each edge shared by exactly two faces, a = e.halfedge()
// in face f and b = its twin in face g, L_ff += 1, L_gg += 1, L_gf = −T[a] and L_fg = −conj(T[a]),
// T = transportAcross (from h.face()'s frame to h.twin().face()'s), so the matrix is exactly
// Hermitian. Boundary and non-manifold edges couple nothing. Triangle meshes.
void assembleFaceConnectionLaplacian(const MeshView& m, const Vector2* transportAcross,
                                     Eigen::SparseMatrix<std::complex<double>>& L);

} // namespace surface
} // namespace geometrycentral
