#pragma once
// Vector2: a POD 2D vector that doubles as a complex number x + iy.
// Products and quotients of two Vector2 are complex products and quotients.

#include "geometrycentral/utilities/vector3.h"

#include <cmath>
#include <complex>
#include <functional>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>

namespace geometrycentral {

struct Vector2 {
  double x;
  double y;

  static Vector2 zero() { return Vector2{0., 0.}; }
  static Vector2 constant(double c) { return Vector2{c, c}; }
  static Vector2 infinity() {
    const double inf = std::numeric_limits<double>::infinity();
    return Vector2{inf, inf};
  }
  static Vector2 undefined() {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return Vector2{nan, nan};
  }
  // (cos θ, sin θ)
  static Vector2 fromAngle(double theta) { return Vector2{std::cos(theta), std::sin(theta)}; }
  static Vector2 fromComplex(std::complex<double> c) { return Vector2{c.real(), c.imag()}; }

  double& operator[](int index) { return (&x)[index]; }
  double operator[](int index) const { return (&x)[index]; }

  operator std::complex<double>() const { return std::complex<double>(x, y); }

  // Complex product and quotient.
  Vector2 operator*(const Vector2& v) const { return Vector2{x * v.x - y * v.y, x * v.y + y * v.x}; }
  Vector2 operator/(const Vector2& v) const {
    double d = v.x * v.x + v.y * v.y;
    return Vector2{(x * v.x + y * v.y) / d, (y * v.x - x * v.y) / d};
  }
  Vector2 operator+(const Vector2& v) const { return Vector2{x + v.x, y + v.y}; }
  Vector2 operator-(const Vector2& v) const { return Vector2{x - v.x, y - v.y}; }
  Vector2 operator-() const { return Vector2{-x, -y}; }
  template <typename T>
  Vector2 operator*(T s) const {
    return Vector2{x * s, y * s};
  }
  // Multiplies by 1/s.
  Vector2 operator/(double s) const {
    const double r = 1. / s;
    return Vector2{x * r, y * r};
  }

  Vector2& operator+=(const Vector2& v) { x += v.x; y += v.y; return *this; }
  Vector2& operator-=(const Vector2& v) { x -= v.x; y -= v.y; return *this; }
  Vector2& operator*=(const Vector2& v) { *this = *this * v; return *this; }
  Vector2& operator/=(const Vector2& v) { *this = *this / v; return *this; }
  Vector2& operator*=(double s) { x *= s; y *= s; return *this; }
  Vector2& operator/=(double s) { x /= s; y /= s; return *this; }

  bool operator==(const Vector2& v) const { return x == v.x && y == v.y; }
  bool operator!=(const Vector2& v) const { return !(*this == v); }

  // Rotations; `rotate` (deprecated) is clockwise.
  Vector2 rotateCW(double theta) const {
    const double c = std::cos(theta), s = std::sin(theta);
    return Vector2{c * x + s * y, -s * x + c * y};
  }
  Vector2 rotateCCW(double theta) const { return rotateCW(-theta); }
  Vector2 rotate(double theta) const { return rotateCW(theta); }
  Vector2 rotate90() const { return Vector2{-y, x}; }

  Vector2 pow(double p) const { return fromComplex(std::pow(std::complex<double>(*this), p)); }
  Vector2 pow(Vector2 p) const { return fromComplex(std::pow(std::complex<double>(*this), std::complex<double>(p))); }
  Vector2 conj() const { return Vector2{x, -y}; }
  Vector2 inv() const { return Vector2{1., 0.} / *this; }

  // atan2(y, x) in (−π, π].
  double arg() const { return std::atan2(y, x); }
  double norm() const { return std::sqrt(x * x + y * y); }
  double norm2() const { return x * x + y * y; }
  Vector2 normalize() const { return *this / norm(); }
  Vector2 unit() const { return normalize(); }
  // Unchanged if |v| <= mag, else normalised.
  Vector2 normalizeCutoff(double mag = 0.) const {
    double n = norm();
    if (n <= mag) return *this;
    return *this / n;
  }

  bool isFinite() const { return std::isfinite(x) && std::isfinite(y); }
  bool isDefined() const { return !std::isnan(x) && !std::isnan(y); }
};

template <typename T>
inline Vector2 operator*(T s, const Vector2& v) {
  return Vector2{s * v.x, s * v.y};
}

inline double arg(const Vector2& v) { return v.arg(); }
inline double norm(const Vector2& v) { return v.norm(); }
inline double norm2(const Vector2& v) { return v.norm2(); }
inline double dot(const Vector2& u, const Vector2& v) { return u.x * v.x + u.y * v.y; }
inline Vector2 unit(const Vector2& v) { return v.normalize(); }
inline Vector2 normalize(const Vector2& v) { return v.normalize(); }
inline Vector2 normalizeCutoff(const Vector2& v, double mag = 0.) { return v.normalizeCutoff(mag); }
inline bool isfinite(const Vector2& v) { return v.isFinite(); }
inline bool isDefined(const Vector2& v) { return v.isDefined(); }
inline double sum(const Vector2& v) { return v.x + v.y; }
// The scalar uₓv_y − u_yvₓ.
inline double cross(const Vector2& u, const Vector2& v) { return u.x * v.y - u.y * v.x; }
// (0, 0, uₓv_y − u_yvₓ): the cross product of u and v read as vectors of the plane z = 0.
inline Vector3 cross3(const Vector2& u, const Vector2& v) { return Vector3{0., 0., cross(u, v)}; }
// Unsigned angle in [0, π].
inline double angle(const Vector2& u, const Vector2& v) {
  double c = dot(unit(u), unit(v));
  c = c > 1. ? 1. : (c < -1. ? -1. : c);
  return std::acos(c);
}
// Signed angle from u to v, counter-clockwise positive.
inline double orientedAngle(const Vector2& u, const Vector2& v) {
  Vector2 a = unit(u), b = unit(v);
  return std::atan2(cross(a, b), dot(a, b));
}
inline Vector2 clamp(const Vector2& v, const Vector2& lo, const Vector2& hi) {
  return Vector2{v.x > hi.x ? hi.x : (v.x < lo.x ? lo.x : v.x), v.y > hi.y ? hi.y : (v.y < lo.y ? lo.y : v.y)};
}
inline Vector2 componentwiseMin(const Vector2& u, const Vector2& v) {
  return Vector2{std::fmin(u.x, v.x), std::fmin(u.y, v.y)};
}
inline Vector2 componentwiseMax(const Vector2& u, const Vector2& v) {
  return Vector2{std::fmax(u.x, v.x), std::fmax(u.y, v.y)};
}

// Prints "<x, y>".
inline std::ostream& operator<<(std::ostream& out, const Vector2& v) {
  out << "<" << v.x << ", " << v.y << ">";
  return out;
}
inline std::istream& operator>>(std::istream& in, Vector2& v) {
  in >> v.x >> v.y;
  return in;
}

} // namespace geometrycentral

namespace std {
template <>
struct hash<geometrycentral::Vector2> {
  size_t operator()(const geometrycentral::Vector2& v) const {
    size_t hx = std::hash<double>{}(v.x), hy = std::hash<double>{}(v.y);
    return hx ^ (hy + 0x9e3779b97f4a7c15ULL + (hx << 6) + (hx >> 2));
  }
};
inline std::string to_string(geometrycentral::Vector2 v) {
  std::ostringstream out;
  out << v;
  return out.str();
}
} // namespace std
