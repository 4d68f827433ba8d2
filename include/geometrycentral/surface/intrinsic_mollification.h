#pragma once
// Intrinsic mollification (Sharp & Crane, "A Laplacian for Nonmanifold Triangle Meshes", SGP 2020,
// §4.5): adds one constant ε to every edge length so that every triangle satisfies the strict
// triangle inequality with margin δ, which removes zero-area faces and bounds the cotangents.
//
//   ε = max(0, max over the corners of every face of (ℓ_C − ℓ_A − ℓ_B + δ)),
//
// where, for the side A = h, B = next(h), C = next(next(h)) of each interior halfedge h, ℓ are the
// lengths of their edges. After the offset, ℓ_A + ℓ_B − ℓ_C ≥ δ for every corner. A mesh that
// already satisfies the margin is unchanged (ε = 0). Polygon faces: the three halfedges read are
// h, next(h), next(next(h)), as in the reference (use triangles; buildTuftedLaplacian triangulates
// polygon faces before it mollifies).
//
// Throws std::invalid_argument when edgeLengths does not belong to mesh, when a length is NaN,
// infinite or negative (naming the edge), or when the factor is negative or not finite.

#include "geometrycentral/surface/intrinsic_geometry_interface.h"
#include "geometrycentral/surface/surface_mesh.h"

namespace geometrycentral {
namespace surface {

// δ = relativeFactor × the mean edge length (the mean over all edges, each once).
void mollifyIntrinsic(SurfaceMesh& mesh, EdgeData<double>& edgeLengths, double relativeFactor = 1e-6);

// δ = absoluteFactor.
void mollifyIntrinsicAbsolute(SurfaceMesh& mesh, EdgeData<double>& edgeLengths, double absoluteFactor);

} // namespace surface
} // namespace geometrycentral
