#include "surface_picture.h"

#include "bitmap_font.h"
#include "text_format.h"

#include <algorithm>
#include <cmath>

namespace meshq {
namespace cli {

namespace {

const Rgb kText{40, 40, 48};
const Rgb kNanGrey{128, 128, 128};
const Rgb kEdge{30, 30, 36};
const Rgb kFrame{90, 90, 100};
const Rgb kWarning{170, 40, 20};

// Light grey, slightly darker towards the bottom.
Rgb background(int y, int height) {
  double t = height > 1 ? double(y) / double(height - 1) : 0.;
  auto channel = [t](double top, double bottom) { return uint8_t(std::lround(top + t * (bottom - top))); };
  return Rgb{channel(250, 222), channel(250, 225), channel(252, 232)};
}

Rgb scaled(Rgb c, double factor) {
  auto channel = [factor](uint8_t x) { return uint8_t(std::lround(std::min(255., x * factor))); };
  return Rgb{channel(c.r), channel(c.g), channel(c.b)};
}

Rgb mixed(Rgb a, Rgb b, double t) {
  auto channel = [t](uint8_t x, uint8_t y) { return uint8_t(std::lround((1. - t) * x + t * y)); };
  return Rgb{channel(a.r, b.r), channel(a.g, b.g), channel(a.b, b.b)};
}

// The colour of one covered sample.
Rgb shadeSample(const PictureRequest& request, const ColourMap& map, const Fragments& fragments,
                const Fragment& fragment, double lineHalfWidth) {
  const size_t t = size_t(fragment.triangle);
  const std::array<uint32_t, 3>& corners = request.surface.triangles[t];
  double value;
  if (request.perVertex) {
    double b0 = 1. - fragment.b1 - fragment.b2;
    value = b0 * request.values[corners[0]] + fragment.b1 * request.values[corners[1]] +
            fragment.b2 * request.values[corners[2]];
  } else {
    value = request.values[request.surface.polygon[t]];
  }
  Rgb base = std::isfinite(value) ? map.at(request.range.normalized(value)) : kNanGrey;
  // Headlight: ambient + diffuse |cos|, back faces at 80 %.
  double facing = fragments.facing[t];
  double light = 0.3 + 0.7 * std::fabs(facing);
  if (facing < 0.) light *= 0.8;
  Rgb colour = scaled(base, light);
  if (request.drawEdges && fragment.sideDistance < lineHalfWidth) {
    colour = mixed(colour, kEdge, 0.55 * (1. - fragment.sideDistance / lineHalfWidth));
  }
  return colour;
}

// Paints the surface into `image` inside the viewport, supersampling `factor`² samples a pixel.
void paintSurface(const PictureRequest& request, Image& image, int viewportX, int viewportY, int viewportWidth,
                  int viewportHeight) {
  const int factor = size_t(image.width) * image.height <= (size_t(1) << 22) ? 2 : 1;
  const ColourMap& map = request.map;
  Camera camera = fitCamera(request.surface.positions, request.view, viewportX * factor, viewportY * factor,
                            viewportWidth * factor, viewportHeight * factor, 0.04);
  Fragments fragments = rasterize(request.surface, camera, image.width * factor, image.height * factor);
  const double lineHalfWidth = 0.9 * factor;
  for (int y = viewportY; y < viewportY + viewportHeight; y++) {
    for (int x = viewportX; x < viewportX + viewportWidth; x++) {
      double sum[3] = {0., 0., 0.};
      for (int sy = 0; sy < factor; sy++) {
        for (int sx = 0; sx < factor; sx++) {
          const Fragment& fragment = fragments.samples[size_t(y * factor + sy) * fragments.width + x * factor + sx];
          Rgb c = fragment.triangle < 0 ? image.at(x, y) : shadeSample(request, map, fragments, fragment, lineHalfWidth);
          sum[0] += c.r;
          sum[1] += c.g;
          sum[2] += c.b;
        }
      }
      double n = double(factor * factor);
      image.at(x, y) = Rgb{uint8_t(std::lround(sum[0] / n)), uint8_t(std::lround(sum[1] / n)),
                           uint8_t(std::lround(sum[2] / n))};
    }
  }
}

std::string tickLabel(double value) {
  if (value == 0.) return "0";
  return formatted("%.3g", value);
}

// Tick values: five evenly spaced over the range (one if the range is a single value).
std::vector<double> tickValues(const ColourRange& range) {
  if (range.empty()) return {};
  if (range.high == range.low) return {range.low};
  std::vector<double> ticks;
  for (int i = 0; i <= 4; i++) ticks.push_back(range.low + (range.high - range.low) * i / 4.);
  if (range.diverging) ticks[2] = 0.; // exactly, not a rounding residue
  return ticks;
}

// Width the colour bar panel needs at this text scale, with or without the labels.
int colourBarPanelWidth(const ColourRange& range, int scale, bool labels) {
  if (!labels) return 10 * scale + 6 * scale + 4 * scale;
  int labelWidth = textWidth("nan", scale);
  for (double v : tickValues(range)) labelWidth = std::max(labelWidth, textWidth(tickLabel(v), scale));
  return 10 * scale + 6 * scale + 4 * scale + labelWidth + 8 * scale;
}

// The bar (high values at the top), a frame, ticks and labels; a grey "nan" swatch below if needed.
void paintColourBar(const PictureRequest& request, Image& image, int panelX, int top, int bottom, int scale,
                    bool labels) {
  const ColourMap& map = request.map;
  const int barX = panelX + 6 * scale, barWidth = 10 * scale, barHeight = bottom - top;
  for (int y = top; y < bottom; y++) {
    bool singleValue = request.range.high == request.range.low;
    double t = singleValue || barHeight <= 1 ? 0.5 : 1. - double(y - top) / double(barHeight - 1);
    image.fillRectangle(barX, y, barWidth, 1, request.range.empty() ? kNanGrey : map.at(t));
  }
  image.fillRectangle(barX - 1, top - 1, barWidth + 2, 1, kFrame);
  image.fillRectangle(barX - 1, bottom, barWidth + 2, 1, kFrame);
  image.fillRectangle(barX - 1, top - 1, 1, barHeight + 2, kFrame);
  image.fillRectangle(barX + barWidth, top - 1, 1, barHeight + 2, kFrame);
  for (double value : tickValues(request.range)) {
    double t = request.range.normalized(value);
    int y = top + int(std::lround((1. - t) * (barHeight - 1)));
    image.fillRectangle(barX + barWidth, y, 3 * scale, std::max(1, scale / 2), kFrame);
    if (!labels) continue;
    drawText(image, barX + barWidth + 4 * scale, y - textHeight(scale) / 2 + scale / 2, tickLabel(value), scale,
             kText);
  }
  if (request.range.nonFiniteCount > 0) {
    int swatchY = bottom + 4 * scale;
    image.fillRectangle(barX, swatchY, barWidth, barWidth, kNanGrey);
    if (labels) {
      drawText(image, barX + barWidth + 4 * scale, swatchY + barWidth / 2 - textHeight(scale) / 2 + scale / 2, "nan",
               scale, kText);
    }
  }
}

} // namespace

Image renderPicture(const PictureRequest& request) {
  Image image(request.width, request.height);
  for (int y = 0; y < image.height; y++) image.fillRectangle(0, y, image.width, 1, background(y, image.height));

  const int scale = std::max(1, int(std::lround(std::min(image.height / 300., image.width / 400.))));
  const int smallScale = std::max(1, scale / 2);
  // Overlays take at most a third of the width (the colour bar panel) and a fifth of the height
  // (the title block), so in small pictures they do not crowd out the surface: first the bar's
  // labels, then the bar, the subtitle and caption, then the title are left out.
  const bool barLabels = colourBarPanelWidth(request.range, scale, true) <= image.width / 3;
  const bool bar = barLabels || colourBarPanelWidth(request.range, scale, false) <= image.width / 3;
  const int fullTitleHeight =
      2 * textHeight(scale) + 6 * scale + (request.caption.empty() ? 0 : textHeight(smallScale) + scale);
  const bool subtitles = fullTitleHeight <= image.height / 5;
  const bool title = subtitles || textHeight(scale) + 4 * scale <= image.height / 5;
  const int titleHeight = subtitles ? fullTitleHeight : title ? textHeight(scale) + 4 * scale : 0;
  const int panelWidth = bar ? colourBarPanelWidth(request.range, scale, barLabels) : 0;
  // The surface gets what the title and the colour bar leave, at least one pixel inside the image.
  const int viewportY = std::min(titleHeight, image.height - 1);
  const int viewportWidth = std::max(1, image.width - panelWidth);
  const int viewportHeight = image.height - viewportY;
  paintSurface(request, image, 0, viewportY, viewportWidth, viewportHeight);

  if (title) drawText(image, 4 * scale, 3 * scale, request.title, scale, kText);
  if (subtitles) drawText(image, 4 * scale, 4 * scale + textHeight(scale), request.subtitle, smallScale, kText);
  if (subtitles && !request.caption.empty()) {
    drawText(image, 4 * scale, 5 * scale + textHeight(scale) + textHeight(smallScale), request.caption, smallScale,
             kWarning);
  }
  const int barTop = viewportY + viewportHeight / 8;
  const int barBottom = image.height - viewportHeight / 8 - 2 * textHeight(scale);
  if (bar) paintColourBar(request, image, viewportWidth, barTop, std::max(barTop + 2, barBottom), scale, barLabels);
  return image;
}

} // namespace cli
} // namespace meshq
