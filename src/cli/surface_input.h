#pragma once
// Where a command's surface comes from: a mesh file (general or manifold reader), or the built-in
// torus generated in memory.

#include "geometrycentral/surface/surface_mesh.h"
#include "geometrycentral/surface/vertex_position_geometry.h"

#include <memory>
#include <string>

namespace meshq {
namespace cli {

struct SurfaceInput {
  std::unique_ptr<geometrycentral::surface::SurfaceMesh> mesh;
  std::unique_ptr<geometrycentral::surface::VertexPositionGeometry> geometry;
  std::string description; // the file name, or a description of the generated surface
  bool manifoldReader = false;
};

// Reads `path` with readManifoldSurfaceMesh (manifold) or readSurfaceMesh. Errors name the file.
SurfaceInput readSurfaceFile(const std::string& path, bool manifold);

} // namespace cli
} // namespace meshq
