#pragma once
// Every quantity and operator of the geometry API, as benchmark cases. A case is timed as a cold
// require on a fresh geometry whose direct dependencies (the reference's) were required
// beforehand, untimed: the time is the quantity's own kernel, the same work in both libraries.

#include "bench_api.h"

#include <functional>
#include <string>
#include <vector>

namespace bench {

struct QuantityCase {
  std::string name;                      // the member (or group) name, e.g. "faceAreas", "DECOperators"
  std::vector<std::string> dependencies; // cases required, untimed, before the timed one
  std::function<void(VertexPositionGeometry&)> require;
};

// All cases in declaration order (base, intrinsic, extrinsic, embedded).
const std::vector<QuantityCase>& quantityCases();
const QuantityCase& quantityCase(const std::string& name);

// Requires every quantity and operator, in declaration order.
void requireEverything(VertexPositionGeometry& geometry);

} // namespace bench
