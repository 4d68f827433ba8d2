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

// Where a command reads its mesh from and how.
struct MeshSource {
  std::string path;   // a file, or "-" for standard input
  std::string format; // "obj", "ply", "off", "stl"; empty: from the file name's extension
  bool manifold = false; // readManifoldSurfaceMesh instead of readSurfaceMesh
};

// The mesh types the readers know, for --format.
const std::vector<std::string>& meshFormats();

// Reads the mesh with readManifoldSurfaceMesh (manifold) or readSurfaceMesh, from the file or from
// standard input. Throws UsageError when the type is unknown: standard input without --format, or
// a file name without a mesh extension and no --format. Other errors name the file ("<stdin>" for
// standard input). A file without faces (a point cloud, or faces the reader drops as degenerate)
// is refused: the readers give an empty mesh for it, on which every quantity is empty.
SurfaceInput readSurfaceFile(const MeshSource& source);

// The quantity's values on this surface; a library error is re-thrown as
// "<surface>: cannot compute <quantity>: <reason>" on one line.
QuantityValues computeQuantity(const QuantityInfo& quantity, SurfaceInput& input);

// The vertex positions in dense order (the registry's vertexPositions).
std::vector<geometrycentral::Vector3> vertexPositionList(SurfaceInput& input);

} // namespace cli
} // namespace meshq
