#pragma once
// A triangle's area, angles, cotangent weight and circumradius from its three side lengths.
// Shared by the cached intrinsic kernels and the EdgeLengthGeometry immediates, so both give the
// same bits. Degenerate input follows the formulas: a zero-length side makes the angles at its
// ends 0/0 = NaN, a zero area makes cotangents ±inf (or NaN when the numerator is 0 too).

#include "geometrycentral/utilities/utilities.h"

#include <cmath>
#include <utility>

namespace geometrycentral {
namespace surface {

// Heron's formula in Kahan's cancellation-free arrangement (W. Kahan, "Miscalculating Area and
// Angles of a Needle-like Triangle", 2014): with a ≥ b ≥ c,
//   A = ¼ √((a + (b + c)) (c − (a − b)) (c + (a − b)) (a + (b − c))).
// It equals √(s(s−a)(s−b)(s−c)) but keeps full relative accuracy for needles. Lengths violating
// the triangle inequality make the product negative; like the clamped Heron formula, they give 0.
inline double triangleAreaFromLengths(double a, double b, double c) {
  if (a < b) std::swap(a, b);
  if (b < c) std::swap(b, c);
  if (a < b) std::swap(a, b);
  double product = (a + (b + c)) * (c - (a - b)) * (c + (a - b)) * (a + (b - c));
  return 0.25 * std::sqrt(std::fmax(0., product));
}

// The angle between sides a and b (opposite side o), law of cosines:
//   θ = acos((a² + b² − o²) / 2ab), the cosine clamped to [−1, 1] against rounding.
inline double triangleAngleFromLengths(double a, double b, double opposite) {
  double cosine = (a * a + b * b - opposite * opposite) / (2. * a * b);
  return std::acos(clamp(cosine, -1., 1.));
}

// ½ cot θ_k for side ij of triangle (i, j, k) with area A: cot θ_k = (ℓ_jk² + ℓ_ki² − ℓ_ij²) / 4A.
inline double halfCotanFromLengths(double lij, double ljk, double lki, double area) {
  return (-lij * lij + ljk * ljk + lki * lki) / (8. * area);
}

// Circumradius R = abc / 4A.
inline double triangleCircumradiusFromLengths(double a, double b, double c, double area) {
  return a * b * c / (4. * area);
}

} // namespace surface
} // namespace geometrycentral
