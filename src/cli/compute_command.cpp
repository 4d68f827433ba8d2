// `meshq compute`: evaluate quantities and write them in the format the output's extension names.
// Everything that can be checked without the mesh (names, output type, whether the type can hold
// the quantities) is checked first; the output file appears only when everything succeeded.

#include "commands.h"

#include "atomic_output.h"
#include "cli_errors.h"
#include "output_formats.h"
#include "step_timer.h"
#include "surface_input.h"

#include <algorithm>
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
  AtomicOutputFile::checkTarget(options.outputPath);
  const OutputFormat& format = outputFormatFor(options.outputPath);
  format.check(quantities);

  StepTimer timer(!options.quiet);
  SurfaceInput input =
      timer.run("read " + options.meshPath, [&]() { return readSurfaceFile(options.meshPath, options.manifold); });
  std::vector<ComputedQuantity> computed;
  for (const QuantityInfo* q : quantities) {
    computed.push_back({q, timer.run("compute " + q->name, [&]() { return computeQuantity(*q, input); })});
  }
  ExportInput exportInput{*input.mesh, vertexPositionList(input), input.description, input.manifoldReader,
                          options.plyAscii};
  timer.run("write " + options.outputPath, [&]() {
    AtomicOutputFile file(options.outputPath);
    format.write(exportInput, computed, file.stream());
    file.commit();
  });

  if (!options.quiet) {
    std::cout << "wrote " << options.outputPath << ":";
    for (const ComputedQuantity& q : computed) std::cout << " " << q.info->name;
    double seconds = 0.;
    for (const auto& step : timer.steps()) seconds += step.second;
    std::cout << " (" << formatDuration(seconds) << ")\n";
  }
  return 0;
}

} // namespace cli
} // namespace meshq
