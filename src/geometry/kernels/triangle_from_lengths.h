#pragma once
// A triangle's area, angles, cotangent weight and circumradius from its three side lengths.
// Shared by the cached intrinsic kernels and the EdgeLengthGeometry immediates, so both give the
// same bits. Degenerate input follows the formulas: a zero-length side between two equal ones
// makes the angles at its ends 0/0 = NaN, a zero area makes cotangents ±inf (or NaN when the
// numerator is 0 too).
// Areas and angles use W. Kahan's cancellation-free arrangements ("Miscalculating Area and Angles
// of a Needle-like Triangle", 2014), which keep full relative accuracy on needles and slivers.

#include "geometrycentral/utilities/utilities.h"
#include "utilities/vector_math.h"

#include <cmath>
#include <utility>

namespace geometrycentral {
namespace surface {

// Heron's formula in Kahan's arrangement: with a ≥ b ≥ c,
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

// The angle θ between sides a and b, opposite side c, in Kahan's arrangement (same paper):
// with a ≥ b, μ = c − (a − b) if b ≥ c, else b − (a − c), and
//   θ = 2 atan √( ((a − b) + c) μ / ((a + (b + c)) ((a − c) + b)) ).
// This is acos((a² + b² − c²) / 2ab) (the reference's formula) without its loss of digits near 0
// and π, where acos turns a rounding error ε of the cosine into an angle error of about ε/θ.
// Lengths violating the triangle inequality give the limits 0 or π, as the clamped law of
// cosines does; so does a zero-length side a or b, except when the other two sides are equal
// (the angle is then undefined: 0/0 = NaN, as in the reference).
// The angle is computed in two steps so that kernels can take the atan of a whole block at once
// (utilities/vector_math.h): the terms hold √(...) (the tangent of θ/2), or a negative value and
// the limit angle where the lengths violate the triangle inequality.
struct TriangleAngleTerms {
  double halfAngleTangent; // < 0: the angle is `limit`
  double limit;
};
inline TriangleAngleTerms triangleAngleTermsFromLengths(double a, double b, double c) {
  if (a < b) std::swap(a, b);
  double mu = b >= c ? c - (a - b) : b - (a - c);
  double numerator = ((a - b) + c) * mu;
  double denominator = (a + (b + c)) * ((a - c) + b);
  double ratio = numerator / denominator;
  if (ratio < 0.) return {-1., denominator < 0. ? PI : 0.}; // c too long: π; c too short: 0
  return {std::sqrt(ratio), 0.};
}
// θ from the terms and atan(terms.halfAngleTangent).
inline double triangleAngleFromTerms(const TriangleAngleTerms& terms, double atanOfHalfAngleTangent) {
  return terms.halfAngleTangent < 0. ? terms.limit : 2. * atanOfHalfAngleTangent;
}
inline double triangleAngleFromLengths(double a, double b, double c) {
  const TriangleAngleTerms terms = triangleAngleTermsFromLengths(a, b, c);
  return triangleAngleFromTerms(terms, atanOne(terms.halfAngleTangent));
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
