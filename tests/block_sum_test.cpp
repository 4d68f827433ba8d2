// sumInBlocks (src/utilities/block_sum.h): the sum of the length scales, the same for any thread
// count and at least as accurate as one running sum.

#include "utilities/block_sum.h"

#include "geometrycentral/utilities/parallel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <random>
#include <vector>

namespace {

using geometrycentral::sumInBlocks;

TEST(BlockSum, SumsExactlyRepresentableValuesExactlyForEveryLength) {
  for (size_t n : {0, 1, 3, 4, 5, 4095, 4096, 4097, 100003}) {
    std::vector<double> x(n);
    for (size_t i = 0; i < n; i++) x[i] = double(i % 1000) - 300.; // integer partial sums stay exact
    EXPECT_EQ(sumInBlocks(x.data(), n), std::accumulate(x.begin(), x.end(), 0.)) << n;
  }
}

TEST(BlockSum, IsTheSameForAnyThreadCountAndCloseToTheExactSum) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> pick(0., 1.);
  std::vector<double> x(1000003);
  for (double& v : x) v = pick(rng);
  long double exact = 0.;
  for (double v : x) exact += v;

  geometrycentral::setNumThreads(1);
  const double oneThread = sumInBlocks(x.data(), x.size());
  geometrycentral::setNumThreads(2);
  const double twoThreads = sumInBlocks(x.data(), x.size());
  geometrycentral::setNumThreads(0);
  EXPECT_EQ(oneThread, twoThreads);
  const double running = std::accumulate(x.begin(), x.end(), 0.);
  EXPECT_LE(std::abs(oneThread - double(exact)), std::abs(running - double(exact)) + 1e-9);
  EXPECT_NEAR(oneThread, double(exact), 1e-12 * double(exact));
}

} // namespace
