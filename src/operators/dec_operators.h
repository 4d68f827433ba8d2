#pragma once
// The discrete exterior derivatives of discrete exterior calculus (DEC) on a triangle mesh, with
// the orientations of the reference: vertices carry 0-forms, edges 1-forms oriented along
// e.halfedge(), faces 2-forms oriented by their halfedge cycle. The Hodge stars are diagonal
// (diagonal_matrices.h): ⋆0 = diag(A*_v), ⋆1 = diag(w_e), ⋆2 = diag(1/A_f).

#include "geometry/mesh_view.h"

#include <Eigen/SparseCore>

namespace geometrycentral {
namespace surface {

// d0 (E×V): row e holds −1 at the tail and +1 at the tip of e.halfedge().
Eigen::SparseMatrix<double> assembleD0(const MeshView& m);

// d1 (F×E): row f holds, for each side h of f, +1 if h is its edge's halfedge() and −1 otherwise.
// d1·d0 = 0 exactly: around a face each vertex is entered once and left once.
Eigen::SparseMatrix<double> assembleD1(const MeshView& m);

} // namespace surface
} // namespace geometrycentral
