// Shared IO plumbing: error messages, whole-file reading, type detection and format dispatch.

#include "io/mesh_formats.h"
#include "io/text_scanner.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <istream>
#include <limits>

namespace geometrycentral {
namespace surface {
namespace io {

std::string quoteToken(std::string_view token) {
  constexpr size_t maxShown = 40;
  std::string out = "'";
  for (size_t i = 0; i < token.size() && i < maxShown; i++) {
    unsigned char c = static_cast<unsigned char>(token[i]);
    if (c >= 32 && c < 127) {
      out.push_back(char(c));
    } else {
      char hex[8];
      std::snprintf(hex, sizeof(hex), "\\x%02X", c);
      out += hex;
    }
  }
  if (token.size() > maxShown) out += "...";
  return out + "'";
}

void throwLineError(const std::string& source, size_t line, const std::string& what) {
  throw std::runtime_error(source + ", line " + std::to_string(line) + ": " + what);
}

void throwOffsetError(const std::string& source, size_t offset, const std::string& what) {
  throw std::runtime_error(source + ", byte offset " + std::to_string(offset) + ": " + what);
}

void throwFileError(const std::string& source, const std::string& what) {
  throw std::runtime_error(source + ": " + what);
}

// ---------------------------------------------------------------- reading inputs of unknown size

InputGuard::InputGuard(const std::string& type) {
  if (type == "obj") {
    mode_ = Mode::ObjText;
  } else if (type == "off") {
    mode_ = Mode::OffText;
  } else if (type == "ply") {
    mode_ = Mode::PlyHeader;
  } else {
    mode_ = Mode::StlUndecided;
  }
}

namespace {

// The first token of a line (after an optional UTF-8 BOM and blanks).
std::string_view firstToken(const char* p, const char* end, bool atFileStart) {
  if (atFileStart) p += utf8BomLength(p, size_t(end - p));
  while (p != end && isBlank(*p)) p++;
  const char* start = p;
  while (p != end && !isSpace(*p)) p++;
  return std::string_view(start, size_t(p - start));
}

bool startsNumber(std::string_view token) {
  if (token.empty()) return false;
  const char c = token[0];
  return (c >= '0' && c <= '9') || c == '+' || c == '-' || c == '.';
}

bool isStlKeyword(std::string_view token) {
  static const char* const keywords[] = {"solid", "endsolid", "facet", "endfacet", "normal",
                                         "outer", "loop",     "vertex", "endloop"};
  for (const char* k : keywords) {
    if (equalsIgnoreCase(token, k)) return true;
  }
  return equalsIgnoreCase(token, "nan"); // a stored normal may be nan (and -nan starts like a number)
}

bool isPlyHeaderKeyword(std::string_view token) {
  return token == "format" || token == "comment" || token == "obj_info" || token == "element" ||
         token == "property" || token == "end_header";
}

uint32_t readUint32LE(const char* p) {
  const unsigned char* b = reinterpret_cast<const unsigned char*>(p);
  return uint32_t(b[0]) | uint32_t(b[1]) << 8 | uint32_t(b[2]) << 16 | uint32_t(b[3]) << 24;
}

} // namespace

// Whether a whole line (without its '\n') can belong to a file of the mode's format; see the
// class comment. Conservative: it refuses only lines no valid file has there.
bool InputGuard::lineCanBeRead(const char* line, const char* lineEnd) {
  const bool fileStart = lineNumber_ == 1;
  const std::string_view token = firstToken(line, lineEnd, fileStart);
  const bool empty = token.empty();
  switch (mode_) {
  case Mode::ObjText: {
    const bool wasContinued = continued_;
    const bool comment = !empty && token[0] == '#';
    continued_ = !comment && continuesAfter(line, lineEnd);
    std::string_view keyword = token;
    if (continued_ && !keyword.empty() && keyword.back() == '\\' &&
        skipContinuation(keyword.data() + keyword.size() - 1, lineEnd + 1) == lineEnd + 1) {
      keyword.remove_suffix(1); // "v\" then the line end: the keyword v, continued
    }
    return wasContinued || empty || comment || keyword.empty() || isObjKeyword(keyword);
  }
  case Mode::OffText:
    if (empty || token[0] == '#') return true;
    if (!sawFirstLine_) { // the keyword or the counts
      sawFirstLine_ = true;
      return true;
    }
    return startsNumber(token);
  case Mode::PlyHeader:
    if (fileStart) return token == "ply";
    return isPlyHeaderKeyword(token);
  case Mode::PlyAsciiBody: return empty || startsNumber(token);
  case Mode::StlText: return empty || startsNumber(token) || isStlKeyword(token);
  default: return true;
  }
}

// The text rules on the bytes not yet checked.
bool InputGuard::textStop(const char* data, size_t size, size_t& keep, std::string& reason) {
  const char* nul = static_cast<const char*>(std::memchr(data + checked_, '\0', size - checked_));
  const size_t limit = nul ? size_t(nul - data) : size;
  size_t from = std::max(checked_, lineStart_);
  while (from < limit) {
    const char* nl = static_cast<const char*>(std::memchr(data + from, '\n', limit - from));
    if (nl == nullptr) break;
    if (mode_ == Mode::PlyHeader && firstToken(data + lineStart_, nl, false) == "end_header") {
      // The header is complete: the body's rules from here.
      PlyBodyLimits limits;
      if (plyHeaderState(data, size_t(nl - data) + 1, limits) != PlyHeaderState::Complete) {
        keep = size_t(nl - data) + 1;
        reason = "the PLY header is not valid";
        return true;
      }
      lineNumber_++;
      lineStart_ = checked_ = limits.bodyOffset;
      if (limits.ascii) {
        mode_ = Mode::PlyAsciiBody;
        return textStop(data, size, keep, reason);
      }
      mode_ = Mode::PlyBinaryBody;
      limit_ = limits.bodyOffset +
               std::min(limits.maxBodyBytes, std::numeric_limits<size_t>::max() - limits.bodyOffset);
      return stop(data, size, keep, reason);
    }
    if (!lineCanBeRead(data + lineStart_, nl)) {
      keep = size_t(nl - data) + 1;
      reason = "line " + std::to_string(lineNumber_) + " cannot be part of the file";
      return true;
    }
    lineNumber_++;
    lineStart_ = from = size_t(nl - data) + 1;
  }
  checked_ = limit;
  if (nul) {
    keep = limit + 1;
    reason = "line " + std::to_string(lineNumber_) + " holds a NUL byte (byte offset " + std::to_string(limit) +
             "), which no text mesh file holds";
    return true;
  }
  if (size - lineStart_ > kMaxTextLineBytes) {
    keep = lineStart_ + kMaxTextLineBytes;
    reason = "line " + std::to_string(lineNumber_) + " is longer than " + std::to_string(kMaxTextLineBytes >> 20) +
             " MiB";
    return true;
  }
  if (mode_ == Mode::PlyHeader && size > kMaxTextLineBytes) {
    keep = size;
    reason = "no end_header line in the first " + std::to_string(kMaxTextLineBytes >> 20) + " MiB";
    return true;
  }
  return false;
}

// Binary STL: the size its count gives, and finite vertex coordinates in every complete triangle.
bool InputGuard::stlBinaryStop(const char* data, size_t size, size_t& keep, std::string& reason) {
  for (; 84 + 50 * (trianglesChecked_ + 1) <= std::min(size, limit_); trianglesChecked_++) {
    const char* record = data + 84 + 50 * trianglesChecked_;
    for (int k = 3; k < 12; k++) {
      const uint32_t bits = readUint32LE(record + 4 * k);
      if ((bits & 0x7F800000u) == 0x7F800000u) { // exponent all ones: inf or NaN
        keep = size_t(record - data) + 50;
        reason = "binary STL triangle " + std::to_string(trianglesChecked_) + " has a non-finite vertex coordinate";
        return true;
      }
    }
  }
  if (size > limit_) {
    keep = limit_ + 1;
    reason = "the input is longer than the " + countOf(limit_, "byte", "bytes") +
             " of a binary STL with the triangle count at byte offset 80";
    return true;
  }
  return false;
}

bool InputGuard::stop(const char* data, size_t size, size_t& keep, std::string& reason) {
  switch (mode_) {
  case Mode::PlyBinaryBody:
    if (size <= limit_) return false;
    keep = limit_ + 1;
    reason = "the input is longer than the PLY header's element counts allow";
    return true;
  case Mode::StlUndecided: {
    if (size < 84) return false;
    const char* p = data + utf8BomLength(data, size);
    while (p != data + size && isSpace(*p)) p++;
    const bool solid =
        size_t(data + size - p) > 5 && equalsIgnoreCase(std::string_view(p, 5), "solid") && isSpace(p[5]);
    const uint32_t count = readUint32LE(data + 80);
    limit_ = 84 + 50 * size_t(count);
    // Four text bytes as the count (printable ASCII, tab, CR, LF, or UTF-8 bytes >= 0x80): a
    // binary file of over 7 GB, or (far likelier) text. A count whose 3 vertices per triangle
    // exceed what meshq reads (kMaxFlatVertices) cannot be read as binary either.
    bool countIsText = true;
    for (int k = 80; k < 84; k++) {
      const unsigned char c = static_cast<unsigned char>(data[k]);
      countIsText = countIsText && (c >= 0x20 || c == '\t' || c == '\n' || c == '\r') && c != 0x7F;
    }
    const bool countTooLarge = 3 * uint64_t(count) > kMaxFlatVertices;
    if (solid) {
      mode_ = countIsText || countTooLarge ? Mode::StlText : Mode::StlMaybeBinary;
    } else if (countIsText || countTooLarge) {
      keep = 84;
      reason = "it does not start with 'solid', and its triangle count at byte offset 80 " +
               (countIsText ? "reads as text, " + quoteToken(std::string_view(data + 80, 4))
                            : "is " + std::to_string(count) + ", more than meshq reads") +
               ", so it is no binary STL either";
      return true;
    } else {
      mode_ = Mode::StlBinary;
    }
    return stop(data, size, keep, reason);
  }
  case Mode::StlMaybeBinary:
    if (size <= limit_) return false;
    mode_ = Mode::StlText; // longer than its binary size: ASCII or nothing
    return textStop(data, size, keep, reason);
  case Mode::StlBinary: return stlBinaryStop(data, size, keep, reason);
  default: return textStop(data, size, keep, reason);
  }
}

namespace {

// Appends what `readSome(dst, n) -> bytes read` gives until it returns 0, or until `guard` (when
// given) stops it.
template <typename ReadSome>
FileBuffer readAll(size_t sizeHint, InputGuard* guard, ReadSome readSome) {
  FileBuffer buffer;
  size_t capacity = std::max<size_t>(sizeHint + 1, 1 << 16);
  buffer.bytes = allocateFresh<char>(capacity);
  while (true) {
    if (buffer.size == capacity) {
      size_t newCapacity = capacity * 2;
      FreshBuffer<char> bigger = allocateFresh<char>(newCapacity);
      std::memcpy(bigger.get(), buffer.bytes.get(), buffer.size);
      buffer.bytes = std::move(bigger);
      capacity = newCapacity;
    }
    size_t got = readSome(buffer.bytes.get() + buffer.size, capacity - buffer.size);
    if (got == 0) break;
    buffer.size += got;
    size_t keep = 0;
    if (guard && guard->stop(buffer.bytes.get(), buffer.size, keep, buffer.stopReason)) {
      buffer.size = keep;
      break;
    }
  }
  return buffer;
}

} // namespace

FileBuffer readWholeFile(const std::string& filename, const std::string& type) {
  std::error_code ec;
  std::filesystem::file_status status = std::filesystem::status(filename, ec);
  if (status.type() == std::filesystem::file_type::not_found) throwFileError(filename, "file not found");
  if (status.type() == std::filesystem::file_type::directory)
    throwFileError(filename, "is a directory, not a mesh file");

  std::FILE* file = std::fopen(filename.c_str(), "rb");
  if (file == nullptr) throwFileError(filename, std::string("cannot open file: ") + std::strerror(errno));
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> closer(file, &std::fclose);

  // A regular file is read whole (its size bounds it); anything else (a pipe, a device) is
  // guarded, as it may never end.
  const bool regular = status.type() == std::filesystem::file_type::regular;
  uintmax_t size = regular ? std::filesystem::file_size(filename, ec) : 0;
  if (ec) size = 0;
  InputGuard guard(type);
  FileBuffer buffer = readAll(size_t(size), regular ? nullptr : &guard,
                              [&](char* dst, size_t n) { return std::fread(dst, 1, n, file); });
  if (std::ferror(file)) throwFileError(filename, std::string("read error: ") + std::strerror(errno));
  return buffer;
}

FileBuffer readWholeStream(std::istream& in, const std::string& type) {
  if (!in) throwFileError("<stream>", "input stream is not readable");
  InputGuard guard(type);
  FileBuffer buffer = readAll(0, &guard, [&](char* dst, size_t n) {
    in.read(dst, std::streamsize(n));
    return size_t(in.gcount());
  });
  if (in.bad()) throwFileError("<stream>", "read error");
  return buffer;
}

namespace {

// Runs a parse of a buffer whose reading may have stopped early (see InputGuard).
template <typename Parse, typename Clear>
void parseStopped(const FileBuffer& buffer, const std::string& source, Parse parse, Clear clear) {
  if (buffer.stopReason.empty()) return parse();
  const std::string note = "reading stopped after " + countOf(buffer.size, "byte", "bytes") + " of an input of "
                           "unknown size: " + buffer.stopReason;
  try {
    parse();
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string(e.what()) + " (" + note + ")");
  }
  clear(); // what was kept parses, but the input goes on beyond it
  throwFileError(source, note);
}

} // namespace

void parseFileBuffer(const FileBuffer& buffer, const std::string& type, const std::string& source, FlatSoup& out) {
  parseStopped(
      buffer, source, [&] { readMesh(buffer.begin(), buffer.size, type, source, out); }, [&] { out.clear(); });
}

void parseFileBuffer(const FileBuffer& buffer, const std::string& type, const std::string& source,
                     SimplePolygonMesh& out) {
  parseStopped(
      buffer, source, [&] { readMesh(buffer.begin(), buffer.size, type, source, out); }, [&] { out.clear(); });
}

namespace {
const char* const knownTypes[] = {"obj", "ply", "off", "stl"};
}

void checkMeshType(const std::string& type, const std::string& source) {
  for (const char* known : knownTypes) {
    if (type == known) return;
  }
  throwFileError(source, "unknown mesh type " + quoteToken(type) + " (expected obj, ply, off or stl, in lower case)");
}

std::string detectMeshType(const std::string& filename) {
  size_t dot = filename.find_last_of('.');
  size_t slash = filename.find_last_of("/\\");
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) {
    throwFileError(filename, "cannot detect the mesh type: the file name has no extension "
                             "(expected .obj, .ply, .off or .stl, or pass the type explicitly)");
  }
  std::string ext = filename.substr(dot + 1);
  for (char& c : ext) {
    if (c >= 'A' && c <= 'Z') c = char(c - 'A' + 'a');
  }
  for (const char* known : knownTypes) {
    if (ext == known) return ext;
  }
  throwFileError(filename, "cannot detect the mesh type from the extension " + quoteToken("." + ext) +
                               " (expected .obj, .ply, .off or .stl)");
}

void checkWritable(const SimplePolygonMesh& mesh, const char* writer) {
  const size_t nV = mesh.nVertices();
  for (size_t f = 0; f < mesh.nFaces(); f++) {
    for (size_t v : mesh.polygons[f]) {
      if (v >= nV) {
        throw std::runtime_error(std::string(writer) + ": face " + std::to_string(f) + " has vertex index " +
                                 std::to_string(v) + " but the mesh has " + countOf(nV, "vertex", "vertices"));
      }
    }
  }
  if (!mesh.hasParameterization()) return;
  if (mesh.paramCoordinates.size() != mesh.nFaces()) {
    throw std::runtime_error(std::string(writer) + ": paramCoordinates has " +
                             countOf(mesh.paramCoordinates.size(), "entry", "entries") + " but the mesh has " +
                             countOf(mesh.nFaces(), "face", "faces"));
  }
  for (size_t f = 0; f < mesh.nFaces(); f++) {
    if (mesh.paramCoordinates[f].size() != mesh.polygons[f].size()) {
      throw std::runtime_error(std::string(writer) + ": face " + std::to_string(f) + " has " +
                               countOf(mesh.polygons[f].size(), "corner", "corners") + " but " +
                               countOf(mesh.paramCoordinates[f].size(), "UV", "UVs"));
    }
  }
}

void readMesh(const char* data, size_t size, const std::string& type, const std::string& source,
              SimplePolygonMesh& out) {
  out.clear();
  FlatSoup soup;
  readMesh(data, size, type, source, soup);
  toSimplePolygonMesh(std::move(soup), out);
}

void readMesh(const char* data, size_t size, const std::string& type, const std::string& source, FlatSoup& out) {
  checkMeshType(type, source);
  if (type == "obj") {
    readObj(data, size, source, out);
  } else if (type == "ply") {
    readPly(data, size, source, out);
  } else if (type == "off") {
    readOff(data, size, source, out);
  } else {
    readStl(data, size, source, out);
  }
}

void writeMesh(const SimplePolygonMesh& mesh, std::ostream& out, const std::string& type) {
  checkMeshType(type, "<output>");
  if (type == "obj") {
    writeObj(mesh, out);
  } else if (type == "ply") {
    writePly(mesh, out, true);
  } else if (type == "off") {
    writeOff(mesh, out);
  } else {
    writeStl(mesh, out, true);
  }
}

} // namespace io
} // namespace surface
} // namespace geometrycentral
