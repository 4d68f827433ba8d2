#pragma once
// Per-vertex sums over corners — dual areas and angle sums — and the corner angles rescaled by
// them. Arrays are indexed by raw element index; corners share the halfedge numbering. These
// work on polygons too (the areas and angles may come from the embedded overrides).

#include "mesh/mesh_view.h"

namespace geometrycentral {
namespace surface {

// dualArea[v] = Σ_{f ∋ v} A_f / 3: one third of every incident face, whatever its degree (so on
// polygon meshes the total differs from the surface area). Faces are summed in index order.
void vertexDualAreasFromFaceAreas(const MeshView& m, const double* faceArea, double* dualArea);

// angleSum[v] = Θ_v = Σ θ_c over v's corners, summed in corner index order.
void vertexAngleSumsFromCornerAngles(const MeshView& m, const double* cornerAngle, double* angleSum);

// scaledAngle[c] = θ_c · 2π/Θ_v at interior vertices and θ_c · π/Θ_v at boundary vertices, so a
// vertex's scaled angles sum to 2π (π on the boundary). Exterior corner slots are untouched.
void cornerScaledAnglesFromAngleSums(const MeshView& m, const double* cornerAngle, const double* angleSum,
                                     const char* vertexIsBoundary, double* scaledAngle);

} // namespace surface
} // namespace geometrycentral
