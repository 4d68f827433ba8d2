#pragma once
// Intrinsic Delaunay triangulation by edge flips on a length-based (intrinsic) triangulation
// (Bobenko & Springborn, "A Discrete Laplace–Beltrami Operator for Simplicial Surfaces", 2007;
// Sharp & Crane, "A Laplacian for Nonmanifold Triangle Meshes", SGP 2020). The mesh's connectivity
// and the edge lengths are modified together; vertex positions, if any, no longer describe the
// triangulation afterwards.

#include "geometrycentral/surface/intrinsic_geometry_interface.h"
#include "geometrycentral/surface/manifold_surface_mesh.h"

namespace geometrycentral {
namespace surface {

// Euclidean: an edge is Delaunay when its cotan weight ½(cot α + cot β) ≥ −delaunayEPS (α, β the
// angles opposite it), and a flip lays the diamond out in the plane to get the new length.
// Hyperbolic: the Delaunay condition and Ptolemy's length update of Penner coordinates
// (ℓ_cd = (ℓ_bc ℓ_ad + ℓ_ca ℓ_db)/ℓ_ab).
enum class FlipType { Euclidean = 0, Hyperbolic };

// Flips edges until every flippable edge is Delaunay; returns the number of flips. Queue
// discipline as in the reference: all edges in index order, then the four edges of each flipped
// diamond, so on a mesh the reference accepts the flips and their count are its own. Each flip is
// SurfaceMesh::flip(e, false) (the edge keeps its index and halfedges), so the mesh stays
// compressed and validateConnectivity() holds.
//
// Beyond the reference (which throws "boundary" on the first boundary edge and "nonmanifold" on
// the first non-manifold edge it meets): boundary edges and non-manifold edges (three or more
// faces) are never flipped; every other edge is flipped as needed. The result is the intrinsic
// Delaunay triangulation of a surface with boundary, with the non-manifold edges as constraints:
// every interior manifold edge then satisfies the Delaunay condition (except where a flip is
// impossible: an endpoint of degree 1, or a flipped length that would not be finite). Faces whose
// orientations disagree across an edge are flipped as SurfaceMesh::flip does (invert, flip,
// invert back).
//
// Edges of a polygon face are never flipped either (SurfaceMesh::flip refuses them; the reference
// skips them with FlipType::Hyperbolic and asserts triangles with FlipType::Euclidean): only
// triangle–triangle edges are flipped, so a polygon mesh keeps its polygons.
//
// Throws std::invalid_argument when edgeLengths does not belong to mesh, when a length is NaN,
// infinite or negative (naming the edge), or when delaunayEPS is NaN. Degenerate
// (zero-area) triangles are accepted: their cotangents are ±inf and the flips remove them where a
// flip can; mollifyIntrinsic first makes every triangle non-degenerate.
size_t flipToDelaunay(SurfaceMesh& mesh, EdgeData<double>& edgeLengths, FlipType flipType = FlipType::Euclidean,
                      double delaunayEPS = 1e-6);

} // namespace surface
} // namespace geometrycentral
