#pragma once
// PNG encoding with libpng (8-bit RGB, no interlacing).

#include "image.h"

#include <ostream>

namespace meshq {
namespace cli {

// Encodes the image into memory, then writes it to `out`; throws on an encoder or stream error.
void writePng(const Image& image, std::ostream& out);

} // namespace cli
} // namespace meshq
