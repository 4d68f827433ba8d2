#pragma once
// PlyData: a PLY file in memory (elements, typed scalar and list properties), read and written by
// meshq's own PLY reader and writer (src/io/ply_format.cpp). RichSurfaceMeshData
// (rich_surface_mesh_data.h) stores its properties and connectivity in one.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace geometrycentral {
namespace surface {

// ================================================================ PlyData: a PLY file in memory

// The PLY scalar types. Header spellings: char/int8, uchar/uint8, short/int16, ushort/uint16,
// int/int32, uint/uint32, float/float32, double/float64 (written with the first spelling).
enum class PlyScalarType { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };
// "char", "uchar", "short", "ushort", "int", "uint", "float", "double".
const char* plyTypeName(PlyScalarType type);

// The PLY type of a C++ scalar: int8_t / char / signed char, uint8_t / unsigned char, int16_t,
// uint16_t, int32_t, uint32_t, float, double. Other types (bool, size_t, Vector3, ...) have none.
template <typename T>
struct PlyTypeOf {
  static constexpr bool exists = false;
};
#define MESHQ_PLY_TYPE_OF(CppType, Ply)                                                                                \
  template <>                                                                                                          \
  struct PlyTypeOf<CppType> {                                                                                          \
    static constexpr bool exists = true;                                                                               \
    static constexpr PlyScalarType type = PlyScalarType::Ply;                                                          \
  };
MESHQ_PLY_TYPE_OF(char, Int8)
MESHQ_PLY_TYPE_OF(signed char, Int8)
MESHQ_PLY_TYPE_OF(unsigned char, UInt8)
MESHQ_PLY_TYPE_OF(int16_t, Int16)
MESHQ_PLY_TYPE_OF(uint16_t, UInt16)
MESHQ_PLY_TYPE_OF(int32_t, Int32)
MESHQ_PLY_TYPE_OF(uint32_t, UInt32)
MESHQ_PLY_TYPE_OF(float, Float32)
MESHQ_PLY_TYPE_OF(double, Float64)
#undef MESHQ_PLY_TYPE_OF

// Whether a value stored as `stored` reads exactly as `requested`: the same type, or a narrower one
// of the same kind (float -> double; int8 -> int16 -> int32; uint8 -> uint16 -> uint32), as
// happly's promotion.
bool plyTypeReadsAs(PlyScalarType stored, PlyScalarType requested);

// One property of an element. Every PLY value (integers of at most 32 bits, float32, float64) is
// exactly a double, so values are stored as doubles whatever the declared type.
struct PlyProperty {
  std::string name;
  PlyScalarType type = PlyScalarType::Float64; // the item type for lists
  bool isList = false;
  PlyScalarType countType = PlyScalarType::UInt8; // lists only
  // Scalars: one value per record. Lists: all items, record after record; record r holds
  // values[listStart[r] .. listStart[r + 1]) (listStart has count + 1 entries).
  std::vector<double> values;
  std::vector<size_t> listStart;
};

class PlyElement {
public:
  PlyElement(std::string name_, size_t count_) : name(std::move(name_)), count(count_) {}

  std::string name;
  size_t count; // records
  std::vector<PlyProperty> properties; // in file order

  bool hasProperty(const std::string& propertyName) const;
  std::vector<std::string> getPropertyNames() const;
  // The property, or std::runtime_error naming the element and the property.
  const PlyProperty& getPropertyRecord(const std::string& propertyName) const;

  // The values of a scalar (list) property as T; throws naming the element and property when it
  // is missing, is a list (a scalar), or its type does not read as T (plyTypeReadsAs).
  template <typename T>
  std::vector<T> getProperty(const std::string& propertyName) const;
  template <typename T>
  std::vector<std::vector<T>> getListProperty(const std::string& propertyName) const;

  // Adds (or replaces) a property of PLY type PlyTypeOf<T>; throws unless there is one value (list)
  // per record and the name is a valid PLY word (non-empty, no whitespace or control characters).
  // Lists get a uchar count when every list has at most 255 items, else uint.
  template <typename T>
  void addProperty(const std::string& propertyName, const std::vector<T>& data);
  template <typename T>
  void addListProperty(const std::string& propertyName, const std::vector<std::vector<T>>& data);

private:
  const PlyProperty& propertyToRead(const std::string& propertyName, PlyScalarType requested, bool list) const;
  PlyProperty& propertyToWrite(const std::string& propertyName, size_t nRecords);
};

enum class PlyDataFormat { ASCII, Binary, BinaryBigEndian };

// A whole PLY file: its elements in order, every property of every element, and its comments.
// Reading uses meshq's PLY reader (docs/IO.md: every format and scalar type, strict checks, errors
// naming the file and the line or byte offset); ASCII integers must fit their declared type.
class PlyData {
public:
  PlyData() {}
  explicit PlyData(const std::string& filename);
  explicit PlyData(std::istream& in);

  std::vector<PlyElement> elements;  // in file order
  std::vector<std::string> comments; // `comment` lines, without the keyword

  bool hasElement(const std::string& name) const;
  std::vector<std::string> getElementNames() const;
  // The element, or std::runtime_error naming it.
  PlyElement& getElement(const std::string& name);
  const PlyElement& getElement(const std::string& name) const;
  // Appends an element with `count` records and no properties; throws if the name is taken or is
  // not a valid PLY word. References to elements are invalidated by the next addElement.
  PlyElement& addElement(const std::string& name, size_t count);

  // Writes the file. ASCII prints integers exactly and floating-point values in their shortest
  // form that reads back to the same float32 / double; binary writes each value in its declared
  // type. Throws std::runtime_error when the stream fails or a value does not fit its type.
  void write(const std::string& filename, PlyDataFormat format = PlyDataFormat::Binary) const;
  void write(std::ostream& out, PlyDataFormat format = PlyDataFormat::Binary) const;
};

// ---------------------------------------------------------------- template members

namespace detail {
template <typename T>
struct PlyListItem {
  static constexpr bool isList = false;
  using type = T;
};
template <typename T, typename A>
struct PlyListItem<std::vector<T, A>> {
  static constexpr bool isList = true;
  using type = T;
};
} // namespace detail

// ---------------------------------------------------------------- PlyElement

template <typename T>
std::vector<T> PlyElement::getProperty(const std::string& propertyName) const {
  static_assert(PlyTypeOf<T>::exists, "PLY properties are char, uchar, short, ushort, int, uint, float or double");
  const PlyProperty& p = propertyToRead(propertyName, PlyTypeOf<T>::type, false);
  std::vector<T> out(p.values.size());
  for (size_t i = 0; i < out.size(); i++) out[i] = static_cast<T>(p.values[i]);
  return out;
}

template <typename T>
std::vector<std::vector<T>> PlyElement::getListProperty(const std::string& propertyName) const {
  static_assert(PlyTypeOf<T>::exists, "PLY list items are char, uchar, short, ushort, int, uint, float or double");
  const PlyProperty& p = propertyToRead(propertyName, PlyTypeOf<T>::type, true);
  std::vector<std::vector<T>> out(count);
  for (size_t r = 0; r < count; r++) {
    out[r].reserve(p.listStart[r + 1] - p.listStart[r]);
    for (size_t i = p.listStart[r]; i < p.listStart[r + 1]; i++) out[r].push_back(static_cast<T>(p.values[i]));
  }
  return out;
}

template <typename T>
void PlyElement::addProperty(const std::string& propertyName, const std::vector<T>& data) {
  static_assert(PlyTypeOf<T>::exists, "PLY properties are char, uchar, short, ushort, int, uint, float or double");
  PlyProperty& p = propertyToWrite(propertyName, data.size());
  p.type = PlyTypeOf<T>::type;
  p.isList = false;
  p.values.assign(data.begin(), data.end());
  p.listStart.clear();
}

template <typename T>
void PlyElement::addListProperty(const std::string& propertyName, const std::vector<std::vector<T>>& data) {
  static_assert(PlyTypeOf<T>::exists, "PLY list items are char, uchar, short, ushort, int, uint, float or double");
  PlyProperty& p = propertyToWrite(propertyName, data.size());
  p.type = PlyTypeOf<T>::type;
  p.isList = true;
  p.values.clear();
  p.listStart.assign(1, 0);
  size_t longest = 0;
  for (const std::vector<T>& list : data) {
    p.values.insert(p.values.end(), list.begin(), list.end());
    p.listStart.push_back(p.values.size());
    longest = std::max(longest, list.size());
  }
  if (longest > 4294967295ull) throw std::runtime_error("PLY list property '" + propertyName + "': a list is too long");
  p.countType = longest <= 255 ? PlyScalarType::UInt8 : PlyScalarType::UInt32;
}

} // namespace surface
} // namespace geometrycentral
