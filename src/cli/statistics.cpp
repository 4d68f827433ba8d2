#include "statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace meshq {
namespace cli {

namespace {

// The q-quantile of sorted values.
double quantileOfSorted(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return std::numeric_limits<double>::quiet_NaN();
  double position = q * double(sorted.size() - 1);
  size_t below = static_cast<size_t>(std::floor(position));
  size_t above = std::min(below + 1, sorted.size() - 1);
  double t = position - double(below);
  return sorted[below] + t * (sorted[above] - sorted[below]);
}

} // namespace

Summary summarize(const std::vector<double>& values, size_t offset, size_t stride) {
  Summary s;
  std::vector<double> finite;
  for (size_t i = offset; i < values.size(); i += stride) {
    double x = values[i];
    s.count++;
    if (std::isnan(x)) {
      s.nanCount++;
    } else if (std::isinf(x)) {
      s.infCount++;
    } else {
      finite.push_back(x);
    }
  }
  s.finiteCount = finite.size();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  s.min = s.max = s.mean = s.sum = s.standardDeviation = s.percentile2 = s.median = s.percentile98 = nan;
  if (finite.empty()) return s;

  // Mean and (population) standard deviation by Welford's update, which stays accurate when the
  // mean is large compared with the spread.
  double mean = 0., m2 = 0., sum = 0.;
  for (size_t k = 0; k < finite.size(); k++) {
    double delta = finite[k] - mean;
    mean += delta / double(k + 1);
    m2 += delta * (finite[k] - mean);
    sum += finite[k];
  }
  s.mean = mean;
  s.sum = sum;
  s.standardDeviation = std::sqrt(m2 / double(finite.size()));

  std::sort(finite.begin(), finite.end());
  s.min = finite.front();
  s.max = finite.back();
  s.percentile2 = quantileOfSorted(finite, 0.02);
  s.median = quantileOfSorted(finite, 0.5);
  s.percentile98 = quantileOfSorted(finite, 0.98);
  return s;
}

} // namespace cli
} // namespace meshq
