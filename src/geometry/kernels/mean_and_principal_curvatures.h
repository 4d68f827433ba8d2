#pragma once
// Integrated mean curvature (Steiner formula) and pointwise principal curvatures.

#include "mesh/mesh_view.h"

#include <algorithm>
#include <cmath>

namespace geometrycentral {
namespace surface {

// H_v = ¼ Σ_{h out of v} β_e ℓ_e: each edge, seen as a thin cylinder of angle β_e, carries mean
// curvature ½ β_e ℓ_e, and half of it goes to each end. Integrated (units of length); positive
// on convex shapes. Works on any polygon mesh. "Out of v" is every halfedge whose tail is v (on
// a manifold mesh the exterior one at a boundary vertex too, where β = 0).
void meanCurvaturesFromDihedralAngles(const MeshView& m, const double* edgeLengths, const double* dihedralAngles,
                                      double* meanCurvatures);

// Pointwise principal curvatures from integrated H_v, K_v and the dual area A*_v:
// H = H_v/A*, K = K_v/A*, c = √max(0, H² − K); κ_min = H − c, κ_max = H + c. When H² < K (the two
// estimators disagree) c is 0 and κ_min = κ_max = H. A* = 0 gives ±inf or NaN.
enum class PrincipalCurvature { Min, Max };
inline double principalCurvature(PrincipalCurvature which, double integratedMean, double integratedGaussian,
                                 double dualArea) {
  const double H = integratedMean / dualArea;
  const double K = integratedGaussian / dualArea;
  const double c = std::sqrt(std::max(0., H * H - K));
  return which == PrincipalCurvature::Min ? H - c : H + c;
}

void principalCurvaturesFromMeanAndGaussian(size_t nVertices, PrincipalCurvature which, const double* meanCurvatures,
                                            const double* gaussianCurvatures, const double* dualAreas,
                                            double* curvatures);

} // namespace surface
} // namespace geometrycentral
