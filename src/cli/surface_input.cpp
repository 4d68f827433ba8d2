#include "surface_input.h"

#include "cli_errors.h"
#include "text_format.h"

#include "geometrycentral/surface/meshio.h"

#include <algorithm>
#include <cctype>
#include <iostream>
#include <stdexcept>

namespace meshq {
namespace cli {

using namespace geometrycentral::surface;

const std::vector<std::string>& meshFormats() {
  static const std::vector<std::string> formats = {"obj", "ply", "off", "stl"};
  return formats;
}

namespace {

const char* const kStandardInput = "<stdin>";

std::string formatList() {
  std::string list;
  for (const std::string& f : meshFormats()) list += (list.empty() ? "" : "|") + f;
  return list;
}

// The type to read `source` as: --format, else the lower-cased extension of the file name.
std::string meshTypeOf(const MeshSource& source) {
  if (!source.format.empty()) return source.format;
  if (source.path == "-") {
    throw UsageError("reading the mesh from standard input (-) needs --format " + formatList());
  }
  size_t slash = source.path.find_last_of('/');
  size_t dot = source.path.find_last_of('.');
  std::string extension;
  if (dot != std::string::npos && (slash == std::string::npos || dot > slash)) extension = source.path.substr(dot + 1);
  std::string lower = extension;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  for (const std::string& f : meshFormats()) {
    if (lower == f) return f;
  }
  throw UsageError(source.path + ": cannot tell the mesh type from the file name (" +
                   (extension.empty() ? std::string("no extension") : "extension '." + extension + "'") +
                   "); name it .obj, .ply, .off or .stl, or give --format " + formatList());
}

} // namespace

SurfaceInput readSurfaceFile(const MeshSource& source) {
  const std::string type = meshTypeOf(source);
  const bool fromStandardInput = source.path == "-";
  SurfaceInput input;
  input.description = fromStandardInput ? kStandardInput : source.path;
  input.manifoldReader = source.manifold;
  try {
    if (!fromStandardInput) {
      if (source.manifold) {
        std::unique_ptr<ManifoldSurfaceMesh> mesh;
        std::tie(mesh, input.geometry) = readManifoldSurfaceMesh(source.path, type);
        input.mesh = std::move(mesh);
      } else {
        std::tie(input.mesh, input.geometry) = readSurfaceMesh(source.path, type);
      }
    } else if (source.manifold) {
      std::unique_ptr<ManifoldSurfaceMesh> mesh;
      std::tie(mesh, input.geometry) = readManifoldSurfaceMesh(std::cin, type);
      input.mesh = std::move(mesh);
    } else {
      std::tie(input.mesh, input.geometry) = readSurfaceMesh(std::cin, type);
    }
  } catch (const std::exception& e) {
    // The readers name the file in their messages (streams as "<stream>"); make sure of it.
    std::string message = e.what();
    const std::string streamName = "<stream>";
    size_t at = message.find(streamName);
    if (fromStandardInput && at != std::string::npos) message.replace(at, streamName.size(), kStandardInput);
    if (message.find(input.description) == std::string::npos) message = input.description + ": " + message;
    throw std::runtime_error(message);
  }
  if (input.mesh->nFaces() == 0) {
    throw std::runtime_error(input.description + ": the file has no faces (only vertices, or faces the reader drops "
                                                 "as degenerate), so there is no surface to measure");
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
