#pragma once
// CouplingPattern: direct compressed-column (CSC) assembly of the square sparse operators.
//
// Their nonzeros are the diagonal plus, for each coupling k between two indices a_k and b_k, the
// entries (a_k, b_k) and (b_k, a_k): a vertex and its neighbours (couplings = edges), the edges
// sharing a face (couplings = corners), the faces sharing an edge (couplings = interior edges).
//
// The pattern comes straight from the couplings (counting sort by column, then a small sort
// inside each column), with no triplet list. assemble() then fills every column in parallel,
// each column gathering all the contributions it receives, so a thread writes only its own
// columns and the result is bitwise identical for any thread count. As with Eigen's
// setFromTriplets, couplings that land on the same entry add up (multi-edges of a Δ-complex), a
// coupling with a_k == b_k lands on the diagonal, zeros are stored, and every diagonal entry is
// stored even without couplings.

#include "geometrycentral/utilities/utilities.h"

#include <Eigen/SparseCore>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace geometrycentral {
namespace surface {

// What coupling k adds to the column of one of its ends c: `diagonal` at (c, c) and
// `offDiagonal` at (other end, c).
template <typename T>
struct CouplingContribution {
  T diagonal;
  T offDiagonal;
};

class CouplingPattern {
public:
  // Coupling k joins ends[2k] and ends[2k + 1] (both < n); ends[2k] == INVALID_IND means absent.
  CouplingPattern(size_t n, const std::vector<size_t>& ends);

  size_t size() const { return n; }
  size_t nonZeros() const { return inner.size(); }

  // The n×n matrix; contribution(k, side) is coupling k's CouplingContribution<T> to the column
  // of its end ends[2k + side] (side 0 or 1).
  template <typename T, typename ContributionF>
  Eigen::SparseMatrix<T> assemble(ContributionF contribution) const;

private:
  using StorageIndex = Eigen::SparseMatrix<double>::StorageIndex;

  size_t n;
  std::vector<StorageIndex> outer, inner; // the CSC structure
  std::vector<StorageIndex> diagonalSlot; // position of (c, c) among the values
  // The couplings at column c are incidences [incidenceStart[c], incidenceStart[c + 1]): each
  // holds 2k + side, sorted by the other end, and the position of the entry (other end, c).
  std::vector<size_t> incidenceStart;
  std::vector<size_t> incidence;
  std::vector<StorageIndex> incidenceSlot;
};

template <typename T, typename ContributionF>
Eigen::SparseMatrix<T> CouplingPattern::assemble(ContributionF contribution) const {
  Eigen::SparseMatrix<T> matrix(n, n);
  matrix.resizeNonZeros(inner.size());
  std::copy(outer.begin(), outer.end(), matrix.outerIndexPtr());
  std::copy(inner.begin(), inner.end(), matrix.innerIndexPtr());
  T* values = matrix.valuePtr();

#pragma omp parallel for schedule(static)
  for (size_t c = 0; c < n; c++) {
    std::fill(values + outer[c], values + outer[c + 1], T(0));
    for (size_t i = incidenceStart[c]; i < incidenceStart[c + 1]; i++) {
      CouplingContribution<T> add = contribution(incidence[i] / 2, static_cast<int>(incidence[i] % 2));
      values[diagonalSlot[c]] += add.diagonal;
      values[incidenceSlot[i]] += add.offDiagonal;
    }
  }
  return matrix;
}

} // namespace surface
} // namespace geometrycentral
