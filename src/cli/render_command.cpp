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
  checkRenderable(quantity, options.areaMode, options.averageToGiven);
  checkPngPath(options.outputPath);
  AtomicOutputFile::checkTarget(options.outputPath);

  StepTimer timer(!options.quiet);
  SurfaceInput input = timer.run("read " + options.mesh.path, [&]() { return readSurfaceFile(options.mesh); });
  auto compute = [&](const QuantityInfo& q) {
    return timer.run("compute " + q.name, [&]() { return computeQuantity(q, input); });
  };
  RenderField field = computeRenderField(quantity, input, options.areaMode, options.averageTo, compute);

  PictureRequest request;
  request.perVertex = field.perVertex;
  request.values = std::move(field.values);
  const bool noise = field.noiseBound >= 0.;
  if (options.fixedRange) {
    request.range = fixedColourRange(request.values, options.rangeLow, options.rangeHigh);
  } else if (noise) {
    // Zero up to rounding: one colour (the middle of the map), not rounding errors spread over it.
    request.range = fixedColourRange(request.values, 0., 0.);
    request.range.clampedCount = 0;
  } else {
    request.range = robustColourRange(request.values);
  }
  request.map = namedColourMap(options.colourMap, request.range);
  request.surface = fanTriangulate(input.mesh->getFaceVertexList(), vertexPositionList(input));
  request.drawEdges = edgesWanted(options.edges, input.mesh->nFaces(), options.width, options.height);
  request.view = options.view;
  std::string upReason = "given";
  if (request.view.upAxis < 0) request.view.upAxis = chooseUpAxis(request.surface.positions, upReason);
  std::string frontReason = "the default for a given --view";
  if (request.view.frontAxis == kChooseFront) {
    request.view.frontAxis = chooseFrontAxis(request.surface.positions, request.view.upAxis, frontReason);
  }
  request.width = options.width;
  request.height = options.height;
  request.title = field.title;
  std::string rangeNote = options.fixedRange ? formatted("colours span the given range [%g, %g]", options.rangeLow,
                                                         options.rangeHigh)
                          : noise             ? std::string("drawn as 0")
                                              : std::string("colours span the 2nd-98th percentile") +
                                        (request.range.diverging ? ", symmetric about 0" : "");
  request.subtitle = field.origin + (field.areaNote.empty() ? "" : "; " + field.areaNote) + "; " + rangeNote;
  std::string noiseNote;
  if (noise && field.noiseBound == 0.) {
    noiseNote = "all values are exactly 0";
  } else if (noise) {
    noiseNote = formatted("values are rounding noise (|v| <= %.2g, below 1e-8 x the natural scale %.3g)",
                          field.noiseBound, field.naturalScale);
  }
  request.caption = noiseNote;

  Image image = timer.run("render", [&]() { return renderPicture(request); });
  timer.run("write " + options.outputPath, [&]() {
    AtomicOutputFile file(options.outputPath);
    writePng(image, file.stream());
    file.commit();
  });

  if (!options.quiet) {
    const ColourRange& r = request.range;
    std::cout << formatted("%s (%s%s%s): 2nd-98th percentiles [%.6g, %.6g]; %s colour map over [%.6g, %.6g]%s%s; %zu "
                           "values clamped, %zu non-finite drawn grey\n",
                           field.title.c_str(), field.origin.c_str(), field.areaNote.empty() ? "" : ", ",
                           field.areaNote.c_str(), r.percentile2, r.percentile98,
                           options.colourMap != "auto" ? options.colourMap.c_str()
                           : r.diverging               ? "diverging"
                                                       : "sequential",
                           r.low, r.high, r.diverging ? " (symmetric about 0)" : "",
                           options.fixedRange ? " (given)" : "", r.clampedCount, r.nonFiniteCount);
    if (noise) std::cout << noiseNote << "\n";
    std::cout << formatted("view: azimuth %g, elevation %g, +%c up (%s), front %s (%s)\n",
                           request.view.azimuthDegrees, request.view.elevationDegrees, char('x' + request.view.upAxis),
                           upReason.c_str(), frontName(request.view).c_str(), frontReason.c_str());
    std::cout << formatted("wrote %s (%d x %d)\n", options.outputPath.c_str(), options.width, options.height);
  }
  return 0;
}

} // namespace cli
} // namespace meshq
