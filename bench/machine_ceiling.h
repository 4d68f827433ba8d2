#pragma once
// The machine's own 2-thread ceiling, beside the kernels (see machine_ceiling.cpp).

#include <string>

namespace bench {

void registerMachineCeilingBenchmarks(const std::string& meshName);

} // namespace bench
