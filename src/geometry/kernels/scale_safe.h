#pragma once
// Scale-safe norms and unit vectors for the kernels whose results do not depend on the mesh's
// scale (normals, angles, tangent frames, dihedral angles) and for lengths and areas, which are
// representable far beyond the range where their squares are.
//
// |v|² = x² + y² + z² underflows for components below about 1e-154 and overflows above about
// 1e154, although |v| itself is representable; a cross product of two edge vectors squares the
// scale once more (areas, normals: components below 1e-77 or above 1e77 put |n|² out of range).
// The plain formula is kept wherever |v|² is a normal finite double, so results there are bit for
// bit those of the plain formula and the fast loops only gain one well-predicted comparison. Only
// otherwise (|v|² zero, subnormal, infinite or NaN) a slow path rescales the inputs by an exact
// power of two, 2^−k with k the exponent of the largest |component| (std::ilogb), computes
// there, and scales back where the result has a dimension. Scaling by a power of two changes no
// significant bit (unless a component falls below the normal range, i.e. a face spans more than
// ~300 orders of magnitude), so the results equal the unit-scale ones to rounding.

#include "geometrycentral/utilities/vector3.h"

#include <algorithm>
#include <cfloat>
#include <cmath>

namespace geometrycentral {
namespace surface {

// Whether |v|² = n2 can be used as it is: a normal, finite, positive double.
inline bool isNormalSquare(double n2) { return n2 >= DBL_MIN && n2 <= DBL_MAX; }

inline double maxAbsComponent(const Vector3& v) {
  return std::max(std::fabs(v.x), std::max(std::fabs(v.y), std::fabs(v.z)));
}

// The exponent k with 2^−k · maxAbs in [1, 2), or 0 when maxAbs is zero or not finite (nothing
// to rescale: the plain formula's result stands).
inline int rescaleExponent(double maxAbs) { return maxAbs > 0. && maxAbs <= DBL_MAX ? std::ilogb(maxAbs) : 0; }

inline Vector3 ldexp(const Vector3& v, int k) {
  return Vector3{std::ldexp(v.x, k), std::ldexp(v.y, k), std::ldexp(v.z, k)};
}

// Slow paths (out of line: they are rare).
Vector3 unitRescaled(const Vector3& v);
double normRescaled(const Vector3& v);

// unit(v), also where |v|² is out of range. The same bits as unit(v) wherever |v|² is a normal
// double. A zero vector gives NaN, as unit(v).
inline Vector3 unitScaleSafe(const Vector3& v) {
  const double n2 = v.norm2();
  if (isNormalSquare(n2)) return v / std::sqrt(n2);
  return unitRescaled(v);
}

// |v|, also where |v|² is out of range (then to rounding, not bit for bit the plain formula,
// which gives 0, a few digits or inf there).
inline double normScaleSafe(const Vector3& v) {
  const double n2 = v.norm2();
  if (isNormalSquare(n2)) return std::sqrt(n2);
  return normRescaled(v);
}

} // namespace surface
} // namespace geometrycentral
