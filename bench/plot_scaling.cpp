// Draws the scaling plot of docs/BENCHMARKS.md: time against face count on log-log axes, one
// line per series, written as PNG with libpng. Input: a CSV with the header series,faces,ms (as
// run_benchmarks.py writes it).
//   meshq_bench_plot <in.csv> <out.png> "<title>"

#include <png.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct Color {
  unsigned char r, g, b;
};

class Image {
public:
  Image(int width, int height) : w(width), h(height), pixels(3 * width * height, 255) {}

  void set(int x, int y, Color c) {
    if (x < 0 || y < 0 || x >= w || y >= h) return;
    unsigned char* p = &pixels[3 * (y * w + x)];
    p[0] = c.r, p[1] = c.g, p[2] = c.b;
  }
  void fillRect(int x0, int y0, int x1, int y1, Color c) {
    for (int y = y0; y <= y1; y++)
      for (int x = x0; x <= x1; x++) set(x, y, c);
  }
  // A line of the given thickness (square pen), stepping along the longer axis.
  void line(double x0, double y0, double x1, double y1, Color c, int thickness) {
    int steps = static_cast<int>(std::max(std::abs(x1 - x0), std::abs(y1 - y0))) + 1;
    for (int i = 0; i <= steps; i++) {
      double t = static_cast<double>(i) / steps;
      int x = static_cast<int>(std::lround(x0 + t * (x1 - x0))), y = static_cast<int>(std::lround(y0 + t * (y1 - y0)));
      fillRect(x - thickness / 2, y - thickness / 2, x + (thickness - 1) / 2, y + (thickness - 1) / 2, c);
    }
  }
  bool writePng(const std::string& path) const {
    FILE* file = std::fopen(path.c_str(), "wb");
    if (!file) return false;
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png_create_info_struct(png);
    if (setjmp(png_jmpbuf(png))) {
      png_destroy_write_struct(&png, &info);
      std::fclose(file);
      return false;
    }
    png_init_io(png, file);
    png_set_IHDR(png, info, w, h, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int y = 0; y < h; y++) png_write_row(png, const_cast<png_bytep>(&pixels[3 * y * w]));
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    return std::fclose(file) == 0;
  }

  const int w, h;

private:
  std::vector<unsigned char> pixels;
};

// A 5×7 bitmap font: each glyph is 7 rows of 5 bits, most significant bit on the left. Lower-case
// letters are drawn as capitals.
const std::map<char, std::array<unsigned char, 7>>& font() {
  static const std::map<char, std::array<unsigned char, 7>> glyphs{
      {'A', {14, 17, 17, 31, 17, 17, 17}}, {'B', {30, 17, 17, 30, 17, 17, 30}}, {'C', {14, 17, 16, 16, 16, 17, 14}},
      {'D', {30, 17, 17, 17, 17, 17, 30}}, {'E', {31, 16, 16, 30, 16, 16, 31}}, {'F', {31, 16, 16, 30, 16, 16, 16}},
      {'G', {14, 17, 16, 23, 17, 17, 15}}, {'H', {17, 17, 17, 31, 17, 17, 17}}, {'I', {14, 4, 4, 4, 4, 4, 14}},
      {'J', {7, 2, 2, 2, 2, 18, 12}},      {'K', {17, 18, 20, 24, 20, 18, 17}}, {'L', {16, 16, 16, 16, 16, 16, 31}},
      {'M', {17, 27, 21, 21, 17, 17, 17}}, {'N', {17, 17, 25, 21, 19, 17, 17}}, {'O', {14, 17, 17, 17, 17, 17, 14}},
      {'P', {30, 17, 17, 30, 16, 16, 16}}, {'Q', {14, 17, 17, 17, 21, 18, 13}}, {'R', {30, 17, 17, 30, 20, 18, 17}},
      {'S', {15, 16, 16, 14, 1, 1, 30}},   {'T', {31, 4, 4, 4, 4, 4, 4}},       {'U', {17, 17, 17, 17, 17, 17, 14}},
      {'V', {17, 17, 17, 17, 17, 10, 4}},  {'W', {17, 17, 17, 21, 21, 21, 10}}, {'X', {17, 17, 10, 4, 10, 17, 17}},
      {'Y', {17, 17, 10, 4, 4, 4, 4}},     {'Z', {31, 1, 2, 4, 8, 16, 31}},     {'0', {14, 17, 19, 21, 25, 17, 14}},
      {'1', {4, 12, 4, 4, 4, 4, 14}},      {'2', {14, 17, 1, 2, 4, 8, 31}},     {'3', {31, 2, 4, 2, 1, 17, 14}},
      {'4', {2, 6, 10, 18, 31, 2, 2}},     {'5', {31, 16, 30, 1, 1, 17, 14}},   {'6', {6, 8, 16, 30, 17, 17, 14}},
      {'7', {31, 1, 2, 4, 8, 8, 8}},       {'8', {14, 17, 17, 14, 17, 17, 14}}, {'9', {14, 17, 17, 15, 1, 2, 12}},
      {'.', {0, 0, 0, 0, 0, 12, 12}},      {'-', {0, 0, 0, 31, 0, 0, 0}},       {'/', {0, 1, 2, 4, 8, 16, 0}},
      {'(', {2, 4, 8, 8, 8, 4, 2}},        {')', {8, 4, 2, 2, 2, 4, 8}},        {':', {0, 12, 12, 0, 12, 12, 0}},
      {'=', {0, 0, 31, 0, 31, 0, 0}},      {'+', {0, 4, 4, 31, 4, 4, 0}},       {',', {0, 0, 0, 0, 12, 4, 8}},
      {'_', {0, 0, 0, 0, 0, 0, 31}},       {'%', {24, 25, 2, 4, 8, 19, 3}},     {' ', {0, 0, 0, 0, 0, 0, 0}},
  };
  return glyphs;
}

const int glyphScale = 2, glyphAdvance = 6 * glyphScale, glyphHeight = 7 * glyphScale;

void drawText(Image& image, int x, int y, const std::string& text, Color c) {
  for (char ch : text) {
    auto glyph = font().find(static_cast<char>(std::toupper(static_cast<unsigned char>(ch))));
    if (glyph != font().end()) {
      for (int row = 0; row < 7; row++)
        for (int col = 0; col < 5; col++)
          if (glyph->second[row] & (16 >> col))
            image.fillRect(x + col * glyphScale, y + row * glyphScale, x + (col + 1) * glyphScale - 1,
                           y + (row + 1) * glyphScale - 1, c);
    }
    x += glyphAdvance;
  }
}

int textWidth(const std::string& text) { return static_cast<int>(text.size()) * glyphAdvance; }

// "1e3"-style label of a power of ten, or a plain number inside [0.01, 1e4).
std::string decadeLabel(int exponent) {
  if (exponent >= -2 && exponent <= 3) {
    std::ostringstream out;
    out << std::pow(10., exponent);
    return out.str();
  }
  return "1e" + std::to_string(exponent);
}

struct Series {
  std::vector<std::pair<double, double>> points; // (faces, ms), sorted by faces
};

} // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: " << argv[0] << " <in.csv> <out.png> <title>\n";
    return 2;
  }
  std::ifstream in(argv[1]);
  std::vector<std::string> order;
  std::map<std::string, Series> series;
  std::string line;
  std::getline(in, line); // header
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string name, faces, ms;
    if (!std::getline(fields, name, ',') || !std::getline(fields, faces, ',') || !std::getline(fields, ms)) continue;
    if (!series.count(name)) order.push_back(name);
    series[name].points.push_back({std::stod(faces), std::stod(ms)});
  }
  if (order.empty()) {
    std::cerr << argv[1] << ": no data\n";
    return 1;
  }
  double xMin = 1e300, xMax = 0, yMin = 1e300, yMax = 0;
  for (auto& [name, s] : series) {
    std::sort(s.points.begin(), s.points.end());
    for (auto [x, y] : s.points) {
      xMin = std::min(xMin, x), xMax = std::max(xMax, x), yMin = std::min(yMin, y), yMax = std::max(yMax, y);
    }
  }
  const int x0 = std::floor(std::log10(xMin)), x1 = std::ceil(std::log10(xMax));
  const int y0 = std::floor(std::log10(yMin)), y1 = std::max(y0 + 1, static_cast<int>(std::ceil(std::log10(yMax))));

  Image image(1100, 760);
  const int left = 110, right = image.w - 30, top = 60, bottom = image.h - 80;
  auto px = [&](double x) { return left + (std::log10(x) - x0) / (x1 - x0) * (right - left); };
  auto py = [&](double y) { return bottom - (std::log10(y) - y0) / (y1 - y0) * (bottom - top); };
  const Color black{0, 0, 0}, grid{225, 225, 225};

  for (int e = x0; e <= x1; e++) {
    image.line(px(std::pow(10., e)), top, px(std::pow(10., e)), bottom, grid, 1);
    std::string label = decadeLabel(e);
    drawText(image, static_cast<int>(px(std::pow(10., e))) - textWidth(label) / 2, bottom + 10, label, black);
  }
  for (int e = y0; e <= y1; e++) {
    image.line(left, py(std::pow(10., e)), right, py(std::pow(10., e)), grid, 1);
    std::string label = decadeLabel(e);
    drawText(image, left - 10 - textWidth(label), static_cast<int>(py(std::pow(10., e))) - glyphHeight / 2, label,
             black);
  }
  image.line(left, top, left, bottom, black, 2);
  image.line(left, bottom, right, bottom, black, 2);
  drawText(image, (left + right - textWidth("faces")) / 2, bottom + 40, "faces", black);
  drawText(image, 10, top - 30, "ms per call", black);
  drawText(image, (left + right - textWidth(argv[3])) / 2, 15, argv[3], black);

  const Color palette[] = {{31, 119, 180}, {255, 127, 14}, {44, 160, 44}, {214, 39, 40},
                           {148, 103, 189}, {140, 86, 75}, {227, 119, 194}, {127, 127, 127}};
  for (size_t k = 0; k < order.size(); k++) {
    const Color c = palette[k % 8];
    const auto& points = series[order[k]].points;
    for (size_t i = 0; i < points.size(); i++) {
      double x = px(points[i].first), y = py(points[i].second);
      image.fillRect(static_cast<int>(x) - 4, static_cast<int>(y) - 4, static_cast<int>(x) + 4, static_cast<int>(y) + 4, c);
      if (i > 0) image.line(px(points[i - 1].first), py(points[i - 1].second), x, y, c, 3);
    }
    int legendY = top + 10 + static_cast<int>(k) * (glyphHeight + 8);
    image.fillRect(left + 20, legendY + 2, left + 44, legendY + glyphHeight - 2, c);
    drawText(image, left + 54, legendY, order[k], black);
  }
  if (!image.writePng(argv[2])) {
    std::cerr << "cannot write " << argv[2] << "\n";
    return 1;
  }
  return 0;
}
