// `meshq render`: a picture of the surface coloured by a per-vertex (interpolated) or per-face
// (flat) scalar quantity, written as PNG.

#include "commands.h"

#include "atomic_output.h"
#include "cli_errors.h"
#include "png_writer.h"
#include "step_timer.h"
#include "surface_input.h"
#include "surface_picture.h"
#include "text_format.h"

#include <algorithm>
#include <cctype>
#include <iostream>

namespace meshq {
namespace cli {

namespace {

void checkRenderable(const QuantityInfo& q) {
  bool scalar = q.valueType == ValueType::Real || q.valueType == ValueType::Index;
  bool onVerticesOrFaces = q.element == ElementKind::Vertex || q.element == ElementKind::Face;
  if (!scalar || !onVerticesOrFaces) {
    throw UsageError("render colours by a per-vertex or per-face number, but " + q.name + " is " +
                     describeQuantityKind(q));
  }
}

void checkPngPath(const std::string& path) {
  std::string lower = path;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (lower.size() < 4 || lower.compare(lower.size() - 4, 4, ".png") != 0) {
    throw UsageError(path + ": render writes PNG pictures; give an output ending in .png");
  }
}

// Mesh edges are worth drawing when faces get enough pixels to show them.
bool edgesWanted(EdgeMode mode, size_t nFaces, int width, int height) {
  if (mode != EdgeMode::Auto) return mode == EdgeMode::On;
  return double(width) * double(height) >= 250. * double(std::max<size_t>(nFaces, 1));
}

} // namespace

int runRender(const RenderOptions& options) {
  const QuantityInfo& quantity = findQuantity(options.quantity);
  checkRenderable(quantity);
  checkPngPath(options.outputPath);
  AtomicOutputFile::checkTarget(options.outputPath);

  StepTimer timer(!options.quiet);
  SurfaceInput input =
      timer.run("read " + options.meshPath, [&]() { return readSurfaceFile(options.meshPath, options.manifold); });
  if (input.mesh->nFaces() == 0) throw std::runtime_error(input.description + ": nothing to draw (the mesh has no faces)");
  QuantityValues values = timer.run("compute " + quantity.name, [&]() { return computeQuantity(quantity, input); });

  PictureRequest request;
  request.perVertex = quantity.element == ElementKind::Vertex;
  request.values = values.values;
  request.range = robustColourRange(values.values);
  request.surface = fanTriangulate(input.mesh->getFaceVertexList(), vertexPositionList(input));
  request.drawEdges = edgesWanted(options.edges, input.mesh->nFaces(), options.width, options.height);
  request.view = options.view;
  request.width = options.width;
  request.height = options.height;
  request.title = quantity.name;
  request.subtitle = std::string(request.perVertex ? "per vertex" : "per face") +
                     "; colours span the 2nd-98th percentile" +
                     (request.range.diverging ? ", symmetric about 0" : "");

  Image image = timer.run("render", [&]() { return renderPicture(request); });
  timer.run("write " + options.outputPath, [&]() {
    AtomicOutputFile file(options.outputPath);
    writePng(image, file.stream());
    file.commit();
  });

  if (!options.quiet) {
    const ColourRange& r = request.range;
    std::cout << formatted("%s (%s): 2nd-98th percentiles [%.6g, %.6g]; %s colour map over [%.6g, %.6g]%s; %zu "
                           "values clamped, %zu non-finite drawn grey\n",
                           quantity.name.c_str(), request.perVertex ? "per vertex, interpolated" : "per face, flat",
                           r.percentile2, r.percentile98, r.diverging ? "diverging" : "sequential", r.low, r.high,
                           r.diverging ? " (symmetric about 0)" : "", r.clampedCount, r.nonFiniteCount);
    std::cout << formatted("wrote %s (%d x %d)\n", options.outputPath.c_str(), options.width, options.height);
  }
  return 0;
}

} // namespace cli
} // namespace meshq
