#include "surface_input.h"

#include "text_format.h"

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

QuantityValues computeQuantity(const QuantityInfo& quantity, SurfaceInput& input) {
  try {
    return quantity.evaluate(*input.geometry);
  } catch (const std::exception& e) {
    std::string reason = singleLine(e.what());
    const std::string ownPrefix = quantity.name + ": "; // library messages often start with the name
    if (reason.compare(0, ownPrefix.size(), ownPrefix) == 0) reason.erase(0, ownPrefix.size());
    throw std::runtime_error(input.description + ": cannot compute " + quantity.name + ": " + reason);
  }
}

std::vector<geometrycentral::Vector3> vertexPositionList(SurfaceInput& input) {
  QuantityValues positions = computeQuantity(findQuantity("vertexPositions"), input);
  std::vector<geometrycentral::Vector3> list(positions.nElements);
  for (size_t i = 0; i < list.size(); i++) list[i] = {positions.at(i, 0), positions.at(i, 1), positions.at(i, 2)};
  return list;
}

} // namespace cli
} // namespace meshq
