// OFF reader and writer (Geomview Object File Format).
//
// Layout: an optional header keyword [ST][C][N]OFF (OFF, COFF, NOFF, CNOFF, STOFF, ...), then
// "nV nF [nE]" (on the keyword's line or the next one), nV vertex lines "x y z [extra...]" and nF
// face lines "d i_1 ... i_d [colour...]" with 0-based indices. Extra numeric columns (colours,
// normals, texture coordinates) are ignored; '#' starts a comment anywhere; blank lines are
// skipped. Each vertex and face is one line. 4OFF / nOFF (other dimensions) and binary OFF are
// rejected, as is anything but blanks and comments after the last face. A leading UTF-8
// byte-order mark is skipped.

#include "io/flat_soup.h"
#include "io/mesh_formats.h"
#include "io/text_scanner.h"

#include <algorithm>

namespace geometrycentral {
namespace surface {
namespace io {

namespace {

// [ST][C][N]OFF
bool isOffKeyword(std::string_view k) {
  if (k.size() < 3 || k.substr(k.size() - 3) != "OFF") return false;
  k.remove_suffix(3);
  if (k.substr(0, 2) == "ST") k.remove_prefix(2);
  if (!k.empty() && k.front() == 'C') k.remove_prefix(1);
  if (!k.empty() && k.front() == 'N') k.remove_prefix(1);
  return k.empty();
}

// Moves to the next line holding data (not blank, not a comment); false at the end of the file.
bool nextDataLine(TextScanner& sc) {
  do {
    if (!sc.nextLine()) return false;
  } while (sc.atLineEnd(true));
  return true;
}

// Reads "nV nF [nE]" at the current position.
void readCounts(TextScanner& sc, size_t& nV, size_t& nF) {
  nV = sc.lineInteger<size_t>("vertex count");
  nF = sc.lineInteger<size_t>("face count");
  if (!sc.atLineEnd(true)) sc.lineInteger<size_t>("edge count");
  sc.expectLineEnd(true, "after the counts 'nVertices nFaces nEdges'");
}

// Positions the scanner on the counts, past the header keyword if there is one.
void readHeader(TextScanner& sc) {
  if (sc.atLineEnd(true) && !nextDataLine(sc)) throwFileError(sc.source(), "file is empty");
  const char* start = sc.position();
  std::string_view keyword = sc.token();
  size_t unusedCount;
  if (parseInteger(keyword.data(), keyword.data() + keyword.size(), unusedCount)) {
    // No keyword (it is optional): this line already holds the counts.
    sc.rewindTo(start);
    return;
  }
  if (!isOffKeyword(keyword)) {
    if (keyword.find("OFF") != std::string_view::npos)
      sc.fail("unsupported OFF variant " + quoteToken(keyword) + " (only 3D [ST][C][N]OFF is read)");
    sc.fail("not an OFF file: expected the keyword OFF (or COFF, NOFF, ...), found " + quoteToken(keyword));
  }
  if (sc.atLineEnd(true)) {
    if (!nextDataLine(sc)) sc.fail("unexpected end of file: expected the vertex and face counts");
    return;
  }
  const char* afterKeyword = sc.position();
  if (sc.token() == "BINARY") sc.fail("binary OFF is not supported");
  sc.rewindTo(afterKeyword);
}

} // namespace

void readOff(const char* data, size_t size, const std::string& source, FlatSoup& out) {
  out.clear();
  if (size == 0) throwFileError(source, "file is empty");
  TextScanner sc(data + utf8BomLength(data, size), data + size, source); // a leading UTF-8 BOM is skipped
  readHeader(sc);
  size_t nV, nF;
  readCounts(sc, nV, nF);
  if (nV == 0) sc.fail("the OFF file declares no vertices");

  // Reserve only what the rest of the file could hold (a vertex line takes at least 6 bytes,
  // "0 0 0\n", a face line 8), so absurd counts cost nothing before they fail.
  const size_t left = size_t(sc.end() - sc.position());
  out.positions.reserve(std::min(nV, left / 6));
  out.faceStart.reserve(std::min(nF, left / 8) + 1);
  for (size_t i = 0; i < nV; i++) {
    if (!nextDataLine(sc)) {
      sc.fail("unexpected end of file: " + std::to_string(i) + " of " + countOf(nV, "vertex", "vertices") + " read");
    }
    Vector3 p;
    p.x = sc.lineDouble("x coordinate");
    p.y = sc.lineDouble("y coordinate");
    p.z = sc.lineDouble("z coordinate");
    sc.skipNumbersToLineEnd(true, "vertex value (after x y z only numbers such as colours may follow)");
    out.positions.push_back(p);
  }
  checkFlatVertexCount(nV, source); // after the vertices, so that a bad count fails as truncation

  for (size_t i = 0; i < nF; i++) {
    if (!nextDataLine(sc)) {
      sc.fail("unexpected end of file: " + std::to_string(i) + " of " + countOf(nF, "face", "faces") + " read");
    }
    size_t degree = sc.lineInteger<size_t>("face vertex count");
    if (degree < 3) sc.fail("face with " + countOf(degree, "vertex", "vertices") + " (at least 3 are needed)");
    if (degree > size_t(sc.end() - sc.position()) / 2) {
      sc.fail("face vertex count " + std::to_string(degree) + " exceeds the rest of the file");
    }
    for (size_t j = 0; j < degree; j++) {
      size_t v = sc.lineInteger<size_t>("vertex index");
      if (v >= nV) {
        sc.fail("vertex index " + std::to_string(v) + " is out of range (the file has " +
                countOf(nV, "vertex", "vertices") + "; OFF indices start at 0)");
      }
      out.corners.push_back(uint32_t(v));
    }
    sc.skipNumbersToLineEnd(true, "face value (after the indices only numbers such as colours may follow)");
    out.endFace();
  }

  if (nextDataLine(sc)) sc.fail("unexpected data " + quoteToken(sc.token()) + " after the last face");
}

void writeOff(const SimplePolygonMesh& mesh, std::ostream& os) {
  checkWritable(mesh, "writeOff");
  OutputBuffer out(os);
  out.put("OFF\n");
  out.putUnsigned(mesh.nVertices());
  out.put(' ');
  out.putUnsigned(mesh.nFaces());
  out.put(" 0\n");
  for (const Vector3& p : mesh.vertexCoordinates) {
    out.putDouble(p.x);
    out.put(' ');
    out.putDouble(p.y);
    out.put(' ');
    out.putDouble(p.z);
    out.put('\n');
  }
  for (const std::vector<size_t>& face : mesh.polygons) {
    out.putUnsigned(face.size());
    for (size_t v : face) {
      out.put(' ');
      out.putUnsigned(v);
    }
    out.put('\n');
  }
  out.finish();
}

} // namespace io
} // namespace surface
} // namespace geometrycentral
