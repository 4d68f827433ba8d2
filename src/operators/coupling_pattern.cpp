// Builds the CSC structure of a CouplingPattern (see coupling_pattern.h).

#include "operators/coupling_pattern.h"

#include <limits>
#include <stdexcept>
#include <utility>

namespace geometrycentral {
namespace surface {

CouplingPattern::CouplingPattern(size_t n_, const std::vector<size_t>& ends) : n(n_) {
  const size_t nCouplings = ends.size() / 2;
  // Incidence 2k + side sits at column ends[2k + side]; its row is the other end, ends[(2k + side) ^ 1].
  auto rowOf = [&](size_t inc) { return ends[inc ^ 1]; };

  // Bucket the incidences by column (counting sort; increasing k within a column).
  incidenceStart.assign(n + 1, 0);
  for (size_t k = 0; k < nCouplings; k++) {
    if (ends[2 * k] == INVALID_IND) continue;
    incidenceStart[ends[2 * k] + 1]++;
    incidenceStart[ends[2 * k + 1] + 1]++;
  }
  for (size_t c = 0; c < n; c++) incidenceStart[c + 1] += incidenceStart[c];
  incidence.resize(incidenceStart[n]);
  incidenceSlot.resize(incidenceStart[n]);
  {
    std::vector<size_t> cursor(incidenceStart.begin(), incidenceStart.end() - 1);
    for (size_t k = 0; k < nCouplings; k++) {
      if (ends[2 * k] == INVALID_IND) continue;
      incidence[cursor[ends[2 * k]]++] = 2 * k;
      incidence[cursor[ends[2 * k + 1]]++] = 2 * k + 1;
    }
  }

  // Sort each column by row (ties by coupling, so the summation order is fixed) and count its
  // distinct rows; the diagonal is always one of them.
  std::vector<size_t> columnSize(n);
#pragma omp parallel for schedule(static)
  for (size_t c = 0; c < n; c++) {
    auto first = incidence.begin() + incidenceStart[c], last = incidence.begin() + incidenceStart[c + 1];
    std::sort(first, last, [&](size_t a, size_t b) { return std::make_pair(rowOf(a), a) < std::make_pair(rowOf(b), b); });
    size_t distinct = 1;
    for (auto it = first; it != last; ++it) {
      size_t row = rowOf(*it);
      if (row != c && (it == first || rowOf(*(it - 1)) != row)) distinct++;
    }
    columnSize[c] = distinct;
  }

  outer.resize(n + 1);
  size_t nnz = 0;
  for (size_t c = 0; c < n; c++) {
    outer[c] = static_cast<StorageIndex>(nnz);
    nnz += columnSize[c];
  }
  if (nnz > static_cast<size_t>(std::numeric_limits<StorageIndex>::max())) {
    throw std::runtime_error("sparse operator: more nonzeros than Eigen's index type can hold");
  }
  outer[n] = static_cast<StorageIndex>(nnz);

  // Write each column's rows in increasing order, the diagonal among them, and point every
  // incidence at its entry.
  inner.resize(nnz);
  diagonalSlot.resize(n);
#pragma omp parallel for schedule(static)
  for (size_t c = 0; c < n; c++) {
    StorageIndex pos = outer[c];
    bool diagonalWritten = false;
    auto writeDiagonal = [&]() {
      inner[pos] = static_cast<StorageIndex>(c);
      diagonalSlot[c] = pos++;
      diagonalWritten = true;
    };
    size_t i = incidenceStart[c];
    const size_t end = incidenceStart[c + 1];
    while (i < end) {
      size_t row = rowOf(incidence[i]);
      if (!diagonalWritten && row >= c) writeDiagonal();
      if (row == c) {
        incidenceSlot[i++] = diagonalSlot[c];
        continue;
      }
      inner[pos] = static_cast<StorageIndex>(row);
      for (; i < end && rowOf(incidence[i]) == row; i++) incidenceSlot[i] = pos;
      pos++;
    }
    if (!diagonalWritten) writeDiagonal();
  }
}

} // namespace surface
} // namespace geometrycentral
