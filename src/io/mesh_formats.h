#pragma once
// Internal (not installed): the per-format readers and writers behind SimplePolygonMesh and meshio.
//
// Readers parse a complete in-memory file. `source` names it in error messages (a file name, or
// "<stream>"). Every error is a std::runtime_error of the form
//   "<source>, line <n>: <what>"          (text formats; lines counted from 1)
//   "<source>, byte offset <n>: <what>"   (binary formats; offsets counted from 0)
//   "<source>: <what>"                    (whole-file problems)
// Readers fill `out` from scratch, keep the file's vertex and face order, and never merge or drop.
// They write the flat soup of io/flat_soup.h; the SimplePolygonMesh forms convert it.

#include "geometrycentral/surface/io_writers.h"
#include "geometrycentral/surface/simple_polygon_mesh.h"

#include "io/flat_soup.h"
#include "utilities/fresh_buffer.h"

#include <cstddef>
#include <ostream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace geometrycentral {
namespace surface {
class PlyData;               // geometrycentral/surface/ply_data.h
enum class PlyDataFormat;
namespace io {

// A whole file (or stream) in memory; a FreshBuffer, so that a large file is read into pages
// advised for huge pages, or recycled from an earlier read.
struct FileBuffer {
  FreshBuffer<char> bytes;
  size_t size = 0;
  std::string stopReason; // non-empty when reading stopped before the end (see InputGuard)
  const char* begin() const { return bytes.get(); }
  const char* end() const { return bytes.get() + size; }
};

// Reads a whole file; clear errors for a missing file, a directory, or a read failure. An input
// whose size is not known in advance (a pipe, a device such as /dev/zero, any stream) is read in
// blocks, and reading stops early where the input can no longer be a `type` file (see
// InputGuard), with the reason in `stopReason`; regular files are read whole.
FileBuffer readWholeFile(const std::string& filename, const std::string& type);
// Reads a stream to its end, or to where it can no longer be a `type` file.
FileBuffer readWholeStream(std::istream& in, const std::string& type);

// Decides, block by block, where an input of unknown size must stop being read. Each rule stops
// only where no valid file of the format can go on:
//   - text (OBJ, OFF, a PLY header and ASCII body, ASCII STL): at the first NUL byte, which no
//     text mesh file holds; after a whole line that cannot start a record (OBJ: not a known
//     keyword or comment; OFF after its first line, ASCII PLY bodies: not a number or comment;
//     PLY header: not a header keyword; ASCII STL: not an STL keyword or number); when a line
//     grows beyond kMaxTextLineBytes; for a PLY header, beyond kMaxTextLineBytes in all;
//   - binary PLY: once the body is longer than its header's element counts and list count types
//     allow;
//   - binary STL (no leading "solid"): one byte past the size its triangle count (byte 80) gives,
//     or after the first triangle with a non-finite vertex coordinate. A count of four text bytes
//     (printable, tab, CR, LF: a binary file of over 7 GB) is taken for text: without "solid" that
//     is no STL, and reading stops at byte 84; with "solid" the text rules apply at once, and
//     otherwise once the input is longer than the binary size.
// The parser then reads what was kept and reports the first problem as usual; parseFileBuffer()
// adds the reason reading stopped to its message, or throws that reason if the kept part parses.
class InputGuard {
public:
  static constexpr size_t kMaxTextLineBytes = size_t(64) << 20;
  explicit InputGuard(const std::string& type);
  // Called after each block with the whole input so far; true when reading must stop, with the
  // bytes to keep in `keep` and the reason in `reason`.
  bool stop(const char* data, size_t size, size_t& keep, std::string& reason);

private:
  enum class Mode { ObjText, OffText, PlyHeader, PlyAsciiBody, PlyBinaryBody, StlUndecided, StlMaybeBinary, StlText,
                    StlBinary };
  bool textStop(const char* data, size_t size, size_t& keep, std::string& reason);
  bool lineCanBeRead(const char* line, const char* lineEnd);
  bool stlBinaryStop(const char* data, size_t size, size_t& keep, std::string& reason);
  Mode mode_;
  size_t checked_ = 0;          // text modes: bytes already checked
  size_t lineStart_ = 0;        // text modes: start of the current line
  size_t lineNumber_ = 1;       // text modes: its number
  bool continued_ = false;      // OBJ: the previous line ends with a continuation backslash
  bool sawFirstLine_ = false;   // OFF: the keyword / counts line has been seen
  size_t limit_ = 0;            // binary modes: the most bytes a valid file can have
  size_t trianglesChecked_ = 0; // binary STL
};

// Parses a buffer read by readWholeFile / readWholeStream: as readMesh(), and when reading had
// stopped early, the reason is added to the parser's error, or thrown when the kept part parses.
void parseFileBuffer(const FileBuffer& buffer, const std::string& type, const std::string& source, FlatSoup& out);
void parseFileBuffer(const FileBuffer& buffer, const std::string& type, const std::string& source,
                     SimplePolygonMesh& out);

// For InputGuard: whether [data, data + size) holds a complete PLY header, and then where the body
// starts, whether it is ASCII and the most bytes its declared elements can take (SIZE_MAX if
// that does not fit).
enum class PlyHeaderState { Incomplete, Invalid, Complete };
struct PlyBodyLimits {
  size_t bodyOffset = 0;
  bool ascii = true;
  size_t maxBodyBytes = 0;
};
PlyHeaderState plyHeaderState(const char* data, size_t size, PlyBodyLimits& limits);

// The type named by the lower-cased text after the last '.' of `filename`; throws unless it is
// obj, ply, off or stl.
std::string detectMeshType(const std::string& filename);
// Throws unless `type` is exactly one of obj, ply, off, stl (explicit types must be lower case).
void checkMeshType(const std::string& type, const std::string& source);

// Parses `data` as `type` (checked with checkMeshType).
void readMesh(const char* data, size_t size, const std::string& type, const std::string& source, FlatSoup& out);
void readMesh(const char* data, size_t size, const std::string& type, const std::string& source,
              SimplePolygonMesh& out);

// PropertyList (named per-element scalar properties): geometrycentral/surface/io_writers.h.

// Whether `keyword` starts an OBJ record the reader knows (read or ignored).
bool isObjKeyword(std::string_view keyword);
// OBJ: v, vt, vn, f (i, i/t, i/t/n, i//n; negative = relative to the vertices read so far), any
// degree; g/o/s/usemtl/mtllib/l/p and other known records are ignored, unknown records rejected.
// Parsed in parallel; the result does not depend on the thread count.
void readObj(const char* data, size_t size, const std::string& source, FlatSoup& out);
// PLY ascii / binary_little_endian / binary_big_endian. If `vertexProps` / `faceProps` are given
// they receive every scalar vertex property other than x, y, z and every scalar face property,
// as doubles, in header order.
void readPly(const char* data, size_t size, const std::string& source, FlatSoup& out,
             PropertyList* vertexProps = nullptr, PropertyList* faceProps = nullptr);
void readPly(const char* data, size_t size, const std::string& source, SimplePolygonMesh& out,
             PropertyList* vertexProps = nullptr, PropertyList* faceProps = nullptr);
// Whether `name` can name a PLY element or property: non-empty, no whitespace or control characters.
bool isPlyWord(const std::string& name);
// Every element and property of a PLY file, in file order, with the readPly checks; ASCII
// integers must also fit their declared types. Behind PlyData(file / stream).
void readPlyData(const char* data, size_t size, const std::string& source, PlyData& out);
// The same on a buffer read by readWholeFile / readWholeStream, with parseFileBuffer's handling of
// an input whose reading stopped early.
void readPlyData(const FileBuffer& buffer, const std::string& source, PlyData& out);
// Writes `data` (checked first: names, value counts, values that fit their types, finite values in
// ASCII); ASCII values are printed in their shortest round-trip form. Behind PlyData::write.
void writePlyData(const PlyData& data, std::ostream& out, PlyDataFormat format);
// OFF and its COFF / NOFF / STOFF variants (extra per-vertex and per-face columns are ignored).
void readOff(const char* data, size_t size, const std::string& source, FlatSoup& out);
// STL, ASCII or binary (binary is recognised by its exact size even when the header says "solid").
// Every triangle gets three new vertices, reversed if its geometric normal opposes the stored one.
void readStl(const char* data, size_t size, const std::string& source, FlatSoup& out);

// Throws unless every polygon index is < nVertices() and paramCoordinates, when present, is shaped
// like polygons; `writer` names the caller in the message.
void checkWritable(const SimplePolygonMesh& mesh, const char* writer);

// Writers. Text formats print doubles with %.17g (exact round trip). Each throws on a mesh the
// format cannot hold (e.g. an index that does not fit the format's integer types).
// OBJ: v lines, one vt per corner when the mesh has UVs, one vn per corner for cornerNormals (face
// by face, in polygon order; empty for none, otherwise one per corner or it throws), then faces.
void writeObj(const SimplePolygonMesh& mesh, std::ostream& out, const std::vector<Vector3>& cornerNormals = {});
// writePly (binary little-endian or ascii, with optional properties): geometrycentral/surface/io_writers.h.
void writeOff(const SimplePolygonMesh& mesh, std::ostream& out);
// Polygons are fan-triangulated. Binary STL stores float32 coordinates (rounded); ASCII keeps %.17g.
void writeStl(const SimplePolygonMesh& mesh, std::ostream& out, bool binary);

// Writes `mesh` as `type` (checked with checkMeshType); binary for ply and stl.
void writeMesh(const SimplePolygonMesh& mesh, std::ostream& out, const std::string& type);

// "a, b, c" ("none" when empty), for messages that list a PLY file's elements or properties.
std::string joinNames(const std::vector<std::string>& names);

} // namespace io
} // namespace surface
} // namespace geometrycentral
