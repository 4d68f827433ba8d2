// `meshq` (built-in torus) and `meshq info MESH`: the surface report.

#include "commands.h"

#include "surface_report.h"

#include <iostream>

namespace meshq {
namespace cli {

int runBuiltinReport(const TorusParameters& torus, bool quiet) {
  StepTimer timer(!quiet);
  SurfaceInput input = timer.run("generate torus", [&]() { return makeBuiltinTorus(torus); });
  ExactTorusValues exact = exactTorusValues(torus);
  printSurfaceReport(input, &exact, timer, std::cout);
  return 0;
}

int runInfo(const MeshSource& mesh, bool quiet) {
  StepTimer timer(!quiet);
  SurfaceInput input = timer.run("read mesh", [&]() { return readSurfaceFile(mesh); });
  printSurfaceReport(input, nullptr, timer, std::cout);
  return 0;
}

} // namespace cli
} // namespace meshq
