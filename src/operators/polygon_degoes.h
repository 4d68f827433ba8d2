#pragma once
// de Goes, Butts, Desbrun, "Discrete Differential Operators on Polygonal Meshes", ACM TOG 2020.
//
// Per face of degree d, with corner positions X (d×3), unit normal n and area A:
//   E = D X (side vectors e_i = p_{i+1} − p_i), B = Avg X (side midpoints), c = corner average;
//   gradient      G = (1/A) [n]× Eᵀ Avg          3×d, i.e. (1/A) Σ_i n × e_i (u_i + u_{i+1})/2
//   sharp         U = (1/A) [n]× (Bᵀ − c 1ᵀ)     3×d, side 1-form ↦ tangent vector
//   flat          V = E (I − n nᵀ)               d×3, vector ↦ side 1-form
//   projection    P = I − V U                    d×d, removes what U reproduces
//   inner product M = A UᵀU + λ PᵀP               d×d, on side 1-forms (λ = polygonLambda)
//   Laplacian     L = Dᵀ M D                      d×d, on corner values; PSD, L·1 = 0
// Sign convention (the reference's): n × e_i points into the face, so G = −∇ of the linear function
// with corner values u (U D = −G), and the divergence Gᵀ diag(A) makes (Gᵀ A) G positive semidefinite.

#include "geometry/mesh_view.h"
#include "geometrycentral/utilities/vector3.h"

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <array>
#include <complex>

namespace geometrycentral {
namespace surface {

// ---- Per-face matrices (X relative or absolute: all are translation invariant).
Eigen::MatrixXd polygonGradient(const Eigen::MatrixXd& X, const Eigen::Vector3d& n, double area);
Eigen::MatrixXd polygonSharp(const Eigen::MatrixXd& X, const Eigen::Vector3d& n, double area);
Eigen::MatrixXd polygonFlat(const Eigen::MatrixXd& X, const Eigen::Vector3d& n);
Eigen::MatrixXd polygonInnerProduct(const Eigen::MatrixXd& X, const Eigen::Vector3d& n, double area, double lambda);
Eigen::MatrixXd polygonLocalLaplacian(const Eigen::MatrixXd& X, const Eigen::Vector3d& n, double area, double lambda);

// Vertex i's tangent basis T_i (3×2) carried into face f: S_i = (I − n_f n_fᵀ) Q T_i, where Q
// rotates the vertex normal n_v onto n_f: Q = I + [a]× + [a]×²/(1 + c), a = n_v × n_f, c = n_v·n_f,
// or Q = −I when |c + 1| < 1e-5 (opposite normals).
Eigen::Matrix<double, 3, 2> vertexBasisInFacePlane(const Eigen::Vector3d& faceNormal, const Eigen::Vector3d& vertexNormal,
                                                   const std::array<Vector3, 2>& vertexBasis);

// ---- Mesh kernels (faceNormals, faceAreas per face; rows and columns are raw = dense indices).
// V×V Σ_f L_f.
Eigen::SparseMatrix<double> assemblePolygonLaplacian(const MeshView& m, const Vector3* positions,
                                                     const Vector3* faceNormals, const double* faceAreas, double lambda);
// 3F×V: rows 3f..3f+2 hold G_f.
Eigen::SparseMatrix<double> assemblePolygonGradient(const MeshView& m, const Vector3* positions,
                                                    const Vector3* faceNormals, const double* faceAreas);
// V×3F: A_f G_fᵀ per face.
Eigen::SparseMatrix<double> assemblePolygonDivergence(const MeshView& m, const Vector3* positions,
                                                      const Vector3* faceNormals, const double* faceAreas);
// H×H Σ_f M_f at the faces' halfedges (exterior halfedges get nothing).
Eigen::SparseMatrix<double> assemblePolygonInnerProduct(const MeshView& m, const Vector3* positions,
                                                        const Vector3* faceNormals, const double* faceAreas,
                                                        double lambda);
// unit(Σ_{f ∋ v} A_f n_f), the vertex normals the connection aligns with each face.
void computeAreaWeightedVertexNormals(const MeshView& m, const Vector3* faceNormals, const double* faceAreas,
                                      Vector3* vertexNormals);
// Complex V×V. The real 2d×2d face matrix is R_fᵀ (L_f ⊗ I₂) R_f, with block (i, j) = L_f(i, j) S_iᵀ S_j
// (the face frame cancels: only the projection onto the face plane remains). Its block (i, j) enters as
// z = B(0,0) + i·B(1,0): ½z at (v_i, v_j) and ½conj(z) at (v_j, v_i), so the result is Hermitian.
Eigen::SparseMatrix<std::complex<double>>
assemblePolygonConnectionLaplacian(const MeshView& m, const Vector3* positions, const Vector3* faceNormals,
                                   const double* faceAreas, double lambda, const Vector3* vertexNormals,
                                   const std::array<Vector3, 2>* vertexBases);

} // namespace surface
} // namespace geometrycentral
