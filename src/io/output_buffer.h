#pragma once
// Internal: buffered output for the writers. Numbers are formatted with std::to_chars; doubles use
// the %.17g form (general notation, 17 significant digits), which reads back to the same bits.

#include <charconv>
#include <cstring>
#include <ostream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace geometrycentral {
namespace surface {
namespace io {

class OutputBuffer {
public:
  explicit OutputBuffer(std::ostream& out) : out_(out) { buffer_.reserve(flushSize + 64); }

  void put(std::string_view s) {
    buffer_.append(s.data(), s.size());
    maybeFlush();
  }
  void put(char c) {
    buffer_.push_back(c);
    maybeFlush();
  }
  // %.17g
  void putDouble(double x) {
    char text[40];
    std::to_chars_result r = std::to_chars(text, text + sizeof(text), x, std::chars_format::general, 17);
    put(std::string_view(text, size_t(r.ptr - text)));
  }
  void putUnsigned(unsigned long long x) {
    char text[24];
    std::to_chars_result r = std::to_chars(text, text + sizeof(text), x);
    put(std::string_view(text, size_t(r.ptr - text)));
  }
  // Raw bytes (binary formats).
  void putBytes(const void* bytes, size_t count) {
    buffer_.append(static_cast<const char*>(bytes), count);
    maybeFlush();
  }
  template <typename T>
  void putLittleEndian(T value) {
    static_assert(std::is_arithmetic<T>::value, "scalar expected");
    unsigned char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    if (!hostIsLittleEndian()) {
      for (size_t i = 0; i < sizeof(T) / 2; i++) std::swap(bytes[i], bytes[sizeof(T) - 1 - i]);
    }
    putBytes(bytes, sizeof(T));
  }

  // Writes what is left; throws if the stream failed at any point.
  void finish() {
    flush();
    out_.flush();
    if (!out_) throw std::runtime_error("error while writing the mesh (output stream failed)");
  }

  static bool hostIsLittleEndian() {
    const unsigned short one = 1;
    unsigned char first;
    std::memcpy(&first, &one, 1);
    return first == 1;
  }

private:
  static constexpr size_t flushSize = size_t(1) << 20;

  void maybeFlush() {
    if (buffer_.size() >= flushSize) flush();
  }
  void flush() {
    out_.write(buffer_.data(), std::streamsize(buffer_.size()));
    buffer_.clear();
  }

  std::ostream& out_;
  std::string buffer_;
};

} // namespace io
} // namespace surface
} // namespace geometrycentral
