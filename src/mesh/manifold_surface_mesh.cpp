// ManifoldSurfaceMesh construction: sides are glued to their reverse sides found through a
// per-vertex counting sort (no hash maps), then edges, exterior halfedges and boundary loops are
// laid out and every manifold condition is checked, with a diagnosis naming the elements.

#include "geometrycentral/surface/manifold_surface_mesh.h"

#include "mesh/fresh_arrays.h"
#include "mesh/index_grouping.h"
#include "mesh/polygon_source.h"
#include "utilities/parallel_for.h"

#include <algorithm>
#include <deque>

namespace geometrycentral {
namespace surface {

namespace {

// Sides numbered face by face: side s of face f runs from poly[s] to poly[s + 1].
struct SideTable {
  std::vector<size_t> tail, tip;
  std::vector<size_t> faceOffset; // nFaces + 1

  // The face of side s (only error diagnoses ask, so a search rather than another array).
  size_t faceOf(size_t s) const {
    return static_cast<size_t>(std::upper_bound(faceOffset.begin(), faceOffset.end(), s) - faceOffset.begin()) - 1;
  }
};

template <typename Polygons>
SideTable makeSideTable(const Polygons& polygons) {
  SideTable t;
  t.faceOffset.resize(polygons.size() + 1, 0);
  for (size_t f = 0; f < polygons.size(); f++) t.faceOffset[f + 1] = t.faceOffset[f] + polygons.degree(f);
  size_t nS = t.faceOffset.back();
  t.tail.resize(nS);
  t.tip.resize(nS);
  for (size_t f = 0; f < polygons.size(); f++) {
    const size_t degree = polygons.degree(f);
    const auto* poly = polygons.corners(f);
    for (size_t i = 0; i < degree; i++) {
      size_t s = t.faceOffset[f] + i;
      t.tail[s] = poly[i];
      t.tip[s] = poly[(i + 1) % degree];
    }
  }
  return t;
}

std::string faceList(const std::vector<size_t>& faces) {
  std::string out;
  for (size_t i = 0; i < faces.size(); i++) out += (i ? ", " : "") + std::to_string(faces[i]);
  return out;
}

// Sides with tail a and tip b, found in a's group (sorted by tip).
std::pair<size_t, size_t> sidesFromTo(const detail::IndexGroups& byTail, const SideTable& sides, size_t a, size_t b) {
  const size_t *first = byTail.first(a), *last = byTail.last(a);
  auto lo = std::lower_bound(first, last, b, [&](size_t s, size_t v) { return sides.tip[s] < v; });
  auto hi = std::upper_bound(lo, last, b, [&](size_t v, size_t s) { return v < sides.tip[s]; });
  return {static_cast<size_t>(lo - byTail.items.get()), static_cast<size_t>(hi - byTail.items.get())};
}

// Side s's edge is shared by three or more faces.
[[noreturn]] void throwNonManifoldEdge(const SideTable& sides, const detail::IndexGroups& byTail, size_t s) {
  size_t a = sides.tail[s], b = sides.tip[s];
  std::vector<size_t> faces;
  for (auto range : {sidesFromTo(byTail, sides, a, b), sidesFromTo(byTail, sides, b, a)}) {
    for (size_t k = range.first; k < range.second; k++) faces.push_back(sides.faceOf(byTail.items[k]));
  }
  std::sort(faces.begin(), faces.end());
  throw std::runtime_error("non-manifold edge between vertices " + std::to_string(std::min(a, b)) + " and " +
                           std::to_string(std::max(a, b)) + ": it is shared by " + std::to_string(faces.size()) +
                           " faces (" + faceList(faces) + "), a manifold edge has at most 2");
}

// Called when some directed side occurs twice but no edge has three faces: decide between faces
// that are merely flipped (orientable) and a non-orientable surface, by propagating orientations.
[[noreturn]] void throwOrientationProblem(const SideTable& sides, const detail::IndexGroups& byTail, size_t nFaces,
                                          size_t exampleSide) {
  std::vector<int> flip(nFaces, -1);
  std::vector<size_t> flipped;
  for (size_t seed = 0; seed < nFaces; seed++) {
    if (flip[seed] != -1) continue;
    std::vector<size_t> component{seed}, componentFlipped;
    flip[seed] = 0;
    std::deque<size_t> queue{seed};
    while (!queue.empty()) {
      size_t f = queue.front();
      queue.pop_front();
      for (size_t s = sides.faceOffset[f]; s < sides.faceOffset[f + 1]; s++) {
        size_t a = sides.tail[s], b = sides.tip[s];
        // Same direction: the neighbour must be flipped relative to f; opposite: same state.
        for (int relation = 1; relation >= 0; relation--) {
          auto range = relation ? sidesFromTo(byTail, sides, a, b) : sidesFromTo(byTail, sides, b, a);
          for (size_t k = range.first; k < range.second; k++) {
            size_t g = sides.faceOf(byTail.items[k]);
            if (g == f) continue;
            int want = flip[f] ^ relation;
            if (flip[g] == -1) {
              flip[g] = want;
              component.push_back(g);
              queue.push_back(g);
            } else if (flip[g] != want) {
              throw std::runtime_error("the surface is not orientable (like a Möbius strip): faces " +
                                       std::to_string(f) + " and " + std::to_string(g) + " meet at edge (" +
                                       std::to_string(a) + ", " + std::to_string(b) +
                                       ") and no choice of face orientations is consistent around it; a "
                                       "ManifoldSurfaceMesh must be oriented, use SurfaceMesh instead");
            }
          }
        }
      }
    }
    for (size_t f : component) {
      if (flip[f] == 1) componentFlipped.push_back(f);
    }
    if (2 * componentFlipped.size() > component.size()) { // flip the smaller set
      componentFlipped.clear();
      for (size_t f : component) {
        if (flip[f] == 0) componentFlipped.push_back(f);
      }
    }
    flipped.insert(flipped.end(), componentFlipped.begin(), componentFlipped.end());
  }
  std::sort(flipped.begin(), flipped.end());
  size_t nShown = std::min<size_t>(flipped.size(), 10);
  std::vector<size_t> shown(flipped.begin(), flipped.begin() + nShown);
  auto dup = sidesFromTo(byTail, sides, sides.tail[exampleSide], sides.tip[exampleSide]);
  std::vector<size_t> dupFaces;
  for (size_t k = dup.first; k < dup.second; k++) dupFaces.push_back(sides.faceOf(byTail.items[k]));
  throw std::runtime_error("inconsistent face orientation: faces " + faceList(dupFaces) + " all traverse edge " +
                           std::to_string(sides.tail[exampleSide]) + " -> " + std::to_string(sides.tip[exampleSide]) +
                           " in the same direction; flipping face" + (flipped.size() > 1 ? "s " : " ") +
                           faceList(shown) + (flipped.size() > nShown ? ", ..." : "") + " (" +
                           std::to_string(flipped.size()) +
                           " in all) would orient the mesh consistently (SimplePolygonMesh::consistentlyOrientFaces)");
}

} // namespace

ManifoldSurfaceMesh::ManifoldSurfaceMesh() : SurfaceMesh(true) {}

namespace {

// twinSide of every side: its reverse side, INVALID_IND on the boundary; throws on a non-manifold
// edge or inconsistent orientation. The side tables live only here, so they are freed before the
// mesh arrays are built.
template <typename Polygons>
std::vector<size_t> glueReverseSides(const Polygons& polygons, size_t nV) {
  SideTable sides = makeSideTable(polygons);
  const size_t nS = sides.tail.size();

  // Sides grouped by tail vertex and sorted by tip, so the reverse of a->b is a binary search in b's group.
  detail::IndexGroups byTail = detail::groupByKey(nS, nV, [&](size_t s) { return sides.tail[s]; });
  MESHQ_PARALLEL_FOR(nV)
  for (size_t v = 0; v < nV; v++) {
    std::sort(byTail.first(v), byTail.last(v), [&](size_t a, size_t b) {
      return sides.tip[a] != sides.tip[b] ? sides.tip[a] < sides.tip[b] : a < b;
    });
  }

  // In parallel every side only notes whether it is a problem; the first problem side in side order
  // is diagnosed afterwards, so the error does not depend on the thread count. A non-manifold edge
  // anywhere takes precedence over an orientation problem.
  std::vector<size_t> twinSide(nS, INVALID_IND);
  size_t nonManifoldSide = INVALID_IND, orientationProblemSide = INVALID_IND;
#pragma omp parallel for schedule(dynamic, kParallelChunk) \
    reduction(min : nonManifoldSide, orientationProblemSide) if (nS >= kMinParallelIterations)
  for (size_t s = 0; s < nS; s++) {
    size_t a = sides.tail[s], b = sides.tip[s];
    auto forward = sidesFromTo(byTail, sides, a, b);
    auto backward = sidesFromTo(byTail, sides, b, a);
    size_t nForward = forward.second - forward.first, nBackward = backward.second - backward.first;
    if (nForward + nBackward > 2) {
      nonManifoldSide = std::min(nonManifoldSide, s);
    } else if (nForward > 1) {
      orientationProblemSide = std::min(orientationProblemSide, s);
    } else if (nBackward == 1) {
      twinSide[s] = byTail.items[backward.first];
    }
  }
  if (nonManifoldSide != INVALID_IND) throwNonManifoldEdge(sides, byTail, nonManifoldSide);
  if (orientationProblemSide != INVALID_IND) {
    throwOrientationProblem(sides, byTail, polygons.size(), orientationProblemSide);
  }
  return twinSide;
}

} // namespace

ManifoldSurfaceMesh::ManifoldSurfaceMesh(const std::vector<std::vector<size_t>>& polygons,
                                         const std::vector<std::vector<std::tuple<size_t, size_t>>>& twins)
    : SurfaceMesh(true) {
  const detail::NestedPolygons source{polygons};
  const size_t nV = detail::validatePolygons(source);
  SideTable sides = makeSideTable(source);
  if (twins.size() != polygons.size()) {
    throw std::runtime_error("ManifoldSurfaceMesh: twins lists " + std::to_string(twins.size()) + " faces, polygons " +
                             std::to_string(polygons.size()));
  }
  std::vector<size_t> twinSide(sides.tail.size(), INVALID_IND);
  for (size_t f = 0; f < polygons.size(); f++) {
    if (twins[f].size() != polygons[f].size()) {
      throw std::runtime_error("ManifoldSurfaceMesh: twins of face " + std::to_string(f) + " list " +
                               std::to_string(twins[f].size()) + " sides, the face has " +
                               std::to_string(polygons[f].size()));
    }
    for (size_t i = 0; i < twins[f].size(); i++) {
      size_t g = std::get<0>(twins[f][i]), r = std::get<1>(twins[f][i]);
      std::string where = "face " + std::to_string(f) + " side " + std::to_string(i);
      if (g == INVALID_IND && r == INVALID_IND) continue;
      if (g >= polygons.size() || r >= polygons[g].size()) {
        throw std::runtime_error("ManifoldSurfaceMesh: " + where + " is glued to a side that does not exist");
      }
      if (std::get<0>(twins[g][r]) != f || std::get<1>(twins[g][r]) != i) {
        throw std::runtime_error("ManifoldSurfaceMesh: " + where + " is glued to face " + std::to_string(g) + " side " +
                                 std::to_string(r) + ", which is not glued back to it");
      }
      size_t s = sides.faceOffset[f] + i, t = sides.faceOffset[g] + r;
      if (s == t || sides.tail[s] != sides.tip[t] || sides.tip[s] != sides.tail[t]) {
        throw std::runtime_error("ManifoldSurfaceMesh: " + where +
                                 " is glued to a side that does not join the same vertices in the opposite direction");
      }
      twinSide[s] = t;
    }
  }
  buildFromTwinSides(source, nV, std::move(twinSide));
}

template <typename Polygons>
void ManifoldSurfaceMesh::buildFromTwinSides(const Polygons& polygons, size_t nV, std::vector<size_t> twinSide) {
  const size_t nF = polygons.size();
  const size_t nS = twinSide.size();

  // Edges in order of first encounter: a side whose twin came earlier takes the odd halfedge.
  // Computed in place: when side s is reached, every earlier slot already holds its halfedge.
  std::vector<size_t>& sideHalfedge = twinSide;
  size_t nE = 0;
  for (size_t s = 0; s < nS; s++) {
    size_t t = twinSide[s];
    sideHalfedge[s] = (t != INVALID_IND && t < s) ? (sideHalfedge[t] ^ 1) : 2 * nE++;
  }
  const size_t nH = 2 * nE;
  fillFresh(heNextArr, nH, INVALID_IND);
  fillFresh(heVertexArr, nH);
  fillFresh(heFaceArr, nH, INVALID_IND);
  fHalfedgeArr.resize(nF);
  for (size_t f = 0, s = 0; f < nF; f++) {
    const size_t degree = polygons.degree(f);
    const auto* poly = polygons.corners(f);
    fHalfedgeArr[f] = sideHalfedge[s];
    for (size_t i = 0; i < degree; i++) {
      size_t h = sideHalfedge[s + i];
      heVertexArr[h] = poly[i];
      heNextArr[h] = sideHalfedge[s + (i + 1) % degree];
      heFaceArr[h] = f;
    }
    s += degree;
  }

  // Exterior halfedges: each runs opposite to its interior twin; its next() is the exterior
  // halfedge leaving its tip, which must be unique for the boundary to be manifold.
  std::vector<size_t> exteriorOut(nV, INVALID_IND), exteriorIn(nV, INVALID_IND);
  for (size_t e = 0; e < nE; e++) {
    size_t x = 2 * e + 1;
    if (heNextArr[x] != INVALID_IND) continue;
    size_t tail = heVertexArr[heNextArr[2 * e]], tip = heVertexArr[2 * e];
    heVertexArr[x] = tail;
    for (auto [list, v] : {std::make_pair(&exteriorOut, tail), std::make_pair(&exteriorIn, tip)}) {
      if ((*list)[v] != INVALID_IND) {
        throw std::runtime_error("non-manifold vertex " + std::to_string(v) +
                                 " (a bowtie): the boundary passes through it more than once, so separate fans of "
                                 "faces touch there");
      }
      (*list)[v] = x;
    }
  }
  for (size_t e = 0; e < nE; e++) {
    size_t x = 2 * e + 1;
    if (heFaceArr[x] != INVALID_IND) continue;
    heNextArr[x] = exteriorOut[heVertexArr[2 * e]];
    if (heNextArr[x] == INVALID_IND) {
      throw std::runtime_error("non-manifold vertex " + std::to_string(heVertexArr[2 * e]) +
                               ": the boundary enters it but does not leave it");
    }
  }

  // Boundary loops, found by scanning halfedges in index order. They occupy the back of the face
  // array: the k-th loop found takes face slot nF + k, hence BoundaryLoop index nBL − 1 − k (as in
  // the reference).
  std::vector<size_t> loopStart;
  for (size_t h = 1; h < nH; h += 2) {
    if (heFaceArr[h] != INVALID_IND) continue;
    size_t g = h;
    do {
      heFaceArr[g] = nF + loopStart.size();
      g = heNextArr[g];
    } while (g != h);
    loopStart.push_back(h);
  }
  const size_t nBL = loopStart.size();
  fHalfedgeArr.resize(nF + nBL);
  for (size_t k = 0; k < nBL; k++) fHalfedgeArr[nF + k] = loopStart[k];

  // v.halfedge(): the outgoing halfedge at v's last corner; boundary vertices take the interior
  // halfedge leaving them along the boundary.
  vHalfedgeArr.assign(nV, INVALID_IND);
  std::vector<size_t> nOutgoing(nV, 0);
  for (size_t s = 0; s < nS; s++) {
    size_t h = sideHalfedge[s];
    vHalfedgeArr[heVertexArr[h]] = h;
    nOutgoing[heVertexArr[h]]++;
  }
  for (size_t v = 0; v < nV; v++) {
    if (exteriorIn[v] != INVALID_IND) {
      vHalfedgeArr[v] = exteriorIn[v] ^ 1;
      nOutgoing[v]++;
    }
  }

  // One fan per vertex: the twin().next() walk from v.halfedge() must meet every outgoing halfedge.
  // The first failing vertex is reported, whatever the thread count.
  size_t severalFans = INVALID_IND;
#pragma omp parallel for schedule(dynamic, kParallelChunk) reduction(min : severalFans) \
    if (nV >= kMinParallelIterations)
  for (size_t v = 0; v < nV; v++) {
    size_t start = vHalfedgeArr[v], h = start, count = 0;
    do {
      count++;
      h = heNextArr[h ^ 1];
    } while (h != start && count <= nOutgoing[v]);
    if (count != nOutgoing[v]) severalFans = std::min(severalFans, v);
  }
  if (severalFans != INVALID_IND) {
    throw std::runtime_error("non-manifold vertex " + std::to_string(severalFans) +
                             " (an hourglass / bowtie): its faces form more than one fan");
  }

  nHalfedgesCount = nH;
  nInteriorHalfedgesCount = nS;
  nVerticesCount = nV;
  nEdgesCount = nE;
  nFacesCount = nF;
  nBoundaryLoopsCount = nBL;
  setFillCountsToCounts();
}

ManifoldSurfaceMesh::ManifoldSurfaceMesh(const std::vector<std::vector<size_t>>& polygons) : SurfaceMesh(true) {
  const detail::NestedPolygons source{polygons};
  const size_t nV = detail::validatePolygons(source);
  buildFromTwinSides(source, nV, glueReverseSides(source, nV));
}

ManifoldSurfaceMesh::ManifoldSurfaceMesh(const FlatPolygons& polygons) : SurfaceMesh(true) {
  const size_t nV = detail::validatePolygons(polygons);
  buildFromTwinSides(polygons, nV, glueReverseSides(polygons, nV));
}

std::unique_ptr<ManifoldSurfaceMesh> ManifoldSurfaceMesh::copy() const {
  std::unique_ptr<ManifoldSurfaceMesh> out(new ManifoldSurfaceMesh());
  copyArraysTo(*out);
  return out;
}

std::unique_ptr<SurfaceMesh> ManifoldSurfaceMesh::copyToSurfaceMesh() const { return copy(); }

VertexData<Vertex> ManifoldSurfaceMesh::separateNonmanifoldVertices() {
  VertexData<Vertex> parents(*this);
  for (Vertex v : vertices()) parents[v] = v;
  return parents;
}

} // namespace surface
} // namespace geometrycentral
