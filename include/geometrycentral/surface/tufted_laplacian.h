#pragma once
// The tufted Laplacian: a cotan Laplacian and lumped mass matrix for any triangle (or polygon)
// mesh — non-manifold, with boundary, with degenerate faces — that is positive semidefinite with
// non-negative off-diagonal weights (−L_ij ≥ 0) and a positive mass. Sharp & Crane, "A Laplacian
// for Nonmanifold Triangle Meshes", SGP 2020.
//
// Construction: (1) edge lengths from the vertex positions, (2) optional intrinsic mollification
// (intrinsic_mollification.h), (3) the tufted cover: every face is doubled into a front sheet (the
// face) and a back sheet (the face reversed), and around every edge the sheets are glued in the
// angular order of the faces about the edge, so that the cover is a closed, oriented, edge-manifold
// triangulation with the same vertices, (4) flips to its intrinsic Delaunay triangulation
// (simple_idt.h, FlipType::Euclidean, delaunayEPS = 1e-6), (5) the cotan Laplacian and lumped
// (barycentric) mass of the cover, both halved, since the cover has twice the area. So M's
// diagonal sums to the input's total area (the area of the mollified lengths when mollified) and
// L·1 = 0.
//
// Conventions: rows and columns are the dense vertex indices (mesh.getVertexIndices()). A vertex
// without faces would get a zero row and column and zero mass (meshq meshes have none; Python's
// meshq.robust_laplacian places such vertices back as zero rows). Without mollification a
// degenerate face gives infinite or NaN entries (as in the reference) unless the flips remove it;
// with a factor > 0 (robust_laplacian's default is 1e-5) every face of the cover has a positive area.
//
// Beyond the reference (which asserts triangular faces): a polygon face of degree d is first
// split into the fan of d − 2 triangles (v0, v_i, v_{i+1}) from f.halfedge()'s tail — the
// triangulation ManifoldSurfaceMesh::triangulate and the STL writer make — and its diagonals
// are ordinary edges of the input (two sheets each in the cover, mollified like the rest). On a
// planar face the choice does not matter: the flips of step (4) make the face's triangles Delaunay
// whatever the fan, so the result depends only on the face's geometry; on a non-planar face the
// fan fixes the intrinsic surface, as any triangulation would. The matrices equal those of the reference on the mesh fan-triangulated first.
// Angular order at an edge with three or more faces: the angle of each face's third vertex about
// the edge (from e.halfedge()'s tail, in the basis of Vector3::buildTangentBasis of the edge
// vector), decreasing, sorted by std::sort as the reference does; a face whose angle is undefined
// (a coincident vertex) counts as angle −4, below every other. Edges of one or two faces need no
// order. Faces whose angle ties are interchangeable only if they are geometrically identical (a
// duplicated face); the order std::sort gives them is the reference's.
//
// Throws std::invalid_argument when a position is NaN or infinite (naming the vertex) or when the
// factor is negative or not finite; std::runtime_error when the cover exceeds 2^31 halfedges.

#include "geometrycentral/numerical/linear_algebra_utilities.h"
#include "geometrycentral/surface/embedded_geometry_interface.h"
#include "geometrycentral/surface/intrinsic_geometry_interface.h"
#include "geometrycentral/surface/surface_mesh.h"

#include <tuple>

namespace geometrycentral {
namespace surface {

// (L, M) of the tufted cover (see above); the mollification δ is relativeMollificationFactor × the
// mean edge length (0: none). The input mesh and geometry are not modified. No copy of a compressed
// mesh is made: the cover is built, flipped and assembled on plain arrays read from the mesh's (an
// edited, uncompressed mesh is read through a compressed copy).
std::tuple<SparseMatrix<double>, SparseMatrix<double>>
buildTuftedLaplacian(SurfaceMesh& mesh, EmbeddedGeometryInterface& geom, double relativeMollificationFactor = 0.);

// Turns a general SurfaceMesh (not a ManifoldSurfaceMesh: std::invalid_argument) and its edge
// lengths into the tufted cover, in place, with the reference's element order: each face f gets a
// duplicate (duplicateFace, then invertOrientation: the back sheet) in face order, then, edge by
// edge, the sheets around each original edge are glued pairwise by separateToNewEdge (new edges
// take the original's length). With posGeom the faces around an edge are glued in angular order
// (see above), else in the edge's sibling order. Polygon faces are doubled as they are (the cover of
// a polygon mesh is a polygon mesh). The mesh is left uncompressed.
void buildIntrinsicTuftedCover(SurfaceMesh& mesh, EdgeData<double>& edgeLengths,
                               EmbeddedGeometryInterface* posGeom = nullptr);

// meshq extension: the intrinsic Delaunay cotan Laplacian and lumped mass of a triangle mesh,
// without a cover: the geometry's edge lengths, optionally mollified (δ = relativeMollificationFactor
// × the mean edge length), flipped to Delaunay on a copy of the mesh (flipToDelaunay: boundary and
// non-manifold edges are kept), then L = the cotan Laplacian, M = the lumped mass matrix of the
// flipped triangulation (not halved: M sums to the total area). The mesh and geometry are not
// modified. On a manifold mesh L is PSD with non-negative weights wherever every edge could be
// flipped; use buildTuftedLaplacian for non-manifold input. Throws as flipToDelaunay does.
std::tuple<SparseMatrix<double>, SparseMatrix<double>>
buildIntrinsicDelaunayLaplacian(SurfaceMesh& mesh, IntrinsicGeometryInterface& geom,
                                double relativeMollificationFactor = 0.);

} // namespace surface
} // namespace geometrycentral
