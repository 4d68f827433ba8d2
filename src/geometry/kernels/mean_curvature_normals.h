#pragma once
// Integrated mean-curvature normals ½ L P from cotan weights (triangles only).

#include "mesh/mesh_view.h"
#include "geometrycentral/utilities/vector3.h"

namespace geometrycentral {
namespace surface {

// (HN)_v = ½ Σ_{edges (v, j)} w_e (p_v − p_j), i.e. ½ (L P)_v for the cotan Laplacian L: the
// gradient of the surface area with respect to p_v, ≈ H A*_v N_v, pointing outward on convex
// shapes. Not the same number as vertexMeanCurvatures times a normal.
void meanCurvatureNormalsFromCotanWeights(const MeshView& m, const Vector3* positions, const double* edgeCotanWeights,
                                          Vector3* meanCurvatureNormals);

} // namespace surface
} // namespace geometrycentral
