#pragma once
// Small helpers shared by the whole library: constants, angle and complex helpers,
// random numbers, string formatting, safety checks.

#include <cmath>
#include <complex>
#include <cstddef>
#include <cstdio>
#include <limits>
#include <memory>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <typeinfo>
#include <vector>

namespace geometrycentral {

// Sentinel for "no element" / "no index".
const size_t INVALID_IND = std::numeric_limits<size_t>::max();

const double PI = 3.1415926535897932384;

// hi if val > hi, else lo if val < lo, else val.
template <typename T>
T clamp(T val, T low, T high) {
  if (val > high) return high;
  if (val < low) return low;
  return val;
}

// An angle mapped to [0, 2π).
inline double regularizeAngle(double theta) { return theta - 2 * PI * std::floor(theta / (2 * PI)); }

inline bool isfinite(const std::complex<double>& c) { return std::isfinite(c.real()) && std::isfinite(c.imag()); }

// Conjugate: identity on reals, std::conj on complex numbers.
template <typename T>
T conj(T val) {
  return val;
}
inline std::complex<double> conj(std::complex<double> val) { return std::conj(val); }

template <typename T>
void safeDelete(T*& x) {
  delete x;
  x = nullptr;
}
template <typename T>
void safeDeleteArray(T*& x) {
  delete[] x;
  x = nullptr;
}

template <typename T>
std::string typeNameString(const T& x) {
  return typeid(x).name();
}
template <typename T>
std::string typeNameString(const T* x) {
  return typeid(*x).name();
}

// out[i] = src[perm[i]].
template <typename T>
std::vector<T> applyPermutation(const std::vector<T>& src, const std::vector<size_t>& perm) {
  std::vector<T> out(perm.size());
  for (size_t i = 0; i < perm.size(); i++) out[i] = src[perm[i]];
  return out;
}

// Removes every occurrence of `elem`.
template <typename T>
void removeFromVector(std::vector<T>& vec, const T& elem) {
  for (auto it = vec.begin(); it != vec.end();) {
    if (*it == elem) {
      it = vec.erase(it);
    } else {
      ++it;
    }
  }
}

// ---- Random numbers, all drawn from one global generator.
extern std::mt19937 util_mersenne_twister;

inline double unitRand() {
  std::uniform_real_distribution<double> dist(0., 1.);
  return dist(util_mersenne_twister);
}
inline double randomReal(double minVal, double maxVal) {
  std::uniform_real_distribution<double> dist(minVal, maxVal);
  return dist(util_mersenne_twister);
}
// Uniform in [lower, upper], both inclusive.
inline int randomInt(int lower, int upper) {
  std::uniform_int_distribution<int> dist(lower, upper);
  return dist(util_mersenne_twister);
}
// Uniform in [0, size).
inline size_t randomIndex(size_t size) {
  std::uniform_int_distribution<size_t> dist(0, size - 1);
  return dist(util_mersenne_twister);
}
inline double randomNormal(double mean = 0.0, double stddev = 1.0) {
  std::normal_distribution<double> dist{mean, stddev};
  return dist(util_mersenne_twister);
}

// "[a,b,c]"
template <typename T>
std::string to_string(const std::vector<T>& vec) {
  std::ostringstream out;
  out << "[";
  for (size_t i = 0; i < vec.size(); i++) {
    if (i > 0) out << ",";
    out << vec[i];
  }
  out << "]";
  return out.str();
}

// printf into a std::string.
template <typename... Args>
std::string str_printf(const std::string& format, Args... args) {
  int size = std::snprintf(nullptr, 0, format.c_str(), args...);
  if (size < 0) throw std::runtime_error("str_printf: bad format");
  std::string out(size_t(size) + 1, '\0');
  std::snprintf(&out[0], out.size(), format.c_str(), args...);
  out.pop_back();
  return out;
}

} // namespace geometrycentral

// Throws std::runtime_error("GC_SAFETY_ASSERT FAILURE from <file>:<line> - <msg>") unless the
// condition holds. Compiled out under NGC_SAFETY_CHECKS; on by default, release builds included.
#ifndef NGC_SAFETY_CHECKS
#define GC_SAFETY_ASSERT(A, msg)                                                                                       \
  do {                                                                                                                 \
    if (!(A)) {                                                                                                        \
      throw std::runtime_error(std::string("GC_SAFETY_ASSERT FAILURE from ") + __FILE__ + ":" +                       \
                               std::to_string(__LINE__) + " - " + (msg));                                              \
    }                                                                                                                  \
  } while (false)
#else
#define GC_SAFETY_ASSERT(A, msg)
#endif
