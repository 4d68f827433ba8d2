#pragma once
// The combinatorial and diagonal parts of the polygon DEC (de Goes et al. 2020): 1-forms live on
// halfedges (each face owns its sides), so H = nHalfedges rows, exterior halfedges left empty.

#include "mesh/mesh_view.h"
#include "operators/polygon_corners.h"

#include <Eigen/SparseCore>

#include <vector>

namespace geometrycentral {
namespace surface {

// H×V: for each interior halfedge h, −1 at its tail and +1 at its tip.
void assemblePolygonD0(const PolygonCorners& corners, Eigen::SparseMatrix<double>& d0);
// F×H: +1 for every side of every face (no orientation signs: each side belongs to one face).
void assemblePolygonD1(const MeshView& m, Eigen::SparseMatrix<double>& d1);
// Σ_{f ∋ v} A_f / deg(f) for each vertex: the lumped polygon mass.
std::vector<double> polygonLumpedVertexAreas(const MeshView& m, const double* faceAreas);

} // namespace surface
} // namespace geometrycentral
