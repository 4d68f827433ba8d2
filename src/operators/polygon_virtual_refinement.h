#pragma once
// Bunge, Herholz, Kazhdan, Botsch, "Polygon Laplacian Made Simple", CGF 2020.
//
// Each face of degree d is refined into the fan of d triangles (p_i, p_{i+1}, x_f) around a virtual
// vertex x_f = Σ w_i p_i (weights: simplePolygonVirtualVertex). Linear finite elements on the fan
// give (d+1)×(d+1) matrices, which are restricted to the polygon's corners by the prolongation
// P = [I_d; wᵀ] (each corner keeps its value, x_f gets Σ w_i u_i): S_f = Pᵀ S_fan P.

#include "geometry/mesh_view.h"
#include "geometrycentral/utilities/vector3.h"

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace geometrycentral {
namespace surface {

// ---- Per-face matrices, from the d×3 corner positions X and the face's weights w.
// Fan cotan stiffness (½cot weights), skipping fan triangles whose doubled area is <= 1e-7
// (an absolute threshold, kept from the reference), prolongated.
Eigen::MatrixXd virtualRefinementStiffness(const Eigen::MatrixXd& X, const Eigen::VectorXd& w);
// Fan P1 mass (A/6 on the diagonal, A/12 off it, per fan triangle), prolongated.
Eigen::MatrixXd virtualRefinementMass(const Eigen::MatrixXd& X, const Eigen::VectorXd& w);

// ---- Mesh kernels. weights[h] is the weight of corner h.vertex() in face h.face() (interior h).
void computeVirtualVertexWeights(const MeshView& m, const Vector3* positions, double* weights);
// V×V: Σ_f S_f, Σ_f M_f, and diag of the row sums of each M_f.
Eigen::SparseMatrix<double> assembleVirtualRefinementLaplacian(const MeshView& m, const Vector3* positions,
                                                               const double* weights);
Eigen::SparseMatrix<double> assembleVirtualRefinementGalerkinMass(const MeshView& m, const Vector3* positions,
                                                                  const double* weights);
Eigen::SparseMatrix<double> assembleVirtualRefinementLumpedMass(const MeshView& m, const Vector3* positions,
                                                                const double* weights);

} // namespace surface
} // namespace geometrycentral
