// `meshq compute`: evaluate quantities and write them in the format the output's extension names.
// Everything that can be checked without the mesh (names, output type, whether the type can hold
// the quantities) is checked first; the output file appears only when everything succeeded. The
// quantities are computed one at a time as the format writes them (see output_formats.h).

#include "commands.h"

#include "atomic_output.h"
#include "cli_errors.h"
#include "output_formats.h"
#include "step_timer.h"
#include "surface_input.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>

namespace meshq {
namespace cli {

int runCompute(const ComputeOptions& options) {
  std::vector<const QuantityInfo*> quantities;
  for (const std::string& name : options.quantities) {
    const QuantityInfo* q = &findQuantity(name);
    if (std::find(quantities.begin(), quantities.end(), q) == quantities.end()) quantities.push_back(q);
  }
  if (quantities.empty()) throw UsageError("--quantity names no quantity");
  if (!std::isfinite(options.mollifyFactor) || options.mollifyFactor < 0.) {
    throw UsageError("--mollify-factor " + std::to_string(options.mollifyFactor) + " must be finite and non-negative");
  }
  quantityParameters().mollifyFactor = options.mollifyFactor;
  AtomicOutputFile::checkTarget(options.outputPath);
  const OutputFormat& format = outputFormatFor(options.outputPath);
  format.check(quantities);
  if (options.plyAscii && format.extension != ".ply") {
    throw UsageError("--ascii chooses ascii .ply output; " + options.outputPath + " is written as " + format.extension +
                     " (" + format.description + "), which has no ascii or binary choice");
  }

  StepTimer timer(!options.quiet);
  const auto start = std::chrono::steady_clock::now();
  SurfaceInput input = timer.run("read " + options.mesh.path, [&]() { return readSurfaceFile(options.mesh); });
  ExportInput exportInput{*input.mesh,
                          input.description,
                          options.outputPath,
                          input.manifoldReader,
                          options.plyAscii,
                          quantities,
                          [&](const QuantityInfo& q) {
                            return timer.run("compute " + q.name, [&]() { return computeQuantity(q, input); });
                          },
                          [&]() { return vertexPositionList(input); },
                          timer};
  // The temporary output exists from here: each quantity is written (or spilled) as soon as it is
  // computed, then released.
  AtomicOutputFile file(options.outputPath);
  format.write(exportInput, file.stream());
  timer.run("finish " + options.outputPath, [&]() { file.commit(); });

  if (!options.quiet) {
    std::cout << "wrote " << options.outputPath << ":";
    for (const QuantityInfo* q : quantities) std::cout << " " << q->name;
    double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << " (" << formatDuration(seconds) << ")\n";
  }
  return 0;
}

} // namespace cli
} // namespace meshq
