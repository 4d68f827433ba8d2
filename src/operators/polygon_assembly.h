#pragma once
// Assembly of the polygon operators from per-face dense blocks.
//
// Each face contributes a fixed number of triplets (a function of its degree), written into its own
// slice of one buffer; faces are processed in parallel, then setFromTriplets sums duplicates
// serially in buffer order. The result is therefore identical for any thread count. Explicit zeros
// are stored, as in the reference.

#include "operators/polygon_face.h"

#include <Eigen/SparseCore>

#include <cstddef>
#include <vector>

namespace geometrycentral {
namespace surface {

// tripletCount(degree) -> size_t; fill(f, const PolygonFace&, Eigen::Triplet<Scalar>* slice) writes
// exactly tripletCount(face.degree()) triplets.
template <typename Scalar, typename CountFn, typename FillFn>
Eigen::SparseMatrix<Scalar> assemblePerFace(const MeshView& m, const Vector3* positions, Eigen::Index rows,
                                            Eigen::Index cols, CountFn tripletCount, FillFn fill) {
  std::vector<size_t> offset(m.nFaces + 1, 0);
  for (size_t f = 0; f < m.nFaces; f++) offset[f + 1] = offset[f] + tripletCount(faceDegree(m, f));
  std::vector<Eigen::Triplet<Scalar>> triplets(offset[m.nFaces]);

#pragma omp parallel
  {
    PolygonFace face;
#pragma omp for schedule(static)
    for (long long f = 0; f < static_cast<long long>(m.nFaces); f++) {
      gatherPolygonFace(m, positions, f, face);
      fill(static_cast<size_t>(f), face, triplets.data() + offset[f]);
    }
  }

  Eigen::SparseMatrix<Scalar> matrix(rows, cols);
  matrix.setFromTriplets(triplets.begin(), triplets.end());
  return matrix;
}

// Writes block(i, j) at (rowIndex[i], colIndex[j]), column by column.
template <typename Scalar, typename Block>
void writeBlock(Eigen::Triplet<Scalar>* out, const std::vector<size_t>& rowIndex, const std::vector<size_t>& colIndex,
                const Block& block) {
  for (Eigen::Index j = 0; j < block.cols(); j++) {
    for (Eigen::Index i = 0; i < block.rows(); i++) {
      *out++ = Eigen::Triplet<Scalar>(rowIndex[i], colIndex[j], block(i, j));
    }
  }
}

// Triplets per face for the usual block shapes: d×d, 3×d (or d×3), d (a diagonal).
inline size_t squareOfDegree(size_t degree) { return degree * degree; }
inline size_t threeTimesDegree(size_t degree) { return 3 * degree; }
inline size_t degreeItself(size_t degree) { return degree; }

} // namespace surface
} // namespace geometrycentral
