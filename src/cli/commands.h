#pragma once
// The commands of the meshq tool. Each returns the exit status (0) or throws: UsageError for a
// wrong command line, any other std::exception for a failure (see cli_errors.h).

#include "builtin_torus.h"
#include "rasterizer.h"
#include "render_field.h"
#include "surface_input.h"

#include <string>
#include <vector>

namespace meshq {
namespace cli {

// `meshq` with no command: the surface report on the built-in torus, with exact values.
int runBuiltinReport(const TorusParameters& torus, bool quiet);

// `meshq info MESH`: the surface report on a file.
int runInfo(const MeshSource& mesh, bool quiet);

// `meshq list`: every quantity with its element, value type, face degrees and definition; then the
// output types. `markdown`: the quantity reference page (docs/QUANTITIES.md) instead.
int runList(bool markdown);

struct ComputeOptions {
  MeshSource mesh;
  std::vector<std::string> quantities;
  std::string outputPath;
  bool plyAscii = false;
  bool quiet = false;
  double mollifyFactor = 1e-5; // tuftedLaplacian / tuftedLumpedMassMatrix
};
// `meshq compute MESH --quantity A,B --output FILE`.
int runCompute(const ComputeOptions& options);

enum class EdgeMode { Auto, On, Off };
struct RenderOptions {
  MeshSource mesh;
  std::string quantity;
  std::string outputPath;
  int width = 800, height = 600;
  EdgeMode edges = EdgeMode::Auto;
  ViewDirection view;
  AreaMode areaMode = AreaMode::Default;
  AverageTarget averageTo = AverageTarget::Vertices;
  bool averageToGiven = false; // --average-to given (refused for vertex and face quantities)
  bool fixedRange = false; // --range LO,HI given
  double rangeLow = 0., rangeHigh = 0.;
  std::string colourMap = "auto";
  bool quiet = false;
};
// `meshq render MESH --quantity NAME --output FILE.png [--size WxH]`.
int runRender(const RenderOptions& options);

} // namespace cli
} // namespace meshq
