// Inline bodies of the element handles, walks and traits (included by surface_mesh.h).
#pragma once

namespace geometrycentral {
namespace surface {

// ---- Halfedge
inline bool Halfedge::isDead() const { return mesh->heNextArr[ind] == INVALID_IND; }
inline Halfedge Halfedge::twin() const {
  return Halfedge(mesh, mesh->useImplicitTwinFlag ? (ind ^ 1) : mesh->heSiblingArr[ind]);
}
inline Halfedge Halfedge::sibling() const { return twin(); }
inline Halfedge Halfedge::next() const { return Halfedge(mesh, mesh->heNextArr[ind]); }
inline Vertex Halfedge::vertex() const { return Vertex(mesh, mesh->heVertexArr[ind]); }
inline Vertex Halfedge::tailVertex() const { return vertex(); }
inline Vertex Halfedge::tipVertex() const { return Vertex(mesh, mesh->heVertexArr[mesh->heNextArr[ind]]); }
inline Edge Halfedge::edge() const { return Edge(mesh, mesh->useImplicitTwinFlag ? (ind / 2) : mesh->heEdgeArr[ind]); }
inline Face Halfedge::face() const { return Face(mesh, mesh->heFaceArr[ind]); }
inline Corner Halfedge::corner() const { return Corner(mesh, ind); }
inline Halfedge Halfedge::nextOutgoingNeighbor() const {
  if (mesh->useImplicitTwinFlag) return twin().next();
  return Halfedge(mesh, mesh->heVertOutNextArr[ind]);
}
inline Halfedge Halfedge::nextIncomingNeighbor() const {
  if (mesh->useImplicitTwinFlag) return next().twin();
  return Halfedge(mesh, mesh->heVertInNextArr[ind]);
}
inline Halfedge Halfedge::prevOrbitFace() const {
  Halfedge h = *this;
  while (true) {
    Halfedge n = h.next();
    if (n == *this) return h;
    h = n;
  }
}
inline Halfedge Halfedge::prevOrbitVertex() const {
  // Among the halfedges arriving at the tail, the one whose next() is this halfedge.
  if (mesh->useImplicitTwinFlag) {
    Halfedge h = twin();
    while (h.next() != *this) h = h.next().twin();
    return h;
  }
  size_t tail = mesh->heVertexArr[ind];
  Halfedge start(mesh, mesh->vHeInStartArr[tail]);
  Halfedge h = start;
  do {
    if (h.next() == *this) return h;
    h = h.nextIncomingNeighbor();
  } while (h != start);
  return prevOrbitFace(); // unreachable on a valid mesh
}
inline bool Halfedge::isInterior() const {
  return !mesh->useImplicitTwinFlag || mesh->heFaceArr[ind] < mesh->nFacesFillCount;
}
inline bool Halfedge::orientation() const {
  return mesh->useImplicitTwinFlag ? (ind % 2 == 0) : (mesh->heOrientArr[ind] != 0);
}

// ---- Corner
inline Halfedge Corner::halfedge() const { return Halfedge(mesh, ind); }
inline Vertex Corner::vertex() const { return halfedge().vertex(); }
inline Face Corner::face() const { return halfedge().face(); }
inline bool Corner::isDead() const { return halfedge().isDead() || !halfedge().isInterior(); }

// ---- Vertex
inline Halfedge Vertex::halfedge() const { return Halfedge(mesh, mesh->vHalfedgeArr[ind]); }
inline Corner Vertex::corner() const { return halfedge().corner(); }
inline bool Vertex::isDead() const { return mesh->vHalfedgeArr[ind] == INVALID_IND; }

// ---- Edge
inline Halfedge Edge::halfedge() const {
  return Halfedge(mesh, mesh->useImplicitTwinFlag ? 2 * ind : mesh->eHalfedgeArr[ind]);
}
inline Vertex Edge::firstVertex() const { return halfedge().tailVertex(); }
inline Vertex Edge::secondVertex() const { return halfedge().tipVertex(); }
inline Vertex Edge::otherVertex(Vertex v) const {
  Halfedge h = halfedge();
  return h.tailVertex() == v ? h.tipVertex() : h.tailVertex();
}
inline std::array<Vertex, 2> Edge::adjacentVertices() const { return {{firstVertex(), secondVertex()}}; }
inline bool Edge::isBoundary() const {
  Halfedge h = halfedge();
  if (mesh->useImplicitTwinFlag) return !h.twin().isInterior();
  return h.sibling() == h;
}
inline bool Edge::isManifold() const {
  if (mesh->useImplicitTwinFlag) return true;
  Halfedge h = halfedge();
  return h.sibling().sibling() == h;
}
inline bool Edge::isOriented() const {
  if (mesh->useImplicitTwinFlag) return true;
  Halfedge h = halfedge();
  Halfedge s = h.sibling();
  if (s == h) return true;
  if (s.sibling() != h) return false;
  return h.orientation() != s.orientation();
}
inline bool Edge::isDead() const {
  if (mesh->useImplicitTwinFlag) return mesh->heNextArr[2 * ind] == INVALID_IND;
  return mesh->eHalfedgeArr[ind] == INVALID_IND;
}

// ---- Face
inline Halfedge Face::halfedge() const { return Halfedge(mesh, mesh->fHalfedgeArr[ind]); }
inline bool Face::isBoundaryLoop() const { return ind >= mesh->nFacesFillCount; }
inline BoundaryLoop Face::asBoundaryLoop() const {
  GC_SAFETY_ASSERT(isBoundaryLoop(), "face is not a boundary loop");
  return BoundaryLoop(mesh, mesh->faceIndToBoundaryLoopInd(ind));
}
inline bool Face::isTriangle() const {
  Halfedge h = halfedge();
  return h.next().next().next() == h;
}
inline size_t Face::degree() const {
  size_t k = 0;
  Halfedge first = halfedge(), h = first;
  do {
    k++;
    h = h.next();
  } while (h != first);
  return k;
}
inline bool Face::isDead() const { return mesh->fHalfedgeArr[ind] == INVALID_IND; }

// ---- BoundaryLoop
inline Halfedge BoundaryLoop::halfedge() const { return asFace().halfedge(); }
inline Face BoundaryLoop::asFace() const { return Face(mesh, mesh->boundaryLoopIndToFaceInd(ind)); }
inline bool BoundaryLoop::isDead() const { return asFace().isDead(); }
inline size_t BoundaryLoop::degree() const { return asFace().degree(); }

// ---- Walk policies: step, which halfedges to yield, what to yield.
struct VertexOutgoingHalfedgePolicy {
  using Etype = Halfedge;
  static Halfedge step(Halfedge h) { return h.nextOutgoingNeighbor(); }
  static bool valid(Halfedge) { return true; }
  static Etype get(Halfedge h) { return h; }
};
struct VertexIncomingHalfedgePolicy {
  using Etype = Halfedge;
  static Halfedge step(Halfedge h) { return h.nextIncomingNeighbor(); }
  static bool valid(Halfedge) { return true; }
  static Etype get(Halfedge h) { return h; }
};
struct VertexAdjacentCornerPolicy {
  using Etype = Corner;
  static Halfedge step(Halfedge h) { return h.nextOutgoingNeighbor(); }
  static bool valid(Halfedge h) { return h.isInterior(); }
  static Etype get(Halfedge h) { return h.corner(); }
};
struct VertexAdjacentFacePolicy {
  using Etype = Face;
  static Halfedge step(Halfedge h) { return h.nextOutgoingNeighbor(); }
  static bool valid(Halfedge h) { return h.isInterior(); }
  static Etype get(Halfedge h) { return h.face(); }
};
struct EdgeAdjacentHalfedgePolicy {
  using Etype = Halfedge;
  static Halfedge step(Halfedge h) { return h.sibling(); }
  static bool valid(Halfedge) { return true; }
  static Etype get(Halfedge h) { return h; }
};
struct EdgeAdjacentInteriorHalfedgePolicy {
  using Etype = Halfedge;
  static Halfedge step(Halfedge h) { return h.sibling(); }
  static bool valid(Halfedge h) { return h.isInterior(); }
  static Etype get(Halfedge h) { return h; }
};
struct EdgeAdjacentFacePolicy {
  using Etype = Face;
  static Halfedge step(Halfedge h) { return h.sibling(); }
  static bool valid(Halfedge h) { return h.isInterior(); }
  static Etype get(Halfedge h) { return h.face(); }
};
struct FaceAdjacentHalfedgePolicy {
  using Etype = Halfedge;
  static Halfedge step(Halfedge h) { return h.next(); }
  static bool valid(Halfedge) { return true; }
  static Etype get(Halfedge h) { return h; }
};
struct FaceAdjacentVertexPolicy {
  using Etype = Vertex;
  static Halfedge step(Halfedge h) { return h.next(); }
  static bool valid(Halfedge) { return true; }
  static Etype get(Halfedge h) { return h.vertex(); }
};
struct FaceAdjacentEdgePolicy {
  using Etype = Edge;
  static Halfedge step(Halfedge h) { return h.next(); }
  static bool valid(Halfedge) { return true; }
  static Etype get(Halfedge h) { return h.edge(); }
};
struct FaceAdjacentCornerPolicy {
  using Etype = Corner;
  static Halfedge step(Halfedge h) { return h.next(); }
  static bool valid(Halfedge) { return true; }
  static Etype get(Halfedge h) { return h.corner(); }
};

template <typename P>
struct HalfedgeCycleNavigator {
  using Etype = typename P::Etype;
  Halfedge first;
  Halfedge curr;
  bool advance() {
    curr = P::step(curr);
    return curr != first;
  }
  bool isValid() const { return P::valid(curr); }
  Etype getCurrent() const { return P::get(curr); }
  bool sameState(const HalfedgeCycleNavigator& other) const { return curr == other.curr; }
};

template <typename P>
inline HalfedgeCycleSet<P> makeCycleSet(Halfedge start) {
  bool empty = start.getIndex() == INVALID_IND;
  return HalfedgeCycleSet<P>(HalfedgeCycleNavigator<P>{start, start}, empty);
}

template <typename ResultT>
struct VertexAdjacentEdgeNavigator {
  using Etype = ResultT;
  Halfedge firstOut;
  Halfedge firstIn;
  Halfedge curr;
  bool incomingPhase;

  bool advance() {
    if (!incomingPhase) {
      curr = curr.nextOutgoingNeighbor();
      if (curr != firstOut) return true;
      if (curr.getMesh()->usesImplicitTwin()) return false;
      incomingPhase = true;
      curr = firstIn;
      return true;
    }
    curr = curr.nextIncomingNeighbor();
    return curr != firstIn;
  }
  bool isValid() const {
    if (curr.getMesh()->usesImplicitTwin()) return true;
    return curr == curr.edge().halfedge();
  }
  Etype getCurrent() const {
    if constexpr (std::is_same<ResultT, Edge>::value) {
      return curr.edge();
    } else {
      return incomingPhase ? curr.tailVertex() : curr.tipVertex();
    }
  }
  bool sameState(const VertexAdjacentEdgeNavigator& other) const {
    return curr == other.curr && incomingPhase == other.incomingPhase;
  }
};

struct FaceAdjacentFaceNavigator {
  using Etype = Face;
  Halfedge firstSide;
  Halfedge side;
  Halfedge sibling; // == side when at the start of a side's sibling cycle

  bool advance() {
    sibling = sibling.sibling();
    if (sibling != side) return true;
    side = side.next();
    sibling = side;
    return side != firstSide;
  }
  bool isValid() const { return sibling != side && sibling.isInterior(); }
  Etype getCurrent() const { return sibling.face(); }
  bool sameState(const FaceAdjacentFaceNavigator& other) const {
    return side == other.side && sibling == other.sibling;
  }
};

// ---- Element ranges
inline HalfedgeCycleSet<VertexOutgoingHalfedgePolicy> Vertex::outgoingHalfedges() const {
  return makeCycleSet<VertexOutgoingHalfedgePolicy>(halfedge());
}
// The incoming walks start at the halfedge before halfedge() in its face, found around the vertex
// (prevOrbitVertex, O(vertex degree)) rather than around the face: a face of a million sides would
// make every vertex walk cost a million steps.
inline HalfedgeCycleSet<VertexIncomingHalfedgePolicy> Vertex::incomingHalfedges() const {
  Halfedge h = halfedge();
  return makeCycleSet<VertexIncomingHalfedgePolicy>(h.getIndex() == INVALID_IND ? h : h.prevOrbitVertex());
}
inline HalfedgeCycleSet<VertexAdjacentCornerPolicy> Vertex::adjacentCorners() const {
  return makeCycleSet<VertexAdjacentCornerPolicy>(halfedge());
}
inline HalfedgeCycleSet<VertexAdjacentFacePolicy> Vertex::adjacentFaces() const {
  return makeCycleSet<VertexAdjacentFacePolicy>(halfedge());
}
inline NavigationSetBase<VertexAdjacentEdgeNavigator<Vertex>> Vertex::adjacentVertices() const {
  Halfedge h = halfedge();
  bool empty = h.getIndex() == INVALID_IND;
  Halfedge in = empty || h.getMesh()->usesImplicitTwin() ? h : h.prevOrbitVertex(); // implicit twins: unused
  return NavigationSetBase<VertexAdjacentEdgeNavigator<Vertex>>({h, in, h, false}, empty);
}
inline NavigationSetBase<VertexAdjacentEdgeNavigator<Edge>> Vertex::adjacentEdges() const {
  Halfedge h = halfedge();
  bool empty = h.getIndex() == INVALID_IND;
  Halfedge in = empty || h.getMesh()->usesImplicitTwin() ? h : h.prevOrbitVertex(); // implicit twins: unused
  return NavigationSetBase<VertexAdjacentEdgeNavigator<Edge>>({h, in, h, false}, empty);
}
inline HalfedgeCycleSet<EdgeAdjacentHalfedgePolicy> Edge::adjacentHalfedges() const {
  return makeCycleSet<EdgeAdjacentHalfedgePolicy>(halfedge());
}
inline HalfedgeCycleSet<EdgeAdjacentInteriorHalfedgePolicy> Edge::adjacentInteriorHalfedges() const {
  return makeCycleSet<EdgeAdjacentInteriorHalfedgePolicy>(halfedge());
}
inline HalfedgeCycleSet<EdgeAdjacentFacePolicy> Edge::adjacentFaces() const {
  return makeCycleSet<EdgeAdjacentFacePolicy>(halfedge());
}
inline HalfedgeCycleSet<FaceAdjacentVertexPolicy> Face::adjacentVertices() const {
  return makeCycleSet<FaceAdjacentVertexPolicy>(halfedge());
}
inline HalfedgeCycleSet<FaceAdjacentHalfedgePolicy> Face::adjacentHalfedges() const {
  return makeCycleSet<FaceAdjacentHalfedgePolicy>(halfedge());
}
inline HalfedgeCycleSet<FaceAdjacentCornerPolicy> Face::adjacentCorners() const {
  return makeCycleSet<FaceAdjacentCornerPolicy>(halfedge());
}
inline HalfedgeCycleSet<FaceAdjacentEdgePolicy> Face::adjacentEdges() const {
  return makeCycleSet<FaceAdjacentEdgePolicy>(halfedge());
}
inline NavigationSetBase<FaceAdjacentFaceNavigator> Face::adjacentFaces() const {
  Halfedge h = halfedge();
  return NavigationSetBase<FaceAdjacentFaceNavigator>({h, h, h}, h.getIndex() == INVALID_IND);
}
inline HalfedgeCycleSet<FaceAdjacentVertexPolicy> BoundaryLoop::adjacentVertices() const {
  return makeCycleSet<FaceAdjacentVertexPolicy>(halfedge());
}
inline HalfedgeCycleSet<FaceAdjacentHalfedgePolicy> BoundaryLoop::adjacentHalfedges() const {
  return makeCycleSet<FaceAdjacentHalfedgePolicy>(halfedge());
}
inline HalfedgeCycleSet<FaceAdjacentEdgePolicy> BoundaryLoop::adjacentEdges() const {
  return makeCycleSet<FaceAdjacentEdgePolicy>(halfedge());
}

inline size_t Vertex::degree() const {
  size_t k = 0;
  for (Edge e : adjacentEdges()) {
    (void)e;
    k++;
  }
  return k;
}
inline size_t Vertex::faceDegree() const {
  size_t k = 0;
  for (Face f : adjacentFaces()) {
    (void)f;
    k++;
  }
  return k;
}
inline size_t Edge::degree() const {
  size_t k = 0;
  for (Halfedge h : adjacentInteriorHalfedges()) {
    (void)h;
    k++;
  }
  return k;
}

// ---- Mesh-wide ranges
inline bool VertexRangeF::elementOkay(const SurfaceMesh& mesh, size_t ind) {
  return mesh.vHalfedgeArr[ind] != INVALID_IND;
}
inline bool HalfedgeRangeF::elementOkay(const SurfaceMesh& mesh, size_t ind) {
  return mesh.heNextArr[ind] != INVALID_IND;
}
inline bool HalfedgeInteriorRangeF::elementOkay(const SurfaceMesh& mesh, size_t ind) {
  return mesh.heNextArr[ind] != INVALID_IND && (!mesh.useImplicitTwinFlag || mesh.heFaceArr[ind] < mesh.nFacesFillCount);
}
inline bool HalfedgeExteriorRangeF::elementOkay(const SurfaceMesh& mesh, size_t ind) {
  return mesh.heNextArr[ind] != INVALID_IND && mesh.useImplicitTwinFlag && mesh.heFaceArr[ind] >= mesh.nFacesFillCount;
}
inline bool CornerRangeF::elementOkay(const SurfaceMesh& mesh, size_t ind) {
  return HalfedgeInteriorRangeF::elementOkay(mesh, ind);
}
inline bool EdgeRangeF::elementOkay(const SurfaceMesh& mesh, size_t ind) {
  if (mesh.useImplicitTwinFlag) return mesh.heNextArr[2 * ind] != INVALID_IND;
  return mesh.eHalfedgeArr[ind] != INVALID_IND;
}
inline bool FaceRangeF::elementOkay(const SurfaceMesh& mesh, size_t ind) {
  return mesh.fHalfedgeArr[ind] != INVALID_IND;
}
inline bool BoundaryLoopRangeF::elementOkay(const SurfaceMesh& mesh, size_t ind) {
  return mesh.fHalfedgeArr[mesh.boundaryLoopIndToFaceInd(ind)] != INVALID_IND;
}

inline VertexSet SurfaceMesh::vertices() { return VertexSet(this, 0, vertexIndexSize()); }
inline HalfedgeSet SurfaceMesh::halfedges() { return HalfedgeSet(this, 0, halfedgeIndexSize()); }
inline HalfedgeInteriorSet SurfaceMesh::interiorHalfedges() {
  return HalfedgeInteriorSet(this, 0, halfedgeIndexSize());
}
inline HalfedgeExteriorSet SurfaceMesh::exteriorHalfedges() {
  return HalfedgeExteriorSet(this, 0, halfedgeIndexSize());
}
inline CornerSet SurfaceMesh::corners() { return CornerSet(this, 0, halfedgeIndexSize()); }
inline EdgeSet SurfaceMesh::edges() { return EdgeSet(this, 0, edgeIndexSize()); }
inline FaceSet SurfaceMesh::faces() { return FaceSet(this, 0, faceIndexSize()); }
inline BoundaryLoopSet SurfaceMesh::boundaryLoops() { return BoundaryLoopSet(this, 0, boundaryLoopIndexSize()); }

inline Vertex SurfaceMesh::vertex(size_t index) { return Vertex(this, index); }
inline Halfedge SurfaceMesh::halfedge(size_t index) { return Halfedge(this, index); }
inline Corner SurfaceMesh::corner(size_t index) { return Corner(this, index); }
inline Edge SurfaceMesh::edge(size_t index) { return Edge(this, index); }
inline Face SurfaceMesh::face(size_t index) { return Face(this, index); }
inline BoundaryLoop SurfaceMesh::boundaryLoop(size_t index) { return BoundaryLoop(this, index); }

// ---- Templated constructors and accessors
template <typename T>
std::vector<std::vector<size_t>> polygonsFromMatrix(const Eigen::MatrixBase<T>& faces) {
  std::vector<std::vector<size_t>> polygons(static_cast<size_t>(faces.rows()));
  for (Eigen::Index i = 0; i < faces.rows(); i++) {
    polygons[i].resize(static_cast<size_t>(faces.cols()));
    for (Eigen::Index j = 0; j < faces.cols(); j++) {
      auto value = faces(i, j);
      if (value < 0) {
        throw std::runtime_error("face " + std::to_string(i) + " has a negative vertex index (" +
                                 std::to_string(static_cast<long long>(value)) + ")");
      }
      polygons[i][j] = static_cast<size_t>(value);
    }
  }
  return polygons;
}

template <typename T>
SurfaceMesh::SurfaceMesh(const Eigen::MatrixBase<T>& faces) : SurfaceMesh(polygonsFromMatrix(faces)) {}

template <typename T>
Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> SurfaceMesh::getFaceVertexMatrix() {
  std::vector<std::vector<size_t>> list = getFaceVertexList();
  size_t degree = list.empty() ? 0 : list[0].size();
  Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> out(list.size(), degree);
  for (size_t i = 0; i < list.size(); i++) {
    if (list[i].size() != degree) {
      throw std::runtime_error("getFaceVertexMatrix: face " + std::to_string(i) + " has degree " +
                               std::to_string(list[i].size()) + ", the first face " + std::to_string(degree));
    }
    for (size_t j = 0; j < degree; j++) out(i, j) = static_cast<T>(list[i][j]);
  }
  return out;
}

} // namespace surface
} // namespace geometrycentral

namespace geometrycentral {

// ---- Traits used by MeshData
template <>
inline size_t nElements<surface::Vertex>(const surface::SurfaceMesh* m) { return m->nVertices(); }
template <>
inline size_t nElements<surface::Halfedge>(const surface::SurfaceMesh* m) { return m->nHalfedges(); }
template <>
inline size_t nElements<surface::Corner>(const surface::SurfaceMesh* m) { return m->nCorners(); }
template <>
inline size_t nElements<surface::Edge>(const surface::SurfaceMesh* m) { return m->nEdges(); }
template <>
inline size_t nElements<surface::Face>(const surface::SurfaceMesh* m) { return m->nFaces(); }
template <>
inline size_t nElements<surface::BoundaryLoop>(const surface::SurfaceMesh* m) { return m->nBoundaryLoops(); }

template <>
inline size_t elementCapacity<surface::Vertex>(const surface::SurfaceMesh* m) { return m->nVerticesCapacity(); }
template <>
inline size_t elementCapacity<surface::Halfedge>(const surface::SurfaceMesh* m) { return m->nHalfedgesCapacity(); }
template <>
inline size_t elementCapacity<surface::Corner>(const surface::SurfaceMesh* m) { return m->nHalfedgesCapacity(); }
template <>
inline size_t elementCapacity<surface::Edge>(const surface::SurfaceMesh* m) { return m->nEdgesCapacity(); }
template <>
inline size_t elementCapacity<surface::Face>(const surface::SurfaceMesh* m) { return m->nFacesCapacity(); }
template <>
inline size_t elementCapacity<surface::BoundaryLoop>(const surface::SurfaceMesh* m) { return m->nBoundaryLoopsCapacity(); }

template <>
inline size_t elementIndexSize<surface::Vertex>(const surface::SurfaceMesh* m) { return m->vertexIndexSize(); }
template <>
inline size_t elementIndexSize<surface::Halfedge>(const surface::SurfaceMesh* m) { return m->halfedgeIndexSize(); }
template <>
inline size_t elementIndexSize<surface::Corner>(const surface::SurfaceMesh* m) { return m->cornerIndexSize(); }
template <>
inline size_t elementIndexSize<surface::Edge>(const surface::SurfaceMesh* m) { return m->edgeIndexSize(); }
template <>
inline size_t elementIndexSize<surface::Face>(const surface::SurfaceMesh* m) { return m->faceIndexSize(); }
template <>
inline size_t elementIndexSize<surface::BoundaryLoop>(const surface::SurfaceMesh* m) { return m->boundaryLoopIndexSize(); }

template <>
inline bool elementIsLive<surface::Vertex>(const surface::SurfaceMesh* m, size_t i) { return surface::VertexRangeF::elementOkay(*m, i); }
template <>
inline bool elementIsLive<surface::Halfedge>(const surface::SurfaceMesh* m, size_t i) { return surface::HalfedgeRangeF::elementOkay(*m, i); }
template <>
inline bool elementIsLive<surface::Corner>(const surface::SurfaceMesh* m, size_t i) { return surface::CornerRangeF::elementOkay(*m, i); }
template <>
inline bool elementIsLive<surface::Edge>(const surface::SurfaceMesh* m, size_t i) { return surface::EdgeRangeF::elementOkay(*m, i); }
template <>
inline bool elementIsLive<surface::Face>(const surface::SurfaceMesh* m, size_t i) { return surface::FaceRangeF::elementOkay(*m, i); }
template <>
inline bool elementIsLive<surface::BoundaryLoop>(const surface::SurfaceMesh* m, size_t i) {
  return surface::BoundaryLoopRangeF::elementOkay(*m, i);
}

template <>
inline std::list<std::function<void(size_t)>>& getExpandCallbackList<surface::Vertex>(surface::SurfaceMesh* m) { return m->vertexExpandCallbackList; }
template <>
inline std::list<std::function<void(size_t)>>& getExpandCallbackList<surface::Halfedge>(surface::SurfaceMesh* m) { return m->halfedgeExpandCallbackList; }
template <>
inline std::list<std::function<void(size_t)>>& getExpandCallbackList<surface::Corner>(surface::SurfaceMesh* m) { return m->halfedgeExpandCallbackList; }
template <>
inline std::list<std::function<void(size_t)>>& getExpandCallbackList<surface::Edge>(surface::SurfaceMesh* m) { return m->edgeExpandCallbackList; }
template <>
inline std::list<std::function<void(size_t)>>& getExpandCallbackList<surface::Face>(surface::SurfaceMesh* m) { return m->faceExpandCallbackList; }
template <>
inline std::list<std::function<void(size_t)>>& getExpandCallbackList<surface::BoundaryLoop>(surface::SurfaceMesh* m) { return m->faceExpandCallbackList; }

using PermuteCallbacks = std::list<std::function<void(const std::vector<size_t>&)>>;
template <>
inline PermuteCallbacks& getPermuteCallbackList<surface::Vertex>(surface::SurfaceMesh* m) { return m->vertexPermuteCallbackList; }
template <>
inline PermuteCallbacks& getPermuteCallbackList<surface::Halfedge>(surface::SurfaceMesh* m) { return m->halfedgePermuteCallbackList; }
template <>
inline PermuteCallbacks& getPermuteCallbackList<surface::Corner>(surface::SurfaceMesh* m) { return m->halfedgePermuteCallbackList; }
template <>
inline PermuteCallbacks& getPermuteCallbackList<surface::Edge>(surface::SurfaceMesh* m) { return m->edgePermuteCallbackList; }
template <>
inline PermuteCallbacks& getPermuteCallbackList<surface::Face>(surface::SurfaceMesh* m) { return m->facePermuteCallbackList; }
template <>
inline PermuteCallbacks& getPermuteCallbackList<surface::BoundaryLoop>(surface::SurfaceMesh* m) { return m->boundaryLoopPermuteCallbackList; }

template <>
inline std::string typeShortName<surface::Vertex>() { return "v"; }
template <>
inline std::string typeShortName<surface::Halfedge>() { return "he"; }
template <>
inline std::string typeShortName<surface::Corner>() { return "c"; }
template <>
inline std::string typeShortName<surface::Edge>() { return "e"; }
template <>
inline std::string typeShortName<surface::Face>() { return "f"; }
template <>
inline std::string typeShortName<surface::BoundaryLoop>() { return "bl"; }

} // namespace geometrycentral
