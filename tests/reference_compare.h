#pragma once
// Comparisons of meshq values with the reference dumps (tests/data/reference).
// Values agree when |a − b| <= relTol · max(|b|, scale), where scale is the largest magnitude of
// the reference quantity (so entries that should be 0 are judged against the quantity's size).
// NaN must sit exactly where the reference has NaN; ±inf must match exactly.

#include "reference_dump.h"

#include "geometrycentral/utilities/mesh_data.h"
#include "geometrycentral/utilities/vector2.h"
#include "geometrycentral/utilities/vector3.h"

#include <Eigen/SparseCore>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <complex>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace meshq_test {

inline std::vector<double> components(double v) { return {v}; }
inline std::vector<double> components(size_t v) { return {double(v)}; }
inline std::vector<double> components(const geometrycentral::Vector2& v) { return {v.x, v.y}; }
inline std::vector<double> components(const geometrycentral::Vector3& v) { return {v.x, v.y, v.z}; }
inline std::vector<double> components(const std::array<geometrycentral::Vector3, 2>& b) {
  return {b[0].x, b[0].y, b[0].z, b[1].x, b[1].y, b[1].z};
}

// Whether a and b agree under the rule above.
inline bool valuesAgree(double a, double b, double relTol, double scale) {
  if (std::isnan(b)) return std::isnan(a);
  if (std::isinf(b)) return a == b;
  if (!std::isfinite(a)) return false;
  return std::fabs(a - b) <= relTol * std::max(std::fabs(b), scale);
}

// Every row of `ref` (indexed by raw element index) against data[index].
template <typename E, typename T>
::testing::AssertionResult matchesReference(const geometrycentral::MeshData<E, T>& data, const ReferenceQuantity& ref,
                                            double relTol = 1e-8) {
  double scale = 0.;
  for (const auto& row : ref.values) {
    for (double x : row) {
      if (std::isfinite(x)) scale = std::max(scale, std::fabs(x));
    }
  }
  size_t nBad = 0;
  std::ostringstream report;
  for (size_t r = 0; r < ref.values.size(); r++) {
    size_t i = ref.index[r];
    if (i >= data.size()) return ::testing::AssertionFailure() << "element " << i << " is outside the container";
    std::vector<double> mine = components(data[i]);
    if (mine.size() != ref.values[r].size()) return ::testing::AssertionFailure() << "component count differs";
    for (size_t k = 0; k < mine.size(); k++) {
      if (!valuesAgree(mine[k], ref.values[r][k], relTol, scale)) {
        if (nBad++ < 5) {
          report << "\n  " << ref.element << " " << i << " component " << k << ": meshq " << mine[k] << ", reference "
                 << ref.values[r][k];
        }
      }
    }
  }
  if (nBad == 0) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << nBad << " values differ (scale " << scale << ")" << report.str();
}

// Entry by entry; entries stored on one side only must be (near) zero on the other.
template <typename S>
::testing::AssertionResult matchesReference(const Eigen::SparseMatrix<S>& matrix, const ReferenceMatrix& ref,
                                            double relTol = 1e-8) {
  if (size_t(matrix.rows()) != ref.rows || size_t(matrix.cols()) != ref.cols) {
    return ::testing::AssertionFailure() << "size " << matrix.rows() << "x" << matrix.cols() << ", reference "
                                         << ref.rows << "x" << ref.cols;
  }
  std::map<std::pair<size_t, size_t>, std::complex<double>> mine, theirs;
  for (int k = 0; k < matrix.outerSize(); k++) {
    for (typename Eigen::SparseMatrix<S>::InnerIterator it(matrix, k); it; ++it) {
      mine[{size_t(it.row()), size_t(it.col())}] += std::complex<double>(it.value());
    }
  }
  double scale = 0.;
  for (const auto& e : ref.entries) {
    theirs[{e.row, e.col}] += std::complex<double>(e.re, e.im);
    if (std::isfinite(e.re)) scale = std::max(scale, std::fabs(e.re));
    if (std::isfinite(e.im)) scale = std::max(scale, std::fabs(e.im));
  }
  size_t nBad = 0;
  std::ostringstream report;
  auto check = [&](std::pair<size_t, size_t> key, std::complex<double> a, std::complex<double> b) {
    if (valuesAgree(a.real(), b.real(), relTol, scale) && valuesAgree(a.imag(), b.imag(), relTol, scale)) return;
    if (nBad++ < 5) report << "\n  (" << key.first << ", " << key.second << "): meshq " << a << ", reference " << b;
  };
  for (const auto& kv : theirs) {
    auto it = mine.find(kv.first);
    check(kv.first, it == mine.end() ? std::complex<double>(0.) : it->second, kv.second);
  }
  for (const auto& kv : mine) {
    if (!theirs.count(kv.first)) check(kv.first, kv.second, 0.);
  }
  if (nBad == 0) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << nBad << " entries differ (scale " << scale << ")" << report.str();
}

} // namespace meshq_test
