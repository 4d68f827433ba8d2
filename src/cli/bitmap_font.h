#pragma once
// A tiny built-in 5×7 pixel font (printable ASCII) for the labels of rendered pictures, so the
// renderer needs no font files. Each glyph cell is 6×8 pixels (one column and one row of spacing),
// drawn at an integer scale.

#include "image.h"

#include <string>

namespace meshq {
namespace cli {

constexpr int glyphCellWidth = 6;
constexpr int glyphCellHeight = 8;

// Size of `text` in pixels at `scale`.
int textWidth(const std::string& text, int scale);
inline int textHeight(int scale) { return glyphCellHeight * scale; }

// Draws `text` with its top-left corner at (x, y); characters outside printable ASCII draw as '?'.
void drawText(Image& image, int x, int y, const std::string& text, int scale, Rgb colour);

} // namespace cli
} // namespace meshq
