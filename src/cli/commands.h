#pragma once
// The commands of the meshq tool. Each returns the exit status (0) or throws: UsageError for a
// wrong command line, any other std::exception for a failure (see cli_errors.h).

#include "builtin_torus.h"
#include "rasterizer.h"

#include <string>
#include <vector>

namespace meshq {
namespace cli {

// `meshq` with no command: the surface report on the built-in torus, with exact values.
int runBuiltinReport(const TorusParameters& torus, bool quiet);

// `meshq info MESH`: the surface report on a file.
int runInfo(const std::string& meshPath, bool manifold, bool quiet);

// `meshq list`: every quantity with its element, value type, face degrees and definition; then the
// output types. `markdown`: the quantity reference page (docs/QUANTITIES.md) instead.
int runList(bool markdown);

struct ComputeOptions {
  std::string meshPath;
  std::vector<std::string> quantities;
  std::string outputPath;
  bool manifold = false;
  bool plyAscii = false;
  bool quiet = false;
};
// `meshq compute MESH --quantity A,B --output FILE`.
int runCompute(const ComputeOptions& options);

enum class EdgeMode { Auto, On, Off };
struct RenderOptions {
  std::string meshPath;
  std::string quantity;
  std::string outputPath;
  bool manifold = false;
  int width = 800, height = 600;
  EdgeMode edges = EdgeMode::Auto;
  ViewDirection view;
  bool quiet = false;
};
// `meshq render MESH --quantity NAME --output FILE.png [--size WxH]`.
int runRender(const RenderOptions& options);

} // namespace cli
} // namespace meshq
