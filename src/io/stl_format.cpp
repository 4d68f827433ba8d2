// STL reader and writer.
//
// Detection: a file is binary when it is at least 84 bytes long and its size is exactly
// 84 + 50 * (the triangle count at byte 80), whatever its header says (many binary files start
// with "solid"); otherwise it is ASCII if its first word is "solid" (any case, leading whitespace
// allowed, after an optional UTF-8 byte-order mark); anything else is an error (there is no
// fallback from a broken ASCII file to binary).
// Every triangle gets three new vertices (v1, v2, v3), reversed to (v3, v2, v1) when its geometric
// normal (v2 - v1) x (v3 - v1) has a negative dot product with the stored normal. Callers that want
// shared vertices merge identical ones (readSurfaceMesh does).
// ASCII grammar (keywords in any case, whitespace-separated, several solids allowed):
//   solid [name] { facet normal nx ny nz outer loop vertex x y z (x3) endloop endfacet } endsolid [name]
// A stored normal may be non-finite (some exporters write nan for degenerate facets); it then
// orients nothing. Vertex coordinates must be finite.

#include "io/flat_soup.h"
#include "io/mesh_formats.h"
#include "io/text_scanner.h"

#include <cstring>
#include <limits>

namespace geometrycentral {
namespace surface {
namespace io {

namespace {

constexpr size_t binaryHeaderBytes = 84; // 80-byte header + uint32 triangle count
constexpr size_t binaryTriangleBytes = 50;

uint32_t readUint32LE(const unsigned char* b) {
  return uint32_t(b[0]) | uint32_t(b[1]) << 8 | uint32_t(b[2]) << 16 | uint32_t(b[3]) << 24;
}

float readFloatLE(const unsigned char* b) {
  uint32_t bits = readUint32LE(b);
  float f;
  std::memcpy(&f, &bits, sizeof(f));
  return f;
}

// Appends triangle (a, b, c) with the orientation rule above.
// The readers check the vertex count against kMaxFlatVertices first.
void addTriangle(FlatSoup& soup, Vector3 normal, Vector3 a, Vector3 b, Vector3 c) {
  const uint32_t first = uint32_t(soup.positions.size());
  soup.positions.insert(soup.positions.end(), {a, b, c});
  if (dot(cross(b - a, c - a), normal) < 0) {
    soup.corners.insert(soup.corners.end(), {first + 2, first + 1, first});
  } else {
    soup.corners.insert(soup.corners.end(), {first, first + 1, first + 2});
  }
  soup.endFace();
}

bool binarySizeMatches(const char* data, size_t size) {
  if (size < binaryHeaderBytes) return false;
  uint64_t count = readUint32LE(reinterpret_cast<const unsigned char*>(data) + 80);
  return binaryHeaderBytes + binaryTriangleBytes * count == size;
}

bool startsWithSolid(const char* data, size_t size) {
  const char* p = data + utf8BomLength(data, size);
  const char* end = data + size;
  while (p != end && isSpace(*p)) p++;
  return size_t(end - p) >= 5 && equalsIgnoreCase(std::string_view(p, 5), "solid") &&
         (size_t(end - p) == 5 || isSpace(p[5]));
}

void readBinaryStl(const char* data, const std::string& source, FlatSoup& out) {
  const unsigned char* bytes = reinterpret_cast<const unsigned char*>(data);
  size_t count = readUint32LE(bytes + 80);
  if (count == 0) throwOffsetError(source, 80, "the binary STL file contains no triangles");
  checkFlatVertexCount(3 * count, source);
  out.positions.reserve(3 * count);
  out.faceStart.reserve(count + 1);
  out.corners.reserve(3 * count);
  for (size_t t = 0; t < count; t++) {
    const unsigned char* record = bytes + binaryHeaderBytes + binaryTriangleBytes * t;
    Vector3 v[4]; // normal, then the three corners
    for (int k = 0; k < 4; k++) {
      v[k] = Vector3{readFloatLE(record + 12 * k), readFloatLE(record + 12 * k + 4), readFloatLE(record + 12 * k + 8)};
    }
    for (int k = 1; k < 4; k++) {
      if (!isfinite(v[k])) {
        throwOffsetError(source, binaryHeaderBytes + binaryTriangleBytes * t + 12 * k,
                         "triangle " + std::to_string(t) + ": non-finite vertex coordinate (NaN and infinite "
                                                           "values are rejected)");
      }
    }
    addTriangle(out, isfinite(v[0]) ? v[0] : Vector3{0., 0., 0.}, v[1], v[2], v[3]);
  }
}

void expectKeyword(TextScanner& sc, const char* keyword) {
  if (!sc.skipWhitespace()) sc.fail(std::string("unexpected end of file: expected '") + keyword + "'");
  std::string_view tok = sc.token();
  if (!equalsIgnoreCase(tok, keyword)) sc.fail(std::string("expected '") + keyword + "', found " + quoteToken(tok));
}

Vector3 readAsciiVector(TextScanner& sc, const char* what) {
  Vector3 v;
  for (int k = 0; k < 3; k++) {
    if (!sc.skipWhitespace()) sc.fail(std::string("unexpected end of file: expected ") + what);
    v[k] = sc.finiteDouble(what);
  }
  return v;
}

// The stored normal: three numbers, possibly nan (then it orients nothing).
Vector3 readAsciiNormal(TextScanner& sc) {
  Vector3 n;
  for (int k = 0; k < 3; k++) {
    if (!sc.skipWhitespace()) sc.fail("unexpected end of file: expected a facet normal");
    const char* start = sc.position();
    std::string_view tok = sc.token();
    if (equalsIgnoreCase(tok, "nan") || equalsIgnoreCase(tok, "-nan")) {
      n[k] = 0.;
      continue;
    }
    sc.rewindTo(start);
    n[k] = sc.finiteDouble("facet normal component");
  }
  return n;
}

void readFacet(TextScanner& sc, FlatSoup& out) {
  expectKeyword(sc, "normal");
  Vector3 normal = readAsciiNormal(sc);
  expectKeyword(sc, "outer");
  expectKeyword(sc, "loop");
  Vector3 corners[3];
  for (Vector3& c : corners) {
    expectKeyword(sc, "vertex");
    c = readAsciiVector(sc, "vertex coordinate");
  }
  if (!sc.skipWhitespace()) sc.fail("unexpected end of file: expected 'endloop'");
  std::string_view tok = sc.token();
  if (equalsIgnoreCase(tok, "vertex")) sc.fail("facet with more than 3 vertices (STL facets are triangles)");
  if (!equalsIgnoreCase(tok, "endloop")) sc.fail("expected 'endloop', found " + quoteToken(tok));
  expectKeyword(sc, "endfacet");
  addTriangle(out, normal, corners[0], corners[1], corners[2]);
}

void skipRestOfLine(TextScanner& sc) {
  sc.skipBlanks();
  if (!sc.atEnd() && *sc.position() != '\n') sc.nextLine();
}

// A file that starts with "solid" but is not binary by its size is read as ASCII. When that fails
// and the file looks binary (a NUL byte in it, and a size of 84 + 50·k bytes), the likely problem
// is a binary STL whose triangle count (bytes 80..83) is wrong: the ASCII error gets that note.
std::string binaryLookalike(const char* data, size_t size) {
  if (size < binaryHeaderBytes || (size - binaryHeaderBytes) % binaryTriangleBytes != 0) return "";
  if (std::memchr(data, '\0', size) == nullptr) return "";
  const uint64_t count = readUint32LE(reinterpret_cast<const unsigned char*>(data) + 80);
  return " (read as ASCII STL because of its leading 'solid'; but it holds NUL bytes and its size, " +
         countOf(size, "byte", "bytes") + ", is that of a binary STL of " +
         countOf((size - binaryHeaderBytes) / binaryTriangleBytes, "triangle", "triangles") +
         ": if it is binary, the triangle count at byte offset 80, " + std::to_string(count) + ", is wrong)";
}

void readAsciiStl(const char* data, size_t size, const std::string& source, FlatSoup& out) {
  TextScanner sc(data + utf8BomLength(data, size), data + size, source);
  while (sc.skipWhitespace()) {
    expectKeyword(sc, "solid");
    skipRestOfLine(sc); // the solid's name
    while (true) {
      if (!sc.skipWhitespace()) sc.fail("unexpected end of file: missing 'endsolid' (truncated file?)");
      std::string_view tok = sc.token();
      if (equalsIgnoreCase(tok, "endsolid")) break;
      if (!equalsIgnoreCase(tok, "facet")) sc.fail("expected 'facet' or 'endsolid', found " + quoteToken(tok));
      checkFlatVertexCount(out.nVertices() + 3, source);
      readFacet(sc, out);
    }
    skipRestOfLine(sc); // the name after endsolid
  }
  if (out.nFaces() == 0) throwFileError(source, "the ASCII STL file contains no facets");
}

} // namespace

void readStl(const char* data, size_t size, const std::string& source, FlatSoup& out) {
  out.clear();
  if (size == 0) throwFileError(source, "file is empty");
  try {
    if (binarySizeMatches(data, size)) {
      readBinaryStl(data, source, out);
    } else if (startsWithSolid(data, size)) {
      try {
        readAsciiStl(data, size, source, out);
      } catch (const std::runtime_error& e) {
        const std::string note = binaryLookalike(data, size);
        if (note.empty()) throw;
        throw std::runtime_error(e.what() + note);
      }
    } else if (size < binaryHeaderBytes) {
      throwFileError(source, "not an STL file: too short for binary STL (" + std::to_string(size) +
                                 " bytes) and not ASCII STL (no 'solid' keyword)");
    } else {
      uint64_t count = readUint32LE(reinterpret_cast<const unsigned char*>(data) + 80);
      throwOffsetError(source, 80,
                       "not ASCII STL (no leading 'solid') and not a valid binary STL: the header declares " +
                           countOf(count, "triangle", "triangles") + ", which need " +
                           countOf(binaryHeaderBytes + binaryTriangleBytes * count, "byte", "bytes") +
                           ", but the file has " + countOf(size, "byte", "bytes"));
    }
  } catch (...) {
    out.clear();
    throw;
  }
}

namespace {

// Triangles of the mesh: polygons fan-triangulated (p0, p_{i-1}, p_i).
template <typename Visit>
void forEachTriangle(const SimplePolygonMesh& mesh, Visit visit) {
  for (const std::vector<size_t>& face : mesh.polygons) {
    for (size_t i = 2; i < face.size(); i++) {
      visit(mesh.vertexCoordinates[face[0]], mesh.vertexCoordinates[face[i - 1]], mesh.vertexCoordinates[face[i]]);
    }
  }
}

Vector3 unitNormal(Vector3 a, Vector3 b, Vector3 c) {
  Vector3 n = cross(b - a, c - a);
  double length = norm(n);
  return length > 0 ? n / length : Vector3{0., 0., 0.};
}

void putFloatLE(OutputBuffer& out, double value) {
  float f = float(value);
  if (!std::isfinite(f)) {
    throw std::runtime_error("writeStl: coordinate " + std::to_string(value) + " does not fit binary STL's float32");
  }
  out.putLittleEndian(f);
}

void putVectorText(OutputBuffer& out, const char* prefix, Vector3 v) {
  out.put(prefix);
  out.putDouble(v.x);
  out.put(' ');
  out.putDouble(v.y);
  out.put(' ');
  out.putDouble(v.z);
  out.put('\n');
}

} // namespace

void writeStl(const SimplePolygonMesh& mesh, std::ostream& os, bool binary) {
  checkWritable(mesh, "writeStl");
  size_t nTriangles = 0;
  for (const std::vector<size_t>& face : mesh.polygons) nTriangles += face.size() >= 3 ? face.size() - 2 : 0;
  OutputBuffer out(os);
  if (binary) {
    if (nTriangles > std::numeric_limits<uint32_t>::max()) throw std::runtime_error("writeStl: too many triangles");
    char header[80];
    std::memset(header, ' ', sizeof(header));
    const char title[] = "binary STL written by meshq";
    std::memcpy(header, title, sizeof(title) - 1);
    out.putBytes(header, sizeof(header));
    out.putLittleEndian(uint32_t(nTriangles));
    forEachTriangle(mesh, [&](Vector3 a, Vector3 b, Vector3 c) {
      Vector3 n = unitNormal(a, b, c);
      for (Vector3 v : {n, a, b, c}) {
        putFloatLE(out, v.x);
        putFloatLE(out, v.y);
        putFloatLE(out, v.z);
      }
      out.putLittleEndian(uint16_t(0));
    });
  } else {
    out.put("solid meshq\n");
    forEachTriangle(mesh, [&](Vector3 a, Vector3 b, Vector3 c) {
      putVectorText(out, "facet normal ", unitNormal(a, b, c));
      out.put("outer loop\n");
      putVectorText(out, "vertex ", a);
      putVectorText(out, "vertex ", b);
      putVectorText(out, "vertex ", c);
      out.put("endloop\nendfacet\n");
    });
    out.put("endsolid meshq\n");
  }
  out.finish();
}

} // namespace io
} // namespace surface
} // namespace geometrycentral
