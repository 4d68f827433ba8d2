#pragma once
// Elementary functions over arrays, evaluated several elements at a time.
//
// glibc's scalar atan2, atan and sincos take 8–16 ns per call, which made them most of the cost of
// corner angles, dihedral angles and vertex tangent frames. glibc also ships vector versions of
// them (libmvec, glibc ≥ 2.35 on x86-64): 4 lanes with AVX2, 2 with the baseline SSE2, 5–9×
// faster per element and within 4 ulp of the scalar functions (see docs/CONVENTIONS.md). Where
// libmvec is absent the functions below fall back to the scalar ones.
//
// Every element goes through the same vector routine whatever its position, the array length or
// the thread count (short tails are padded to a full vector), and the *One functions evaluate a
// single element by that routine too, so cached arrays, their blocks and the immediate
// single-element methods agree bit for bit.

#include <cstddef>

namespace geometrycentral {

// out[i] = atan2(y[i], x[i]) for i < n; out may be y or x.
void atan2Array(const double* y, const double* x, double* out, size_t n);
double atan2One(double y, double x);

// out[i] = atan(x[i]) for i < n; out may be x.
void atanArray(const double* x, double* out, size_t n);
double atanOne(double x);

// (sines[i], cosines[i]) = (sin a[i], cos a[i]) for i < n; either output may be a.
void sinCosArray(const double* a, double* sines, double* cosines, size_t n);
void sinCosOne(double a, double& sine, double& cosine);

} // namespace geometrycentral
