// flipToDelaunay (simple_idt.h): the array kernel (operators/kernels/intrinsic_delaunay_flips.h)
// on a copy of the mesh's connectivity, then the same flips replayed by SurfaceMesh::flip, which
// keeps every connectivity invariant (vertex lists, sibling cycles, vertex and face halfedges).
// Meshes whose faces disagree in orientation across a flippable edge take the element-handle loop
// below, with the same queue discipline.

#include "geometrycentral/surface/simple_idt.h"

#include "operators/intrinsic_length_checks.h"
#include "operators/kernels/intrinsic_delaunay_flips.h"
#include "utilities/fresh_buffer.h"
#include "utilities/parallel_for.h"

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
    const double flippedLength = diamondFlippedLengthIfNotDelaunay(d, test, eps);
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

uint32_t narrow(size_t i) { return i == INVALID_IND ? ImplicitTwinTopology::kNone : static_cast<uint32_t>(i); }

} // namespace

size_t flipToDelaunay(SurfaceMesh& mesh, EdgeData<double>& edgeLengths, FlipType flipType, double delaunayEPS) {
  const char* call = "flipToDelaunay";
  if (std::isnan(delaunayEPS)) throw std::invalid_argument(std::string(call) + ": delaunayEPS is NaN");
  checkEdgeLengths(call, mesh, edgeLengths);
  const DelaunayTest test = delaunayTestOf(flipType);
  const size_t nHalfedges = mesh.halfedgeIndexSize(), nEdges = mesh.edgeIndexSize();
  if (nHalfedges >= ImplicitTwinTopology::kNone || nEdges >= ImplicitTwinTopology::kNone) {
    throw std::runtime_error(std::string(call) + ": the mesh has too many halfedges for 32-bit indices");
  }

  // 32-bit copies of the connectivity over the raw index space (dead slots are never flipped).
  const size_t* rawNext = mesh.rawHalfedgeNext().data();
  const size_t* rawTail = mesh.rawHalfedgeVertex().data();
  std::vector<uint32_t> flipped;
  size_t nFlips = 0;
  double* lengths = edgeLengths.raw().data();
  if (mesh.usesImplicitTwin()) {
    // twin = h ^ 1, so every live halfedge is below 2 × nEdges. One pass over the edges copies both
    // halfedges and marks the edges never flipped: boundary (an exterior halfedge) and dead slots.
    if (nHalfedges != 2 * nEdges) {
      throw std::logic_error(std::string(call) + ": a manifold mesh with " + std::to_string(nHalfedges) +
                             " halfedge slots for " + std::to_string(nEdges) + " edge slots");
    }
    FreshBuffer<uint32_t> next = allocateFresh<uint32_t>(2 * nEdges), tail = allocateFresh<uint32_t>(2 * nEdges);
    FreshBuffer<char> fixed = allocateFresh<char>(nEdges);
    MESHQ_PARALLEL_FOR(nEdges)
    for (size_t e = 0; e < nEdges; e++) {
      const size_t h = 2 * e;
      next[h] = narrow(rawNext[h]);
      next[h + 1] = narrow(rawNext[h + 1]);
      tail[h] = narrow(rawTail[h]);
      tail[h + 1] = narrow(rawTail[h + 1]);
      fixed[e] = rawNext[h] == INVALID_IND; // a dead slot
    }
    // Boundary edges stay: the edges of the exterior halfedges, found by walking the boundary loops
    // (fewer than the faces' halfedges, whose face array need not be read).
    for (BoundaryLoop loop : mesh.boundaryLoops()) {
      for (Halfedge h : loop.adjacentHalfedges()) fixed[h.edge().getIndex()] = 1;
    }
    ImplicitTwinTopology topology{next.get(), tail.get(), fixed.get()};
    nFlips = flipToDelaunayArrays(topology, lengths, nEdges, test, delaunayEPS, &flipped);
  } else {
    // The mesh's own edge and sibling arrays. The kernel's rotation assumes agreeing faces: a
    // two-halfedge edge whose halfedges leave the same vertex (and is no loop) sends the mesh to
    // the element-handle loop. The same pass makes the 32-bit copies.
    const size_t* rawSibling = mesh.rawHalfedgeSibling().data();
    FreshBuffer<uint32_t> next = allocateFresh<uint32_t>(nHalfedges), tail = allocateFresh<uint32_t>(nHalfedges);
    bool disagreeing = false;
#pragma omp parallel for schedule(static) reduction(|| : disagreeing) if (nHalfedges >= kMinParallelIterations)
    for (size_t h = 0; h < nHalfedges; h++) {
      next[h] = narrow(rawNext[h]);
      tail[h] = narrow(rawTail[h]);
      if (rawNext[h] == INVALID_IND) continue;
      const size_t s = rawSibling[h];
      if (s == h || rawSibling[s] != h) continue;
      if (rawTail[s] == rawTail[h] && rawTail[rawNext[h]] != rawTail[h]) disagreeing = true;
    }
    if (disagreeing) return flipWithHandles(mesh, edgeLengths, test, delaunayEPS);
    SiblingTopology topology{next.get(), tail.get(), mesh.rawHalfedgeEdge().data(), rawSibling,
                             mesh.rawEdgeHalfedge().data()};
    nFlips = flipToDelaunayArrays(topology, lengths, nEdges, test, delaunayEPS, &flipped);
  }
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
