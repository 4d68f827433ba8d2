// PLY reader and writer (ascii, binary_little_endian, binary_big_endian).
//
// Reading follows the header exactly: every element and property is read in the declared order
// with its declared type, so scalar face properties before or after the index list, lists with any
// count type, extra elements (camera, edge, material, ...) and extra properties are all skipped
// correctly. Roles:
//   vertex     scalar x, y, z (any scalar type) -> positions
//   face       list vertex_indices (or vertex_index) of integers -> faces, each >= 3 vertices
//   tristrips  list vertex_indices of integers: strips, -1 restarts; turned into triangles with
//              alternating winding (degenerate stitching triangles are dropped), appended in
//              element order after / before the face element's polygons
// Before anything is allocated, the element counts are checked against the bytes left in the
// file (each record needs a minimum size), so absurd counts fail fast; faces are reserved only as
// far as the file could hold valid (3-vertex) faces.
// readPlyData / writePlyData read and write every element and property of a file as a PlyData
// (ply_data.h) with the same header parser, body readers and checks.

#include "geometrycentral/surface/ply_data.h"

#include "io/flat_soup.h"
#include "io/mesh_formats.h"
#include "io/text_scanner.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>

namespace geometrycentral {
namespace surface {
namespace io {

namespace {

using PlyType = PlyScalarType; // the public enum of ply_data.h

size_t typeSize(PlyType t) {
  switch (t) {
  case PlyType::Int8:
  case PlyType::UInt8: return 1;
  case PlyType::Int16:
  case PlyType::UInt16: return 2;
  case PlyType::Int32:
  case PlyType::UInt32:
  case PlyType::Float32: return 4;
  case PlyType::Float64: return 8;
  }
  return 0;
}

bool isIntegerType(PlyType t) { return t != PlyType::Float32 && t != PlyType::Float64; }

bool parseTypeName(std::string_view name, PlyType& t) {
  struct Entry {
    const char* name;
    PlyType type;
  };
  static const Entry names[] = {{"char", PlyType::Int8},     {"int8", PlyType::Int8},       {"uchar", PlyType::UInt8},
                                {"uint8", PlyType::UInt8},   {"short", PlyType::Int16},     {"int16", PlyType::Int16},
                                {"ushort", PlyType::UInt16}, {"uint16", PlyType::UInt16},   {"int", PlyType::Int32},
                                {"int32", PlyType::Int32},   {"uint", PlyType::UInt32},     {"uint32", PlyType::UInt32},
                                {"float", PlyType::Float32}, {"float32", PlyType::Float32}, {"double", PlyType::Float64},
                                {"float64", PlyType::Float64}};
  for (const Entry& e : names) {
    if (name == e.name) {
      t = e.type;
      return true;
    }
  }
  return false;
}

struct PlyHeaderProperty {
  std::string name;
  PlyType type = PlyType::Float32; // item type for lists
  bool isList = false;
  PlyType countType = PlyType::UInt8;
};

struct PlyHeaderElement {
  std::string name;
  unsigned long long count = 0;
  std::vector<PlyHeaderProperty> properties;
  size_t headerLine = 0;
};

enum class PlyFormat { Ascii, BinaryLittleEndian, BinaryBigEndian };

struct PlyHeader {
  PlyFormat format = PlyFormat::Ascii;
  std::vector<PlyHeaderElement> elements;
  std::vector<std::string> comments; // text after 'comment', in order
  size_t bodyOffset = 0; // first byte after the end_header line
  size_t bodyLine = 1;   // line number of that byte (ascii bodies)
};

// ---------------------------------------------------------------- header

void parseFormatLine(TextScanner& sc, PlyHeader& header, bool& seen) {
  if (seen) sc.fail("second 'format' line");
  seen = true;
  sc.skipBlanks();
  std::string_view name = sc.token();
  if (name == "ascii") {
    header.format = PlyFormat::Ascii;
  } else if (name == "binary_little_endian") {
    header.format = PlyFormat::BinaryLittleEndian;
  } else if (name == "binary_big_endian") {
    header.format = PlyFormat::BinaryBigEndian;
  } else {
    sc.fail("unknown PLY format " + quoteToken(name) + " (expected ascii, binary_little_endian or binary_big_endian)");
  }
  sc.skipBlanks();
  std::string_view version = sc.token();
  if (version != "1.0" && version != "1") sc.fail("unsupported PLY version " + quoteToken(version) + " (expected 1.0)");
  sc.expectLineEnd(false, "after the format line");
}

PlyType typeFromName(const TextScanner& sc, std::string_view name, const char* what) {
  PlyType t;
  if (!parseTypeName(name, t)) sc.fail("unknown PLY " + std::string(what) + " type " + quoteToken(name));
  return t;
}

PlyType parseType(TextScanner& sc, const char* what) {
  sc.skipBlanks();
  return typeFromName(sc, sc.token(), what);
}

// property <type> <name>  |  property list <count type> <item type> <name>
void parsePropertyLine(TextScanner& sc, PlyHeader& header) {
  if (header.elements.empty()) sc.fail("'property' before any 'element'");
  PlyHeaderElement& element = header.elements.back();
  PlyHeaderProperty prop;
  sc.skipBlanks();
  std::string_view first = sc.token();
  if (first == "list") {
    prop.isList = true;
    prop.countType = parseType(sc, "list count");
    if (!isIntegerType(prop.countType)) sc.fail("a list count type must be an integer type");
    prop.type = parseType(sc, "list item");
  } else {
    prop.type = typeFromName(sc, first, "property");
  }
  sc.skipBlanks();
  prop.name = std::string(sc.token());
  if (prop.name.empty()) sc.fail("property without a name");
  sc.expectLineEnd(false, "after the property name");
  for (const PlyHeaderProperty& other : element.properties) {
    if (other.name == prop.name) sc.fail("duplicate property " + quoteToken(prop.name) + " in element " + element.name);
  }
  element.properties.push_back(prop);
}

void parseElementLine(TextScanner& sc, PlyHeader& header) {
  PlyHeaderElement element;
  element.headerLine = sc.line();
  sc.skipBlanks();
  element.name = std::string(sc.token());
  if (element.name.empty()) sc.fail("element without a name");
  element.count = sc.lineInteger<unsigned long long>("element count");
  sc.expectLineEnd(false, "after the element count");
  for (const PlyHeaderElement& other : header.elements) {
    if (other.name == element.name) sc.fail("duplicate element " + quoteToken(element.name));
  }
  header.elements.push_back(element);
}

PlyHeader parseHeader(const char* data, size_t size, const std::string& source) {
  if (size == 0) throwFileError(source, "file is empty");
  TextScanner sc(data, data + size, source);
  if (sc.token() != "ply" || !sc.atLineEnd(false)) sc.fail("not a PLY file (the first line must be 'ply')");
  PlyHeader header;
  bool seenFormat = false;
  while (sc.nextLine()) {
    sc.skipBlanks();
    std::string_view keyword = sc.token();
    if (keyword == "format") {
      parseFormatLine(sc, header, seenFormat);
    } else if (keyword == "comment") {
      sc.skipBlanks();
      const char* start = sc.position();
      const void* nl = std::memchr(start, '\n', size_t(sc.end() - start));
      const char* stop = nl ? static_cast<const char*>(nl) : sc.end();
      if (stop != start && stop[-1] == '\r') stop--;
      header.comments.emplace_back(start, size_t(stop - start));
    } else if (keyword == "obj_info") {
      continue;
    } else if (keyword == "element") {
      if (!seenFormat) sc.fail("'element' before the 'format' line");
      parseElementLine(sc, header);
    } else if (keyword == "property") {
      parsePropertyLine(sc, header);
    } else if (keyword == "end_header") {
      sc.expectLineEnd(false, "after end_header");
      if (!seenFormat) sc.fail("the header has no 'format' line");
      size_t line = sc.line();
      bool more = sc.nextLine();
      header.bodyOffset = size_t(sc.position() - data);
      header.bodyLine = more ? sc.line() : line;
      return header;
    } else if (keyword.empty() && sc.atLineEnd(false)) {
      if (sc.atEnd()) break;
      sc.fail("blank line in the PLY header");
    } else {
      sc.fail("unknown PLY header keyword " + quoteToken(keyword));
    }
  }
  throwFileError(source, "the PLY header has no end_header line (truncated or not a PLY file)");
}

// ---------------------------------------------------------------- body readers

std::string recordContext(const PlyHeaderElement& e, size_t record) {
  return "element '" + e.name + "' record " + std::to_string(record) + " of " + std::to_string(e.count);
}

// Both readers expose the same interface to BodyParser: remaining bytes, location() (byte offset or
// line of the next value, for messages), fail(), readReal / readInteger / skipItems, the least
// bytes a record can take (minRecordBytes, plus slackBytes at the very end) and checkFullyRead().

class BinaryReader {
public:
  static constexpr size_t slackBytes = 0;

  BinaryReader(const char* data, size_t bodyOffset, size_t size, bool swapBytes, const std::string& source)
      : data_(data), p_(data + bodyOffset), end_(data + size), swap_(swapBytes), source_(source) {}

  size_t remaining() const { return size_t(end_ - p_); }
  size_t offset() const { return size_t(p_ - data_); }
  // Records have no delimiters in binary.
  void beginRecord(const PlyHeaderElement&, size_t) {}
  void endRecord() {}
  [[noreturn]] void fail(const std::string& what, size_t offset) const { throwOffsetError(source_, offset, what); }
  [[noreturn]] void fail(const std::string& what) const { fail(what, offset()); }
  size_t location() const { return offset(); }

  double readReal(PlyType t) {
    switch (t) {
    case PlyType::Int8: return double(read<int8_t>());
    case PlyType::UInt8: return double(read<uint8_t>());
    case PlyType::Int16: return double(read<int16_t>());
    case PlyType::UInt16: return double(read<uint16_t>());
    case PlyType::Int32: return double(read<int32_t>());
    case PlyType::UInt32: return double(read<uint32_t>());
    case PlyType::Float32: return double(read<float>());
    case PlyType::Float64: return read<double>();
    }
    return 0.;
  }
  // Integer types only (checked by the header parser for list counts, by the walker for indices).
  long long readInteger(PlyType t) {
    switch (t) {
    case PlyType::Int8: return read<int8_t>();
    case PlyType::UInt8: return read<uint8_t>();
    case PlyType::Int16: return read<int16_t>();
    case PlyType::UInt16: return read<uint16_t>();
    case PlyType::Int32: return read<int32_t>();
    case PlyType::UInt32: return read<uint32_t>();
    default: fail("internal error: integer expected");
    }
  }
  void skipItems(PlyType t, size_t n) {
    size_t bytes = typeSize(t) * n;
    if (bytes > remaining()) truncated();
    p_ += bytes;
  }
  // Least bytes any record takes; lists count as their count field plus `listMinimum` items.
  static size_t minRecordBytes(const PlyHeaderElement& e, size_t listMinimum) {
    size_t bytes = 0;
    for (const PlyHeaderProperty& p : e.properties) {
      bytes += p.isList ? typeSize(p.countType) + listMinimum * typeSize(p.type) : typeSize(p.type);
    }
    return bytes;
  }
  // Whether `n` list items of type t can still be present.
  bool canHoldItems(PlyType t, size_t n) const { return n <= remaining() / typeSize(t); }

  void checkFullyRead() const {
    if (p_ != end_) fail(countOf(remaining(), "unexpected byte", "unexpected bytes") + " after the last element");
  }

private:
  template <typename T>
  T read() {
    if (remaining() < sizeof(T)) truncated();
    unsigned char bytes[sizeof(T)];
    std::memcpy(bytes, p_, sizeof(T));
    if (swap_) std::reverse(bytes, bytes + sizeof(T));
    T value;
    std::memcpy(&value, bytes, sizeof(T));
    p_ += sizeof(T);
    return value;
  }
  [[noreturn]] void truncated() const { fail("unexpected end of file (truncated binary PLY body)"); }

  const char* data_;
  const char* p_;
  const char* end_;
  bool swap_;
  const std::string& source_;
};

class AsciiReader {
public:
  static constexpr size_t slackBytes = 1; // the last token needs no separator

  AsciiReader(const char* data, size_t bodyOffset, size_t size, size_t bodyLine, const std::string& source)
      : sc_(data + bodyOffset, data + size, source, bodyLine) {}

  size_t remaining() const { return size_t(sc_.end() - sc_.position()); }
  [[noreturn]] void fail(const std::string& what, size_t line) const { throwLineError(sc_.source(), line, what); }
  [[noreturn]] void fail(const std::string& what) const { sc_.fail(what); }
  // Line of the next token.
  size_t location() {
    sc_.skipWhitespace();
    return sc_.line();
  }

  // Each record is one line: beginRecord() moves to the record's first value (past blank lines),
  // every further value must be on the same line, and nothing but blanks may follow the last one.
  void beginRecord(const PlyHeaderElement& e, size_t record) {
    element_ = &e;
    record_ = record;
    if (!sc_.skipWhitespace()) truncated();
  }
  void endRecord() {
    if (!sc_.atLineEnd(false)) {
      sc_.fail(recordContext(*element_, record_) + ": unexpected " + quoteToken(sc_.token()) +
               " after the record's last value (" + countOf(element_->properties.size(), "property", "properties") +
               " declared; each record is one line)");
    }
  }

  double readReal(PlyType t) {
    nextValue();
    if (isIntegerType(t)) return double(sc_.integer<long long>("integer property value"));
    double value = sc_.finiteDouble("property value");
    // A float32 property holds float32 values, as in a binary file.
    return t == PlyType::Float32 ? double(float(value)) : value;
  }
  long long readInteger(PlyType) {
    nextValue();
    return sc_.integer<long long>("integer value");
  }
  void skipItems(PlyType t, size_t n) {
    for (size_t i = 0; i < n; i++) readReal(t);
  }
  // Every token takes at least one character and one separator.
  static size_t minRecordBytes(const PlyHeaderElement& e, size_t listMinimum) {
    size_t tokens = 0;
    for (const PlyHeaderProperty& p : e.properties) tokens += p.isList ? 1 + listMinimum : 1;
    return 2 * tokens;
  }
  bool canHoldItems(PlyType, size_t n) const { return n <= (remaining() + 1) / 2; }

  void checkFullyRead() {
    if (sc_.skipWhitespace()) sc_.fail("unexpected data " + quoteToken(sc_.token()) + " after the last element");
  }

private:
  // To the next value of the current record, which must be on the record's line.
  void nextValue() {
    sc_.skipBlanks();
    if (sc_.atEnd()) truncated();
    if (*sc_.position() == '\n') {
      sc_.fail(recordContext(*element_, record_) +
               ": the line ends before the record's last value (each record is one line)");
    }
  }
  [[noreturn]] void truncated() const { sc_.fail("unexpected end of file (truncated PLY body)"); }
  TextScanner sc_;
  const PlyHeaderElement* element_ = nullptr;
  size_t record_ = 0;
};

// ---------------------------------------------------------------- element walker

size_t findProperty(const PlyHeaderElement& e, const char* name) {
  for (size_t i = 0; i < e.properties.size(); i++) {
    if (e.properties[i].name == name) return i;
  }
  return INVALID_IND;
}


// Fails before any allocation if the declared counts cannot fit in the body.
template <typename Reader>
void checkElementCounts(const Reader& r, const PlyHeader& header, const std::string& source) {
  const size_t available = r.remaining() + Reader::slackBytes;
  size_t needed = 0;
  for (const PlyHeaderElement& e : header.elements) {
    size_t minBytes = Reader::minRecordBytes(e, 0);
    if (minBytes == 0) continue;
    if (e.count > (available - needed) / minBytes) {
      throwLineError(source, e.headerLine,
                     "element '" + e.name + "' declares " + countOf(e.count, "record", "records") +
                         ", which need at least " + countOf(minBytes, "byte", "bytes") + " each, but the body has only " +
                         countOf(r.remaining(), "byte", "bytes") + " (truncated file or bad count)");
    }
    needed += size_t(e.count) * minBytes;
  }
}

template <typename Reader>
class BodyParser {
public:
  BodyParser(Reader& reader, const PlyHeader& header, const std::string& source, size_t nVertices, FlatSoup& soup,
             PropertyList* vertexProps, PropertyList* faceProps)
      : r_(reader), header_(header), source_(source), nV_(nVertices), soup_(soup), vertexProps_(vertexProps),
        faceProps_(faceProps) {}

  void run() {
    for (const PlyHeaderElement& e : header_.elements) {
      if (e.name == "vertex") {
        requireScalar(e, "x"), requireScalar(e, "y"), requireScalar(e, "z");
      } else if (e.name == "face" || e.name == "tristrips") {
        requireIndexList(e);
      }
    }
    checkElementCounts(r_, header_, source_);
    for (const PlyHeaderElement& e : header_.elements) {
      if (e.name == "vertex") {
        readVertices(e);
      } else if (e.name == "face") {
        readFaces(e);
      } else if (e.name == "tristrips") {
        readStrips(e);
      } else {
        skipElement(e);
      }
    }
    r_.checkFullyRead();
  }

private:
  // Reads one record; scalars go to `values` (one slot per property), the chosen list to `list`.
  void readRecord(const PlyHeaderElement& e, size_t record, size_t indexList, std::vector<double>& values,
                  std::vector<long long>& list) {
    r_.beginRecord(e, record);
    for (size_t k = 0; k < e.properties.size(); k++) {
      const PlyHeaderProperty& p = e.properties[k];
      if (!p.isList) {
        values[k] = r_.readReal(p.type);
        continue;
      }
      long long n = r_.readInteger(p.countType);
      if (n < 0 || !r_.canHoldItems(p.type, size_t(n))) {
        r_.fail("list '" + p.name + "' has length " + std::to_string(n) + ", which " +
                (n < 0 ? "is negative" : "exceeds the rest of the file"));
      }
      if (k == indexList) {
        list.resize(size_t(n));
        for (long long& item : list) item = r_.readInteger(p.type);
      } else {
        r_.skipItems(p.type, size_t(n));
      }
    }
    r_.endRecord();
  }

  // Property sinks for extra scalar properties (all but `except`) when the caller asked for them.
  std::vector<std::vector<double>*> makeSinks(const PlyHeaderElement& e, PropertyList* props,
                                              std::initializer_list<size_t> except) {
    std::vector<std::vector<double>*> sinks(e.properties.size(), nullptr);
    if (!props) return sinks;
    props->reserve(e.properties.size());
    for (size_t k = 0; k < e.properties.size(); k++) {
      if (e.properties[k].isList || std::find(except.begin(), except.end(), k) != except.end()) continue;
      props->emplace_back(e.properties[k].name, std::vector<double>(size_t(e.count)));
      sinks[k] = &props->back().second;
    }
    return sinks;
  }

  size_t requireScalar(const PlyHeaderElement& e, const char* name) {
    size_t k = findProperty(e, name);
    if (k == INVALID_IND)
      throwLineError(source_, e.headerLine, "element 'vertex' has no '" + std::string(name) + "' property");
    if (e.properties[k].isList)
      throwLineError(source_, e.headerLine, "vertex property '" + std::string(name) + "' must be a scalar, not a list");
    return k;
  }

  void readVertices(const PlyHeaderElement& e) {
    size_t kx = requireScalar(e, "x"), ky = requireScalar(e, "y"), kz = requireScalar(e, "z");
    std::vector<std::vector<double>*> sinks = makeSinks(e, vertexProps_, {kx, ky, kz});
    soup_.positions.resize(size_t(e.count));
    std::vector<double> values(e.properties.size());
    std::vector<long long> unused;
    for (size_t i = 0; i < e.count; i++) {
      size_t where = r_.location();
      readRecord(e, i, INVALID_IND, values, unused);
      Vector3 p{values[kx], values[ky], values[kz]};
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
        r_.fail(recordContext(e, i) + ": non-finite vertex coordinate (NaN and infinite values are rejected)", where);
      }
      soup_.positions[i] = p;
      storeScalars(sinks, values, i);
    }
  }

  static void storeScalars(const std::vector<std::vector<double>*>& sinks, const std::vector<double>& values,
                           size_t i) {
    for (size_t k = 0; k < sinks.size(); k++) {
      if (sinks[k]) (*sinks[k])[i] = values[k];
    }
  }

  size_t requireIndexList(const PlyHeaderElement& e) {
    size_t k = findProperty(e, "vertex_indices");
    if (k == INVALID_IND) k = findProperty(e, "vertex_index");
    if (k == INVALID_IND)
      throwLineError(source_, e.headerLine,
                     "element '" + e.name + "' has no 'vertex_indices' (or 'vertex_index') list property");
    const PlyHeaderProperty& p = e.properties[k];
    if (!p.isList || !isIntegerType(p.type))
      throwLineError(source_, e.headerLine, "property '" + p.name + "' of element '" + e.name +
                                                "' must be a list of integers");
    return k;
  }

  // Checks and converts one index of a face or strip (any index below nV_ fits: PLY integers have
  // at most 32 bits).
  uint32_t checkedIndex(long long idx, const PlyHeaderElement& e, size_t record, size_t where) {
    if (idx < 0 || static_cast<unsigned long long>(idx) >= nV_) {
      r_.fail(recordContext(e, record) + ": vertex index " + std::to_string(idx) + " is out of range (the file has " +
                  countOf(nV_, "vertex", "vertices") + ")",
              where);
    }
    return uint32_t(idx);
  }

  // Appends the element's faces to the faces read so far.
  void readFaces(const PlyHeaderElement& e) {
    size_t kList = requireIndexList(e);
    std::vector<std::vector<double>*> sinks = makeSinks(e, faceProps_, {kList});
    const size_t plausible = std::min(size_t(e.count), r_.remaining() / Reader::minRecordBytes(e, 3));
    soup_.faceStart.reserve(soup_.faceStart.size() + plausible);
    soup_.corners.reserve(soup_.corners.size() + 3 * plausible);
    std::vector<double> values(e.properties.size());
    std::vector<long long> list;
    for (size_t i = 0; i < e.count; i++) {
      size_t where = r_.location();
      readRecord(e, i, kList, values, list);
      if (list.size() < 3) {
        r_.fail(recordContext(e, i) + ": face with " + countOf(list.size(), "vertex", "vertices") +
                    " (at least 3 are needed)",
                where);
      }
      for (long long idx : list) soup_.corners.push_back(checkedIndex(idx, e, i, where));
      soup_.endFace();
      storeScalars(sinks, values, i);
    }
  }

  // Triangle j of a run (j >= 2, counted from the last restart) is (s[j-2], s[j-1], s[j]) for even
  // j and (s[j-1], s[j-2], s[j]) for odd j, so all triangles share the strip's winding.
  void readStrips(const PlyHeaderElement& e) {
    size_t kList = requireIndexList(e);
    std::vector<double> values(e.properties.size());
    std::vector<long long> list;
    for (size_t i = 0; i < e.count; i++) {
      size_t where = r_.location();
      readRecord(e, i, kList, values, list);
      size_t runStart = 0;
      for (size_t j = 0; j < list.size(); j++) {
        if (list[j] == -1) {
          runStart = j + 1;
          continue;
        }
        checkedIndex(list[j], e, i, where);
        size_t pos = j - runStart;
        if (pos < 2) continue;
        uint32_t a = uint32_t(list[j - 2]), b = uint32_t(list[j - 1]), c = uint32_t(list[j]);
        if (pos % 2 == 1) std::swap(a, b);
        if (a == b || b == c || a == c) continue;
        soup_.corners.insert(soup_.corners.end(), {a, b, c});
        soup_.endFace();
      }
    }
  }

  void skipElement(const PlyHeaderElement& e) {
    if (e.properties.empty()) return;
    std::vector<double> values(e.properties.size());
    std::vector<long long> unused;
    for (size_t i = 0; i < e.count; i++) readRecord(e, i, INVALID_IND, values, unused);
  }

  Reader& r_;
  const PlyHeader& header_;
  const std::string& source_;
  size_t nV_;
  FlatSoup& soup_;
  PropertyList* vertexProps_;
  PropertyList* faceProps_;
};

size_t vertexCount(const PlyHeader& header, const std::string& source) {
  for (const PlyHeaderElement& e : header.elements) {
    if (e.name == "vertex") return size_t(e.count);
  }
  throwFileError(source, "the PLY header declares no 'vertex' element");
}

template <typename Reader>
void parseBody(Reader& reader, const PlyHeader& header, const std::string& source, FlatSoup& out,
               PropertyList* vertexProps, PropertyList* faceProps) {
  BodyParser<Reader>(reader, header, source, vertexCount(header, source), out, vertexProps, faceProps).run();
}

// Calls f(reader) with the body reader of the header's format.
template <typename F>
void withBodyReader(const char* data, size_t size, const PlyHeader& header, const std::string& source, F f) {
  if (header.format == PlyFormat::Ascii) {
    AsciiReader reader(data, header.bodyOffset, size, header.bodyLine, source);
    f(reader);
  } else {
    bool fileBigEndian = header.format == PlyFormat::BinaryBigEndian;
    BinaryReader reader(data, header.bodyOffset, size, fileBigEndian == OutputBuffer::hostIsLittleEndian(), source);
    f(reader);
  }
}

// ---------------------------------------------------------------- writer helpers

void checkPropertyList(const PropertyList& props, size_t count, const char* element,
                       std::initializer_list<const char*> reserved) {
  for (size_t i = 0; i < props.size(); i++) {
    const std::string& name = props[i].first;
    bool bad = !isPlyWord(name);
    for (const char* r : reserved) bad = bad || name == r;
    for (size_t j = 0; j < i; j++) bad = bad || props[j].first == name;
    if (bad) throw std::runtime_error(std::string("writePly: invalid or duplicate ") + element + " property name " +
                                      quoteToken(name));
    if (props[i].second.size() != count) {
      throw std::runtime_error(std::string("writePly: ") + element + " property " + quoteToken(name) + " has " +
                               countOf(props[i].second.size(), "value", "values") + " for " +
                               countOf(count, element, std::string(element) == "vertex" ? "vertices" : "faces"));
    }
  }
}

void putProperties(OutputBuffer& out, const PropertyList& props) {
  for (const auto& prop : props) {
    out.put("property double ");
    out.put(prop.first);
    out.put('\n');
  }
}

void putValue(OutputBuffer& out, bool binary, double value, bool first) {
  if (binary) {
    out.putLittleEndian(value);
  } else {
    if (!first) out.put(' ');
    out.putDouble(value);
  }
}

} // namespace

namespace {

// The largest count a list count field of type t can hold.
unsigned long long maxListCount(PlyType t) {
  switch (t) {
  case PlyType::Int8: return 127;
  case PlyType::UInt8: return 255;
  case PlyType::Int16: return 32767;
  case PlyType::UInt16: return 65535;
  case PlyType::Int32: return 2147483647ull;
  default: return 4294967295ull;
  }
}

// a * b + c, saturating at SIZE_MAX.
size_t saturatingMulAdd(unsigned long long a, unsigned long long b, size_t c) {
  if (b != 0 && a > (std::numeric_limits<size_t>::max() - c) / b) return std::numeric_limits<size_t>::max();
  return size_t(a * b) + c;
}

} // namespace

PlyHeaderState plyHeaderState(const char* data, size_t size, PlyBodyLimits& limits) {
  // The header is complete once a line whose first word is end_header has ended.
  const char* p = data;
  const char* end = data + size;
  const char* headerEnd = nullptr;
  const std::string source = "<header>";
  while (p != end) {
    const char* nl = static_cast<const char*>(std::memchr(p, '\n', size_t(end - p)));
    if (nl == nullptr) break;
    TextScanner line(p, nl, source);
    line.skipBlanks();
    if (line.token() == "end_header") {
      headerEnd = nl + 1;
      break;
    }
    p = nl + 1;
  }
  if (headerEnd == nullptr) return PlyHeaderState::Incomplete;
  PlyHeader header;
  try {
    header = parseHeader(data, size_t(headerEnd - data), source);
  } catch (const std::runtime_error&) {
    return PlyHeaderState::Invalid;
  }
  limits.bodyOffset = header.bodyOffset;
  limits.ascii = header.format == PlyFormat::Ascii;
  limits.maxBodyBytes = 0;
  for (const PlyHeaderElement& e : header.elements) {
    size_t record = 0;
    for (const PlyHeaderProperty& prop : e.properties) {
      record = prop.isList ? saturatingMulAdd(maxListCount(prop.countType), typeSize(prop.type),
                                              saturatingMulAdd(1, typeSize(prop.countType), record))
                           : saturatingMulAdd(1, typeSize(prop.type), record);
    }
    limits.maxBodyBytes = saturatingMulAdd(e.count, record, limits.maxBodyBytes);
  }
  return PlyHeaderState::Complete;
}

void readPly(const char* data, size_t size, const std::string& source, FlatSoup& out, PropertyList* vertexProps,
             PropertyList* faceProps) {
  out.clear();
  if (vertexProps) vertexProps->clear();
  if (faceProps) faceProps->clear();
  PlyHeader header = parseHeader(data, size, source);
  try {
    withBodyReader(data, size, header, source,
                   [&](auto& reader) { parseBody(reader, header, source, out, vertexProps, faceProps); });
  } catch (...) {
    out.clear();
    throw;
  }
  if (out.nVertices() == 0) throwFileError(source, "the PLY file has no vertices");
}

void readPly(const char* data, size_t size, const std::string& source, SimplePolygonMesh& out,
             PropertyList* vertexProps, PropertyList* faceProps) {
  out.clear();
  FlatSoup soup;
  readPly(data, size, source, soup, vertexProps, faceProps);
  toSimplePolygonMesh(std::move(soup), out);
}

void writePly(const SimplePolygonMesh& mesh, std::ostream& os, bool binary, const PropertyList& vertexProps,
              const PropertyList& faceProps) {
  checkWritable(mesh, "writePly");
  checkPropertyList(vertexProps, mesh.nVertices(), "vertex", {"x", "y", "z"});
  checkPropertyList(faceProps, mesh.nFaces(), "face", {"vertex_indices", "vertex_index"});
  size_t maxDegree = 0;
  for (const std::vector<size_t>& face : mesh.polygons) maxDegree = std::max(maxDegree, face.size());
  if (maxDegree > std::numeric_limits<uint32_t>::max() || mesh.nVertices() > std::numeric_limits<uint32_t>::max()) {
    throw std::runtime_error("writePly: the mesh is too large for PLY's 32-bit indices");
  }
  const bool wideCount = maxDegree > 255;
  const bool unsignedIndex = mesh.nVertices() > size_t(std::numeric_limits<int32_t>::max());

  OutputBuffer out(os);
  out.put("ply\nformat ");
  out.put(binary ? "binary_little_endian 1.0\n" : "ascii 1.0\n");
  out.put("comment written by meshq\nelement vertex ");
  out.putUnsigned(mesh.nVertices());
  out.put("\nproperty double x\nproperty double y\nproperty double z\n");
  putProperties(out, vertexProps);
  out.put("element face ");
  out.putUnsigned(mesh.nFaces());
  out.put(wideCount ? "\nproperty list uint " : "\nproperty list uchar ");
  out.put(unsignedIndex ? "uint vertex_indices\n" : "int vertex_indices\n");
  putProperties(out, faceProps);
  out.put("end_header\n");

  for (size_t v = 0; v < mesh.nVertices(); v++) {
    const Vector3& p = mesh.vertexCoordinates[v];
    putValue(out, binary, p.x, true);
    putValue(out, binary, p.y, false);
    putValue(out, binary, p.z, false);
    for (const auto& prop : vertexProps) putValue(out, binary, prop.second[v], false);
    if (!binary) out.put('\n');
  }
  for (size_t f = 0; f < mesh.nFaces(); f++) {
    const std::vector<size_t>& face = mesh.polygons[f];
    if (binary) {
      if (wideCount) {
        out.putLittleEndian(uint32_t(face.size()));
      } else {
        out.putLittleEndian(uint8_t(face.size()));
      }
      for (size_t v : face) out.putLittleEndian(uint32_t(v)); // same bits as int for v <= INT32_MAX
    } else {
      out.putUnsigned(face.size());
      for (size_t v : face) {
        out.put(' ');
        out.putUnsigned(v);
      }
    }
    for (const auto& prop : faceProps) putValue(out, binary, prop.second[f], false);
    if (!binary) out.put('\n');
  }
  out.finish();
}


// ---------------------------------------------------------------- PlyData (ply_data.h)

namespace {

// The shortest text of a value, for messages.
std::string formatNumber(double v) {
  char text[40];
  std::to_chars_result r = std::to_chars(text, text + sizeof(text), v);
  return std::string(text, size_t(r.ptr - text));
}

// Whether `value` is exactly a value of type t.
bool fitsType(double value, PlyType t) {
  switch (t) {
  case PlyType::Int8: return value >= -128 && value <= 127 && value == std::trunc(value);
  case PlyType::UInt8: return value >= 0 && value <= 255 && value == std::trunc(value);
  case PlyType::Int16: return value >= -32768 && value <= 32767 && value == std::trunc(value);
  case PlyType::UInt16: return value >= 0 && value <= 65535 && value == std::trunc(value);
  case PlyType::Int32: return value >= -2147483648. && value <= 2147483647. && value == std::trunc(value);
  case PlyType::UInt32: return value >= 0 && value <= 4294967295. && value == std::trunc(value);
  case PlyType::Float32: return std::isnan(value) || double(float(value)) == value;
  case PlyType::Float64: return true;
  }
  return false;
}

// Reads every element and property into `out` (the record loop of readRecord, keeping all values).
template <typename Reader>
void readPlyDataBody(Reader& r, const PlyHeader& header, const std::string& source, PlyData& out) {
  checkElementCounts(r, header, source);
  for (const PlyHeaderElement& e : header.elements) {
    surface::PlyElement& element = out.elements.emplace_back(e.name, size_t(e.count));
    for (const PlyHeaderProperty& hp : e.properties) {
      surface::PlyProperty& p = element.properties.emplace_back();
      p.name = hp.name;
      p.type = hp.type;
      p.isList = hp.isList;
      p.countType = hp.countType;
      if (p.isList) {
        p.listStart.reserve(size_t(e.count) + 1);
        p.listStart.push_back(0);
      } else {
        p.values.reserve(size_t(e.count));
      }
    }
    auto value = [&](PlyType t, size_t record, const PlyHeaderProperty& hp, const char* what) {
      double v = r.readReal(t);
      if (!fitsType(v, t)) {
        r.fail(recordContext(e, record) + ": " + what + " of property '" + hp.name + "' is " + formatNumber(v) +
               ", which is not a " + plyTypeName(t) + " value");
      }
      return v;
    };
    // Records without properties hold nothing (in ASCII, blank lines, which the reader skips).
    for (size_t i = 0; i < e.count && !e.properties.empty(); i++) {
      r.beginRecord(e, i);
      for (size_t k = 0; k < e.properties.size(); k++) {
        const PlyHeaderProperty& hp = e.properties[k];
        surface::PlyProperty& p = element.properties[k];
        if (!hp.isList) {
          p.values.push_back(value(hp.type, i, hp, "the value"));
          continue;
        }
        double n = value(hp.countType, i, hp, "the list length");
        if (n < 0 || !r.canHoldItems(hp.type, size_t(n))) {
          r.fail(recordContext(e, i) + ": list '" + hp.name + "' has length " + formatNumber(n) + ", which " +
                 (n < 0 ? "is negative" : "exceeds the rest of the file"));
        }
        for (size_t j = 0; j < size_t(n); j++) p.values.push_back(value(hp.type, i, hp, "an item"));
        p.listStart.push_back(p.values.size());
      }
      r.endRecord();
    }
  }
  r.checkFullyRead();
}

void putPlyValue(OutputBuffer& out, PlyDataFormat format, PlyType t, double v) {
  if (format == PlyDataFormat::ASCII) {
    if (isIntegerType(t)) {
      out.putSigned((long long)v);
    } else if (t == PlyType::Float32) {
      out.putShortest(float(v));
    } else {
      out.putShortest(v);
    }
    return;
  }
  const bool big = format == PlyDataFormat::BinaryBigEndian;
  switch (t) {
  case PlyType::Int8: out.putBinary(int8_t(v), big); break;
  case PlyType::UInt8: out.putBinary(uint8_t(v), big); break;
  case PlyType::Int16: out.putBinary(int16_t(v), big); break;
  case PlyType::UInt16: out.putBinary(uint16_t(v), big); break;
  case PlyType::Int32: out.putBinary(int32_t(v), big); break;
  case PlyType::UInt32: out.putBinary(uint32_t(v), big); break;
  case PlyType::Float32: out.putBinary(float(v), big); break;
  case PlyType::Float64: out.putBinary(v, big); break;
  }
}

// Throws unless `data` can be written as PLY in `format`: valid unique names, value counts that
// match the record counts, values that fit their types (and are finite in ASCII, which the reader
// requires).
void checkPlyData(const PlyData& data, PlyDataFormat format) {
  auto fail = [](const std::string& what) { throw std::runtime_error("PlyData::write: " + what); };
  for (const std::string& c : data.comments) {
    if (c.find('\n') != std::string::npos) fail("a comment holds a newline");
  }
  for (size_t i = 0; i < data.elements.size(); i++) {
    const surface::PlyElement& e = data.elements[i];
    if (!isPlyWord(e.name)) fail("invalid element name " + quoteToken(e.name));
    for (size_t j = 0; j < i; j++) {
      if (data.elements[j].name == e.name) fail("duplicate element " + quoteToken(e.name));
    }
    for (size_t k = 0; k < e.properties.size(); k++) {
      const surface::PlyProperty& p = e.properties[k];
      const std::string where = "property '" + p.name + "' of element '" + e.name + "'";
      if (!isPlyWord(p.name)) fail("invalid property name " + quoteToken(p.name) + " in element '" + e.name + "'");
      for (size_t j = 0; j < k; j++) {
        if (e.properties[j].name == p.name) fail("duplicate " + where);
      }
      if (p.isList) {
        bool shaped = p.listStart.size() == e.count + 1 && p.listStart.front() == 0 &&
                      p.listStart.back() == p.values.size() && std::is_sorted(p.listStart.begin(), p.listStart.end());
        if (!shaped) fail(where + ": listStart does not describe " + countOf(e.count, "list", "lists"));
        if (!isIntegerType(p.countType)) fail(where + ": the list count type must be an integer type");
        for (size_t r = 0; r < e.count; r++) {
          if (!fitsType(double(p.listStart[r + 1] - p.listStart[r]), p.countType)) {
            fail(where + ": list " + std::to_string(r) + " is too long for its count type " + plyTypeName(p.countType));
          }
        }
      } else if (p.values.size() != e.count) {
        fail(where + " has " + countOf(p.values.size(), "value", "values") + " for " +
             countOf(e.count, "record", "records"));
      }
      for (size_t j = 0; j < p.values.size(); j++) {
        const double v = p.values[j];
        const std::string value = where + ": value " + std::to_string(j) + " (" + formatNumber(v) + ")";
        if (!fitsType(v, p.type)) fail(value + " is not a " + plyTypeName(p.type) + " value");
        if (format == PlyDataFormat::ASCII && !std::isfinite(v)) {
          fail(value + " is not finite, and ASCII PLY holds finite values only (write binary)");
        }
      }
    }
  }
}

} // namespace

bool isPlyWord(const std::string& name) {
  return !name.empty() && std::none_of(name.begin(), name.end(), [](char c) { return c < 33 || c == 127; });
}

void readPlyData(const char* data, size_t size, const std::string& source, PlyData& out) {
  out = PlyData();
  PlyHeader header = parseHeader(data, size, source);
  try {
    out.comments = header.comments;
    withBodyReader(data, size, header, source, [&](auto& reader) { readPlyDataBody(reader, header, source, out); });
  } catch (...) {
    out = PlyData();
    throw;
  }
}

void readPlyData(const FileBuffer& buffer, const std::string& source, PlyData& out) {
  if (buffer.stopReason.empty()) return readPlyData(buffer.begin(), buffer.size, source, out);
  // As parseFileBuffer: the reason reading stopped goes with the parser's error, or is the error.
  const std::string note = "reading stopped after " + countOf(buffer.size, "byte", "bytes") +
                           " of an input of unknown size: " + buffer.stopReason;
  try {
    readPlyData(buffer.begin(), buffer.size, source, out);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string(e.what()) + " (" + note + ")");
  }
  out = PlyData();
  throwFileError(source, note);
}

void writePlyData(const PlyData& data, std::ostream& os, PlyDataFormat format) {
  checkPlyData(data, format);
  OutputBuffer out(os);
  out.put("ply\nformat ");
  out.put(format == PlyDataFormat::ASCII    ? "ascii 1.0\n"
          : format == PlyDataFormat::Binary ? "binary_little_endian 1.0\n"
                                            : "binary_big_endian 1.0\n");
  for (const std::string& c : data.comments) {
    out.put("comment ");
    out.put(c);
    out.put('\n');
  }
  for (const surface::PlyElement& e : data.elements) {
    out.put("element ");
    out.put(e.name);
    out.put(' ');
    out.putUnsigned(e.count);
    out.put('\n');
    for (const surface::PlyProperty& p : e.properties) {
      out.put("property ");
      if (p.isList) {
        out.put("list ");
        out.put(plyTypeName(p.countType));
        out.put(' ');
      }
      out.put(plyTypeName(p.type));
      out.put(' ');
      out.put(p.name);
      out.put('\n');
    }
  }
  out.put("end_header\n");
  const bool ascii = format == PlyDataFormat::ASCII;
  for (const surface::PlyElement& e : data.elements) {
    // A record without properties is an empty line in ASCII (as happly writes and reads it) and
    // nothing in binary.
    if (e.properties.empty() && !ascii) continue;
    for (size_t r = 0; r < e.count; r++) {
      for (size_t k = 0; k < e.properties.size(); k++) {
        const surface::PlyProperty& p = e.properties[k];
        if (ascii && k > 0) out.put(' ');
        if (!p.isList) {
          putPlyValue(out, format, p.type, p.values[r]);
          continue;
        }
        putPlyValue(out, format, p.countType, double(p.listStart[r + 1] - p.listStart[r]));
        for (size_t i = p.listStart[r]; i < p.listStart[r + 1]; i++) {
          if (ascii) out.put(' ');
          putPlyValue(out, format, p.type, p.values[i]);
        }
      }
      if (ascii) out.put('\n');
    }
  }
  out.finish();
}

} // namespace io
} // namespace surface
} // namespace geometrycentral
