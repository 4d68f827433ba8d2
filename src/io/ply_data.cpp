// PlyData, PlyElement and the PLY scalar types (geometrycentral/surface/ply_data.h); reading and
// writing whole files are io::readPlyData / io::writePlyData (ply_format.cpp).

#include "geometrycentral/surface/ply_data.h"

#include "io/mesh_formats.h"
#include "io/text_scanner.h"

#include <algorithm>
#include <fstream>
#include <limits>

namespace geometrycentral {
namespace surface {

// ---------------------------------------------------------------- PLY types

bool plyTypeReadsAs(PlyScalarType stored, PlyScalarType requested) {
  using T = PlyScalarType;
  if (stored == requested) return true;
  switch (requested) {
  case T::Int16: return stored == T::Int8;
  case T::Int32: return stored == T::Int8 || stored == T::Int16;
  case T::UInt16: return stored == T::UInt8;
  case T::UInt32: return stored == T::UInt8 || stored == T::UInt16;
  case T::Float64: return stored == T::Float32;
  default: return false;
  }
}

const char* plyTypeName(PlyScalarType type) {
  switch (type) {
  case PlyScalarType::Int8: return "char";
  case PlyScalarType::UInt8: return "uchar";
  case PlyScalarType::Int16: return "short";
  case PlyScalarType::UInt16: return "ushort";
  case PlyScalarType::Int32: return "int";
  case PlyScalarType::UInt32: return "uint";
  case PlyScalarType::Float32: return "float";
  case PlyScalarType::Float64: return "double";
  }
  return "?";
}

std::string io::joinNames(const std::vector<std::string>& names) {
  if (names.empty()) return "none";
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

namespace {

// The item of `items` (properties or elements, const or not) named `name`, or nullptr.
template <typename Items>
auto findNamed(Items& items, const std::string& name) -> decltype(items.data()) {
  for (auto& item : items) {
    if (item.name == name) return &item;
  }
  return nullptr;
}

template <typename T>
std::vector<std::string> namesOf(const std::vector<T>& items) {
  std::vector<std::string> names;
  for (const T& item : items) names.push_back(item.name);
  return names;
}

} // namespace

// ---------------------------------------------------------------- PlyElement

bool PlyElement::hasProperty(const std::string& propertyName) const {
  return findNamed(properties, propertyName) != nullptr;
}

std::vector<std::string> PlyElement::getPropertyNames() const { return namesOf(properties); }

const PlyProperty& PlyElement::getPropertyRecord(const std::string& propertyName) const {
  if (const PlyProperty* p = findNamed(properties, propertyName)) return *p;
  throw std::runtime_error("PLY element '" + name + "' has no property '" + propertyName +
                           "' (its properties: " + io::joinNames(getPropertyNames()) + ")");
}

const PlyProperty& PlyElement::propertyToRead(const std::string& propertyName, PlyScalarType requested,
                                              bool list) const {
  const PlyProperty& p = getPropertyRecord(propertyName);
  const std::string where = "property '" + propertyName + "' of PLY element '" + name + "'";
  if (p.isList != list) {
    throw std::runtime_error(where + " is " + (p.isList ? "a list" : "a scalar") + ", not " +
                             (list ? "a list" : "a scalar"));
  }
  if (!plyTypeReadsAs(p.type, requested)) {
    throw std::runtime_error(where + " has type " + plyTypeName(p.type) + ", which does not read exactly as " +
                             plyTypeName(requested));
  }
  // Shape checks for data edited in place (the reader and addProperty always shape it right).
  const bool shaped = list ? p.listStart.size() == count + 1 && p.listStart.back() == p.values.size() &&
                                 std::is_sorted(p.listStart.begin(), p.listStart.end())
                           : p.values.size() == count;
  if (!shaped) throw std::runtime_error(where + " does not hold one " + (list ? "list" : "value") + " per record");
  return p;
}

PlyProperty& PlyElement::propertyToWrite(const std::string& propertyName, size_t nRecords) {
  if (!io::isPlyWord(propertyName)) {
    throw std::runtime_error("PLY element '" + name + "': invalid property name " + io::quoteToken(propertyName) +
                             " (PLY names are non-empty words without whitespace)");
  }
  if (nRecords != count) {
    throw std::runtime_error("PLY element '" + name + "': property '" + propertyName + "' has " +
                             io::countOf(nRecords, "value", "values") + " for " +
                             io::countOf(count, "record", "records"));
  }
  if (PlyProperty* p = findNamed(properties, propertyName)) return *p;
  properties.emplace_back();
  properties.back().name = propertyName;
  return properties.back();
}

// ---------------------------------------------------------------- PlyData

PlyData::PlyData(const std::string& filename) {
  io::readPlyData(io::readWholeFile(filename, "ply"), filename, *this);
}

PlyData::PlyData(std::istream& in) { io::readPlyData(io::readWholeStream(in, "ply"), "<stream>", *this); }

bool PlyData::hasElement(const std::string& name) const { return findNamed(elements, name) != nullptr; }

std::vector<std::string> PlyData::getElementNames() const { return namesOf(elements); }

const PlyElement& PlyData::getElement(const std::string& name) const {
  if (const PlyElement* e = findNamed(elements, name)) return *e;
  throw std::runtime_error("the PLY data has no element '" + name + "' (its elements: " +
                           io::joinNames(getElementNames()) + ")");
}

PlyElement& PlyData::getElement(const std::string& name) {
  return const_cast<PlyElement&>(static_cast<const PlyData&>(*this).getElement(name));
}

PlyElement& PlyData::addElement(const std::string& name, size_t count) {
  if (!io::isPlyWord(name)) {
    throw std::runtime_error("PlyData: invalid element name " + io::quoteToken(name) +
                             " (PLY names are non-empty words without whitespace)");
  }
  if (hasElement(name)) throw std::runtime_error("PlyData: element '" + name + "' already exists");
  elements.emplace_back(name, count);
  return elements.back();
}

void PlyData::write(const std::string& filename, PlyDataFormat format) const {
  std::ofstream out(filename, std::ios::binary);
  if (!out) throw std::runtime_error(filename + ": cannot open the file for writing");
  try {
    write(out, format);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(filename + ": " + e.what());
  }
}

void PlyData::write(std::ostream& out, PlyDataFormat format) const { io::writePlyData(*this, out, format); }

} // namespace surface
} // namespace geometrycentral
