#pragma once
// The V×V operators on the vertex–edge pattern (each vertex and its neighbours, nnz = V + 2E
// without multi-edges): cotan Laplacian, P1 Galerkin mass matrix, vertex connection Laplacian.
// Triangle meshes; rows and columns are raw (= dense) vertex indices. Each writes its output argument.

#include "mesh/mesh_view.h"
#include "geometrycentral/utilities/vector2.h"

#include <Eigen/SparseCore>

#include <complex>

namespace geometrycentral {
namespace surface {

// Per edge (i, j) = (tail, tip) of e.halfedge(): L_ii += w_e, L_jj += w_e, L_ij = L_ji −= w_e.
// Positive semidefinite when the weights are non-negative; rows sum to 0.
void assembleCotanLaplacian(const MeshView& m, const double* edgeCotanWeights, Eigen::SparseMatrix<double>& L);

// P1 mass, ∫ φ_i φ_j: per triangle A/6 on the diagonal and A/12 between its vertices. Assembled
// per edge: M_ij = Σ_{f ∋ ij} A_f/12 and M_ii = Σ_j M_ij (each triangle at i has two edges at i).
void assembleVertexGalerkinMassMatrix(const MeshView& m, const double* faceAreas, Eigen::SparseMatrix<double>& M);

// (Lx)_i = Σ_j w_ij (x_i − r_{j→i} x_j) on tangent vectors at vertices (Sharp, Soliman, Crane,
// "The Vector Heat Method", 2019, §5.3). With r = transportAlong[e.halfedge()], the rotation from
// the tail's frame to the tip's: L_ij = −w_e·conj(r) (row tail), L_ji = −w_e·r, so the matrix is
// exactly Hermitian. Where r is NaN (an endpoint without a tangent frame) those two entries are
// NaN; the diagonal is always Σ w_e.
void assembleVertexConnectionLaplacian(const MeshView& m, const double* edgeCotanWeights, const Vector2* transportAlong,
                                       Eigen::SparseMatrix<std::complex<double>>& L);

} // namespace surface
} // namespace geometrycentral
