#pragma once
// The surface `meshq` reports on when run without arguments: a torus of revolution, generated in
// memory, whose area and curvatures are known exactly.
//
// Torus with tube-centre radius R and tube radius r (R > r), angle u around the z axis and v
// around the tube: p(u, v) = ((R + r cos v) cos u, (R + r cos v) sin u, r sin v), outward normal.
// Exact values (c = cos v ∈ [−1, 1]; all are increasing in c):
//   area      4π² R r
//   K         c / (r (R + r c))                 ∈ [−1/(r(R − r)), 1/(r(R + r))]
//   H         (R + 2 r c) / (2 r (R + r c))     ∈ [(R − 2r)/(2r(R − r)), (R + 2r)/(2r(R + r))]
//   κ_max     1/r (the tube's circles)
//   κ_min     c / (R + r c)                     ∈ [−1/(R − r), 1/(R + r)]
//   χ = 0, genus 1, so Σ K = 0.

#include "surface_input.h"

#include <utility>

namespace meshq {
namespace cli {

struct TorusParameters {
  double majorRadius = 3.;
  double minorRadius = 1.;
  int tubeSegments = 64; // around the tube; 2× as many around the z axis
};

struct ExactTorusValues {
  double area;
  std::pair<double, double> gaussianCurvature, meanCurvature, minPrincipalCurvature, maxPrincipalCurvature;
};

// Regular (2n × n) grid in (u, v), each quad split into two triangles, as a ManifoldSurfaceMesh.
SurfaceInput makeBuiltinTorus(const TorusParameters& parameters);
ExactTorusValues exactTorusValues(const TorusParameters& parameters);

} // namespace cli
} // namespace meshq
