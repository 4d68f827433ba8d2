#include "surface_input.h"

#include "geometrycentral/surface/meshio.h"

#include <stdexcept>

namespace meshq {
namespace cli {

using namespace geometrycentral::surface;

SurfaceInput readSurfaceFile(const std::string& path, bool manifold) {
  SurfaceInput input;
  input.description = path;
  input.manifoldReader = manifold;
  try {
    if (manifold) {
      std::unique_ptr<ManifoldSurfaceMesh> mesh;
      std::tie(mesh, input.geometry) = readManifoldSurfaceMesh(path);
      input.mesh = std::move(mesh);
    } else {
      std::tie(input.mesh, input.geometry) = readSurfaceMesh(path);
    }
  } catch (const std::exception& e) {
    // The readers name the file in their messages; make sure of it.
    std::string message = e.what();
    if (message.find(path) == std::string::npos) message = path + ": " + message;
    throw std::runtime_error(message);
  }
  return input;
}

} // namespace cli
} // namespace meshq
