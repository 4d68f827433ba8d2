#pragma once
// bare-solver/{factor-solve,resolve}/<mesh>: CHOLMOD called directly (bare_solvers.cpp); registers
// nothing in a build without SuiteSparse.

#include <string>

namespace bench {

void registerBareSolverBenchmarks(const std::string& meshName);

} // namespace bench
