#pragma once
// meshq extension (geometry-central has no such header): the building blocks of meshq's mesh
// writers, public so that programs built on meshq, the `meshq` command among them, write numbers
// and PLY files exactly as the library's writers do.
//
//   - OutputBuffer: buffered output to a std::ostream. Doubles are printed with std::to_chars in
//     the %.17g form (general notation, 17 significant digits), which reads back to the same bits,
//     or in their shortest round-trip form (putShortest); binary values are written little-endian
//     (or big-endian on request) whatever the host. Stream failures are reported by
//     finish(), which throws std::runtime_error.
//   - writePly: the PLY writer behind writeSurfaceMesh(..., "ply"), with optional per-vertex and
//     per-face scalar properties.

#include "geometrycentral/surface/simple_polygon_mesh.h"

#include <charconv>
#include <cstddef>
#include <cstring>
#include <ostream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace geometrycentral {
namespace surface {
namespace io {

// Collects output in a 1 MiB buffer and writes it to `out` when full and at finish(); the stream
// must outlive the buffer. Call finish() once at the end: what is still buffered is lost otherwise.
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
  // The shortest text that reads back to the same double (float): std::to_chars without a precision.
  void putShortest(double x) {
    char text[40];
    std::to_chars_result r = std::to_chars(text, text + sizeof(text), x);
    put(std::string_view(text, size_t(r.ptr - text)));
  }
  void putShortest(float x) {
    char text[40];
    std::to_chars_result r = std::to_chars(text, text + sizeof(text), x);
    put(std::string_view(text, size_t(r.ptr - text)));
  }
  void putSigned(long long x) {
    char text[24];
    std::to_chars_result r = std::to_chars(text, text + sizeof(text), x);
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
    putBinary(value, false);
  }
  // Little-endian, or big-endian when `bigEndian`, whatever the host.
  template <typename T>
  void putBinary(T value, bool bigEndian) {
    static_assert(std::is_arithmetic<T>::value, "scalar expected");
    unsigned char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    if (hostIsLittleEndian() == bigEndian) {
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

// Named per-element scalar properties, each with one value per element.
using PropertyList = std::vector<std::pair<std::string, std::vector<double>>>;

// Writes `mesh` as PLY, binary little-endian (binary = true) or ascii (doubles as %.17g): vertices
// with `property double x, y, z` and then one `property double <name>` per entry of vertexProps,
// in order; faces as `property list uchar int vertex_indices` (uint count above degree 255, uint
// indices above INT32_MAX vertices) and then faceProps likewise. Throws std::runtime_error, naming
// writePly and the problem, for a polygon index out of range, a mesh too large for 32-bit indices,
// a property name that is empty, repeated, reserved (x, y, z; vertex_indices, vertex_index) or
// contains a character below '!' (whitespace, control characters), or a property whose value
// count differs from its element count.
void writePly(const SimplePolygonMesh& mesh, std::ostream& out, bool binary, const PropertyList& vertexProps = {},
              const PropertyList& faceProps = {});

} // namespace io
} // namespace surface
} // namespace geometrycentral
