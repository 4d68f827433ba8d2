#pragma once
// The combinatorial and diagonal parts of the polygon DEC (de Goes et al. 2020): 1-forms live on
// halfedges (each face owns its sides), so H = nHalfedges rows, exterior halfedges left empty.

#include "geometry/mesh_view.h"

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace geometrycentral {
namespace surface {

// H×V: for each interior halfedge h, −1 at its tail and +1 at its tip.
Eigen::SparseMatrix<double> assemblePolygonD0(const MeshView& m);
// F×H: +1 for every side of every face (no orientation signs: each side belongs to one face).
Eigen::SparseMatrix<double> assemblePolygonD1(const MeshView& m);
// Σ_{f ∋ v} A_f / deg(f) for each vertex: the lumped polygon mass.
Eigen::VectorXd polygonLumpedVertexAreas(const MeshView& m, const double* faceAreas);

} // namespace surface
} // namespace geometrycentral
