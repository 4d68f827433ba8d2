#pragma once
// Which vertices lie on the boundary: on a ManifoldSurfaceMesh, those whose v.halfedge() has an
// exterior twin; on a general mesh, those with an incident boundary edge (a single halfedge).

#include "geometry/mesh_view.h"

#include <vector>

namespace geometrycentral {
namespace surface {

// One flag per raw vertex index (char rather than bool, so kernels can read it as an array).
std::vector<char> vertexBoundaryFlags(const MeshView& m);

} // namespace surface
} // namespace geometrycentral
