#pragma once
// What surrounds each vertex, for gather kernels (each vertex sums its own terms, so loops over
// vertices parallelise without write conflicts and give the same bits for any thread count).
//
// On a ManifoldSurfaceMesh both lists are walks of the vertex fan, h -> next(twin(h)), starting at
// v.halfedge() (the order of v.outgoingHalfedges()); nothing is allocated. On a general mesh
// they are counting-sorted lists built once, in increasing index order.

#include "geometry/mesh_view.h"
#include "mesh/index_grouping.h"

#include <cstddef>

namespace geometrycentral {
namespace surface {

// Every halfedge whose tail is v. On a manifold mesh this includes the exterior halfedge leaving
// a boundary vertex; on a general mesh it is every face side starting at v (an edge can appear
// twice, or not at all, where faces around v disagree in orientation).
class OutgoingHalfedges {
public:
  explicit OutgoingHalfedges(const MeshView& m) : view(m) {
    if (!m.implicitTwin) {
      groups = detail::groupByKey(m.nHalfedges, m.nVertices, [&](size_t h) { return m.heVertex[h]; });
    }
  }

  template <typename Fn> void forEach(size_t v, Fn&& visit) const {
    if (view.implicitTwin) {
      const size_t first = view.vHalfedge[v];
      size_t h = first;
      do {
        visit(h);
        h = view.heNext[h ^ 1];
      } while (h != first);
      return;
    }
    for (size_t i = groups.begin(v); i < groups.end(v); i++) visit(groups.items[i]);
  }

private:
  const MeshView& view;
  detail::IndexGroups groups;
};

// Every edge incident to v, once each, with the vertex at its other end.
class IncidentEdges {
public:
  explicit IncidentEdges(const MeshView& m) : view(m) {
    if (!m.implicitTwin) {
      // Item 2e is edge e seen from the tail of e.halfedge(), item 2e + 1 from its tip.
      groups = detail::groupByKey(2 * m.nEdges, m.nVertices, [&](size_t item) {
        size_t h = m.eHalfedge[item / 2];
        return item % 2 == 0 ? m.tail(h) : m.tip(h);
      });
    }
  }

  // visit(edge, otherVertex)
  template <typename Fn> void forEach(size_t v, Fn&& visit) const {
    if (view.implicitTwin) {
      const size_t first = view.vHalfedge[v];
      size_t h = first;
      do {
        visit(h >> 1, view.heVertex[h ^ 1]);
        h = view.heNext[h ^ 1];
      } while (h != first);
      return;
    }
    for (size_t i = groups.begin(v); i < groups.end(v); i++) {
      size_t item = groups.items[i];
      size_t h = view.eHalfedge[item / 2];
      visit(item / 2, item % 2 == 0 ? view.tip(h) : view.tail(h));
    }
  }

private:
  const MeshView& view;
  detail::IndexGroups groups;
};

} // namespace surface
} // namespace geometrycentral
