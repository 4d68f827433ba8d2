#include "colour_map.h"

#include "statistics.h"

#include <algorithm>
#include <cmath>

namespace meshq {
namespace cli {

ColourMap ColourMap::viridis() {
  // matplotlib's viridis at t = 0, 1/8, ..., 1.
  return ColourMap({{68, 1, 84},
                    {71, 45, 123},
                    {59, 82, 139},
                    {44, 114, 142},
                    {33, 145, 140},
                    {40, 174, 128},
                    {94, 201, 98},
                    {173, 220, 48},
                    {253, 231, 37}});
}

ColourMap ColourMap::coolWarm() {
  // Moreland, "Diverging Color Maps for Scientific Visualization" (2009), at t = 0, 1/8, ..., 1.
  return ColourMap({{59, 76, 192},
                    {98, 130, 234},
                    {141, 176, 254},
                    {184, 208, 249},
                    {221, 221, 221},
                    {245, 196, 173},
                    {244, 154, 123},
                    {222, 96, 77},
                    {180, 4, 38}});
}

ColourMap ColourMap::greys() { return ColourMap({{0, 0, 0}, {255, 255, 255}}); }

Rgb ColourMap::at(double t) const {
  if (!(t > 0.)) t = 0.; // also catches NaN
  if (t > 1.) t = 1.;
  double position = t * double(points.size() - 1);
  size_t below = std::min(size_t(position), points.size() - 2);
  double s = position - double(below);
  const Rgb& a = points[below];
  const Rgb& b = points[below + 1];
  auto mix = [s](uint8_t x, uint8_t y) { return uint8_t(std::lround((1. - s) * x + s * y)); };
  return Rgb{mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b)};
}

double ColourRange::normalized(double value) const {
  if (high == low) return 0.5;
  return (value - low) / (high - low);
}

ColourRange robustColourRange(const std::vector<double>& values) {
  Summary s = summarize(values);
  ColourRange range;
  range.percentile2 = s.percentile2;
  range.percentile98 = s.percentile98;
  range.nonFiniteCount = s.nanCount + s.infCount;
  // Percentiles of a constant field may differ in the last bits; treat it as a single value, and do
  // not count such rounding differences as clamping.
  const double tolerance = 1e-9 * std::max(std::fabs(s.percentile2), std::fabs(s.percentile98));
  if (s.percentile98 - s.percentile2 <= tolerance) {
    s.percentile2 = s.percentile98 = s.median;
  }
  range.diverging = s.percentile2 < 0. && s.percentile98 > 0.;
  if (range.diverging) {
    double m = std::max(-s.percentile2, s.percentile98);
    range.low = -m;
    range.high = m;
  } else {
    range.low = s.percentile2;
    range.high = s.percentile98;
  }
  range.clampedCount = 0;
  for (double x : values) {
    if (std::isfinite(x) && (x < range.low - tolerance || x > range.high + tolerance)) range.clampedCount++;
  }
  return range;
}

ColourRange fixedColourRange(const std::vector<double>& values, double low, double high) {
  Summary s = summarize(values);
  ColourRange range;
  range.percentile2 = s.percentile2;
  range.percentile98 = s.percentile98;
  range.nonFiniteCount = s.nanCount + s.infCount;
  range.low = low;
  range.high = high;
  range.diverging = low == -high;
  range.clampedCount = 0;
  for (double x : values) {
    if (std::isfinite(x) && (x < low || x > high)) range.clampedCount++;
  }
  return range;
}

ColourMap colourMapFor(const ColourRange& range) {
  return range.diverging ? ColourMap::coolWarm() : ColourMap::viridis();
}

const std::vector<std::string>& colourMapNames() {
  static const std::vector<std::string> names = {"auto", "viridis", "coolwarm", "greys"};
  return names;
}

ColourMap namedColourMap(const std::string& name, const ColourRange& range) {
  if (name == "viridis") return ColourMap::viridis();
  if (name == "coolwarm") return ColourMap::coolWarm();
  if (name == "greys") return ColourMap::greys();
  return colourMapFor(range);
}

} // namespace cli
} // namespace meshq
