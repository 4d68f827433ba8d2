#include "builtin_torus.h"

#include "geometrycentral/surface/surface_mesh_factories.h"
#include "geometrycentral/utilities/utilities.h"

#include <cmath>
#include <cstdio>

namespace meshq {
namespace cli {

using namespace geometrycentral;
using namespace geometrycentral::surface;

SurfaceInput makeBuiltinTorus(const TorusParameters& parameters) {
  const double R = parameters.majorRadius, r = parameters.minorRadius;
  const size_t nV = size_t(parameters.tubeSegments), nU = 2 * nV;
  std::vector<Vector3> positions;
  positions.reserve(nU * nV);
  for (size_t i = 0; i < nU; i++) {
    double u = 2. * PI * double(i) / double(nU);
    for (size_t j = 0; j < nV; j++) {
      double v = 2. * PI * double(j) / double(nV);
      positions.push_back(Vector3{(R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u),
                                  r * std::sin(v)});
    }
  }
  // (i, j) → (i+1, j) → (i+1, j+1) → (i, j+1) is counter-clockwise seen from outside
  // (∂p/∂u × ∂p/∂v points outward).
  auto index = [&](size_t i, size_t j) { return (i % nU) * nV + (j % nV); };
  std::vector<std::vector<size_t>> triangles;
  triangles.reserve(2 * nU * nV);
  for (size_t i = 0; i < nU; i++) {
    for (size_t j = 0; j < nV; j++) {
      size_t a = index(i, j), b = index(i + 1, j), c = index(i + 1, j + 1), d = index(i, j + 1);
      triangles.push_back({a, b, c});
      triangles.push_back({a, c, d});
    }
  }
  SurfaceInput input;
  std::unique_ptr<ManifoldSurfaceMesh> mesh;
  std::tie(mesh, input.geometry) = makeManifoldSurfaceMeshAndGeometry(triangles, positions);
  input.mesh = std::move(mesh);
  input.manifoldReader = true;
  char description[160];
  std::snprintf(description, sizeof description, "built-in torus R = %g, r = %g, %zu x %zu grid, triangulated", R,
                r, nU, nV);
  input.description = description;
  return input;
}

ExactTorusValues exactTorusValues(const TorusParameters& parameters) {
  const double R = parameters.majorRadius, r = parameters.minorRadius;
  ExactTorusValues exact;
  exact.area = 4. * PI * PI * R * r;
  exact.gaussianCurvature = {-1. / (r * (R - r)), 1. / (r * (R + r))};
  exact.meanCurvature = {(R - 2. * r) / (2. * r * (R - r)), (R + 2. * r) / (2. * r * (R + r))};
  exact.minPrincipalCurvature = {-1. / (R - r), 1. / (R + r)};
  exact.maxPrincipalCurvature = {1. / r, 1. / r};
  return exact;
}

} // namespace cli
} // namespace meshq
