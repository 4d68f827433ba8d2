#pragma once
// Minimal value types for the bare loops: 3-vectors and complex numbers as plain doubles, with the
// textbook formulas (no NaN/inf special cases, like meshq's Vector2/Vector3).

#include <cmath>

namespace bench {

struct V3 {
  double x, y, z;
};
inline V3 load3(const double* p, int i) { return {p[3 * i], p[3 * i + 1], p[3 * i + 2]}; }
inline void store3(double* p, int i, V3 v) {
  p[3 * i] = v.x;
  p[3 * i + 1] = v.y;
  p[3 * i + 2] = v.z;
}
inline V3 operator+(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline V3 operator-(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline V3 operator*(double s, V3 a) { return {s * a.x, s * a.y, s * a.z}; }
inline double dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline V3 cross(V3 a, V3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
inline double norm(V3 a) { return std::sqrt(dot(a, a)); }
inline V3 unit(V3 a) { return (1. / norm(a)) * a; }

struct C2 {
  double re, im;
};
inline C2 load2(const double* p, int i) { return {p[2 * i], p[2 * i + 1]}; }
inline void store2(double* p, int i, C2 z) {
  p[2 * i] = z.re;
  p[2 * i + 1] = z.im;
}
inline C2 operator*(C2 a, C2 b) { return {a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re}; }
inline C2 operator*(double s, C2 a) { return {s * a.re, s * a.im}; }
inline C2 operator/(C2 a, C2 b) {
  double d = b.re * b.re + b.im * b.im;
  return {(a.re * b.re + a.im * b.im) / d, (a.im * b.re - a.re * b.im) / d};
}
inline C2 operator-(C2 a) { return {-a.re, -a.im}; }
inline C2 conj(C2 a) { return {a.re, -a.im}; }
inline double abs(C2 a) { return std::sqrt(a.re * a.re + a.im * a.im); }
inline C2 unit(C2 a) { return (1. / abs(a)) * a; }
inline C2 inverse(C2 a) { return C2{1., 0.} / a; }

} // namespace bench
