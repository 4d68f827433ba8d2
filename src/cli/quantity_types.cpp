#include "quantity_types.h"

namespace meshq {
namespace cli {

const char* elementName(ElementKind element) {
  switch (element) {
  case ElementKind::Vertex: return "vertex";
  case ElementKind::Halfedge: return "halfedge";
  case ElementKind::Corner: return "corner";
  case ElementKind::Edge: return "edge";
  case ElementKind::Face: return "face";
  case ElementKind::BoundaryLoop: return "boundaryLoop";
  case ElementKind::Matrix: return "matrix";
  case ElementKind::Scalar: return "scalar";
  }
  return "?";
}

const char* valueTypeName(ValueType type) {
  switch (type) {
  case ValueType::Real: return "double";
  case ValueType::Index: return "index";
  case ValueType::Vector2: return "Vector2";
  case ValueType::Vector3: return "Vector3";
  case ValueType::TangentBasis: return "tangent basis";
  case ValueType::RealMatrix: return "real sparse";
  case ValueType::ComplexMatrix: return "complex sparse";
  }
  return "?";
}

std::vector<std::string> componentSuffixes(ValueType type) {
  switch (type) {
  case ValueType::Vector2: return {"x", "y"};
  case ValueType::Vector3: return {"x", "y", "z"};
  case ValueType::TangentBasis: return {"X_x", "X_y", "X_z", "Y_x", "Y_y", "Y_z"};
  default: return {""};
  }
}

std::vector<size_t> valueShape(ValueType type) {
  switch (type) {
  case ValueType::Vector2: return {2};
  case ValueType::Vector3: return {3};
  case ValueType::TangentBasis: return {2, 3};
  default: return {};
  }
}

std::string columnName(const std::string& quantity, const std::string& suffix) {
  return suffix.empty() ? quantity : quantity + "_" + suffix;
}

} // namespace cli
} // namespace meshq
