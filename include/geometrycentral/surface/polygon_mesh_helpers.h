#pragma once
// Small dense building blocks of the polygon-mesh operators (see embedded_geometry_interface.h).
// A face of degree d is handled through its corners in next() order from f.halfedge(); its
// local d×3 position matrix has row i = p_i.
//
// Bunge, Herholz, Kazhdan, Botsch, "Polygon Laplacian Made Simple", CGF 2020.
// de Goes, Butts, Desbrun, "Discrete Differential Operators on Polygonal Meshes", TOG 2020.

#include "geometrycentral/surface/halfedge_element_types.h"

#include <Eigen/Core>

namespace geometrycentral {
namespace surface {

// Affine weights w (Σ w_i = 1) of Bunge et al.'s virtual vertex x = Σ w_i p_i of the polygon with
// rows p_i: x minimises Σ_i area(p_i, p_{i+1}, x)²; among the weights that express it, the ones of
// least Euclidean norm (they are not unique for planar polygons of degree ≥ 4). poly: d×3, d ≥ 3.
Eigen::VectorXd simplePolygonVirtualVertex(const Eigen::MatrixXd& poly);

// d×d, row i: ½ at columns i and i+1 (mod d) — values at vertices to values at side midpoints.
Eigen::MatrixXd polygonAveragingMatrix(const Face& f);
// d×d, row i: −1 at column i, +1 at column i+1 (mod d) — the difference along side i.
Eigen::MatrixXd polygonDerivativeMatrix(const Face& f);

// The cross-product matrix [n]×, so that [n]× u = n × u.
Eigen::Matrix3d bracket(const Eigen::Vector3d& n);
// u with its component along n removed (n need not be unit).
Eigen::Vector3d project(const Eigen::Vector3d& u, const Eigen::Vector3d& n);
// M ⊗ I₂: every entry m becomes the 2×2 block m·I.
Eigen::MatrixXd kroneckerWithI2(const Eigen::MatrixXd& M);

} // namespace surface
} // namespace geometrycentral
