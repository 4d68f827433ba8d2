#pragma once
// Which vertices lie on the boundary: on a ManifoldSurfaceMesh, the vertices of its boundary loops
// (O(boundary) after zeroing the flags); on a general mesh, those with an incident boundary edge (a
// single halfedge).

#include "mesh/mesh_view.h"

#include <vector>

namespace geometrycentral {
namespace surface {

// One flag per raw vertex index (char rather than bool, so kernels can read it as an array).
std::vector<char> vertexBoundaryFlags(const MeshView& m);

} // namespace surface
} // namespace geometrycentral
