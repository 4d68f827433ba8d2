// Dense element numberings; stored as doubles (exact below 2^53) like every bare result.
#include "bare/bare_kernels.h"

#include <cstddef>
#include <limits>

namespace bench {
namespace {

BareValue iota(int n) {
  BareValue out;
  out.dense.resize(n);
  for (int i = 0; i < n; i++) out.dense[i] = i;
  return out;
}

} // namespace

BareValue bareVertexIndices(const BareMesh& m, const BareInputs&) { return iota(m.nVertices); }

// Interior vertices numbered in order; INVALID_IND (max size_t) on the boundary.
BareValue bareInteriorVertexIndices(const BareMesh& m, const BareInputs&) {
  BareValue out;
  out.dense.resize(m.nVertices);
  double next = 0;
  for (int v = 0; v < m.nVertices; v++) {
    out.dense[v] = m.vertexOnBoundary[v] ? static_cast<double>(std::numeric_limits<size_t>::max()) : next++;
  }
  return out;
}

BareValue bareHalfedgeIndices(const BareMesh& m, const BareInputs&) { return iota(m.nHalfedges); }

// Corners are the interior halfedges, numbered in halfedge order.
BareValue bareCornerIndices(const BareMesh& m, const BareInputs&) {
  BareValue out;
  out.cornerLayout = true;
  out.dense.resize(m.nHalfedges);
  double next = 0;
  for (int h = 0; h < m.nHalfedges; h++) {
    if (m.isInterior(h)) out.dense[h] = next++;
  }
  return out;
}

BareValue bareEdgeIndices(const BareMesh& m, const BareInputs&) { return iota(m.nEdges); }
BareValue bareFaceIndices(const BareMesh& m, const BareInputs&) { return iota(m.nFaces); }
BareValue bareBoundaryLoopIndices(const BareMesh& m, const BareInputs&) { return iota(m.nBoundaryLoops); }

} // namespace bench
