#include "png_writer.h"

#include <png.h>

#include <stdexcept>
#include <vector>

namespace meshq {
namespace cli {

namespace {

void appendToBuffer(png_structp png, png_bytep data, png_size_t length) {
  auto* buffer = static_cast<std::vector<unsigned char>*>(png_get_io_ptr(png));
  buffer->insert(buffer->end(), data, data + length);
}

void noFlush(png_structp) {}

// libpng reports errors by longjmp; this function keeps every C++ object it needs alive outside
// the setjmp scope so the jump skips no destructor.
bool encode(const Image& image, std::vector<png_bytep>& rows, std::vector<unsigned char>& encoded) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, info ? &info : nullptr);
    return false;
  }
  png_set_write_fn(png, &encoded, appendToBuffer, noFlush);
  png_set_IHDR(png, info, png_uint_32(image.width), png_uint_32(image.height), 8, PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_write_image(png, rows.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

} // namespace

void writePng(const Image& image, std::ostream& out) {
  static_assert(sizeof(Rgb) == 3, "Rgb must be three packed bytes");
  std::vector<png_bytep> rows(size_t(image.height));
  for (int y = 0; y < image.height; y++) {
    rows[size_t(y)] = reinterpret_cast<png_bytep>(const_cast<Rgb*>(&image.at(0, y)));
  }
  std::vector<unsigned char> encoded;
  encoded.reserve(size_t(image.width) * image.height);
  if (!encode(image, rows, encoded)) throw std::runtime_error("PNG encoding failed");
  out.write(reinterpret_cast<const char*>(encoded.data()), std::streamsize(encoded.size()));
}

} // namespace cli
} // namespace meshq
