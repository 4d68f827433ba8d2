#pragma once
// Integrated Gaussian curvature as angle defect, at vertices and in faces.

#include "mesh/mesh_view.h"

namespace geometrycentral {
namespace surface {

// K_v = 2π − Θ_v at interior vertices and 0 at boundary vertices (the reference convention: the
// boundary's geodesic curvature is not counted, so Σ K_v = 2πχ holds only on closed meshes).
void vertexAngleDefects(const MeshView& m, const double* angleSum, const char* vertexIsBoundary, double* curvature);

// K_f = −π + Σ of the face's three scaled angles θ̃ (triangles): the holonomy of the vertex frames
// around f. Summing over faces gives 2πχ on a closed mesh.
void faceAngleDefects(const MeshView& m, const double* scaledAngle, double* curvature);

} // namespace surface
} // namespace geometrycentral
