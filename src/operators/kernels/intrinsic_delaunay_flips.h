#pragma once
// Intrinsic Delaunay edge flipping over plain arrays: the kernel behind flipToDelaunay and the
// tufted Laplacian (Sharp & Crane, "A Laplacian for Nonmanifold Triangle Meshes", SGP 2020; the
// flip algorithm is Bobenko & Springborn, "A Discrete Laplace–Beltrami Operator for Simplicial
// Surfaces", 2007).
//
// The triangulation is a set of halfedges with next() and tail vertex, grouped into edges by a
// topology object (below) that also names each halfedge's twin. Faces are the next() cycles; every
// face the kernel flips through must be a triangle and consistently oriented with its neighbour
// (the twin runs the other way). Lengths are per edge.
//
// Queue discipline (geometry-central's simple_idt): every edge is queued once in increasing index;
// an edge is popped, flipped if it is not Delaunay, and after a flip the four edges of its diamond
// are queued (if not queued already) in the order next(h), next(next(h)), next(t), next(next(t))
// for h = the edge's halfedge and t its twin, after the flip. With the same numbering and flip
// convention the flips, their order and their count are the reference's.
//
// An edge is flippable when it has a twin (not boundary, not non-manifold), both its faces are
// triangles and neither endpoint has degree 1 (the two halfedges are not in one face); other edges
// are constraints that are never flipped. The flip rotates the edge inside its diamond exactly as
// SurfaceMesh::flip does (h = a -> b in (a, b, c), t in (b, a, d): h becomes c -> d, the faces
// (c, d, b) and (d, c, a)), so a replay of the recorded flips on the mesh reproduces the arrays.

#include "geometry/kernels/triangle_from_lengths.h"
#include "utilities/fresh_buffer.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace geometrycentral {
namespace surface {

// Delaunay test. Euclidean: the cotan weight ½(cot α + cot β) of the edge, from the lengths of its
// two triangles, is < −ε (the angles opposite the edge sum to more than π). Hyperbolic (Penner
// coordinates, the edge-length form of the Delaunay condition for decorated hyperbolic metrics):
// Σ over the two triangles of (−ℓ_e/(ℓ_b ℓ_c) + ℓ_b/(ℓ_c ℓ_e) + ℓ_c/(ℓ_e ℓ_b)) < −ε.
// Degenerate triangles: a zero area gives a cotangent of ±inf (flips when −inf) or NaN (never flips).
enum class DelaunayTest { Euclidean, Hyperbolic };

// The lengths of an edge's diamond: a -> b in (a, b, c), twin in (b, a, d).
struct DiamondLengths {
  double ab, bc, ca, ad, db;
};

// The Delaunay test and the flip together: the length of the flipped edge c–d when the edge is
// not Delaunay, else NaN (so that one isfinite() test says whether to flip). Euclidean: lay the
// diamond out in the plane with a at the origin and b on the positive x-axis, c above and d below:
// x_c = (ℓ_ab² + ℓ_ca² − ℓ_bc²)/(2ℓ_ab), y_c = 2A_abc/ℓ_ab (Kahan's area, accurate for needles),
// likewise for d, and ℓ_cd = |c − d| = hypot((ℓ_ca² − ℓ_bc² − ℓ_ad² + ℓ_db²)/(2ℓ_ab), y_c + y_d); the
// two areas serve both the cotangents and the layout. Hyperbolic: Ptolemy's relation,
// ℓ_cd = (ℓ_bc ℓ_ad + ℓ_ca ℓ_db)/ℓ_ab. A non-finite length (ℓ_ab = 0) also means: do not flip.
inline double diamondFlippedLengthIfNotDelaunay(const DiamondLengths& d, DelaunayTest test, double eps) {
  if (test == DelaunayTest::Hyperbolic) {
    auto term = [](double e, double b, double c) { return -e / (b * c) + b / (c * e) + c / (e * b); };
    if (!(term(d.ab, d.bc, d.ca) + term(d.ab, d.ad, d.db) < -eps)) return NAN;
    return (d.bc * d.ad + d.ca * d.db) / d.ab;
  }
  const double areaA = triangleAreaFromLengths(d.ab, d.bc, d.ca), areaB = triangleAreaFromLengths(d.ab, d.ad, d.db);
  const double weight = halfCotanFromLengths(d.ab, d.bc, d.ca, areaA) + halfCotanFromLengths(d.ab, d.ad, d.db, areaB);
  if (!(weight < -eps)) return NAN;
  const double dx = (d.ca * d.ca - d.bc * d.bc - d.ad * d.ad + d.db * d.db) / (2. * d.ab);
  const double dy = 2. * (areaA + areaB) / d.ab;
  return std::hypot(dx, dy);
}

// Topology with twin(h) = h ^ 1 and edge(h) = h / 2: the tufted cover (closed: fixed = nullptr)
// and a ManifoldSurfaceMesh, whose boundary and dead edges are marked in fixed[e] (never flipped).
struct ImplicitTwinTopology {
  uint32_t* next;
  uint32_t* tail;
  const char* fixed = nullptr;
  static constexpr uint32_t kNone = UINT32_MAX;
  uint32_t edge(uint32_t h) const { return h >> 1; }
  uint32_t edgeHalfedge(uint32_t e) const { return 2 * e; }
  uint32_t twin(uint32_t h) const { return fixed && fixed[h >> 1] ? kNone : h ^ 1; }
};

// Topology of a general SurfaceMesh, read from its own (read-only) edge and sibling arrays, which
// flips do not change: the twin of h is its sibling when the edge has exactly two halfedges, else
// kNone (boundary: h is its own sibling; non-manifold: three or more). Dead edges have no halfedge.
struct SiblingTopology {
  uint32_t* next;
  uint32_t* tail;
  const size_t* edges;
  const size_t* siblings;
  const size_t* edgeHalfedges;
  static constexpr uint32_t kNone = UINT32_MAX;
  uint32_t edge(uint32_t h) const { return static_cast<uint32_t>(edges[h]); }
  uint32_t edgeHalfedge(uint32_t e) const {
    const size_t h = edgeHalfedges[e];
    return h == INVALID_IND ? kNone : static_cast<uint32_t>(h);
  }
  uint32_t twin(uint32_t h) const {
    const size_t s = siblings[h];
    return s == h || siblings[s] != h ? kNone : static_cast<uint32_t>(s);
  }
};

// Flips edges of the triangulation until every flippable edge is Delaunay (see the discipline
// above); returns the number of flips. lengths[e] is updated for every flipped edge; `flipped`, if
// given, receives the flipped edges in order. A flip whose new length is not finite is skipped, as
// in the reference. Terminates: each Euclidean flip of a non-Delaunay edge strictly lowers the
// Dirichlet energy of the piecewise-linear interpolant (Bobenko & Springborn), and ε > 0 keeps
// near-ties from cycling.
template <typename Topology>
size_t flipToDelaunayArrays(Topology& t, double* lengths, size_t nEdges, DelaunayTest test, double eps,
                            std::vector<uint32_t>* flipped = nullptr) {
  const uint32_t none = Topology::kNone;
  // Ring buffer: each edge is in the queue at most once, so nEdges slots suffice.
  FreshBuffer<uint32_t> queue = allocateFresh<uint32_t>(nEdges);
  FreshBuffer<char> inQueue = allocateFresh<char>(nEdges);
  size_t head = 0, count = 0;
  for (size_t e = 0; e < nEdges; e++) {
    const bool live = t.edgeHalfedge(static_cast<uint32_t>(e)) != none;
    inQueue[e] = live;
    if (live) queue[count++] = static_cast<uint32_t>(e);
  }
  auto push = [&](uint32_t e) {
    if (inQueue[e]) return;
    inQueue[e] = 1;
    size_t slot = head + count;
    if (slot >= nEdges) slot -= nEdges;
    queue[slot] = e;
    count++;
  };

  size_t nFlips = 0;
  while (count > 0) {
    const uint32_t e = queue[head];
    head = head + 1 == nEdges ? 0 : head + 1;
    count--;
    inQueue[e] = 0;

    const uint32_t a1 = t.edgeHalfedge(e), b1 = t.twin(a1);
    if (b1 == none) continue;
    const uint32_t a2 = t.next[a1], a3 = t.next[a2];
    const uint32_t b2 = t.next[b1], b3 = t.next[b2];
    if (t.next[a3] != a1 || t.next[b3] != b1) continue; // not between two triangles
    if (a2 == b1 || b2 == a1) continue;                 // an endpoint of degree 1

    const uint32_t ea2 = t.edge(a2), ea3 = t.edge(a3), eb2 = t.edge(b2), eb3 = t.edge(b3);
    const DiamondLengths d{lengths[e], lengths[ea2], lengths[ea3], lengths[eb2], lengths[eb3]};
    const double flippedLength = diamondFlippedLengthIfNotDelaunay(d, test, eps);
    if (!std::isfinite(flippedLength)) continue;

    // (a, b, c) + (b, a, d) -> (c, d, b) through a1, b3, a2 and (d, c, a) through b1, a3, b2.
    const uint32_t c = t.tail[a3], dv = t.tail[b3];
    t.next[a1] = b3;
    t.next[b3] = a2;
    t.next[a2] = a1;
    t.next[b1] = a3;
    t.next[a3] = b2;
    t.next[b2] = b1;
    t.tail[a1] = c;
    t.tail[b1] = dv;
    lengths[e] = flippedLength;
    nFlips++;
    if (flipped) flipped->push_back(e);
    push(eb3);
    push(ea2);
    push(ea3);
    push(eb2);
  }
  return nFlips;
}

} // namespace surface
} // namespace geometrycentral
