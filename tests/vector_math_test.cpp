// The batched elementary functions (src/utilities/vector_math.h): close to the scalar libm
// functions, identical element by element whatever the array length or position, in place too.

#include "utilities/vector_math.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace {

using geometrycentral::atan2Array;
using geometrycentral::atan2One;
using geometrycentral::atanArray;
using geometrycentral::atanOne;
using geometrycentral::sinCosArray;
using geometrycentral::sinCosOne;

// Distance in units in the last place between two finite doubles of the same sign.
double ulpDistance(double a, double b) {
  if (a == b) return 0.;
  return std::abs(a - b) / (std::nextafter(std::abs(b), INFINITY) - std::abs(b));
}

std::vector<double> uniform(size_t n, double lo, double hi, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> pick(lo, hi);
  std::vector<double> values(n);
  for (double& v : values) v = pick(rng);
  return values;
}

TEST(VectorMath, Atan2IsWithinFourUlpOfLibmAndEqualsTheSingleElementForm) {
  const size_t n = 1003; // not a multiple of any lane count
  std::vector<double> y = uniform(n, -2., 2., 1), x = uniform(n, -2., 2., 2), out(n);
  y[0] = 1e-300; // tiny angles keep their relative accuracy
  x[0] = 1.;
  atan2Array(y.data(), x.data(), out.data(), n);
  for (size_t i = 0; i < n; i++) {
    EXPECT_LE(ulpDistance(out[i], std::atan2(y[i], x[i])), 4.) << i;
    EXPECT_EQ(out[i], atan2One(y[i], x[i])) << i;
  }
}

TEST(VectorMath, EveryElementIsTheSameForAnyArrayLengthOrOffset) {
  const std::vector<double> y = uniform(64, -1., 1., 3), x = uniform(64, -1., 1., 4);
  std::vector<double> whole(64);
  atan2Array(y.data(), x.data(), whole.data(), 64);
  for (size_t offset = 0; offset < 5; offset++) {
    for (size_t length = 0; offset + length <= 64; length += 7) {
      std::vector<double> part(length);
      atan2Array(y.data() + offset, x.data() + offset, part.data(), length);
      for (size_t i = 0; i < length; i++) EXPECT_EQ(part[i], whole[offset + i]);
    }
  }
}

TEST(VectorMath, Atan2KeepsTheSpecialValuesOfLibm) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = INFINITY;
  const std::vector<double> y = {0., 0., -0., 1., nan, 0., inf, 1e-320}, x = {1., -1., 1., 0., 1., nan, inf, 1.};
  std::vector<double> out(y.size());
  atan2Array(y.data(), x.data(), out.data(), y.size());
  EXPECT_EQ(out[0], 0.);
  EXPECT_FALSE(std::signbit(out[0]));
  EXPECT_DOUBLE_EQ(out[1], M_PI);
  EXPECT_TRUE(out[2] == 0. && std::signbit(out[2]));
  EXPECT_DOUBLE_EQ(out[3], M_PI / 2);
  EXPECT_TRUE(std::isnan(out[4]));
  EXPECT_TRUE(std::isnan(out[5]));
  EXPECT_DOUBLE_EQ(out[6], M_PI / 4);
  EXPECT_GT(out[7], 0.); // a subnormal argument
}

TEST(VectorMath, InPlaceEvaluationMatchesSeparateOutput) {
  std::vector<double> y = uniform(37, -3., 3., 5), x = uniform(37, -3., 3., 6), separate(37);
  atan2Array(y.data(), x.data(), separate.data(), 37);
  atan2Array(y.data(), x.data(), y.data(), 37);
  EXPECT_EQ(y, separate);

  std::vector<double> a = uniform(37, -10., 10., 7), sines(37), cosines(37);
  sinCosArray(a.data(), sines.data(), cosines.data(), 37);
  std::vector<double> inPlace = a;
  std::vector<double> otherCosines(37);
  sinCosArray(inPlace.data(), inPlace.data(), otherCosines.data(), 37);
  EXPECT_EQ(inPlace, sines);
  EXPECT_EQ(otherCosines, cosines);
}

TEST(VectorMath, AtanAndSinCosAreWithinFourUlpOfLibm) {
  const size_t n = 501;
  const std::vector<double> x = uniform(n, -50., 50., 8);
  std::vector<double> atans(n), sines(n), cosines(n);
  atanArray(x.data(), atans.data(), n);
  sinCosArray(x.data(), sines.data(), cosines.data(), n);
  for (size_t i = 0; i < n; i++) {
    EXPECT_LE(ulpDistance(atans[i], std::atan(x[i])), 4.) << i;
    EXPECT_EQ(atans[i], atanOne(x[i])) << i;
    // sin and cos near their zeros: compare absolutely at the scale of the function's range.
    EXPECT_NEAR(sines[i], std::sin(x[i]), 4e-16) << i;
    EXPECT_NEAR(cosines[i], std::cos(x[i]), 4e-16) << i;
    double s, c;
    sinCosOne(x[i], s, c);
    EXPECT_EQ(s, sines[i]);
    EXPECT_EQ(c, cosines[i]);
  }
}

} // namespace
