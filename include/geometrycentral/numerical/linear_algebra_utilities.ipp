// Template bodies of linear_algebra_utilities.h (included at its end, inside no namespace).
#pragma once

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <type_traits>

namespace geometrycentral {
namespace detail {

template <typename T>
struct IsComplex : std::false_type {};
template <typename S>
struct IsComplex<std::complex<S>> : std::true_type {};

template <typename T>
bool isFiniteEntry(const T& x) {
  if constexpr (IsComplex<T>::value) {
    return std::isfinite(x.real()) && std::isfinite(x.imag());
  } else {
    return std::isfinite(static_cast<double>(x));
  }
}

template <typename T>
double meanAbsEntry(const SparseMatrix<T>& m) {
  double sum = 0;
  size_t count = 0;
  for (Eigen::Index k = 0; k < m.outerSize(); ++k) {
    for (typename SparseMatrix<T>::InnerIterator it(m, k); it; ++it) {
      sum += std::abs(it.value());
      count++;
    }
  }
  return count == 0 ? 0. : sum / count;
}

// Shared by checkSymmetric and checkHermitian: every stored m_ij against mirror(m_ji).
template <typename T, typename MirrorF>
void checkMirrored(const SparseMatrix<T>& m, double absoluteEPS, const char* checkName, const char* property,
                   MirrorF mirror) {
  double eps = absoluteEPS < 0 ? 1e-8 * meanAbsEntry(m) : absoluteEPS;
  for (Eigen::Index k = 0; k < m.outerSize(); ++k) {
    for (typename SparseMatrix<T>::InnerIterator it(m, k); it; ++it) {
      T other = m.coeff(it.col(), it.row());
      if (!(std::abs(it.value() - mirror(other)) <= eps)) {
        std::ostringstream msg;
        msg << checkName << "() failure: " << property << " entry at [" << it.row() << "," << it.col() << "]: ["
            << it.row() << "," << it.col() << "] = " << it.value() << ", [" << it.col() << "," << it.row()
            << "] = " << other;
        throw std::logic_error(msg.str());
      }
    }
  }
}

// Parses one value at p (advancing it); reals accept nan/inf, complex values are "(re,im)".
template <typename T>
bool parseValue(const char*& p, T& out) {
  if constexpr (IsComplex<T>::value) {
    typename T::value_type re, im;
    while (*p == ' ' || *p == '\t') p++;
    if (*p++ != '(' || !parseValue(p, re) || *p++ != ',' || !parseValue(p, im) || *p++ != ')') return false;
    out = T(re, im);
    return true;
  } else if constexpr (std::is_integral<T>::value) {
    char* end;
    errno = 0;
    long long v = std::strtoll(p, &end, 10);
    if (end == p || errno != 0) return false;
    p = end;
    out = static_cast<T>(v);
    return true;
  } else {
    char* end;
    double v = std::strtod(p, &end);
    if (end == p) return false;
    p = end;
    out = static_cast<T>(v);
    return true;
  }
}

inline bool parseIndex(const char*& p, long long& out) { return parseValue(p, out); }

inline bool onlySpaceLeft(const char* p) {
  while (*p == ' ' || *p == '\t' || *p == '\r') p++;
  return *p == '\0';
}

inline std::runtime_error parseError(const std::string& what, size_t lineNumber, const std::string& line) {
  return std::runtime_error(what + " (line " + std::to_string(lineNumber) + ": \"" + line + "\")");
}

inline std::ifstream openForReading(const std::string& filename) {
  std::ifstream in(filename);
  if (!in) throw std::runtime_error("failed to open input file " + filename);
  return in;
}
inline std::ofstream openForWriting(const std::string& filename) {
  std::ofstream out(filename);
  if (!out) throw std::runtime_error("failed to open output file " + filename);
  return out;
}

} // namespace detail

// ---- Construction

template <typename T>
SparseMatrix<T> identityMatrix(size_t N) {
  SparseMatrix<T> eye(N, N);
  eye.setIdentity();
  return eye;
}

template <typename T>
void shiftDiagonal(SparseMatrix<T>& m, T shiftAmount) {
  if (m.rows() != m.cols()) throw std::logic_error("shiftDiagonal: the matrix must be square");
  m += shiftAmount * identityMatrix<T>(m.rows());
}

template <typename T>
SparseMatrix<T> verticalStack(const std::vector<SparseMatrix<T>, Eigen::aligned_allocator<SparseMatrix<T>>>& mats) {
  if (mats.empty()) throw std::logic_error("verticalStack: needs at least one matrix");
  Eigen::Index nCols = mats[0].cols(), nRows = 0, nnz = 0;
  for (const SparseMatrix<T>& mat : mats) {
    if (mat.cols() != nCols) throw std::logic_error("verticalStack: all matrices must have the same column count");
    nRows += mat.rows();
    nnz += mat.nonZeros();
  }
  // Column j of the result is column j of each block in turn, rows shifted by the blocks above.
  SparseMatrix<T> result(nRows, nCols);
  result.reserve(nnz);
  for (Eigen::Index j = 0; j < nCols; j++) {
    result.startVec(j);
    Eigen::Index rowOffset = 0;
    for (const SparseMatrix<T>& mat : mats) {
      for (typename SparseMatrix<T>::InnerIterator it(mat, j); it; ++it) {
        result.insertBack(rowOffset + it.row(), j) = it.value();
      }
      rowOffset += mat.rows();
    }
  }
  result.finalize();
  return result;
}

template <typename T>
SparseMatrix<T> horizontalStack(const std::vector<SparseMatrix<T>, Eigen::aligned_allocator<SparseMatrix<T>>>& mats) {
  if (mats.empty()) throw std::logic_error("horizontalStack: needs at least one matrix");
  Eigen::Index nRows = mats[0].rows(), nCols = 0, nnz = 0;
  for (const SparseMatrix<T>& mat : mats) {
    if (mat.rows() != nRows) throw std::logic_error("horizontalStack: all matrices must have the same row count");
    nCols += mat.cols();
    nnz += mat.nonZeros();
  }
  // The blocks' columns, one block after the other.
  SparseMatrix<T> result(nRows, nCols);
  result.reserve(nnz);
  Eigen::Index colOffset = 0;
  for (const SparseMatrix<T>& mat : mats) {
    for (Eigen::Index j = 0; j < mat.cols(); j++) {
      result.startVec(colOffset + j);
      for (typename SparseMatrix<T>::InnerIterator it(mat, j); it; ++it) {
        result.insertBack(it.row(), colOffset + j) = it.value();
      }
    }
    colOffset += mat.cols();
  }
  result.finalize();
  return result;
}

template <typename T>
std::vector<std::vector<T>> unpackMatrixToStdVector(const DenseMatrix<T>& mat) {
  std::vector<std::vector<T>> rows(mat.rows(), std::vector<T>(mat.cols()));
  for (Eigen::Index i = 0; i < mat.rows(); i++) {
    for (Eigen::Index j = 0; j < mat.cols(); j++) rows[i][j] = mat(i, j);
  }
  return rows;
}

// ---- Sanity checks

template <typename T>
void checkFinite(const SparseMatrix<T>& m) {
  for (Eigen::Index k = 0; k < m.outerSize(); ++k) {
    for (typename SparseMatrix<T>::InnerIterator it(m, k); it; ++it) {
      if (!detail::isFiniteEntry(it.value())) {
        std::ostringstream msg;
        msg << "checkFinite() failure: non-finite matrix entry [" << it.row() << "," << it.col()
            << "] = " << it.value();
        throw std::logic_error(msg.str());
      }
    }
  }
}

template <typename T, int R, int C>
void checkFinite(const Eigen::Matrix<T, R, C>& m) {
  for (Eigen::Index j = 0; j < m.cols(); j++) {
    for (Eigen::Index i = 0; i < m.rows(); i++) {
      if (!detail::isFiniteEntry(m(i, j))) {
        std::ostringstream msg;
        msg << "checkFinite() failure: non-finite entry [" << i << "," << j << "] = " << m(i, j);
        throw std::logic_error(msg.str());
      }
    }
  }
}

template <typename T>
void checkSymmetric(const SparseMatrix<T>& m, double absoluteEPS) {
  detail::checkMirrored(m, absoluteEPS, "checkSymmetric", "non-symmetric", [](const T& x) { return x; });
}

template <typename T>
void checkHermitian(const SparseMatrix<T>& m, double absoluteEPS) {
  detail::checkMirrored(m, absoluteEPS, "checkHermitian", "non-Hermitian", [](const T& x) { return conj(x); });
}

// ---- Block decomposition

template <typename T>
BlockDecompositionResult<T> blockDecomposeSquare(const SparseMatrix<T>& m, const Vector<bool>& Aset,
                                                 bool buildBuildBside) {
  if (m.rows() != m.cols()) throw std::logic_error("blockDecomposeSquare: the matrix must be square");
  if (Aset.size() != m.rows()) throw std::logic_error("blockDecomposeSquare: Aset must have one flag per row");
  const Eigen::Index n = m.rows();

  BlockDecompositionResult<T> r;
  r.isA = Aset;
  r.newInds.resize(n);
  Eigen::Index nA = 0, nB = 0;
  for (Eigen::Index i = 0; i < n; i++) r.newInds[i] = Aset[i] ? nA++ : nB++;
  r.origIndsA.resize(nA);
  r.origIndsB.resize(nB);
  for (Eigen::Index i = 0; i < n; i++) (Aset[i] ? r.origIndsA : r.origIndsB)[r.newInds[i]] = i;

  // Each block keeps the original order, so the columns of m, visited in order, fill each
  // block column by column with increasing rows.
  r.AA.resize(nA, nA);
  r.AB.resize(nA, nB);
  r.BA.resize(buildBuildBside ? nB : 0, buildBuildBside ? nA : 0);
  r.BB.resize(buildBuildBside ? nB : 0, buildBuildBside ? nB : 0);
  for (SparseMatrix<T>* block : {&r.AA, &r.AB, &r.BA, &r.BB}) block->reserve(m.nonZeros());
  for (Eigen::Index c = 0; c < n; c++) {
    bool colA = Aset[c];
    Eigen::Index newCol = r.newInds[c];
    SparseMatrix<T>& topBlock = colA ? r.AA : r.AB;
    SparseMatrix<T>& bottomBlock = colA ? r.BA : r.BB;
    topBlock.startVec(newCol);
    if (buildBuildBside) bottomBlock.startVec(newCol);
    for (typename SparseMatrix<T>::InnerIterator it(m, c); it; ++it) {
      Eigen::Index row = it.row();
      if (Aset[row]) {
        topBlock.insertBack(r.newInds[row], newCol) = it.value();
      } else if (buildBuildBside) {
        bottomBlock.insertBack(r.newInds[row], newCol) = it.value();
      }
    }
  }
  for (SparseMatrix<T>* block : {&r.AA, &r.AB, &r.BA, &r.BB}) {
    block->finalize();
    block->data().squeeze();
  }
  return r;
}

template <typename T>
void decomposeVector(BlockDecompositionResult<T>& decomp, const Vector<T>& vec, Vector<T>& vecAOut,
                     Vector<T>& vecBOut) {
  vecAOut.resize(decomp.origIndsA.size());
  vecBOut.resize(decomp.origIndsB.size());
  for (Eigen::Index i = 0; i < vecAOut.size(); i++) vecAOut[i] = vec[decomp.origIndsA[i]];
  for (Eigen::Index i = 0; i < vecBOut.size(); i++) vecBOut[i] = vec[decomp.origIndsB[i]];
}

template <typename T>
Vector<T> reassembleVector(BlockDecompositionResult<T>& decomp, const Vector<T>& vecA, const Vector<T>& vecB) {
  Vector<T> out(decomp.newInds.size());
  for (Eigen::Index i = 0; i < vecA.size(); i++) out[decomp.origIndsA[i]] = vecA[i];
  for (Eigen::Index i = 0; i < vecB.size(); i++) out[decomp.origIndsB[i]] = vecB[i];
  return out;
}

// ---- Text IO

template <typename T>
void saveSparseMatrix(std::string filename, const SparseMatrix<T>& matrix) {
  std::ofstream out = detail::openForWriting(filename);
  saveSparseMatrix(out, matrix);
}

template <typename T>
void saveSparseMatrix(std::ostream& out, const SparseMatrix<T>& matrix) {
  out << "# sparse " << matrix.rows() << " " << matrix.cols() << "\n";
  out << std::setprecision(std::numeric_limits<double>::max_digits10);
  for (Eigen::Index k = 0; k < matrix.outerSize(); ++k) {
    for (typename SparseMatrix<T>::InnerIterator it(matrix, k); it; ++it) {
      out << (it.row() + 1) << " " << (it.col() + 1) << " " << it.value() << "\n";
    }
  }
}

template <typename T>
void saveDenseMatrix(std::string filename, const DenseMatrix<T>& matrix) {
  std::ofstream out = detail::openForWriting(filename);
  saveDenseMatrix(out, matrix);
}

template <typename T>
void saveDenseMatrix(std::ostream& out, const DenseMatrix<T>& matrix) {
  out << "# dense " << matrix.rows() << " " << matrix.cols() << "\n";
  out << std::setprecision(std::numeric_limits<double>::max_digits10);
  for (Eigen::Index i = 0; i < matrix.rows(); i++) {
    for (Eigen::Index j = 0; j < matrix.cols(); j++) out << (j ? " " : "") << matrix(i, j);
    out << "\n";
  }
}

template <typename T>
SparseMatrix<T> loadSparseMatrix(std::string filename) {
  std::ifstream in = detail::openForReading(filename);
  try {
    return loadSparseMatrix<T>(in);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error("failed to parse sparse matrix " + filename + ": " + e.what());
  }
}

// Lines: an optional "# sparse <rows> <cols>", then "<row> <col> <value>" (1-based); blank lines
// are skipped. Without the comment the size is the largest index seen. Repeated entries add.
template <typename T>
SparseMatrix<T> loadSparseMatrix(std::istream& in) {
  std::vector<Eigen::Triplet<T>> triplets;
  long long rows = -1, cols = -1, maxRow = -1, maxCol = -1;
  std::string line;
  size_t lineNumber = 0;
  while (std::getline(in, line)) {
    lineNumber++;
    const char* p = line.c_str();
    if (detail::onlySpaceLeft(p)) continue;
    std::istringstream fields(line);
    std::string first;
    fields >> first;
    if (first == "#") {
      std::string kind;
      if (!(fields >> kind >> rows >> cols) || kind != "sparse" || rows < 0 || cols < 0) {
        throw detail::parseError("expected \"# sparse <rows> <cols>\"", lineNumber, line);
      }
      continue;
    }
    long long i, j;
    T value;
    if (!detail::parseIndex(p, i) || !detail::parseIndex(p, j) || !detail::parseValue(p, value) ||
        !detail::onlySpaceLeft(p) || i < 1 || j < 1) {
      throw detail::parseError("expected \"<row> <col> <value>\" with 1-based indices", lineNumber, line);
    }
    triplets.emplace_back(i - 1, j - 1, value);
    maxRow = std::max(maxRow, i - 1);
    maxCol = std::max(maxCol, j - 1);
  }
  if (rows < 0) {
    rows = maxRow + 1;
    cols = maxCol + 1;
  } else if (maxRow >= rows || maxCol >= cols) {
    throw std::runtime_error("entries exceed the stated size " + std::to_string(rows) + " x " + std::to_string(cols));
  }
  SparseMatrix<T> m(rows, cols);
  m.setFromTriplets(triplets.begin(), triplets.end());
  return m;
}

template <typename T>
DenseMatrix<T> loadDenseMatrix(std::string filename) {
  std::ifstream in = detail::openForReading(filename);
  try {
    return loadDenseMatrix<T>(in);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error("failed to parse dense matrix " + filename + ": " + e.what());
  }
}

// Lines: "# dense <rows> <cols>", then one line of <cols> values per row.
template <typename T>
DenseMatrix<T> loadDenseMatrix(std::istream& in) {
  std::string line;
  long long rows = -1, cols = -1;
  {
    std::getline(in, line);
    std::istringstream fields(line);
    std::string hash, kind;
    if (!(fields >> hash >> kind >> rows >> cols) || hash != "#" || kind != "dense" || rows < 0 || cols < 0) {
      throw detail::parseError("expected \"# dense <rows> <cols>\"", 1, line);
    }
  }
  DenseMatrix<T> m(rows, cols);
  for (long long i = 0; i < rows; i++) {
    if (!std::getline(in, line)) {
      throw std::runtime_error("expected " + std::to_string(rows) + " rows, found " + std::to_string(i));
    }
    const char* p = line.c_str();
    for (long long j = 0; j < cols; j++) {
      if (!detail::parseValue(p, m(i, j))) {
        throw detail::parseError("expected " + std::to_string(cols) + " values", i + 2, line);
      }
    }
    if (!detail::onlySpaceLeft(p)) throw detail::parseError("extra values", i + 2, line);
  }
  return m;
}

} // namespace geometrycentral
