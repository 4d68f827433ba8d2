#pragma once
// The discrete exterior derivatives of discrete exterior calculus (DEC) on a triangle mesh, with
// the orientations of the reference: vertices carry 0-forms, edges 1-forms oriented along
// e.halfedge(), faces 2-forms oriented by their halfedge cycle. The Hodge stars are diagonal
// (diagonal_matrices.h): ⋆0 = diag(A*_v), ⋆1 = diag(w_e), ⋆2 = diag(1/A_f).

#include "mesh/mesh_view.h"

#include <Eigen/SparseCore>

namespace geometrycentral {
namespace surface {

// d0 (E×V): row e holds −1 at the tail and +1 at the tip of e.halfedge().
void assembleD0(const MeshView& m, Eigen::SparseMatrix<double>& d0);

// d1 (F×E): row f holds, for each side h of f, +1 if h points the same way as its edge's
// halfedge() and −1 otherwise, so d1·d0 = 0 exactly on every mesh (around a face each vertex is
// entered once and left once). On consistently oriented meshes this is the reference's "+1 iff h
// is e.halfedge()"; the reference breaks d1·d0 = 0 where two sides of an edge run the same way
// (non-orientable or inconsistently oriented general meshes, non-manifold edges).
void assembleD1(const MeshView& m, Eigen::SparseMatrix<double>& d1);

} // namespace surface
} // namespace geometrycentral
