#pragma once
// Assembly of the polygon operators from per-face dense blocks.
//
// Each face contributes a fixed number of triplets (a function of its degree), written into its own
// slice of one buffer; faces are processed in parallel, then setFromTriplets sums duplicates
// serially in buffer order. The result is therefore identical for any thread count. Explicit zeros
// are stored, as in the reference. (A hand-written parallel compression of the buffer measured no
// faster than setFromTriplets: the per-face dense algebra dominates.)

#include "operators/polygon_face.h"
#include "operators/sparse_storage.h"
#include "utilities/parallel_for.h"

#include <Eigen/SparseCore>

#include <cstddef>
#include <vector>

namespace geometrycentral {
namespace surface {

// diag(sum) restricted to the entries flagged in `stored`.
inline Eigen::SparseMatrix<double> storedDiagonal(const std::vector<double>& sum, const std::vector<char>& stored) {
  using StorageIndex = Eigen::SparseMatrix<double>::StorageIndex;
  const size_t n = sum.size();
  size_t nnz = 0;
  for (size_t i = 0; i < n; i++) nnz += stored[i];
  Eigen::SparseMatrix<double> matrix(n, n);
  resizeNonZerosForAssembly(matrix, nnz);
  StorageIndex* outer = matrix.outerIndexPtr();
  StorageIndex pos = 0;
  for (size_t i = 0; i < n; i++) {
    outer[i] = pos;
    if (!stored[i]) continue;
    matrix.innerIndexPtr()[pos] = static_cast<StorageIndex>(i);
    matrix.valuePtr()[pos++] = sum[i];
  }
  outer[n] = pos;
  return matrix;
}

// tripletCount(degree) -> size_t; fill(f, const PolygonFace&, Eigen::Triplet<Scalar>* slice) writes
// exactly tripletCount(face.degree()) triplets.
template <typename Scalar, typename CountFn, typename FillFn>
Eigen::SparseMatrix<Scalar> assemblePerFace(const MeshView& m, const Vector3* positions, Eigen::Index rows,
                                            Eigen::Index cols, CountFn tripletCount, FillFn fill) {
  std::vector<size_t> offset(m.nFaces + 1, 0);
  for (size_t f = 0; f < m.nFaces; f++) offset[f + 1] = offset[f] + tripletCount(faceDegree(m, f));
  std::vector<Eigen::Triplet<Scalar>> triplets(offset[m.nFaces]);

#pragma omp parallel if (m.nFaces >= kMinParallelIterations)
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

// The V×V sum of diagonal face blocks, without triplets: values(f, face, out) writes the
// face.degree() entries of face f's block (corner by corner) into out. Faces are evaluated in
// parallel into per-halfedge slots, then summed serially in face order, the order of the triplet
// buffer, from −0 (the additive identity, so each first value is kept bit for bit); as with
// triplets, only vertices of some face get an entry.
template <typename ValuesFn>
Eigen::SparseMatrix<double> assemblePerFaceDiagonal(const MeshView& m, const Vector3* positions, ValuesFn values) {
  std::vector<double> slot(m.nHalfedges);
#pragma omp parallel if (m.nFaces >= kMinParallelIterations)
  {
    PolygonFace face;
    std::vector<double> out;
#pragma omp for schedule(static)
    for (long long f = 0; f < static_cast<long long>(m.nFaces); f++) {
      gatherPolygonFace(m, positions, f, face);
      out.resize(face.degree());
      values(static_cast<size_t>(f), face, out.data());
      for (size_t i = 0; i < face.degree(); i++) slot[face.halfedges[i]] = out[i];
    }
  }

  std::vector<double> sum(m.nVertices, -0.);
  std::vector<char> stored(m.nVertices, 0);
  for (size_t f = 0; f < m.nFaces; f++) {
    size_t h = m.fHalfedge[f];
    do {
      sum[m.heVertex[h]] += slot[h];
      stored[m.heVertex[h]] = 1;
      h = m.heNext[h];
    } while (h != m.fHalfedge[f]);
  }
  return storedDiagonal(sum, stored);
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

// Triplets per face for the usual block shapes: d×d, 3×d (or d×3).
inline size_t squareOfDegree(size_t degree) { return degree * degree; }
inline size_t threeTimesDegree(size_t degree) { return 3 * degree; }

} // namespace surface
} // namespace geometrycentral
