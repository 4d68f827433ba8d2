#pragma once
// de Goes, Butts, Desbrun, "Discrete Differential Operators on Polygonal Meshes", ACM TOG 2020.
//
// Per face of degree d, with corner positions p_i, unit normal n and area A; side i runs from
// p_i to p_{i+1} (indices mod d), e_i = p_{i+1} − p_i, b_i = ½(p_i + p_{i+1}), c = corner average:
//   gradient      G = (1/A) [n]× Eᵀ Avg      3×d, column j: (1/2A) n × (p_{j+1} − p_{j−1})
//   sharp         U                          3×d, column i: (1/A) n × (b_i − c), side 1-form ↦ vector
//   flat          V                          d×3, row i: e_i − (e_i·n) n, vector ↦ side 1-form
//   projection    P = I − V U                d×d, removes what U reproduces
//   inner product M = A UᵀU + λ PᵀP           d×d, on side 1-forms (λ = polygonLambda)
//   Laplacian     L = Dᵀ M D                  d×d, on corner values ((D u)_i = u_{i+1} − u_i); PSD, L·1 = 0
// Sign convention (the reference's): n × e_i points into the face, so G = −∇ of the linear function
// with corner values u (U D = −G), and the divergence Gᵀ diag(A) makes (Gᵀ A) G positive semidefinite.

#include "mesh/mesh_view.h"
#include "operators/polygon_corners.h"
#include "geometrycentral/utilities/vector3.h"

#include <Eigen/SparseCore>

#include <array>
#include <complex>

namespace geometrycentral {
namespace surface {

// faceNormals, faceAreas per face; rows and columns are raw (= dense) indices.
// V×V Σ_f L_f.
void assemblePolygonLaplacian(const PolygonCorners& corners, const Vector3* positions, const Vector3* faceNormals,
                              const double* faceAreas, double lambda, Eigen::SparseMatrix<double>& L);
// 3F×V: rows 3f..3f+2 hold G_f.
void assemblePolygonGradient(const PolygonCorners& corners, const Vector3* positions, const Vector3* faceNormals,
                             const double* faceAreas, Eigen::SparseMatrix<double>& G);
// V×3F: A_f G_fᵀ per face.
void assemblePolygonDivergence(const PolygonCorners& corners, const Vector3* positions, const Vector3* faceNormals,
                               const double* faceAreas, Eigen::SparseMatrix<double>& divergence);
// H×H Σ_f M_f at the faces' halfedges (exterior halfedges get nothing).
void assemblePolygonInnerProduct(const PolygonCorners& corners, const Vector3* positions, const Vector3* faceNormals,
                                 const double* faceAreas, double lambda, Eigen::SparseMatrix<double>& M);
// unit(Σ_{f ∋ v} A_f n_f), the vertex normals the connection aligns with each face.
void computeAreaWeightedVertexNormals(const MeshView& m, const Vector3* faceNormals, const double* faceAreas,
                                      Vector3* vertexNormals);
// Complex V×V. Vertex i's tangent basis T_i (3×2) is carried into face f as
// S_i = (I − n_f n_fᵀ) Q T_i, where Q rotates the vertex normal n_v onto n_f
// (Q = I + [a]× + [a]×²/(1 + c), a = n_v × n_f, c = n_v·n_f; Q = −I when |c + 1| < 1e-5).
// The real 2d×2d face matrix is R_fᵀ (L_f ⊗ I₂) R_f, with block (i, j) = L_f(i, j) S_iᵀ S_j (the
// face frame cancels: only the projection onto the face plane remains). Its block (i, j) enters as
// z_ij = B(0,0) + i·B(1,0): ½z_ij at (v_i, v_j) and ½conj(z_ij) at (v_j, v_i), so the result is Hermitian.
void assemblePolygonConnectionLaplacian(const PolygonCorners& corners, const Vector3* positions, const Vector3* faceNormals,
                                        const double* faceAreas, double lambda, const Vector3* vertexNormals,
                                        const std::array<Vector3, 2>* vertexBases,
                                        Eigen::SparseMatrix<std::complex<double>>& L);

} // namespace surface
} // namespace geometrycentral
