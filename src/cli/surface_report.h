#pragma once
// The readable report printed by `meshq` (on the built-in torus, next to its exact values) and by
// `meshq info MESH`: element counts, topology, total area, the discrete Gauss–Bonnet check,
// pointwise curvature ranges, and the time each step took. Quantities come from the registry; a
// quantity the library cannot compute on this mesh is reported as unavailable, with the reason.

#include "builtin_torus.h"
#include "step_timer.h"
#include "surface_input.h"

#include <ostream>

namespace meshq {
namespace cli {

// `exact` is the torus's exact values, or nullptr for a file. The timer already holds the steps
// that produced `input`.
void printSurfaceReport(SurfaceInput& input, const ExactTorusValues* exact, StepTimer& timer, std::ostream& out);

} // namespace cli
} // namespace meshq
