#pragma once
// Argument checks shared by the intrinsic-triangulation functions (mollification, Delaunay flips,
// the tufted and intrinsic Delaunay Laplacians): each throws std::invalid_argument naming the call,
// the element and the problem.

#include "geometrycentral/surface/surface_mesh.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace geometrycentral {
namespace surface {

// edgeLengths belongs to mesh, and every live edge's length is finite and (unless allowNegative) ≥ 0.
inline void checkEdgeLengths(const char* call, SurfaceMesh& mesh, const EdgeData<double>& edgeLengths,
                             bool allowNegative = false) {
  if (edgeLengths.getMesh() != &mesh) {
    throw std::invalid_argument(std::string(call) + ": edgeLengths is not an EdgeData of this mesh");
  }
  for (Edge e : mesh.edges()) {
    const double l = edgeLengths[e];
    if (!std::isfinite(l) || (!allowNegative && l < 0.)) {
      throw std::invalid_argument(std::string(call) + ": edge e" + std::to_string(e.getIndex()) + " has length " +
                                  std::to_string(l) + "; lengths must be finite and non-negative");
    }
  }
}

// A finite, non-negative scalar argument.
inline void checkFactor(const char* call, const char* name, double value) {
  if (!std::isfinite(value) || value < 0.) {
    throw std::invalid_argument(std::string(call) + ": " + name + " = " + std::to_string(value) +
                                " must be finite and non-negative");
  }
}

} // namespace surface
} // namespace geometrycentral
