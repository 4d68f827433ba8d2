#pragma once
// An 8-bit RGB raster image, rows top to bottom.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace meshq {
namespace cli {

struct Rgb {
  uint8_t r = 0, g = 0, b = 0;
};

struct Image {
  Image(int width_, int height_, Rgb fill = Rgb{}) : width(width_), height(height_), pixels(size_t(width_) * height_, fill) {}
  int width, height;
  std::vector<Rgb> pixels;

  Rgb& at(int x, int y) { return pixels[size_t(y) * width + x]; }
  const Rgb& at(int x, int y) const { return pixels[size_t(y) * width + x]; }
  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
  void fillRectangle(int x0, int y0, int w, int h, Rgb colour) {
    for (int y = y0; y < y0 + h; y++) {
      for (int x = x0; x < x0 + w; x++) {
        if (contains(x, y)) at(x, y) = colour;
      }
    }
  }
};

} // namespace cli
} // namespace meshq
