// flipToDelaunay (simple_idt.h): the array kernel (operators/kernels/intrinsic_delaunay_flips.h)
// on a copy of the mesh's connectivity, then the same flips replayed by SurfaceMesh::flip, which
// keeps every connectivity invariant (vertex lists, sibling cycles, vertex and face halfedges).
// Meshes whose faces disagree in orientation across a flippable edge take the element-handle loop
// below, with the same queue discipline.

#include "geometrycentral/surface/simple_idt.h"

#include "operators/intrinsic_length_checks.h"
#include "operators/kernels/intrinsic_delaunay_flips.h"

#include <cmath>
#include <deque>
#include <stdexcept>
#include <string>
#include <vector>

namespace geometrycentral {
namespace surface {

namespace {

DelaunayTest delaunayTestOf(FlipType type) {
  return type == FlipType::Hyperbolic ? DelaunayTest::Hyperbolic : DelaunayTest::Euclidean;
}

// An edge SurfaceMesh::flip may rotate: interior, manifold, between two triangles, no endpoint of
// degree 1. Returns its halfedges a1 = e.halfedge() and b1 = its sibling.
bool flippableDiamond(Edge e, Halfedge& a1, Halfedge& b1) {
  if (e.isBoundary() || !e.isManifold()) return false;
  a1 = e.halfedge();
  b1 = a1.sibling();
  const Halfedge a2 = a1.next(), b2 = b1.next();
  if (a2.next().next() != a1 || b2.next().next() != b1) return false;
  return a2 != b1 && b2 != a1;
}

// The element-handle loop, for faces of disagreeing orientation.
size_t flipWithHandles(SurfaceMesh& mesh, EdgeData<double>& lengths, DelaunayTest test, double eps) {
  std::deque<Edge> queue;
  EdgeData<char> inQueue(mesh, 0);
  for (Edge e : mesh.edges()) {
    queue.push_back(e);
    inQueue[e] = 1;
  }
  size_t nFlips = 0;
  while (!queue.empty()) {
    const Edge e = queue.front();
    queue.pop_front();
    inQueue[e] = 0;
    Halfedge a1, b1;
    if (!flippableDiamond(e, a1, b1)) continue;
    const Halfedge a2 = a1.next(), a3 = a2.next(), b2 = b1.next(), b3 = b2.next();
    // Face b holds a -> d and d -> b: b2, b3 when it runs b -> a (agreeing faces), else b3, b2.
    const bool disagree = a1.orientation() == b1.orientation();
    const DiamondLengths d{lengths[e], lengths[a2.edge()], lengths[a3.edge()], lengths[(disagree ? b3 : b2).edge()],
                           lengths[(disagree ? b2 : b3).edge()]};
    if (!diamondShouldFlip(d, test, eps)) continue;
    const double flippedLength = diamondFlippedLength(d, test);
    if (!std::isfinite(flippedLength) || !mesh.flip(e, false)) continue;
    lengths[e] = flippedLength;
    nFlips++;
    const Halfedge h = e.halfedge(), hn = h.next(), tn = h.sibling().next();
    for (Edge n : {hn.edge(), hn.next().edge(), tn.edge(), tn.next().edge()}) {
      if (inQueue[n]) continue;
      inQueue[n] = 1;
      queue.push_back(n);
    }
  }
  return nFlips;
}

uint32_t narrow(size_t i) { return i == INVALID_IND ? ExplicitTwinTopology::kNone : static_cast<uint32_t>(i); }

} // namespace

size_t flipToDelaunay(SurfaceMesh& mesh, EdgeData<double>& edgeLengths, FlipType flipType, double delaunayEPS) {
  const char* call = "flipToDelaunay";
  if (std::isnan(delaunayEPS)) throw std::invalid_argument(std::string(call) + ": delaunayEPS is NaN");
  checkEdgeLengths(call, mesh, edgeLengths);
  const DelaunayTest test = delaunayTestOf(flipType);
  const size_t nHalfedges = mesh.halfedgeIndexSize(), nEdges = mesh.edgeIndexSize();
  if (nHalfedges >= ExplicitTwinTopology::kNone || nEdges >= ExplicitTwinTopology::kNone) {
    throw std::runtime_error(std::string(call) + ": the mesh has too many halfedges for 32-bit indices");
  }

  // Plain arrays over the raw index space (dead slots have no edge halfedge and are skipped).
  const std::vector<size_t>& rawNext = mesh.rawHalfedgeNext();
  const std::vector<size_t>& rawTail = mesh.rawHalfedgeVertex();
  std::vector<uint32_t> next(nHalfedges), tail(nHalfedges), edges(nHalfedges);
  std::vector<uint32_t> twins(nHalfedges, ExplicitTwinTopology::kNone), edgeHalfedges(nEdges, ExplicitTwinTopology::kNone);
  const bool implicit = mesh.usesImplicitTwin();
  for (size_t h = 0; h < nHalfedges; h++) {
    next[h] = narrow(rawNext[h]);
    tail[h] = narrow(rawTail[h]);
    edges[h] = implicit ? static_cast<uint32_t>(h / 2) : narrow(mesh.rawHalfedgeEdge()[h]);
  }
  for (Edge e : mesh.edges()) {
    const Halfedge a1 = e.halfedge();
    edgeHalfedges[e.getIndex()] = static_cast<uint32_t>(a1.getIndex());
    if (e.isBoundary() || !e.isManifold()) continue;
    const Halfedge b1 = a1.sibling();
    // Disagreeing orientations (not on a loop edge, whose two halfedges both count as aligned):
    // the kernel's rotation assumes agreeing faces.
    if (a1.orientation() == b1.orientation() && a1.vertex() != a1.tipVertex()) {
      return flipWithHandles(mesh, edgeLengths, test, delaunayEPS);
    }
    twins[a1.getIndex()] = static_cast<uint32_t>(b1.getIndex());
    twins[b1.getIndex()] = static_cast<uint32_t>(a1.getIndex());
  }

  ExplicitTwinTopology topology{next.data(), tail.data(), edges.data(), twins.data(), edgeHalfedges.data()};
  std::vector<uint32_t> flipped;
  const size_t nFlips =
      flipToDelaunayArrays(topology, edgeLengths.raw().data(), nEdges, test, delaunayEPS, &flipped);
  for (uint32_t e : flipped) {
    if (!mesh.flip(mesh.edge(e), false)) {
      throw std::logic_error(std::string(call) + ": SurfaceMesh::flip refused edge e" + std::to_string(e) +
                             ", which the flip kernel rotated");
    }
  }
  return nFlips;
}

} // namespace surface
} // namespace geometrycentral
