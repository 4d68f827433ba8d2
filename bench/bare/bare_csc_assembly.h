#pragma once
// Direct compressed-column assembly for the bare operators: the sparsity pattern comes from the
// connectivity, so each column is counted, then filled with its (row, value) entries, then sorted
// by row. No triplet list, no global sort, no duplicate merging (simplicial manifold input has
// none).

#include "bare/bare_mesh.h"

#include <utility>

namespace bench {

// count(c) gives the number of entries of column c; fill(c, emit) calls emit(row, value) that
// many times.
template <typename T, typename Count, typename Fill>
BareCsc<T> assembleColumns(int rows, int cols, Count count, Fill fill) {
  BareCsc<T> A;
  A.rows = rows;
  A.cols = cols;
  A.outer.resize(cols + 1);
  A.outer[0] = 0;
  for (int c = 0; c < cols; c++) A.outer[c + 1] = A.outer[c] + count(c);
  A.inner.resize(A.outer[cols]);
  A.values.resize(A.outer[cols]);
  for (int c = 0; c < cols; c++) {
    int begin = A.outer[c], k = begin;
    fill(c, [&](int row, T value) {
      // insertion into the sorted prefix of the column
      int j = k++;
      for (; j > begin && A.inner[j - 1] > row; j--) {
        A.inner[j] = A.inner[j - 1];
        A.values[j] = A.values[j - 1];
      }
      A.inner[j] = row;
      A.values[j] = value;
    });
  }
  return A;
}

// diag(d): one entry per column, written directly.
template <typename T, typename Diagonal>
BareCsc<T> assembleDiagonal(int n, Diagonal d) {
  BareCsc<T> A;
  A.rows = A.cols = n;
  A.outer.resize(n + 1);
  A.inner.resize(n);
  A.values.resize(n);
  for (int c = 0; c < n; c++) {
    A.outer[c] = A.inner[c] = c;
    A.values[c] = d(c);
  }
  A.outer[n] = n;
  return A;
}

// Calls visit(h) for each halfedge h leaving v (h ← twin(h).next, exterior ones included).
template <typename Visit>
void forEachOutgoing(const BareMesh& m, int v, Visit visit) {
  int start = m.vertexHalfedge[v], h = start;
  do {
    visit(h);
    h = m.next[BareMesh::twin(h)];
  } while (h != start);
}

// A V×V matrix on the vertex + neighbours pattern. Column v holds entry(h) at row tip(h) for each
// halfedge h leaving v, and Σ_h diagonalTerm(h) at row v.
template <typename T, typename Entry, typename DiagonalTerm>
BareCsc<T> assembleVertexNeighbourMatrix(const BareMesh& m, Entry entry, DiagonalTerm diagonalTerm) {
  return assembleColumns<T>(
      m.nVertices, m.nVertices,
      [&](int v) {
        int n = 1;
        forEachOutgoing(m, v, [&](int) { n++; });
        return n;
      },
      [&](int v, auto emit) {
        T diagonal = T(0);
        forEachOutgoing(m, v, [&](int h) {
          emit(m.tip(h), entry(h));
          diagonal += diagonalTerm(h);
        });
        emit(v, diagonal);
      });
}

// An E×E matrix on the edge + face-neighbours pattern (Crouzeix–Raviart). For each interior
// halfedge g of column edge a, with n1 = next(g), n2 = next(n1): entry(g, n1, n2) at row edge(n1),
// entry(g, n2, n1) at row edge(n2), and diagonalTerm(g, n1, n2) added at row a.
template <typename T, typename Entry, typename DiagonalTerm>
BareCsc<T> assembleEdgeNeighbourMatrix(const BareMesh& m, Entry entry, DiagonalTerm diagonalTerm) {
  return assembleColumns<T>(
      m.nEdges, m.nEdges, [&](int a) { return 1 + 2 * m.isInterior(2 * a) + 2 * m.isInterior(2 * a + 1); },
      [&](int a, auto emit) {
        T diagonal = T(0);
        for (int g : {2 * a, 2 * a + 1}) {
          if (!m.isInterior(g)) continue;
          int n1 = m.next[g], n2 = m.next[n1];
          emit(BareMesh::edge(n1), entry(g, n1, n2));
          emit(BareMesh::edge(n2), entry(g, n2, n1));
          diagonal += diagonalTerm(g, n1, n2);
        }
        emit(a, diagonal);
      });
}

} // namespace bench
