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
#include <utility>
#include <vector>

namespace geometrycentral {
namespace surface {
namespace io {

// A whole file (or stream) in memory; a FreshBuffer, so that a large file is read into pages
// advised for huge pages, or recycled from an earlier read.
struct FileBuffer {
  FreshBuffer<char> bytes;
  size_t size = 0;
  const char* begin() const { return bytes.get(); }
  const char* end() const { return bytes.get() + size; }
};

// Reads a whole file; clear errors for a missing file, a directory, or a read failure.
FileBuffer readWholeFile(const std::string& filename);
// Reads a stream to its end.
FileBuffer readWholeStream(std::istream& in);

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

} // namespace io
} // namespace surface
} // namespace geometrycentral
