#pragma once
// Polygon operators as sums of per-face dense blocks, assembled straight into compressed columns.
//
// First every face's block is computed, in parallel, into its own slice of one buffer; then each
// column of the result gathers the entries of the faces it meets, through the corner table
// (column_assembly.h). No triplet list: the transient memory is the blocks themselves. Entries
// that several faces share are summed in face order, as setFromTriplets would sum a triplet list
// written face by face.

#include "operators/column_assembly.h"
#include "operators/diagonal_matrices.h"
#include "operators/polygon_corners.h"
#include "utilities/fresh_buffer.h"

#include <Eigen/SparseCore>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace geometrycentral {
namespace surface {

// One dense block per face, column-major, one after another.
template <typename T>
struct FaceBlocks {
  size_t uniformSize = 0;    // the size of every block on triangle meshes (then `start` stays empty)
  std::vector<size_t> start; // F + 1: face f's block is values[start[f] .. start[f + 1])
  FreshBuffer<T> values;
  size_t offset(size_t f) const { return uniformSize ? uniformSize * f : start[f]; }
  const T* block(size_t f) const { return values.get() + offset(f); }
};

// blockSize(d): the entries of a degree-d face's block; kernel(f, X) returns it as an Eigen
// matrix (X as in forEachPolygonFace).
template <typename T, typename SizeF, typename Kernel>
FaceBlocks<T> computeFaceBlocks(const PolygonCorners& corners, const Vector3* positions, SizeF blockSize,
                                Kernel kernel) {
  FaceBlocks<T> blocks;
  size_t total = 0;
  if (corners.allTriangles) {
    blocks.uniformSize = blockSize(3);
    total = blocks.uniformSize * corners.nFaces;
  } else {
    blocks.start.resize(corners.nFaces + 1);
    blocks.start[0] = 0;
    for (size_t f = 0; f < corners.nFaces; f++) blocks.start[f + 1] = blocks.start[f] + blockSize(corners.degree(f));
    total = blocks.start[corners.nFaces];
  }
  blocks.values = allocateFresh<T>(total);
  forEachPolygonFace(corners, positions, [&](size_t f, const auto& X) {
    const auto block = kernel(f, X);
    T* out = blocks.values.get() + blocks.offset(f);
    for (Eigen::Index k = 0; k < block.size(); k++) out[k] = block.data()[k];
  });
  return blocks;
}

inline size_t squareOfDegree(size_t degree) { return degree * degree; }

namespace detail {
// Emits the column of corner c's slot in its face's d×d block, at the rows of the face's corners:
// their vertices, or their halfedges (atSides).
template <typename T, typename EmitF>
void emitBlockColumn(const PolygonCorners& corners, const FaceBlocks<T>& blocks, size_t c, bool atSides, EmitF& emit) {
  const size_t f = corners.face(c), d = corners.degree(f), j = c - corners.first(f);
  const uint32_t* row = atSides ? corners.halfedges(f) : corners.vertices(f);
  const T* column = blocks.block(f) + j * d;
  for (size_t i = 0; i < d; i++) emit(row[i], column[i]);
}
} // namespace detail

// V×V Σ_f B_f, B_f d×d on the face's corners: entry (v_i, v_j) gets B_f(i, j).
template <typename T>
void assembleOnFaceVertices(const PolygonCorners& corners, const FaceBlocks<T>& blocks,
                            Eigen::SparseMatrix<T>& matrix) {
  assembleByColumns<T>(
      corners.nVertices, corners.nVertices,
      [&](size_t v, auto emit) {
        for (uint32_t k = corners.vertexStart[v]; k < corners.vertexStart[v + 1]; k++) {
          detail::emitBlockColumn(corners, blocks, corners.vertexCorners[k], false, emit);
        }
      },
      matrix);
}

// H×H Σ_f B_f, B_f d×d on the face's sides (halfedges); exterior halfedges get nothing.
template <typename T>
void assembleOnFaceHalfedges(const PolygonCorners& corners, const FaceBlocks<T>& blocks, Eigen::SparseMatrix<T>& matrix) {
  const size_t nHalfedges = corners.nHalfedges;
  FreshBuffer<uint32_t> cornerOf = allocateFresh<uint32_t>(nHalfedges);
  std::fill(cornerOf.get(), cornerOf.get() + nHalfedges, UINT32_MAX);
  for (size_t c = 0; c < corners.nCorners; c++) cornerOf[corners.cornerHalfedge[c]] = static_cast<uint32_t>(c);
  assembleByColumns<T>(
      nHalfedges, nHalfedges,
      [&](size_t h, auto emit) {
        if (cornerOf[h] != UINT32_MAX) detail::emitBlockColumn(corners, blocks, cornerOf[h], true, emit);
      },
      matrix);
}

// diag(Σ_{corners c at v} value(c)), summed in face order from −0 (so a single value is kept bit
// for bit). Every vertex has a corner: the mesh constructors reject unreferenced vertices.
template <typename ValueF>
void assembleCornerSumDiagonal(const PolygonCorners& corners, ValueF value, Eigen::SparseMatrix<double>& matrix) {
  diagonalMatrixFrom(
      corners.nVertices,
      [&](size_t v) {
        double sum = -0.;
        for (uint32_t k = corners.vertexStart[v]; k < corners.vertexStart[v + 1]; k++) {
          sum += value(corners.vertexCorners[k]);
        }
        return sum;
      },
      matrix);
}

} // namespace surface
} // namespace geometrycentral
