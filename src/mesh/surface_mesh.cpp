// SurfaceMesh: construction of general meshes, topological queries, copies and validation.

#include "geometrycentral/surface/manifold_surface_mesh.h"
#include "geometrycentral/surface/surface_mesh.h"

#include "mesh/block_scan.h"
#include "mesh/disjoint_sets.h"
#include "mesh/fresh_arrays.h"
#include "mesh/index_grouping.h"
#include "mesh/mesh_view.h"
#include "mesh/polygon_source.h"
#include "mesh/vertex_boundary_flags.h"
#include "utilities/parallel_for.h"
#include "utilities/short_sort.h"

#include <algorithm>
#include <cstdint>
#include <iostream>
#include <numeric>
#include <sstream>

namespace geometrycentral {
namespace surface {

SurfaceMesh::SurfaceMesh(bool useImplicitTwin) : useImplicitTwinFlag(useImplicitTwin) {}

SurfaceMesh::SurfaceMesh(const std::vector<std::vector<size_t>>& polygons,
                         const std::vector<std::vector<std::tuple<size_t, size_t>>>& twins)
    : SurfaceMesh(polygons) {
  if (!twins.empty()) {
    throw std::runtime_error("SurfaceMesh(polygons, twins): explicit twins are not implemented for general meshes");
  }
}

namespace {

// A corner seen from its vertex v: the halfedge leaving v and the one arriving at v in its face,
// with their other endpoints. Recorded per vertex, so that the vertex's lists and edges are built
// from consecutive memory; 32-bit indices halve the records (72 MB on a 1.5M-face mesh).
struct CornerRecord {
  uint32_t out, outTip;
  uint32_t in, inTail;
};
constexpr size_t kMaxRecordIndex = UINT32_MAX;

// Links map(*first), ..., map(*(last - 1)) into a circular list through next[]: each points to the
// following one, the last back to the first.
template <typename Map>
void linkCircularList(const CornerRecord* first, const CornerRecord* last, Map map, std::vector<size_t>& next) {
  for (const CornerRecord* c = first; c + 1 != last; ++c) next[map(*c)] = map(*(c + 1));
  next[map(*(last - 1))] = map(*first);
}

// A halfedge between vertex v and a higher vertex; ordered by that vertex, then by index.
struct EdgeSide {
  size_t high, he;
  bool leavesLow; // runs from v to `high`
  bool operator<(const EdgeSide& o) const { return high != o.high ? high < o.high : he < o.he; }
};

// Writes the halfedges between v and higher vertices, from v's corners, to `sides` (room for two
// per corner), sorted; returns the end of what it wrote.
EdgeSide* collectEdgeSides(size_t v, const CornerRecord* first, const CornerRecord* last, EdgeSide* sides) {
  EdgeSide* end = sides;
  for (const CornerRecord* c = first; c != last; ++c) {
    if (c->outTip > v) *end++ = {c->outTip, c->out, true};
    if (c->inTail > v) *end++ = {c->inTail, c->in, false};
  }
  sortShort(sides, end);
  return end;
}

// Makes every run of sorted edge sides with the same higher endpoint one edge: its first halfedge
// h0 is the edge's halfedge (stored in heEdge for now), and the sibling cycle is h0 -> hn -> ... ->
// h1 -> h0 (each later halfedge is inserted right after h0, as in the reference). Hence a halfedge
// is the first of its edge exactly when its sibling is not below it.
void linkEdgeGroups(const EdgeSide* first, const EdgeSide* last, std::vector<size_t>& heEdge,
                    std::vector<size_t>& heSibling, std::vector<char>& heOrient) {
  for (const EdgeSide* groupStart = first; groupStart != last;) {
    const EdgeSide* groupEnd = groupStart;
    while (groupEnd != last && groupEnd->high == groupStart->high) ++groupEnd;
    for (const EdgeSide* side = groupStart; side != groupEnd; ++side) {
      heEdge[side->he] = groupStart->he;
      heSibling[side->he] = (side == groupStart ? groupEnd - 1 : side - 1)->he;
      heOrient[side->he] = side->leavesLow == groupStart->leavesLow;
    }
    groupStart = groupEnd;
  }
}

} // namespace

template <typename Polygons>
void SurfaceMesh::buildGeneral(const Polygons& polygons) {
  const size_t nV = detail::validatePolygons(polygons);
  const size_t nF = polygons.size();

  // Halfedges face by face, side by side: the halfedge of side s of face f is fHalfedge(f) + s.
  const detail::BlockScan faceStart(nF, [&](size_t f) { return polygons.degree(f); });
  const size_t nH = faceStart.total();
  if (nH > kMaxRecordIndex || nV > kMaxRecordIndex) {
    throw std::runtime_error("SurfaceMesh: " + std::to_string(nH) + " halfedges and " + std::to_string(nV) +
                             " vertices; at most 4294967295 of each are supported");
  }
  fillConcurrently(nH >= kMinParallelIterations,
                   {[&] { fillFresh(heNextArr, nH); }, [&] { fillFresh(heVertexArr, nH); },
                    [&] { fillFresh(heFaceArr, nH); }, [&] { fillFresh(heVertOutNextArr, nH); },
                    [&] { fillFresh(heVertInNextArr, nH); }, [&] { fillFresh(heEdgeArr, nH); },
                    [&] { fillFresh(heSiblingArr, nH); }, [&] { fillFresh(fHalfedgeArr, nF); },
                    [&] { fillFresh(vHeOutStartArr, nV); }, [&] { fillFresh(vHeInStartArr, nV); },
                    [&] { fillFresh(vHalfedgeArr, nV); }, [&] { fillFresh(heOrientArr, nH); }});
  faceStart.forEach([&](size_t f, size_t h) {
    const size_t degree = polygons.degree(f);
    const auto* poly = polygons.corners(f);
    fHalfedgeArr[f] = h;
    for (size_t s = 0; s < degree; s++) {
      heVertexArr[h + s] = poly[s];
      heFaceArr[h + s] = f;
      heNextArr[h + s] = h + (s + 1) % degree;
    }
  });

  // The corners at each vertex, in the order of their outgoing halfedges (a vertex has at least one:
  // every vertex is referenced). The arriving halfedges are then in index order too: faces own
  // increasing ranges of halfedges and pass through a vertex at most once.
  auto cornerAtTail = [&](size_t he) {
    const size_t f = heFaceArr[he];
    const size_t in = he != fHalfedgeArr[f] ? he - 1 : (f + 1 < nF ? fHalfedgeArr[f + 1] : nH) - 1;
    return CornerRecord{uint32_t(he), uint32_t(heVertexArr[heNextArr[he]]), uint32_t(in), uint32_t(heVertexArr[in])};
  };
  const detail::Groups<CornerRecord> corners =
      detail::groupItemsByKey(nH, nV, [&](size_t he) { return heVertexArr[he]; }, cornerAtTail);

  // Per vertex: the circular outgoing and incoming lists, in halfedge index order (v.halfedge() is
  // the last outgoing halfedge, the one at v's last corner in input order), and the edges to
  // higher vertices, each a group of the halfedges between the two, in index order.
#pragma omp parallel if (nV >= kMinParallelIterations)
  {
    std::vector<EdgeSide> sides; // scratch, two per corner
    MESHQ_OMP_FOR_CHUNKS
    for (size_t v = 0; v < nV; v++) {
      const CornerRecord *first = corners.first(v), *last = corners.last(v);
      if (sides.size() < 2 * size_t(last - first)) sides.resize(2 * size_t(last - first));
      linkCircularList(first, last, [](const CornerRecord& c) { return c.out; }, heVertOutNextArr);
      linkCircularList(first, last, [](const CornerRecord& c) { return c.in; }, heVertInNextArr);
      vHeOutStartArr[v] = first->out;
      vHeInStartArr[v] = first->in;
      vHalfedgeArr[v] = (last - 1)->out;
      linkEdgeGroups(sides.data(), collectEdgeSides(v, first, last, sides.data()), heEdgeArr, heSiblingArr,
                     heOrientArr);
    }
  }

  // Edges are numbered in the order of their first halfedge.
  auto isEdgeHalfedge = [&](size_t he) { return heSiblingArr[he] >= he; };
  const detail::BlockScan edgeIndex(nH, [&](size_t he) { return size_t(isEdgeHalfedge(he)); });
  fillFresh(eHalfedgeArr, edgeIndex.total());
  edgeIndex.forEach([&](size_t he, size_t e) {
    if (!isEdgeHalfedge(he)) return;
    eHalfedgeArr[e] = he;
    heEdgeArr[he] = e;
  });
  MESHQ_PARALLEL_FOR(nH)
  for (size_t he = 0; he < nH; he++) {
    if (!isEdgeHalfedge(he)) heEdgeArr[he] = heEdgeArr[heEdgeArr[he]]; // the first halfedge holds its edge index
  }

  nHalfedgesCount = nH;
  nInteriorHalfedgesCount = nH;
  nVerticesCount = nV;
  nEdgesCount = eHalfedgeArr.size();
  nFacesCount = nF;
  setFillCountsToCounts();
}

SurfaceMesh::SurfaceMesh(const std::vector<std::vector<size_t>>& polygons) : useImplicitTwinFlag(false) {
  buildGeneral(detail::NestedPolygons{polygons});
}

SurfaceMesh::SurfaceMesh(const FlatPolygons& polygons) : useImplicitTwinFlag(false) { buildGeneral(polygons); }

SurfaceMesh::~SurfaceMesh() {
  // Detach every container still pointing at this mesh (callbacks erase nothing while we iterate).
  std::list<std::function<void()>> callbacks;
  callbacks.swap(meshDeleteCallbackList);
  for (auto& f : callbacks) f();
}

// ---- Counts and properties

size_t SurfaceMesh::nInteriorVertices() {
  size_t n = 0;
  for (Vertex v : vertices()) n += v.isBoundary() ? 0 : 1;
  return n;
}

bool SurfaceMesh::hasBoundary() {
  for (Edge e : edges()) {
    if (e.isBoundary()) return true;
  }
  return false;
}

bool SurfaceMesh::isTriangular() {
  for (Face f : faces()) {
    if (!f.isTriangle()) return false;
  }
  return true;
}

int SurfaceMesh::eulerCharacteristic() const {
  return static_cast<int>(nVerticesCount) - static_cast<int>(nEdgesCount) + static_cast<int>(nFacesCount) +
         static_cast<int>(nBoundaryLoopsCount);
}

int SurfaceMesh::genus() const {
  SurfaceMesh& self = const_cast<SurfaceMesh&>(*this); // ranges are non-const; nothing is modified
  int nBoundaryCurves = static_cast<int>(nBoundaryLoopsCount);
  if (!useImplicitTwinFlag) {
    // Pieces of the boundary-edge graph stand in for boundary loops.
    DisjointSets sets(vertexIndexSize());
    std::vector<char> onBoundary(vertexIndexSize(), 0);
    for (Edge e : self.edges()) {
      if (!e.isBoundary()) continue;
      size_t a = e.firstVertex().getIndex(), b = e.secondVertex().getIndex();
      onBoundary[a] = onBoundary[b] = 1;
      sets.merge(a, b);
    }
    nBoundaryCurves = 0;
    for (size_t v = 0; v < onBoundary.size(); v++) nBoundaryCurves += (onBoundary[v] && sets.find(v) == v) ? 1 : 0;
  }
  int chiOpen = static_cast<int>(nVerticesCount) - static_cast<int>(nEdgesCount) + static_cast<int>(nFacesCount);
  int nComponents = static_cast<int>(nConnectedComponents());
  return (2 * nComponents - nBoundaryCurves - chiOpen) / 2;
}

size_t SurfaceMesh::nConnectedComponents() const {
  SurfaceMesh& self = const_cast<SurfaceMesh&>(*this);
  DisjointSets sets(vertexIndexSize());
  for (Edge e : self.edges()) sets.merge(e.firstVertex().getIndex(), e.secondVertex().getIndex());
  size_t n = 0;
  for (Vertex v : self.vertices()) n += sets.find(v.getIndex()) == v.getIndex() ? 1 : 0;
  return n;
}

bool SurfaceMesh::isEdgeManifold() {
  for (Edge e : edges()) {
    if (!e.isManifold()) return false;
  }
  return true;
}

bool SurfaceMesh::isManifold() {
  if (!isEdgeManifold()) return false;
  for (Vertex v : vertices()) {
    if (!v.isManifold()) return false;
  }
  return true;
}

bool SurfaceMesh::isOriented() {
  for (Edge e : edges()) {
    if (!e.isManifold() || !e.isOriented()) return false;
  }
  return true;
}

VertexData<bool> SurfaceMesh::getVertexBoundaryStatus() {
  VertexData<bool> out(*this, false);
  for (Vertex v : vertices()) out[v] = v.isBoundary();
  return out;
}
VertexData<bool> SurfaceMesh::getVertexManifoldStatus() {
  VertexData<bool> out(*this, false);
  for (Vertex v : vertices()) out[v] = v.isManifold();
  return out;
}
EdgeData<bool> SurfaceMesh::getEdgeManifoldStatus() {
  EdgeData<bool> out(*this, false);
  for (Edge e : edges()) out[e] = e.isManifold();
  return out;
}
EdgeData<bool> SurfaceMesh::getEdgeOrientedStatus() {
  EdgeData<bool> out(*this, false);
  for (Edge e : edges()) out[e] = e.isManifold() && e.isOriented();
  return out;
}

// ---- Vertex and edge predicates that need more than one array lookup

bool Vertex::isBoundary() const {
  if (mesh->usesImplicitTwin()) return !halfedge().twin().isInterior();
  for (Edge e : adjacentEdges()) {
    if (e.isBoundary()) return true;
  }
  return false;
}

bool Vertex::isManifold() const {
  if (mesh->usesImplicitTwin()) return true;
  for (Edge e : adjacentEdges()) {
    if (!e.isManifold()) return false;
  }
  return mesh->vertexFacesFormOneFan(ind);
}

bool Vertex::isManifoldAndOriented() const {
  if (mesh->usesImplicitTwin()) return true;
  size_t deg = degree();
  Halfedge start = halfedge(), h = start;
  for (size_t i = 0; i < deg; i++) {
    h = h.twin().next();
    if (h.vertex() != *this) return false;
    if (h == start) return i + 1 == deg;
  }
  return false;
}

bool SurfaceMesh::vertexFacesFormOneFan(size_t v) const {
  // Faces around v, joined through the edges incident to v; one fan means one group.
  std::vector<size_t> fanFaces;
  Vertex vert(const_cast<SurfaceMesh*>(this), v);
  for (Face f : vert.adjacentFaces()) fanFaces.push_back(f.getIndex());
  std::sort(fanFaces.begin(), fanFaces.end());
  fanFaces.erase(std::unique(fanFaces.begin(), fanFaces.end()), fanFaces.end());
  auto localIndex = [&](size_t f) {
    return static_cast<size_t>(std::lower_bound(fanFaces.begin(), fanFaces.end(), f) - fanFaces.begin());
  };
  DisjointSets sets(fanFaces.size());
  for (Edge e : vert.adjacentEdges()) {
    size_t firstFace = INVALID_IND;
    for (Face f : e.adjacentFaces()) {
      if (firstFace == INVALID_IND) {
        firstFace = localIndex(f.getIndex());
      } else {
        sets.merge(firstFace, localIndex(f.getIndex()));
      }
    }
  }
  size_t nGroups = 0;
  for (size_t i = 0; i < fanFaces.size(); i++) nGroups += sets.find(i) == i ? 1 : 0;
  return nGroups <= 1;
}

std::array<Halfedge, 4> Edge::diamondBoundary() const {
  Halfedge h = halfedge();
  Halfedge s = h.sibling();
  GC_SAFETY_ASSERT(!isBoundary(), "diamondBoundary: edge is on the boundary");
  GC_SAFETY_ASSERT(s.sibling() == h && s != h, "diamondBoundary: edge is not manifold");
  GC_SAFETY_ASSERT(h.face().isTriangle() && s.face().isTriangle(), "diamondBoundary: faces must be triangular");
  return {{h.next(), h.next().next(), s.next(), s.next().next()}};
}

// ---- Indices

namespace {
// A compressed mesh numbers its live elements densely in raw order, so the dense index of element
// i is i: one write pass, no liveness test.
template <typename E>
MeshData<E, size_t> rawOrderIndices(SurfaceMesh& mesh) {
  MeshData<E, size_t> out(mesh, typename MeshData<E, size_t>::Uninitialized{});
  size_t* index = out.raw().data();
  const size_t n = out.raw().size();
  MESHQ_PARALLEL_FOR(n)
  for (size_t i = 0; i < n; i++) index[i] = i;
  return out;
}

// Dense indices of the raw slots for which `counted(i)` holds, INVALID_IND elsewhere.
template <typename E, typename Predicate>
MeshData<E, size_t> indicesWhere(SurfaceMesh& mesh, Predicate counted) {
  MeshData<E, size_t> out(mesh, typename MeshData<E, size_t>::Uninitialized{});
  size_t* index = out.raw().data();
  size_t next = 0;
  for (Eigen::Index i = 0; i < out.raw().size(); i++) index[i] = counted(size_t(i)) ? next++ : INVALID_IND;
  return out;
}

// Dense indices of the live elements of kind E, in iteration order.
template <typename E>
MeshData<E, size_t> denseIndices(SurfaceMesh& mesh) {
  if (mesh.isCompressed()) return rawOrderIndices<E>(mesh);
  return indicesWhere<E>(mesh, [&](size_t i) { return i < elementIndexSize<E>(&mesh) && elementIsLive<E>(&mesh, i); });
}
} // namespace

VertexData<size_t> SurfaceMesh::getVertexIndices() { return denseIndices<Vertex>(*this); }
HalfedgeData<size_t> SurfaceMesh::getHalfedgeIndices() { return denseIndices<Halfedge>(*this); }
EdgeData<size_t> SurfaceMesh::getEdgeIndices() { return denseIndices<Edge>(*this); }
FaceData<size_t> SurfaceMesh::getFaceIndices() { return denseIndices<Face>(*this); }
BoundaryLoopData<size_t> SurfaceMesh::getBoundaryLoopIndices() { return denseIndices<BoundaryLoop>(*this); }
// Corners are the interior halfedges.
CornerData<size_t> SurfaceMesh::getCornerIndices() {
  if (isCompressed() && nInteriorHalfedges() == nHalfedgesCapacity()) return rawOrderIndices<Corner>(*this);
  return indicesWhere<Corner>(*this, [&](size_t h) { return h < halfedgeIndexSize() && CornerRangeF::elementOkay(*this, h); });
}
VertexData<size_t> SurfaceMesh::getInteriorVertexIndices() {
  if (!isCompressed()) {
    return indicesWhere<Vertex>(*this, [&](size_t v) {
      return v < vertexIndexSize() && VertexRangeF::elementOkay(*this, v) && !Vertex(this, v).isBoundary();
    });
  }
  const std::vector<char> isBoundary = vertexBoundaryFlags(MeshView(*this));
  return indicesWhere<Vertex>(*this, [&](size_t v) { return !isBoundary[v]; });
}

std::vector<std::vector<size_t>> SurfaceMesh::getFaceVertexList() {
  VertexData<size_t> vInd = getVertexIndices();
  std::vector<std::vector<size_t>> out;
  out.reserve(nFaces());
  for (Face f : faces()) {
    std::vector<size_t> poly;
    for (Vertex v : f.adjacentVertices()) poly.push_back(vInd[v]);
    out.push_back(std::move(poly));
  }
  return out;
}

Edge SurfaceMesh::connectingEdge(Vertex a, Vertex b) {
  for (Halfedge h : a.outgoingHalfedges()) {
    if (h.tipVertex() == b) return h.edge();
  }
  for (Halfedge h : a.incomingHalfedges()) {
    if (h.tailVertex() == b) return h.edge();
  }
  return Edge();
}

void SurfaceMesh::printStatistics() const {
  std::cout << "SurfaceMesh (" << (useImplicitTwinFlag ? "manifold" : "general") << "): " << nVerticesCount
            << " vertices, " << nHalfedgesCount << " halfedges (" << nInteriorHalfedgesCount << " interior), "
            << nEdgesCount << " edges, " << nFacesCount << " faces, " << nBoundaryLoopsCount << " boundary loops"
            << std::endl;
}

// ---- Copies and conversion

void SurfaceMesh::copyArraysTo(SurfaceMesh& target) const {
  target.heNextArr = heNextArr;
  target.heVertexArr = heVertexArr;
  target.heFaceArr = heFaceArr;
  target.heEdgeArr = heEdgeArr;
  target.heSiblingArr = heSiblingArr;
  target.heOrientArr = heOrientArr;
  target.heVertOutNextArr = heVertOutNextArr;
  target.heVertInNextArr = heVertInNextArr;
  target.vHeOutStartArr = vHeOutStartArr;
  target.vHeInStartArr = vHeInStartArr;
  target.eHalfedgeArr = eHalfedgeArr;
  target.vHalfedgeArr = vHalfedgeArr;
  target.fHalfedgeArr = fHalfedgeArr;
  target.useImplicitTwinFlag = useImplicitTwinFlag;
  target.nHalfedgesCount = nHalfedgesCount;
  target.nHalfedgesFillCount = nHalfedgesFillCount;
  target.nInteriorHalfedgesCount = nInteriorHalfedgesCount;
  target.nVerticesCount = nVerticesCount;
  target.nVerticesFillCount = nVerticesFillCount;
  target.nEdgesCount = nEdgesCount;
  target.nEdgesFillCount = nEdgesFillCount;
  target.nEdgesCapacityCount = nEdgesCapacityCount;
  target.nFacesCount = nFacesCount;
  target.nFacesFillCount = nFacesFillCount;
  target.nBoundaryLoopsCount = nBoundaryLoopsCount;
  target.nBoundaryLoopsFillCount = nBoundaryLoopsFillCount;
  target.isCompressedFlag = isCompressedFlag;
}

std::unique_ptr<SurfaceMesh> SurfaceMesh::copy() const { return copyToSurfaceMesh(); }

std::unique_ptr<SurfaceMesh> SurfaceMesh::copyToSurfaceMesh() const {
  std::unique_ptr<SurfaceMesh> out(new SurfaceMesh(false));
  copyArraysTo(*out);
  return out;
}

std::unique_ptr<ManifoldSurfaceMesh> SurfaceMesh::toManifoldMesh() {
  if (!isManifold() || !isOriented()) {
    throw std::runtime_error("toManifoldMesh: the mesh is not " +
                             std::string(!isManifold() ? "manifold" : "consistently oriented"));
  }
  // Side s of face f is the s-th halfedge from f.halfedge() (the order of getFaceVertexList); its
  // glued side is its sibling. Faces are numbered densely (the mesh may have dead slots).
  FaceData<size_t> faceIndex = getFaceIndices();
  HalfedgeData<size_t> sideIndex(*this, INVALID_IND);
  for (Face f : faces()) {
    size_t side = 0;
    for (Halfedge h : f.adjacentHalfedges()) sideIndex[h] = side++;
  }
  std::vector<std::vector<std::tuple<size_t, size_t>>> twins(nFaces());
  for (Face f : faces()) {
    for (Halfedge h : f.adjacentHalfedges()) {
      Halfedge s = h.sibling();
      if (s == h) {
        twins[faceIndex[f]].emplace_back(INVALID_IND, INVALID_IND);
      } else {
        twins[faceIndex[f]].emplace_back(faceIndex[s.face()], sideIndex[s]);
      }
    }
  }
  return std::unique_ptr<ManifoldSurfaceMesh>(new ManifoldSurfaceMesh(getFaceVertexList(), twins));
}

// ---- Validation

void SurfaceMesh::validateConnectivity() {
  auto fail = [](const std::string& msg) { throw std::logic_error("validateConnectivity: " + msg); };
  auto name = [](const std::string& kind, size_t i) { return kind + " " + std::to_string(i); };
  const size_t nHCap = heNextArr.size();

  size_t nLiveHalfedges = 0, nLiveInterior = 0;
  for (Halfedge h : halfedges()) {
    nLiveHalfedges++;
    size_t i = h.getIndex();
    if (heNextArr[i] >= nHCap || h.next().isDead()) fail(name("halfedge", i) + " has an invalid next()");
    if (heVertexArr[i] >= vHalfedgeArr.size() || h.vertex().isDead()) fail(name("halfedge", i) + " has an invalid vertex()");
    if (h.twin().getIndex() >= nHCap || h.twin().isDead()) fail(name("halfedge", i) + " has an invalid twin()");
    if (h.edge().getIndex() >= nEdgesCapacity() || h.edge().isDead()) fail(name("halfedge", i) + " has an invalid edge()");
    if (h.isInterior()) {
      nLiveInterior++;
      if (h.face().getIndex() >= nFacesFillCount || h.face().isDead()) fail(name("halfedge", i) + " has an invalid face()");
    } else if (!h.face().isBoundaryLoop()) {
      fail(name("exterior halfedge", i) + " does not point to a boundary loop");
    }
    if (h.next().face() != h.face()) fail(name("halfedge", i) + ": next() lies in another face");
    // Twin / sibling: the same edge, the same pair of endpoints.
    Halfedge t = h.twin();
    if (t.edge() != h.edge()) fail(name("halfedge", i) + ": twin() is on another edge");
    std::array<size_t, 2> ends{h.tailVertex().getIndex(), h.tipVertex().getIndex()};
    std::array<size_t, 2> tEnds{t.tailVertex().getIndex(), t.tipVertex().getIndex()};
    if (useImplicitTwinFlag) {
      if (t == h || t.twin() != h) fail(name("halfedge", i) + ": twin() is not an involution");
      if (tEnds[0] != ends[1] || tEnds[1] != ends[0]) fail(name("halfedge", i) + ": twin() does not reverse it");
    } else {
      std::sort(ends.begin(), ends.end());
      std::sort(tEnds.begin(), tEnds.end());
      if (ends != tEnds) fail(name("halfedge", i) + ": sibling() joins other vertices");
      if (h.orientation() != (h.vertex() == h.edge().halfedge().vertex()))
        fail(name("halfedge", i) + " has a wrong orientation()");
    }
    // The sibling cycle contains the edge's halfedge.
    bool found = false;
    Halfedge s = h;
    for (size_t k = 0; k <= nHCap; k++) {
      if (s == h.edge().halfedge()) found = true;
      s = s.sibling();
      if (s == h) break;
      if (k == nHCap) fail(name("halfedge", i) + ": sibling cycle does not close");
    }
    if (!found) fail(name("halfedge", i) + ": its edge's halfedge() is not in its sibling cycle");
  }
  if (nLiveHalfedges != nHalfedgesCount) fail("halfedge count mismatch");
  if (nLiveInterior != nInteriorHalfedgesCount) fail("interior halfedge count mismatch");

  size_t nLiveFaces = 0;
  for (Face f : faces()) {
    nLiveFaces++;
    Halfedge h = f.halfedge();
    if (h.getIndex() >= nHCap || h.isDead() || h.face() != f) fail(name("face", f.getIndex()) + ": halfedge() is not in it");
    size_t k = 0;
    Halfedge g = h;
    do {
      if (g.face() != f) fail(name("face", f.getIndex()) + ": its cycle leaves the face");
      g = g.next();
      if (++k > nHCap) fail(name("face", f.getIndex()) + ": next() cycle does not close");
    } while (g != h);
    if (k < 3) fail(name("face", f.getIndex()) + " has fewer than 3 sides");
  }
  if (nLiveFaces != nFacesCount) fail("face count mismatch");

  size_t nLiveEdges = 0;
  for (Edge e : edges()) {
    nLiveEdges++;
    if (e.halfedge().isDead() || e.halfedge().edge() != e) fail(name("edge", e.getIndex()) + ": halfedge() is not on it");
    if (!e.halfedge().isInterior()) fail(name("edge", e.getIndex()) + ": halfedge() is exterior");
  }
  if (nLiveEdges != nEdgesCount) fail("edge count mismatch");

  size_t nLiveVertices = 0;
  for (Vertex v : vertices()) {
    nLiveVertices++;
    Halfedge h = v.halfedge();
    if (h.getIndex() >= nHCap || h.isDead() || h.vertex() != v) fail(name("vertex", v.getIndex()) + ": halfedge() does not leave it");
    if (useImplicitTwinFlag) {
      bool onBoundary = false;
      for (Halfedge g : v.outgoingHalfedges()) onBoundary = onBoundary || !g.isInterior();
      if (!h.isInterior()) fail(name("vertex", v.getIndex()) + ": halfedge() is exterior");
      if (onBoundary && h.twin().isInterior())
        fail(name("boundary vertex", v.getIndex()) + ": halfedge() is not the one along the boundary");
    }
    size_t k = 0;
    for (Halfedge g : v.outgoingHalfedges()) {
      if (g.vertex() != v) fail(name("vertex", v.getIndex()) + ": outgoing walk leaves the vertex");
      if (++k > nHCap) fail(name("vertex", v.getIndex()) + ": outgoing walk does not close");
    }
    k = 0;
    for (Halfedge g : v.incomingHalfedges()) {
      if (g.tipVertex() != v) fail(name("vertex", v.getIndex()) + ": incoming walk does not arrive at the vertex");
      if (++k > nHCap) fail(name("vertex", v.getIndex()) + ": incoming walk does not close");
    }
  }
  if (nLiveVertices != nVerticesCount) fail("vertex count mismatch");
  // Every halfedge is in its tail's outgoing walk exactly once.
  std::vector<size_t> seen(nHCap, 0);
  for (Vertex v : vertices()) {
    for (Halfedge g : v.outgoingHalfedges()) seen[g.getIndex()]++;
  }
  for (Halfedge h : halfedges()) {
    if (seen[h.getIndex()] != 1) fail(name("halfedge", h.getIndex()) + " is not exactly once in its vertex's outgoing walk");
  }
  // Likewise in its tip's incoming walk; on a general mesh both lists run in increasing index
  // order from their start, the smallest member.
  std::fill(seen.begin(), seen.end(), 0);
  for (Vertex v : vertices()) {
    for (Halfedge g : v.incomingHalfedges()) seen[g.getIndex()]++;
  }
  for (Halfedge h : halfedges()) {
    if (seen[h.getIndex()] != 1) fail(name("halfedge", h.getIndex()) + " is not exactly once in its tip's incoming walk");
  }
  if (!useImplicitTwinFlag) {
    for (Vertex v : vertices()) {
      for (const auto& list : {std::make_pair(&vHeOutStartArr, &heVertOutNextArr), std::make_pair(&vHeInStartArr, &heVertInNextArr)}) {
        const std::vector<size_t>& next = *list.second;
        const size_t start = (*list.first)[v.getIndex()];
        if (start >= nHCap || heNextArr[start] == INVALID_IND) fail(name("vertex", v.getIndex()) + ": list start is not a halfedge");
        for (size_t g = start; next[g] != start; g = next[g]) {
          if (next[g] < g) fail(name("vertex", v.getIndex()) + ": list not in increasing halfedge order");
        }
      }
    }
  }
  if (nHalfedgesCount > nHalfedgesFillCount || nHalfedgesFillCount > nHalfedgesCapacity() ||
      nVerticesCount > nVerticesFillCount || nVerticesFillCount > nVerticesCapacity() ||
      nEdgesCount > nEdgesFillCount || nEdgesFillCount > nEdgesCapacity() || nFacesCount > nFacesFillCount ||
      nBoundaryLoopsCount > nBoundaryLoopsFillCount || nFacesFillCount + nBoundaryLoopsFillCount > fHalfedgeArr.size() ||
      (useImplicitTwinFlag && (nEdgesCapacity() * 2 != nHalfedgesCapacity() || nEdgesFillCount * 2 != nHalfedgesFillCount))) {
    fail("counts, fill counts and capacities are inconsistent");
  }
  if (isCompressedFlag && (nHalfedgesCount != nHalfedgesCapacity() || nVerticesCount != nVerticesCapacity() ||
                           nEdgesCount != nEdgesCapacity() || nFacesCount + nBoundaryLoopsCount != fHalfedgeArr.size())) {
    fail("a compressed mesh has buffers larger than its counts");
  }

  size_t nLiveLoops = 0;
  for (BoundaryLoop bl : boundaryLoops()) {
    nLiveLoops++;
    Halfedge h = bl.halfedge();
    size_t k = 0;
    Halfedge g = h;
    do {
      if (g.isInterior() || g.face() != bl.asFace()) fail(name("boundary loop", bl.getIndex()) + " contains a foreign halfedge");
      g = g.next();
      if (++k > nHCap) fail(name("boundary loop", bl.getIndex()) + ": cycle does not close");
    } while (g != h);
  }
  if (nLiveLoops != nBoundaryLoopsCount) fail("boundary loop count mismatch");
}

} // namespace surface
} // namespace geometrycentral

// ---- Printing

namespace gcs = geometrycentral::surface;
namespace std {
std::ostream& operator<<(std::ostream& out, const gcs::Vertex& e) { return out << "v_" << e.getIndex(); }
std::ostream& operator<<(std::ostream& out, const gcs::Halfedge& e) { return out << "he_" << e.getIndex(); }
std::ostream& operator<<(std::ostream& out, const gcs::Corner& e) { return out << "c_" << e.getIndex(); }
std::ostream& operator<<(std::ostream& out, const gcs::Edge& e) { return out << "e_" << e.getIndex(); }
std::ostream& operator<<(std::ostream& out, const gcs::Face& e) { return out << "f_" << e.getIndex(); }
std::ostream& operator<<(std::ostream& out, const gcs::BoundaryLoop& e) { return out << "bl_" << e.getIndex(); }
std::string to_string(const gcs::Vertex& e) { return "v_" + std::to_string(e.getIndex()); }
std::string to_string(const gcs::Halfedge& e) { return "he_" + std::to_string(e.getIndex()); }
std::string to_string(const gcs::Corner& e) { return "c_" + std::to_string(e.getIndex()); }
std::string to_string(const gcs::Edge& e) { return "e_" + std::to_string(e.getIndex()); }
std::string to_string(const gcs::Face& e) { return "f_" + std::to_string(e.getIndex()); }
std::string to_string(const gcs::BoundaryLoop& e) { return "bl_" + std::to_string(e.getIndex()); }
} // namespace std
