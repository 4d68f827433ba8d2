#pragma once
// Summary statistics of a set of numbers, shared by the JSON export, the surface report and the
// renderer's colour range. NaN and ±inf are counted, then left out of everything else.

#include <cstddef>
#include <vector>

namespace meshq {
namespace cli {

struct Summary {
  size_t count = 0;    // all values
  size_t nanCount = 0;
  size_t infCount = 0;
  size_t finiteCount = 0;
  // Over the finite values; NaN when there are none.
  double min, max, mean, sum, standardDeviation;
  double percentile2, median, percentile98;
};

// Statistics of values[offset], values[offset + stride], .... Percentiles interpolate linearly
// between order statistics (NumPy's default "linear" method): the q-quantile sits at q (n − 1).
Summary summarize(const std::vector<double>& values, size_t offset = 0, size_t stride = 1);

} // namespace cli
} // namespace meshq
