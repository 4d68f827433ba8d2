// Wavefront OBJ reader and writer.
//
// Reading is parallel and deterministic. The buffer is cut into chunks at line boundaries; a first
// pass counts, per chunk, its lines and its v / vt / vn / f records; prefix sums of those counts
// give every chunk its first line number and the global index of its first vertex, UV and face.
// A second pass parses every chunk straight into the final arrays (positions and face degrees; the
// corners of each chunk go to a buffer of its own, copied into place once the prefix sums of the
// degrees give every chunk its first corner). A relative (negative) index in
// a face resolves against the vertices read so far, i.e. the chunk's first vertex index plus the
// vertices already read in the chunk, so the result never depends on the chunking. Each chunk
// stops at its first error and the error of the earliest chunk is reported, which is the first
// error in the file.
//
// Indices: positive indices are 1-based and may refer to any vertex in the file (forward
// references are allowed); 0 is an error; negative indices count back from the vertices read so
// far (-1 = the latest). The same rules apply to vt and vn indices.
// UVs: paramCoordinates is filled only if some face corner has a vt index; corners without one
// get (0, 0).
// A leading UTF-8 byte-order mark is skipped. A record line that ends with '\' (before "\n" or
// "\r\n") continues on the next line, as in the OBJ specification; the backslash reads as a blank
// and errors still name physical lines. Comment lines are not continued.

#include "io/flat_soup.h"
#include "io/mesh_formats.h"
#include "io/text_scanner.h"

#include <algorithm>
#include <cstring>
#include <exception>
#include <numeric>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace geometrycentral {
namespace surface {
namespace io {

namespace {

enum class ObjRecord { Vertex, TexCoord, Normal, Face, Ignored, Unknown };

// Records that carry nothing meshq reads (grouping, materials, lines, points, free-form geometry).
bool isIgnoredKeyword(std::string_view keyword) {
  static const char* const ignored[] = {"g",     "o",    "s",   "usemtl", "mtllib",   "l",        "p",
                                        "vp",    "cstype", "deg", "bmat",   "step",     "curv",     "curv2",
                                        "surf",  "parm", "trim", "hole",   "scrv",     "sp",       "end",
                                        "con",   "mg",   "bevel", "c_interp", "d_interp", "lod",   "shadow_obj",
                                        "trace_obj", "ctech", "stech", "maplib", "usemap"};
  for (const char* word : ignored) {
    if (keyword == word) return true;
  }
  return false;
}

// Both passes classify lines with this function, so their counts always agree.
inline ObjRecord classify(std::string_view keyword) {
  if (keyword == "v") return ObjRecord::Vertex;
  if (keyword == "vt") return ObjRecord::TexCoord;
  if (keyword == "vn") return ObjRecord::Normal;
  if (keyword == "f") return ObjRecord::Face;
  if (isIgnoredKeyword(keyword)) return ObjRecord::Ignored;
  return ObjRecord::Unknown;
}

struct Counts {
  size_t newlines = 0, v = 0, vt = 0, vn = 0, f = 0;
  bool continued = false; // some line ends with a continuation backslash
};

// Whether the keyword at p (which ends at a blank, a newline, a line continuation when they are
// read, or `end`, as the scanner's token() has it) is exactly `word`.
template <bool Continuations>
inline bool keywordIs(const char* p, const char* end, const char* word, size_t length) {
  return size_t(end - p) >= length && std::memcmp(p, word, length) == 0 &&
         (size_t(end - p) == length || isSpace(p[length]) ||
          (Continuations && skipContinuation(p + length, end) != p + length));
}

// Counts lines and v / vt / vn / f records. A record's keyword is what classify() sees: the
// characters after leading blanks (and line continuations) up to the next blank or newline. A
// record's logical line ends at the first '\n' not preceded by a continuation backslash; a comment
// line ('#' first) ends at its first '\n' (comments are not continued, so that a comment ending in
// a Windows path does not swallow the next record). ChunkParser::run() follows the same rules.
// Without Continuations every line is a record, and `continued` notes whether any line ends with
// a backslash, i.e. whether the chunk must be counted again with them.
template <bool Continuations>
Counts countChunk(const char* p, const char* end) {
  Counts c;
  const char* const begin = p;
  while (p != end) {
    while (true) {
      while (p != end && isBlank(*p)) p++;
      const char* next = Continuations ? skipContinuation(p, end) : p;
      if (next == p) break;
      c.newlines++;
      p = next;
    }
    bool followContinuations = Continuations;
    if (p != end) {
      if (*p == 'v') {
        if (keywordIs<Continuations>(p, end, "v", 1)) {
          c.v++;
        } else if (keywordIs<Continuations>(p, end, "vt", 2)) {
          c.vt++;
        } else if (keywordIs<Continuations>(p, end, "vn", 2)) {
          c.vn++;
        }
      } else if (keywordIs<Continuations>(p, end, "f", 1)) {
        c.f++;
      } else if (*p == '#' || *p == '\n') {
        followContinuations = false;
      }
    }
    const char* nl;
    while (true) {
      nl = static_cast<const char*>(std::memchr(p, '\n', size_t(end - p)));
      if (nl == nullptr) break;
      c.newlines++;
      p = nl + 1;
      if (!Continuations) {
        c.continued = c.continued || continuesAfter(begin, nl);
        break;
      }
      if (!followContinuations || !continuesAfter(begin, nl)) break;
    }
    if (nl == nullptr) break;
  }
  return c;
}

// Chunk boundaries: starts of lines near equal fractions of the buffer; chunk i is
// [starts[i], starts[i+1]). A boundary follows a '\n' without a continuation backslash before it,
// so it starts a logical line whatever the line before it was.
std::vector<const char*> splitAtLines(const char* begin, const char* end, size_t nChunks) {
  std::vector<const char*> starts(nChunks + 1, end);
  starts[0] = begin;
  size_t size = size_t(end - begin);
  for (size_t i = 1; i < nChunks; i++) {
    const char* p = std::max(begin + size / nChunks * i, starts[i - 1]);
    while (true) {
      const char* nl = static_cast<const char*>(std::memchr(p, '\n', size_t(end - p)));
      if (nl == nullptr) {
        p = end;
        break;
      }
      p = nl + 1;
      if (!continuesAfter(begin, nl)) break;
    }
    starts[i] = p;
  }
  return starts;
}

size_t chooseChunkCount(size_t size) {
  constexpr size_t minChunkBytes = size_t(1) << 18;
  size_t threads = 1;
#ifdef _OPENMP
  threads = size_t(omp_get_max_threads());
#endif
  return std::max<size_t>(1, std::min(size / minChunkBytes, 8 * threads));
}

// Totals of the whole file, for range checks.
struct Totals {
  size_t v, vt, vn;
};

// Where a chunk writes: the global index of its first vertex / UV / normal / face.
struct ChunkBase {
  size_t line = 1, v = 0, vt = 0, vn = 0, f = 0;
};

// What a chunk keeps aside: its corners (in face order), and for the faces that have any UV, the
// face (global index) and one vt index per corner (INVALID_IND where the corner has none), flattened.
struct ChunkOutput {
  std::vector<uint32_t> corners;
  std::vector<size_t> uvFaces;
  std::vector<size_t> uvIndices;
};

template <typename Scanner>
class ChunkParser {
public:
  // Writes positions and, in faceStart[f + 1], the degree of face f.
  ChunkParser(Scanner& scanner, const ChunkBase& base, const Counts& counted, const Totals& totals, FlatSoup& soup,
              std::vector<Vector2>& uvs, ChunkOutput& output)
      : sc_(scanner), totals_(totals), soup_(soup), uvs_(uvs), out_(output), nV_(base.v), nVT_(base.vt),
        nVN_(base.vn), nF_(base.f), endV_(base.v + counted.v), endVT_(base.vt + counted.vt),
        endF_(base.f + counted.f) {}

  // Blank and comment lines end at their '\n'; a record's line may be continued (countChunk()).
  void run() {
    while (true) {
      const bool record = !sc_.atLineEnd(true);
      if (record) parseRecord();
      if (!sc_.nextLine(record)) break;
    }
  }

private:
  void parseRecord() {
    std::string_view keyword = sc_.token();
    switch (classify(keyword)) {
    case ObjRecord::Vertex:
      checkSlot(nV_, endV_);
      parseVertex();
      break;
    case ObjRecord::TexCoord:
      checkSlot(nVT_, endVT_);
      parseTexCoord();
      break;
    case ObjRecord::Normal: parseNormal(); break;
    case ObjRecord::Face:
      checkSlot(nF_, endF_);
      parseFace();
      break;
    case ObjRecord::Ignored: break;
    case ObjRecord::Unknown: sc_.fail("unknown OBJ record " + quoteToken(keyword));
    }
  }

  // The two passes share their line rules, so a chunk never parses more records than it counted;
  // this check keeps a slip in those rules from writing into another chunk's slots.
  void checkSlot(size_t next, size_t end) const {
    if (next >= end) sc_.fail("internal error: the OBJ record counts of the two passes disagree");
  }

  // v x y z [w | r g b [a]]: extra numeric columns are allowed and ignored.
  void parseVertex() {
    Vector3 p;
    p.x = sc_.lineDouble("x coordinate");
    p.y = sc_.lineDouble("y coordinate");
    p.z = sc_.lineDouble("z coordinate");
    sc_.skipNumbersToLineEnd(true, "vertex value (after x y z only numbers such as colours may follow)");
    soup_.positions[nV_++] = p;
  }

  // vt u [v [w]]
  void parseTexCoord() {
    Vector2 uv{0., 0.};
    uv.x = sc_.lineDouble("u texture coordinate");
    if (!sc_.atLineEnd(true)) uv.y = sc_.lineDouble("v texture coordinate");
    if (!sc_.atLineEnd(true)) sc_.lineDouble("w texture coordinate");
    sc_.expectLineEnd(true, "after the texture coordinates");
    uvs_[nVT_++] = uv;
  }

  // vn x y z: checked, then ignored.
  void parseNormal() {
    sc_.lineDouble("normal x");
    sc_.lineDouble("normal y");
    sc_.lineDouble("normal z");
    sc_.expectLineEnd(true, "after the normal");
    nVN_++;
  }

  // f t1 t2 t3 ...  with tokens i, i/t, i/t/n, i//n (an empty t or n is allowed).
  void parseFace() {
    const size_t first = out_.corners.size();
    cornerUVs_.clear();
    bool anyUV = false;
    while (!sc_.atLineEnd(true)) {
      std::string_view tok = sc_.token();
      size_t fields[3] = {INVALID_IND, INVALID_IND, INVALID_IND};
      splitFaceToken(tok, fields);
      out_.corners.push_back(uint32_t(fields[0])); // < totals_.v <= kMaxFlatVertices
      cornerUVs_.push_back(fields[1]);
      anyUV = anyUV || fields[1] != INVALID_IND;
    }
    const size_t degree = out_.corners.size() - first;
    if (degree < 3) sc_.fail("face with " + countOf(degree, "vertex", "vertices") + " (at least 3 are needed)");
    soup_.faceStart[nF_ + 1] = degree;
    if (anyUV) {
      out_.uvFaces.push_back(nF_);
      out_.uvIndices.insert(out_.uvIndices.end(), cornerUVs_.begin(), cornerUVs_.end());
    }
    nF_++;
  }

  // Splits "i[/[t][/[n]]]" and resolves each present field to a 0-based index.
  void splitFaceToken(std::string_view tok, size_t fields[3]) {
    const size_t readSoFar[3] = {nV_, nVT_, nVN_};
    const size_t totals[3] = {totals_.v, totals_.vt, totals_.vn};
    size_t field = 0;
    const char* p = tok.data();
    const char* end = p + tok.size();
    while (true) {
      const char* fieldEnd = p;
      while (fieldEnd != end && *fieldEnd != '/') fieldEnd++;
      const bool slash = fieldEnd != end;
      if (fieldEnd != p) {
        fields[field] = resolveIndex(p, fieldEnd, readSoFar[field], totals[field], field, tok);
      } else if (field == 0) {
        sc_.fail("face corner " + quoteToken(tok) + " has no vertex index");
      }
      if (!slash) break;
      if (++field == 3) sc_.fail("face corner " + quoteToken(tok) + " has more than three '/'-separated fields");
      p = fieldEnd + 1;
    }
  }

  // Field 0, 1, 2 of a face corner: a vertex, texture coordinate or normal index. The checks stay
  // here; the messages are built in indexError(), out of the hot path.
  size_t resolveIndex(const char* first, const char* last, size_t readSoFar, size_t total, size_t field,
                      std::string_view tok) {
    long long idx;
    if (!parseInteger(first, last, idx)) indexError(first, last, 0, readSoFar, total, field, tok);
    if (idx > 0) {
      if (static_cast<unsigned long long>(idx) > total) indexError(first, last, idx, readSoFar, total, field, tok);
      return size_t(idx - 1);
    }
    if (idx == 0 || idx < -static_cast<long long>(readSoFar)) {
      indexError(first, last, idx, readSoFar, total, field, tok);
    }
    return size_t(static_cast<long long>(readSoFar) + idx);
  }

  // The message for an index that resolveIndex() refused (idx is 0 when it did not parse).
  [[noreturn]] void indexError(const char* first, const char* last, long long idx, size_t readSoFar, size_t total,
                               size_t field, std::string_view tok) const {
    static const char* const names[3] = {"vertex", "texture coordinate", "normal"};
    static const char* const plurals[3] = {"vertices", "texture coordinates", "normals"};
    const std::string kind = names[field];
    long long parsed;
    if (!parseInteger(first, last, parsed)) {
      sc_.fail("invalid " + kind + " index " + quoteToken(std::string_view(first, size_t(last - first))) +
               " in face corner " + quoteToken(tok) + " (expected a non-zero integer)");
    }
    if (idx > 0) {
      sc_.fail(kind + " index " + std::to_string(idx) + " is out of range (the file has " +
               countOf(total, names[field], plurals[field]) + ")");
    }
    if (idx == 0) sc_.fail(kind + " index 0 is invalid (OBJ indices start at 1)");
    sc_.fail("relative " + kind + " index " + std::to_string(idx) + " reaches before the first " + kind + " (only " +
             countOf(readSoFar, names[field], plurals[field]) + " read so far)");
  }

  Scanner& sc_;
  const Totals& totals_;
  FlatSoup& soup_;
  std::vector<Vector2>& uvs_;
  ChunkOutput& out_;
  size_t nV_, nVT_, nVN_, nF_;
  const size_t endV_, endVT_, endF_;
  std::vector<size_t> cornerUVs_;
};

// Turns the degrees in faceStart into offsets and moves every chunk's corners into place.
void assembleCorners(const std::vector<ChunkBase>& bases, std::vector<ChunkOutput>& chunks, FlatSoup& soup) {
  std::partial_sum(soup.faceStart.begin(), soup.faceStart.end(), soup.faceStart.begin());
  soup.corners.resize(soup.faceStart.back());
#pragma omp parallel for schedule(dynamic, 1) if (chunks.size() > 1)
  for (long long c = 0; c < static_cast<long long>(chunks.size()); c++) {
    std::copy(chunks[c].corners.begin(), chunks[c].corners.end(), soup.corners.begin() + soup.faceStart[bases[c].f]);
    std::vector<uint32_t>().swap(chunks[c].corners);
  }
}

// Per-corner UVs, once all vt records are known and the corners are in place.
void assembleUVs(const std::vector<ChunkOutput>& chunks, const std::vector<Vector2>& uvs, FlatSoup& soup) {
  bool any = false;
  for (const ChunkOutput& c : chunks) any = any || !c.uvFaces.empty();
  if (!any) return;
  soup.cornerUVs.assign(soup.corners.size(), Vector2{0., 0.});
#pragma omp parallel for schedule(dynamic, 1) if (chunks.size() > 1)
  for (long long c = 0; c < static_cast<long long>(chunks.size()); c++) {
    const ChunkOutput& chunk = chunks[c];
    size_t k = 0;
    for (size_t f : chunk.uvFaces) {
      for (size_t corner = soup.faceStart[f]; corner < soup.faceStart[f + 1]; corner++) {
        size_t idx = chunk.uvIndices[k++];
        if (idx != INVALID_IND) soup.cornerUVs[corner] = uvs[idx];
      }
    }
  }
}

} // namespace

bool isObjKeyword(std::string_view keyword) { return classify(keyword) != ObjRecord::Unknown; }

void readObj(const char* data, size_t size, const std::string& source, FlatSoup& out) {
  out.clear();
  if (size == 0) throwFileError(source, "file is empty");
  const size_t bom = utf8BomLength(data, size); // line 1 still starts after it
  data += bom;
  size -= bom;

  const size_t nChunks = chooseChunkCount(size);
  const std::vector<const char*> starts = splitAtLines(data, data + size, nChunks);

  // Pass 1: count records per chunk; again, with line continuations, if any line ends with one.
  std::vector<Counts> counts(nChunks);
#pragma omp parallel for schedule(dynamic, 1) if (nChunks > 1)
  for (long long c = 0; c < static_cast<long long>(nChunks); c++) {
    counts[c] = countChunk<false>(starts[c], starts[c + 1]);
  }
  bool continued = false;
  for (const Counts& c : counts) continued = continued || c.continued;
  if (continued) {
#pragma omp parallel for schedule(dynamic, 1) if (nChunks > 1)
    for (long long c = 0; c < static_cast<long long>(nChunks); c++) {
      counts[c] = countChunk<true>(starts[c], starts[c + 1]);
    }
  }

  std::vector<ChunkBase> bases(nChunks);
  for (size_t c = 1; c < nChunks; c++) {
    bases[c].line = bases[c - 1].line + counts[c - 1].newlines;
    bases[c].v = bases[c - 1].v + counts[c - 1].v;
    bases[c].vt = bases[c - 1].vt + counts[c - 1].vt;
    bases[c].vn = bases[c - 1].vn + counts[c - 1].vn;
    bases[c].f = bases[c - 1].f + counts[c - 1].f;
  }
  const Totals totals{bases.back().v + counts.back().v, bases.back().vt + counts.back().vt,
                      bases.back().vn + counts.back().vn};
  checkFlatVertexCount(totals.v, source);
  out.positions.resize(totals.v);
  out.faceStart.assign(bases.back().f + counts.back().f + 1, 0);
  std::vector<Vector2> uvs(totals.vt);

  // Pass 2: parse every chunk into place; keep each chunk's first error.
  std::vector<ChunkOutput> chunks(nChunks);
  std::vector<std::exception_ptr> errors(nChunks);
#pragma omp parallel for schedule(dynamic, 1) if (nChunks > 1)
  for (long long c = 0; c < static_cast<long long>(nChunks); c++) {
    try {
      if (continued) {
        BasicTextScanner<true> scanner(starts[c], starts[c + 1], source, bases[c].line);
        ChunkParser<BasicTextScanner<true>>(scanner, bases[c], counts[c], totals, out, uvs, chunks[c]).run();
      } else {
        TextScanner scanner(starts[c], starts[c + 1], source, bases[c].line);
        ChunkParser<TextScanner>(scanner, bases[c], counts[c], totals, out, uvs, chunks[c]).run();
      }
    } catch (...) {
      errors[c] = std::current_exception();
    }
  }
  for (const std::exception_ptr& e : errors) {
    if (e) {
      out.clear();
      std::rethrow_exception(e);
    }
  }
  if (totals.v == 0) throwFileError(source, "no vertices ('v' records) found; this is not an OBJ mesh");
  assembleCorners(bases, chunks, out);
  assembleUVs(chunks, uvs, out);
}

namespace {
// "<keyword>x y z\n", each coordinate %.17g.
void putVectorRecord(OutputBuffer& out, const char* keyword, const Vector3& p) {
  out.put(keyword);
  out.putDouble(p.x);
  out.put(' ');
  out.putDouble(p.y);
  out.put(' ');
  out.putDouble(p.z);
  out.put('\n');
}
} // namespace

void writeObj(const SimplePolygonMesh& mesh, std::ostream& os, const std::vector<Vector3>& cornerNormals) {
  checkWritable(mesh, "writeObj");
  const bool withUVs = mesh.hasParameterization();
  const bool withNormals = !cornerNormals.empty();
  if (withNormals) {
    size_t nCorners = 0;
    for (const std::vector<size_t>& face : mesh.polygons) nCorners += face.size();
    if (cornerNormals.size() != nCorners) {
      throw std::runtime_error("writeObj: " + std::to_string(cornerNormals.size()) + " corner normals for " +
                               std::to_string(nCorners) + " corners");
    }
  }
  OutputBuffer out(os);
  out.put("# Mesh written by meshq\n#  vertices: ");
  out.putUnsigned(mesh.nVertices());
  out.put("\n#     faces: ");
  out.putUnsigned(mesh.nFaces());
  out.put("\n\n");
  for (const Vector3& p : mesh.vertexCoordinates) putVectorRecord(out, "v ", p);
  for (size_t f = 0; withUVs && f < mesh.nFaces(); f++) {
    for (const Vector2& uv : mesh.paramCoordinates[f]) {
      out.put("vt ");
      out.putDouble(uv.x);
      out.put(' ');
      out.putDouble(uv.y);
      out.put('\n');
    }
  }
  for (const Vector3& n : cornerNormals) putVectorRecord(out, "vn ", n);
  // One vt and one vn per corner, in face order, so corner c (counted from 0 over all faces) uses
  // vt c + 1 and vn c + 1: f v/t, v//n or v/t/n.
  size_t corner = 0;
  for (const std::vector<size_t>& face : mesh.polygons) {
    out.put('f');
    for (size_t v : face) {
      corner++;
      out.put(' ');
      out.putUnsigned(static_cast<unsigned long long>(v) + 1);
      if (withUVs || withNormals) out.put('/');
      if (withUVs) out.putUnsigned(corner);
      if (withNormals) {
        out.put('/');
        out.putUnsigned(corner);
      }
    }
    out.put('\n');
  }
  out.finish();
}

} // namespace io
} // namespace surface
} // namespace geometrycentral
