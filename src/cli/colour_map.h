#pragma once
// Colour maps for scalar fields and the robust value range they span.
//   sequential: viridis (perceptually uniform, dark blue → yellow), for data of one sign;
//   diverging:  Moreland's cool-to-warm (blue → light grey → red), for signed data, centred on 0;
//   greys:      black → white, linear in sRGB (for print).
// Viridis and cool-to-warm are piecewise linear through control points sampled from the published
// maps.

#include "image.h"

#include <cmath>
#include <string>
#include <vector>

namespace meshq {
namespace cli {

class ColourMap {
public:
  static ColourMap viridis();
  static ColourMap coolWarm();
  static ColourMap greys();
  // t in [0, 1], clamped.
  Rgb at(double t) const;

private:
  explicit ColourMap(std::vector<Rgb> controlPoints) : points(std::move(controlPoints)) {}
  std::vector<Rgb> points; // evenly spaced over [0, 1]
};

// The range the colours span: the 2nd and 98th percentiles of the finite values (so a few extreme
// values do not wash out the picture; values outside are clamped to the end colours). If that
// range contains 0 in its interior the data is treated as signed: the range becomes symmetric,
// [−m, m] with m = max(|p2|, |p98|), so 0 maps to the neutral middle colour. A range narrower than
// 1e-9 relative (a constant field) becomes the single value of the median.
struct ColourRange {
  double percentile2, percentile98; // as measured
  double low, high;                 // as mapped
  bool diverging;
  size_t clampedCount; // finite values outside [low, high]
  size_t nonFiniteCount; // NaN and ±inf (drawn grey)
  // Position of `value` in [0, 1] (0.5 when the range is a single value).
  double normalized(double value) const;
  // No finite value at all: nothing to map (the bar is drawn grey, without ticks).
  bool empty() const { return !std::isfinite(low); }
};
ColourRange robustColourRange(const std::vector<double>& values);
// The range [low, high] as given (low < high, both finite): values outside are clamped and
// counted; it is diverging when symmetric about 0 (low = −high). The percentiles are measured.
ColourRange fixedColourRange(const std::vector<double>& values, double low, double high);

// Cool-to-warm for a diverging range, viridis otherwise.
ColourMap colourMapFor(const ColourRange& range);
// The names --colormap accepts ("viridis", "coolwarm", "greys"; "auto" is colourMapFor), and the
// map of one of them.
const std::vector<std::string>& colourMapNames();
ColourMap namedColourMap(const std::string& name, const ColourRange& range);

} // namespace cli
} // namespace meshq
