#pragma once
// Small sparse and dense linear-algebra helpers: construction, stacking, complex ↔ real
// expansion, sanity checks, block decomposition and text IO.
//
// Sanity checks throw std::logic_error naming the first offending entry. The text format of
// save/load is the reference's: a comment line "# sparse <rows> <cols>" (or "# dense <rows>
// <cols>"), then 1-based "<row> <col> <value>" triplets (or one line per dense row). Values are
// written with 17 significant digits, so a save/load round trip is exact.

#include "geometrycentral/numerical/linear_algebra_types.h"
#include "geometrycentral/utilities/utilities.h"

#include <Eigen/Core>
#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <Eigen/StdVector>

#include <complex>
#include <iosfwd>
#include <string>
#include <vector>

namespace geometrycentral {

// ---- Construction

// The N×N identity.
template <typename T>
SparseMatrix<T> identityMatrix(size_t N);

// m += shiftAmount·I, for square m (std::logic_error otherwise).
template <typename T>
void shiftDiagonal(SparseMatrix<T>& m, T shiftAmount = 1e-4);

// [m0; m1; …] (same column count) and [m0 m1 …] (same row count); std::logic_error on an empty
// list or mismatched sizes.
template <typename T>
SparseMatrix<T> verticalStack(const std::vector<SparseMatrix<T>, Eigen::aligned_allocator<SparseMatrix<T>>>& mats);
template <typename T>
SparseMatrix<T> horizontalStack(const std::vector<SparseMatrix<T>, Eigen::aligned_allocator<SparseMatrix<T>>>& mats);

// An N×M complex matrix as the 2N×2M real one: entry a+ib becomes the block [[a, −b], [b, a]]
// (all four entries stored). Vectors interleave (re, im); realToComplex is the inverse.
SparseMatrix<double> complexToReal(const SparseMatrix<std::complex<double>>& m);
Vector<double> complexToReal(const Vector<std::complex<double>>& v);
Vector<std::complex<double>> realToComplex(const Vector<double>& v);

// Rows of a dense matrix as nested vectors.
template <typename T>
std::vector<std::vector<T>> unpackMatrixToStdVector(const DenseMatrix<T>& mat);

// ---- Sanity checks (std::logic_error on failure)

// Every stored entry is finite.
template <typename T>
void checkFinite(const SparseMatrix<T>& m);
template <typename T, int R, int C>
void checkFinite(const Eigen::Matrix<T, R, C>& m);

// |m_ij − m_ji| ≤ eps for every stored entry; eps < 0 means 1e-8 × the mean |stored entry|.
template <typename T>
void checkSymmetric(const SparseMatrix<T>& m, double absoluteEPS = -1.);
// |m_ij − conj(m_ji)| ≤ eps, same default; the same as checkSymmetric on real matrices.
template <typename T>
void checkHermitian(const SparseMatrix<T>& m, double absoluteEPS = -1.);

// ---- Block decomposition of a square system into the index sets A (Aset[i] true) and B.

template <typename T>
struct BlockDecompositionResult {
  Vector<size_t> origIndsA; // original index of each A element, increasing
  Vector<size_t> origIndsB;
  Vector<size_t> newInds; // position of each original index within its own set
  Vector<bool> isA;

  SparseMatrix<T> AA, AB, BA, BB; // BA and BB are 0×0 unless requested
};

template <typename T>
BlockDecompositionResult<T> blockDecomposeSquare(const SparseMatrix<T>& m, const Vector<bool>& Aset,
                                                 bool buildBuildBside = true);
// Splits a vector into its A and B parts, and joins them back.
template <typename T>
void decomposeVector(BlockDecompositionResult<T>& decomp, const Vector<T>& vec, Vector<T>& vecAOut, Vector<T>& vecBOut);
template <typename T>
Vector<T> reassembleVector(BlockDecompositionResult<T>& decomp, const Vector<T>& vecA, const Vector<T>& vecB);

// ---- Text IO (1-based triplets, as in MATLAB). Loading throws std::runtime_error naming the
// file (or stream) line that cannot be parsed.

template <typename T>
void saveSparseMatrix(std::string filename, const SparseMatrix<T>& matrix);
template <typename T>
void saveSparseMatrix(std::ostream& out, const SparseMatrix<T>& matrix);
template <typename T>
void saveDenseMatrix(std::string filename, const DenseMatrix<T>& matrix);
template <typename T>
void saveDenseMatrix(std::ostream& out, const DenseMatrix<T>& matrix);

template <typename T>
SparseMatrix<T> loadSparseMatrix(std::string filename);
template <typename T>
SparseMatrix<T> loadSparseMatrix(std::istream& in);
template <typename T>
DenseMatrix<T> loadDenseMatrix(std::string filename);
template <typename T>
DenseMatrix<T> loadDenseMatrix(std::istream& in);

} // namespace geometrycentral

#include "geometrycentral/numerical/linear_algebra_utilities.ipp"
