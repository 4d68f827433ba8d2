#pragma once
// Where a command's surface comes from — a mesh file (general or manifold reader), or the built-in
// torus generated in memory — and evaluating registry quantities on it.

#include "quantity_registry.h"

#include "geometrycentral/surface/surface_mesh.h"
#include "geometrycentral/surface/vertex_position_geometry.h"

#include <memory>
#include <string>
#include <vector>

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

// The quantity's values on this surface; a library error is re-thrown as
// "<surface>: cannot compute <quantity>: <reason>" on one line.
QuantityValues computeQuantity(const QuantityInfo& quantity, SurfaceInput& input);

// The vertex positions in dense order (the registry's vertexPositions).
std::vector<geometrycentral::Vector3> vertexPositionList(SurfaceInput& input);

} // namespace cli
} // namespace meshq
