#pragma once
// Legacy name: HalfedgeMesh is a ManifoldSurfaceMesh.

#include "geometrycentral/surface/manifold_surface_mesh.h"

namespace geometrycentral {
namespace surface {
using HalfedgeMesh = ManifoldSurfaceMesh;
} // namespace surface
} // namespace geometrycentral
