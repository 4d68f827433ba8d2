#pragma once
// Bunge, Herholz, Kazhdan, Botsch, "Polygon Laplacian Made Simple", CGF 2020.
//
// Each face of degree d is refined into the fan of d triangles (p_i, p_{i+1}, x_f) around a virtual
// vertex x_f = Σ w_i p_i (weights: simplePolygonVirtualVertex). Linear finite elements on the fan
// give (d+1)×(d+1) matrices F, which are restricted to the polygon's corners by the prolongation
// P = [I_d; wᵀ] (each corner keeps its value, x_f gets Σ w_i u_i): S_f = Pᵀ F P, that is
// S_f(a, b) = F(a, b) + w_a F(x, b) + F(a, x) w_b + w_a w_b F(x, x).
//   stiffness: ½cot weights per fan edge, skipping fan triangles whose doubled area is ≤ 1e-7
//              (an absolute threshold, kept from the reference);
//   mass:      A/6 on the diagonal and A/12 off it, per fan triangle of area A.

#include "mesh/mesh_view.h"
#include "operators/polygon_corners.h"
#include "geometrycentral/utilities/vector3.h"

#include <Eigen/SparseCore>

namespace geometrycentral {
namespace surface {

// weights[h] is the weight of corner h.vertex() in face h.face() (interior h). The assemblers read
// no weight of a triangle (theirs are 1/3), so weights may be null when every face is a triangle.
void computeVirtualVertexWeights(const MeshView& m, const Vector3* positions, double* weights);
// V×V: Σ_f S_f, Σ_f M_f, and diag of the row sums of each M_f.
void assembleVirtualRefinementLaplacian(const PolygonCorners& corners, const Vector3* positions, const double* weights,
                                        Eigen::SparseMatrix<double>& L);
void assembleVirtualRefinementGalerkinMass(const PolygonCorners& corners, const Vector3* positions, const double* weights,
                                           Eigen::SparseMatrix<double>& M);
void assembleVirtualRefinementLumpedMass(const PolygonCorners& corners, const Vector3* positions, const double* weights,
                                         Eigen::SparseMatrix<double>& M);

} // namespace surface
} // namespace geometrycentral
