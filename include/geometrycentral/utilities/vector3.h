#pragma once
// Vector3: a POD 3D vector. There is deliberately no Vector3 × Vector3 operator; use dot() or cross().

#include <array>
#include <cmath>
#include <functional>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>

namespace geometrycentral {

struct Vector3 {
  double x;
  double y;
  double z;

  static Vector3 zero() { return Vector3{0., 0., 0.}; }
  static Vector3 constant(double c) { return Vector3{c, c, c}; }
  static Vector3 infinity() {
    const double inf = std::numeric_limits<double>::infinity();
    return Vector3{inf, inf, inf};
  }
  static Vector3 undefined() {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return Vector3{nan, nan, nan};
  }

  double& operator[](int index) { return (&x)[index]; }
  double operator[](int index) const { return (&x)[index]; }

  Vector3 operator+(const Vector3& v) const { return Vector3{x + v.x, y + v.y, z + v.z}; }
  Vector3 operator-(const Vector3& v) const { return Vector3{x - v.x, y - v.y, z - v.z}; }
  Vector3 operator-() const { return Vector3{-x, -y, -z}; }
  template <typename T>
  Vector3 operator*(T s) const {
    return Vector3{x * s, y * s, z * s};
  }
  // Multiplies by 1/s.
  Vector3 operator/(double s) const {
    const double r = 1. / s;
    return Vector3{x * r, y * r, z * r};
  }

  Vector3& operator+=(const Vector3& v) { x += v.x; y += v.y; z += v.z; return *this; }
  Vector3& operator-=(const Vector3& v) { x -= v.x; y -= v.y; z -= v.z; return *this; }
  Vector3& operator*=(double s) { x *= s; y *= s; z *= s; return *this; }
  Vector3& operator/=(double s) { x /= s; y /= s; z /= s; return *this; }

  bool operator==(const Vector3& v) const { return x == v.x && y == v.y && z == v.z; }
  bool operator!=(const Vector3& v) const { return !(*this == v); }

  double norm() const { return std::sqrt(x * x + y * y + z * z); }
  double norm2() const { return x * x + y * y + z * z; }
  Vector3 normalize() const { return *this / norm(); }
  Vector3 unit() const { return normalize(); }
  // Unchanged if |v| <= mag, else normalised.
  Vector3 normalizeCutoff(double mag = 0.) const {
    double n = norm();
    if (n <= mag) return *this;
    return *this / n;
  }

  // Rotation by θ about unit(axis), right-hand rule.
  Vector3 rotateAround(Vector3 axis, double theta) const;
  // v − d(d·v), for unit d.
  Vector3 removeComponent(const Vector3& unitDir) const;
  // Two unit vectors X, Y with (X, Y, unit(this)) right-handed; X = unit(t × n̂) with t = (1,0,0),
  // or (0,1,0) when |t·n̂| > 0.9.
  std::array<Vector3, 2> buildTangentBasis() const;

  bool isFinite() const { return std::isfinite(x) && std::isfinite(y) && std::isfinite(z); }
  bool isDefined() const { return !std::isnan(x) && !std::isnan(y) && !std::isnan(z); }
};

template <typename T>
inline Vector3 operator*(T s, const Vector3& v) {
  return Vector3{s * v.x, s * v.y, s * v.z};
}

inline double norm(const Vector3& v) { return v.norm(); }
inline double norm2(const Vector3& v) { return v.norm2(); }
inline Vector3 normalize(const Vector3& v) { return v.normalize(); }
inline Vector3 normalizeCutoff(const Vector3& v, double mag = 0.) { return v.normalizeCutoff(mag); }
inline Vector3 unit(const Vector3& v) { return v.normalize(); }
inline Vector3 cross(const Vector3& u, const Vector3& v) {
  return Vector3{u.y * v.z - u.z * v.y, u.z * v.x - u.x * v.z, u.x * v.y - u.y * v.x};
}
inline double dot(const Vector3& u, const Vector3& v) { return u.x * v.x + u.y * v.y + u.z * v.z; }
inline double sum(const Vector3& v) { return v.x + v.y + v.z; }
inline bool isfinite(const Vector3& v) { return v.isFinite(); }
inline bool isDefined(const Vector3& v) { return v.isDefined(); }
inline Vector3 clamp(const Vector3& v, const Vector3& lo, const Vector3& hi) {
  auto c = [](double a, double l, double h) { return a > h ? h : (a < l ? l : a); };
  return Vector3{c(v.x, lo.x, hi.x), c(v.y, lo.y, hi.y), c(v.z, lo.z, hi.z)};
}
inline Vector3 componentwiseMin(const Vector3& u, const Vector3& v) {
  return Vector3{std::fmin(u.x, v.x), std::fmin(u.y, v.y), std::fmin(u.z, v.z)};
}
inline Vector3 componentwiseMax(const Vector3& u, const Vector3& v) {
  return Vector3{std::fmax(u.x, v.x), std::fmax(u.y, v.y), std::fmax(u.z, v.z)};
}
// Unsigned angle in [0, π].
inline double angle(const Vector3& u, const Vector3& v) {
  double c = dot(unit(u), unit(v));
  c = c > 1. ? 1. : (c < -1. ? -1. : c);
  return std::acos(c);
}
// Signed angle about `normal`, counter-clockwise positive, from u's projection to v's.
inline double angleInPlane(const Vector3& u, const Vector3& v, const Vector3& normal) {
  Vector3 n = unit(normal);
  Vector3 uPlane = unit(u - dot(u, n) * n);
  Vector3 basisY = cross(n, uPlane);
  return std::atan2(dot(v, basisY), dot(v, uPlane));
}

inline Vector3 Vector3::rotateAround(Vector3 axis, double theta) const {
  Vector3 a = geometrycentral::unit(axis);
  Vector3 parallel = geometrycentral::dot(*this, a) * a;
  Vector3 perp = *this - parallel;
  if (perp.norm2() == 0.) return parallel;
  Vector3 perpUnit = geometrycentral::unit(perp);
  Vector3 side = geometrycentral::cross(a, perpUnit);
  double len = perp.norm();
  return parallel + len * (std::cos(theta) * perpUnit + std::sin(theta) * side);
}

inline Vector3 Vector3::removeComponent(const Vector3& unitDir) const { return *this - unitDir * geometrycentral::dot(unitDir, *this); }

inline std::array<Vector3, 2> Vector3::buildTangentBasis() const {
  Vector3 n = geometrycentral::unit(*this);
  Vector3 t{1., 0., 0.};
  if (std::fabs(geometrycentral::dot(t, n)) > 0.9) t = Vector3{0., 1., 0.};
  Vector3 basisX = geometrycentral::unit(geometrycentral::cross(t, n));
  Vector3 basisY = geometrycentral::unit(geometrycentral::cross(n, basisX));
  return {{basisX, basisY}};
}

// Prints "<x, y, z>".
inline std::ostream& operator<<(std::ostream& out, const Vector3& v) {
  out << "<" << v.x << ", " << v.y << ", " << v.z << ">";
  return out;
}
inline std::istream& operator>>(std::istream& in, Vector3& v) {
  in >> v.x >> v.y >> v.z;
  return in;
}

} // namespace geometrycentral

namespace std {
template <>
struct hash<geometrycentral::Vector3> {
  size_t operator()(const geometrycentral::Vector3& v) const {
    size_t h = std::hash<double>{}(v.x);
    h ^= std::hash<double>{}(v.y) + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
    h ^= std::hash<double>{}(v.z) + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
    return h;
  }
};
inline std::string to_string(geometrycentral::Vector3 v) {
  std::ostringstream out;
  out << v;
  return out.str();
}
} // namespace std
