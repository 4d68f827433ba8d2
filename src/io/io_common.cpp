// Shared IO plumbing: error messages, whole-file reading, type detection and format dispatch.

#include "io/mesh_formats.h"
#include "io/text_scanner.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <istream>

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

namespace {

// Appends up to `count` bytes read by `readSome(dst, n) -> bytes read` until it returns 0.
template <typename ReadSome>
FileBuffer readAll(size_t sizeHint, ReadSome readSome) {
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
  }
  return buffer;
}

} // namespace

FileBuffer readWholeFile(const std::string& filename) {
  std::error_code ec;
  std::filesystem::file_status status = std::filesystem::status(filename, ec);
  if (status.type() == std::filesystem::file_type::not_found) throwFileError(filename, "file not found");
  if (status.type() == std::filesystem::file_type::directory)
    throwFileError(filename, "is a directory, not a mesh file");

  std::FILE* file = std::fopen(filename.c_str(), "rb");
  if (file == nullptr) throwFileError(filename, std::string("cannot open file: ") + std::strerror(errno));
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> closer(file, &std::fclose);

  uintmax_t size = std::filesystem::file_size(filename, ec);
  if (ec) size = 0; // not a regular file (e.g. a pipe): grow as we read
  FileBuffer buffer = readAll(size_t(size), [&](char* dst, size_t n) { return std::fread(dst, 1, n, file); });
  if (std::ferror(file)) throwFileError(filename, std::string("read error: ") + std::strerror(errno));
  return buffer;
}

FileBuffer readWholeStream(std::istream& in) {
  if (!in) throwFileError("<stream>", "input stream is not readable");
  FileBuffer buffer = readAll(0, [&](char* dst, size_t n) {
    in.read(dst, std::streamsize(n));
    return size_t(in.gcount());
  });
  if (in.bad()) throwFileError("<stream>", "read error");
  return buffer;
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
                                 std::to_string(v) + " but the mesh has " + std::to_string(nV) + " vertices");
      }
    }
  }
  if (!mesh.hasParameterization()) return;
  if (mesh.paramCoordinates.size() != mesh.nFaces()) {
    throw std::runtime_error(std::string(writer) + ": paramCoordinates has " +
                             std::to_string(mesh.paramCoordinates.size()) + " entries but the mesh has " +
                             std::to_string(mesh.nFaces()) + " faces");
  }
  for (size_t f = 0; f < mesh.nFaces(); f++) {
    if (mesh.paramCoordinates[f].size() != mesh.polygons[f].size()) {
      throw std::runtime_error(std::string(writer) + ": face " + std::to_string(f) + " has " +
                               std::to_string(mesh.polygons[f].size()) + " corners but " +
                               std::to_string(mesh.paramCoordinates[f].size()) + " UVs");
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
