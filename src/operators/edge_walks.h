#pragma once
// Walks around an edge shared by the operator kernels, on both mesh kinds (see mesh_view.h).

#include "mesh/mesh_view.h"

#include <cstddef>

namespace geometrycentral {
namespace surface {

// Calls visit(h) for each interior halfedge of edge e: on a manifold mesh 2e and 2e+1 unless
// exterior, on a general mesh the sibling cycle from e.halfedge().
template <typename VisitF>
void forEachInteriorHalfedgeOfEdge(const MeshView& m, size_t e, VisitF visit) {
  size_t first = m.edgeHalfedge(e);
  if (m.implicitTwin) {
    if (m.isInterior(first)) visit(first);
    if (m.isInterior(first ^ 1)) visit(first ^ 1);
    return;
  }
  size_t h = first;
  do {
    visit(h);
    h = m.heSibling[h];
  } while (h != first);
}

// Halfedge::orientation(): whether h points the same way as its edge's halfedge().
inline bool halfedgeOrientation(const MeshView& m, size_t h) {
  if (m.implicitTwin) return (h & 1) == 0;
  return m.heVertex[h] == m.heVertex[m.eHalfedge[m.heEdge[h]]];
}

// If edge e is shared by exactly two faces (two interior halfedges, whatever their directions),
// sets a = e.halfedge() and b = its twin and returns true; false on boundary and non-manifold edges.
inline bool twoSidedEdge(const MeshView& m, size_t e, size_t& a, size_t& b) {
  a = m.edgeHalfedge(e);
  b = m.twin(a);
  if (m.implicitTwin) return m.isInterior(a) && m.isInterior(b);
  return b != a && m.heSibling[b] == a;
}

// Σ of the areas of the faces around edge e (both faces of an interior edge, one of a boundary
// edge, all of a non-manifold edge), in the order of forEachInteriorHalfedgeOfEdge. Computed where
// an operator needs it rather than into an edge array first: such an array would be 8 bytes of
// fresh memory per edge, written once and read once.
inline double edgeFaceAreaSum(const MeshView& m, const double* faceAreas, size_t e) {
  double sum = 0;
  forEachInteriorHalfedgeOfEdge(m, e, [&](size_t h) { sum += faceAreas[m.heFace[h]]; });
  return sum;
}

} // namespace surface
} // namespace geometrycentral
