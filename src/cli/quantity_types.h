#pragma once
// What a quantity lives on and what one value of it looks like, and the flat form the command
// line tool passes around: per-element values as one double array (element-major, components
// last), sparse operators as Eigen matrices.

#include <Eigen/SparseCore>

#include <complex>
#include <cstddef>
#include <string>
#include <vector>

namespace meshq {
namespace cli {

enum class ElementKind { Vertex, Halfedge, Corner, Edge, Face, BoundaryLoop, Matrix, Scalar };

enum class ValueType { Real, Index, Vector2, Vector3, TangentBasis, RealMatrix, ComplexMatrix };

// "vertex", "halfedge", ..., "matrix", "scalar".
const char* elementName(ElementKind element);
// "double", "index", "Vector2", "Vector3", "tangent basis", "real sparse", "complex sparse".
const char* valueTypeName(ValueType type);

// Column suffixes of one value: {""} for a single number, {"x","y"} for Vector2, {"x","y","z"}
// for Vector3, {"X_x", "X_y", "X_z", "Y_x", "Y_y", "Y_z"} for a tangent basis (X, Y).
std::vector<std::string> componentSuffixes(ValueType type);
// The shape of one value as an array: {} for a number, {2}, {3}, or {2, 3} for a tangent basis.
std::vector<size_t> valueShape(ValueType type);
// name, or name_suffix.
std::string columnName(const std::string& quantity, const std::string& suffix);

struct QuantityValues {
  // Per-element quantities (a scalar quantity is one element): nElements × nComponents values in
  // dense element order. Index quantities are stored as doubles, INVALID_IND as NaN.
  size_t nElements = 0;
  size_t nComponents = 0;
  std::vector<double> values;
  // Sparse operators (rows and columns by dense element index).
  Eigen::SparseMatrix<double> realMatrix;
  Eigen::SparseMatrix<std::complex<double>> complexMatrix;

  double at(size_t element, size_t component) const { return values[element * nComponents + component]; }
};

} // namespace cli
} // namespace meshq
