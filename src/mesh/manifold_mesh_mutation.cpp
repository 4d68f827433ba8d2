// Mutations of ManifoldSurfaceMesh: edge splits, vertex insertion, face splits, edge cuts,
// collapses, vertex / edge / face removal and triangulation.
//
// Layout recap (surface_mesh.h): twin(h) = h ^ 1, edge(h) = h / 2, e.halfedge() = 2e; an exterior
// halfedge's face entry is its boundary loop's slot at the back of fHalfedgeArr. Every operation
// keeps e.halfedge() interior and a boundary vertex's halfedge() the interior one along the
// boundary, and takes new elements in the order the reference (geometry-central) does, reusing
// the same old elements, so that an edit sequence followed by compress() numbers the mesh
// identically. Checks come before the first write: a refused call (null handle, false, exception)
// leaves every array as it was.

#include "geometrycentral/surface/manifold_surface_mesh.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <unordered_set>
#include <utility>

namespace geometrycentral {
namespace surface {

namespace {

// Raw index range of each kind (a face handle may also name a boundary loop's slot).
size_t indexRange(const SurfaceMesh& mesh, Vertex) { return mesh.vertexIndexSize(); }
size_t indexRange(const SurfaceMesh& mesh, Halfedge) { return mesh.halfedgeIndexSize(); }
size_t indexRange(const SurfaceMesh& mesh, Edge) { return mesh.edgeIndexSize(); }
size_t indexRange(const SurfaceMesh& mesh, Face) { return mesh.rawFaceHalfedge().size(); }

// Throws std::logic_error "op(x_i): ..." unless the element is a live element of `mesh`.
template <typename E>
void requireLive(const SurfaceMesh* mesh, const char* op, E e) {
  if (e.getMesh() != mesh) {
    throw std::logic_error(std::string(op) + "(" + std::to_string(e) + "): the element is not of this mesh");
  }
  if (e.getIndex() >= indexRange(*mesh, e) || e.isDead()) {
    throw std::logic_error(std::string(op) + "(" + std::to_string(e) + "): the element is dead");
  }
}

[[noreturn]] void refuse(const char* op, const std::string& element, const std::string& why) {
  throw std::runtime_error(std::string(op) + "(" + element + "): " + why);
}

// Throws unless the faces beside the edge (one on a boundary edge) are triangles.
void requireTrianglesBeside(const char* op, Edge e) {
  for (Halfedge he : {e.halfedge(), e.halfedge().twin()}) {
    if (!he.isInterior() || he.face().isTriangle()) continue;
    refuse(op, std::to_string(e),
           std::to_string(he.face()) + " beside it has degree " + std::to_string(he.face().degree()) +
               ", the operation needs triangles");
  }
}

} // namespace

// ---- Helpers

void ManifoldSurfaceMesh::exchangeHalfedgeSides(Edge e) {
  // Halfedge he = 2e (tail vA, face fA) takes the place of its twin heT (tail vB, face fB) and vice
  // versa; either face may be a boundary loop.
  const size_t he = 2 * e.getIndex(), heT = he + 1;
  const size_t heN = heNextArr[he], heP = Halfedge(this, he).prevOrbitVertex().getIndex();
  const size_t heTN = heNextArr[heT], heTP = Halfedge(this, heT).prevOrbitVertex().getIndex();
  const size_t fA = heFaceArr[he], fB = heFaceArr[heT];
  const size_t vA = heVertexArr[he], vB = heVertexArr[heT];
  const bool fAIsLoop = fA >= nFacesFillCount, fBIsLoop = fB >= nFacesFillCount;

  // The next() links relabelled by the swap s of he and heT: next'(s(x)) = s(next(x)) for x = he,
  // heT and their predecessors (one of which may be the other halfedge, at a vertex of degree 1).
  auto s = [&](size_t x) { return x == he ? heT : x == heT ? he : x; };
  const size_t nextHe = s(heTN), nextHeT = s(heN), prevHe = s(heTP), prevHeT = s(heP);
  heNextArr[prevHe] = he;
  heNextArr[prevHeT] = heT;
  heNextArr[he] = nextHe;
  heNextArr[heT] = nextHeT;
  heFaceArr[he] = fB;
  heFaceArr[heT] = fA;
  heVertexArr[he] = vB;
  heVertexArr[heT] = vA;
  fHalfedgeArr[fB] = he;
  fHalfedgeArr[fA] = heT;
  // A vertex keeps its halfedge unless that one moved away, or now lies on the boundary.
  if (fAIsLoop || vHalfedgeArr[vB] == heT) vHalfedgeArr[vB] = he;
  if (fBIsLoop || vHalfedgeArr[vA] == he) vHalfedgeArr[vA] = heT;
  modificationTickCount++; // a relabelling: nothing is created or removed, the mesh stays compressed
}

bool ManifoldSurfaceMesh::ensureEdgeHasInteriorHalfedge(Edge e) {
  if (e.halfedge().isInterior()) return false;
  exchangeHalfedgeSides(e);
  return true;
}

void ManifoldSurfaceMesh::ensureVertexHasBoundaryHalfedge(Vertex v) {
  // Clockwise around v (twin().next()) until the halfedge whose twin is exterior.
  while (Halfedge(this, vHalfedgeArr[v.getIndex()]).twin().isInterior()) {
    vHalfedgeArr[v.getIndex()] = heNextArr[vHalfedgeArr[v.getIndex()] ^ 1];
  }
}

// ---- Insertion

Halfedge ManifoldSurfaceMesh::insertVertexAlongEdge(Edge e) {
  requireLive(this, "insertVertexAlongEdge", e);
  const bool isBoundary = e.isBoundary();

  // Before: heACenter = e.halfedge() from vBottom to vTop in face fA, its twin heBCenter in fB
  // (maybe a boundary loop). After: heANew (vBottom -> newV) then heACenter (newV -> vTop) in fA;
  // heBCenter (vTop -> newV) then heBNew (newV -> vBottom) in fB.
  Vertex newV = getNewVertex();
  Halfedge heANew = getNewEdgeTriple(isBoundary);
  Halfedge heBNew = heANew.twin();

  Halfedge heACenter = e.halfedge();
  Halfedge heBCenter = heACenter.twin();
  Halfedge heBNext = heBCenter.next();
  Halfedge heAPrev = heACenter.prevOrbitFace();
  const size_t vBottom = heVertexArr[heACenter.getIndex()];

  vHalfedgeArr[newV.getIndex()] = heACenter.getIndex();
  heNextArr[heANew.getIndex()] = heACenter.getIndex();
  heVertexArr[heANew.getIndex()] = vBottom;
  heFaceArr[heANew.getIndex()] = heFaceArr[heACenter.getIndex()];
  heNextArr[heBNew.getIndex()] = heBNext.getIndex();
  heVertexArr[heBNew.getIndex()] = newV.getIndex();
  heFaceArr[heBNew.getIndex()] = heFaceArr[heBCenter.getIndex()];
  heNextArr[heBCenter.getIndex()] = heBNew.getIndex();
  heNextArr[heAPrev.getIndex()] = heANew.getIndex();
  heVertexArr[heACenter.getIndex()] = newV.getIndex();
  // Only when it moved away: a boundary vertex keeps its halfedge along the boundary (heANew when
  // it was heACenter).
  if (vHalfedgeArr[vBottom] == heACenter.getIndex()) vHalfedgeArr[vBottom] = heANew.getIndex();
  return heACenter;
}

Halfedge ManifoldSurfaceMesh::splitEdgeTriangular(Edge e) {
  requireLive(this, "splitEdgeTriangular", e);
  requireTrianglesBeside("splitEdgeTriangular", e);

  // The reference's definition: insertVertexAlongEdge(e), then connectVertices(he, he.next().next())
  // cuts the primary face and, when the twin is interior, connectVertices(heFirst,
  // heFirst.next().next()) with heFirst = he.twin().next() the secondary one. Below, the same new
  // elements in the same order and the same final arrays, written directly.
  // Before: A = e.halfedge() (vBottom -> vTop) in triangle fA = (A, A2, A3), A3 leaving vC; its twin
  // B (vTop -> vBottom) in fB, a triangle (B, B2, B3) with B3 leaving vD, or a boundary loop.
  // New: vertex m; edges h0 (vBottom -> m), h1 (m -> vC), h2 (m -> vD) with twins h0 + 1, ...;
  // faces g1 (after the primary cut) and g2 (the secondary). After:
  //   fA = (h0, h1, A3), g1 = (A, A2, h1 + 1), A from m;
  //   fB = (B, h2, B3), g2 = (h0 + 1, B2, h2 + 1), or on the boundary the loop ... B, h0 + 1, B2 ...
  const size_t A = 2 * e.getIndex(), B = A + 1;
  if (heFaceArr[A] == heFaceArr[B]) {
    // Both sides of e in one face (a loop edge beside it): the composition itself, which refuses
    // the second step as the reference does.
    Halfedge he = insertVertexAlongEdge(e);
    connectVertices(he, he.next().next());
    if (he.twin().isInterior()) {
      Halfedge heFirst = he.twin().next();
      connectVertices(heFirst, heFirst.next().next());
    }
    return he;
  }
  const bool isBoundary = heFaceArr[B] >= nFacesFillCount;
  const size_t m = getNewVertex().getIndex();
  const size_t h0 = getNewEdgeTriple(isBoundary).getIndex();
  const size_t h1 = getNewEdgeTriple(false).getIndex();
  const size_t g1 = getNewFace().getIndex();
  // Read after the new slots: a growth of the face buffer moves the boundary loops' slots.
  const size_t fA = heFaceArr[A], fB = heFaceArr[B];
  const size_t A2 = heNextArr[A], A3 = heNextArr[A2], B2 = heNextArr[B];
  const size_t vBottom = heVertexArr[A], vC = heVertexArr[A3];

  vHalfedgeArr[m] = A;
  if (vHalfedgeArr[vBottom] == A) vHalfedgeArr[vBottom] = h0;
  heVertexArr[A] = m;
  heVertexArr[h0] = vBottom;
  heVertexArr[h0 + 1] = m;
  heVertexArr[h1] = m;
  heVertexArr[h1 + 1] = vC;
  heNextArr[h0] = h1;
  heNextArr[h1] = A3;
  heNextArr[A3] = h0;
  heNextArr[A2] = h1 + 1;
  heNextArr[h1 + 1] = A;
  heFaceArr[h0] = heFaceArr[h1] = fA;
  heFaceArr[A] = heFaceArr[A2] = heFaceArr[h1 + 1] = g1;
  fHalfedgeArr[fA] = h1;
  fHalfedgeArr[g1] = h1 + 1;
  if (isBoundary) {
    heNextArr[B] = h0 + 1;
    heNextArr[h0 + 1] = B2;
    heFaceArr[h0 + 1] = fB;
    return Halfedge(this, A);
  }

  const size_t h2 = getNewEdgeTriple(false).getIndex();
  const size_t g2 = getNewFace().getIndex();
  const size_t B3 = heNextArr[B2], vD = heVertexArr[B3];
  heVertexArr[h2] = m;
  heVertexArr[h2 + 1] = vD;
  heNextArr[B] = h2;
  heNextArr[h2] = B3;
  heNextArr[h0 + 1] = B2;
  heNextArr[B2] = h2 + 1;
  heNextArr[h2 + 1] = h0 + 1;
  heFaceArr[h2] = fB;
  heFaceArr[h0 + 1] = heFaceArr[B2] = heFaceArr[h2 + 1] = g2;
  fHalfedgeArr[fB] = h2;
  fHalfedgeArr[g2] = h2 + 1;
  return Halfedge(this, A);
}

Halfedge ManifoldSurfaceMesh::connectVertices(Halfedge heA, Halfedge heB) {
  requireLive(this, "connectVertices", heA);
  requireLive(this, "connectVertices", heB);
  auto name = [&] { return std::to_string(heA) + ", " + std::to_string(heB); }; // built only to report
  if (!heA.isInterior()) refuse("connectVertices", name(), "the halfedges lie on a boundary loop, not in a face");
  if (heA.face() != heB.face()) {
    refuse("connectVertices", name(),
           "the halfedges lie in different faces (" + std::to_string(heA.face()) + ", " + std::to_string(heB.face()) +
               ")");
  }
  if (heA == heB || heA.vertex() == heB.vertex()) refuse("connectVertices", name(), "cannot connect a vertex to itself");
  if (heA.next() == heB || heB.next() == heA) {
    refuse("connectVertices", name(), "the vertices are adjacent in " + std::to_string(heA.face()));
  }

  Halfedge heAPrev = heA.prevOrbitFace();
  Halfedge heBPrev = heB.prevOrbitFace();
  const size_t vA = heVertexArr[heA.getIndex()], vB = heVertexArr[heB.getIndex()];
  const size_t fA = heFaceArr[heA.getIndex()];

  // heANew (vA -> vB) closes the old face around heB ... heAPrev; heBNew (vB -> vA) the new face
  // around heA ... heBPrev.
  Halfedge heANew = getNewEdgeTriple(false);
  Halfedge heBNew = heANew.twin();
  Face fB = getNewFace();

  fHalfedgeArr[fA] = heANew.getIndex();
  fHalfedgeArr[fB.getIndex()] = heBNew.getIndex();
  heNextArr[heANew.getIndex()] = heB.getIndex();
  heVertexArr[heANew.getIndex()] = vA;
  heFaceArr[heANew.getIndex()] = fA;
  heNextArr[heBNew.getIndex()] = heA.getIndex();
  heVertexArr[heBNew.getIndex()] = vB;
  heFaceArr[heBNew.getIndex()] = fB.getIndex();
  heNextArr[heAPrev.getIndex()] = heANew.getIndex();
  heNextArr[heBPrev.getIndex()] = heBNew.getIndex();
  for (size_t h = heA.getIndex(); h != heBNew.getIndex(); h = heNextArr[h]) heFaceArr[h] = fB.getIndex();
  return heANew;
}

Vertex ManifoldSurfaceMesh::insertVertex(Face fIn) {
  requireLive(this, "insertVertex", fIn);
  if (fIn.isBoundaryLoop()) refuse("insertVertex", std::to_string(fIn), "the face is a boundary loop");

  // Face i of the fan: boundary side i (a -> b), leading[i] (b -> centre), trailing[i] (centre -> a);
  // trailing[i + 1] is the twin of leading[i]. Face 0 reuses fIn.
  Vertex centre = getNewVertex();
  const size_t degree = fIn.degree();
  std::vector<size_t> innerFaces(degree), leading(degree), trailing(degree), sides;
  for (size_t i = 0; i < degree; i++) {
    innerFaces[i] = i == 0 ? fIn.getIndex() : getNewFace().getIndex();
    const size_t h = getNewEdgeTriple(false).getIndex();
    leading[i] = h;
    trailing[(i + 1) % degree] = h ^ 1;
  }
  sides.reserve(degree);
  for (Halfedge he : fIn.adjacentHalfedges()) sides.push_back(he.getIndex());

  for (size_t i = 0; i < degree; i++) {
    const size_t f = innerFaces[i], side = sides[i];
    fHalfedgeArr[f] = side;
    heNextArr[leading[i]] = trailing[i];
    heVertexArr[leading[i]] = heVertexArr[sides[(i + 1) % degree]];
    heFaceArr[leading[i]] = f;
    heNextArr[trailing[i]] = side;
    heVertexArr[trailing[i]] = centre.getIndex();
    heFaceArr[trailing[i]] = f;
    heNextArr[side] = leading[i];
    heFaceArr[side] = f;
  }
  vHalfedgeArr[centre.getIndex()] = trailing[0];
  return centre;
}

std::vector<Face> ManifoldSurfaceMesh::triangulate(Face f) {
  requireLive(this, "triangulate", f);
  if (f.isBoundaryLoop()) refuse("triangulate", std::to_string(f), "the face is a boundary loop");
  if (f.isTriangle()) return {f};

  // The sides s_0 .. s_{k-1} from f.halfedge(), tails v_0 .. v_{k-1} (on the stack for the usual
  // small degrees).
  const size_t first = fHalfedgeArr[f.getIndex()];
  size_t k = 1;
  for (size_t h = heNextArr[first]; h != first; h = heNextArr[h]) k++;
  constexpr size_t kInline = 16;
  size_t inlineSides[kInline];
  std::vector<size_t> heapSides(k > kInline ? k : 0);
  size_t* sides = k > kInline ? heapSides.data() : inlineSides;
  sides[0] = first;
  for (size_t i = 1; i < k; i++) sides[i] = heNextArr[sides[i - 1]];
  const size_t v0 = heVertexArr[sides[0]];
  // Every diagonal leaves v_0: it must not come round again (a degenerate face).
  for (size_t i = 2; i + 1 < k; i++) {
    if (heVertexArr[sides[i]] != v0) continue;
    refuse("triangulate", std::to_string(f),
           "the face passes twice through " + std::to_string(Vertex(this, v0)) + ", a fan from it would make a loop");
  }

  // The reference's fan: for i = 2 .. k-2, connectVertices(d, s_i) with d the previous diagonal
  // (f.halfedge() at first) cuts off the triangle (v_0, v_{i-1}, v_i) as a new face. The same new
  // elements (diagonal j and then face g_j, j = 1 .. k-3) and the same final arrays, in one pass:
  // diagonal d_j runs v_0 -> v_{j+1} in what is left of f, its twin v_{j+1} -> v_0 in g_j;
  //   g_1 = (s_0, s_1, d_1 + 1), g_j = (d_{j-1}, s_j, d_j + 1), f = (d_{k-3}, s_{k-2}, s_{k-1}).
  std::vector<Face> allFaces;
  allFaces.reserve(k - 2);
  allFaces.push_back(f);
  size_t previous = sides[0]; // the side before s_j in g_j: s_0's place is taken by d_{j-1}
  for (size_t j = 1; j + 2 < k; j++) {
    const size_t d = getNewEdgeTriple(false).getIndex();
    const size_t g = getNewFace().getIndex();
    allFaces.push_back(Face(this, g));
    heVertexArr[d] = v0;
    heVertexArr[d + 1] = heVertexArr[sides[j + 1]];
    heFaceArr[d + 1] = g;
    heFaceArr[previous] = heFaceArr[sides[j]] = g;
    heNextArr[previous] = sides[j]; // unchanged for j = 1 (s_0 -> s_1)
    heNextArr[sides[j]] = d + 1;
    heNextArr[d + 1] = previous;
    fHalfedgeArr[g] = d + 1;
    previous = d;
  }
  // What is left of f: the last diagonal, then s_{k-2} and s_{k-1}.
  heNextArr[previous] = sides[k - 2];
  heNextArr[sides[k - 1]] = previous;
  heFaceArr[previous] = f.getIndex();
  fHalfedgeArr[f.getIndex()] = previous;
  return allFaces;
}

// ---- Cutting and relabelling

Halfedge ManifoldSurfaceMesh::switchHalfedgeSides(Edge e) {
  requireLive(this, "switchHalfedgeSides", e);
  if (e.isBoundary()) {
    refuse("switchHalfedgeSides", std::to_string(e), "a boundary edge: its halfedge() would become exterior");
  }
  exchangeHalfedgeSides(e);
  return e.halfedge();
}

std::tuple<Halfedge, Halfedge> ManifoldSurfaceMesh::separateEdge(Edge e) {
  requireLive(this, "separateEdge", e);
  if (e.isBoundary()) refuse("separateEdge", std::to_string(e), "the edge is already on the boundary");

  Halfedge he = e.halfedge();
  Vertex vA = he.vertex(), vB = he.twin().vertex();
  bool vAIsBoundary = vA.isBoundary(), vBIsBoundary = vB.isBoundary();
  if (vAIsBoundary && vBIsBoundary) {
    refuse("separateEdge", std::to_string(e),
           "both endpoints are on the boundary: the cut would merge two boundary loops or split a component, which is "
           "not implemented");
  }
  // With one endpoint on the boundary, make it vA.
  const bool swapAB = vBIsBoundary;
  if (swapAB) {
    he = he.twin();
    std::swap(vA, vB);
    std::swap(vAIsBoundary, vBIsBoundary);
  }
  Halfedge heT = he.twin();
  Halfedge heTNext = heT.next();
  Halfedge heTPrev = heT.prevOrbitFace();
  const size_t fB = heFaceArr[heT.getIndex()];

  if (!vAIsBoundary) {
    // A new loop of two: heT (vB -> vA) and heN2 (vA -> vB); heN1 takes heT's place in fB.
    Halfedge heN1 = getNewEdgeTriple(true);
    Halfedge heN2 = heN1.twin();
    BoundaryLoop blN = getNewBoundaryLoop();
    const size_t loopSlot = boundaryLoopIndToFaceInd(blN.getIndex());
    heNextArr[heT.getIndex()] = heN2.getIndex();
    heNextArr[heN2.getIndex()] = heT.getIndex();
    heNextArr[heN1.getIndex()] = heTNext.getIndex();
    heNextArr[heTPrev.getIndex()] = heN1.getIndex();
    heVertexArr[heN1.getIndex()] = vB.getIndex();
    heVertexArr[heN2.getIndex()] = vA.getIndex();
    heFaceArr[heT.getIndex()] = loopSlot;
    heFaceArr[heN1.getIndex()] = fB;
    heFaceArr[heN2.getIndex()] = loopSlot;
    fHalfedgeArr[fB] = heN1.getIndex();
    fHalfedgeArr[loopSlot] = heT.getIndex();
    vHalfedgeArr[vA.getIndex()] = he.getIndex();
    vHalfedgeArr[vB.getIndex()] = heN1.getIndex();
    nInteriorHalfedgesCount--; // heT became exterior
    return std::tuple<Halfedge, Halfedge>{he, heN1};
  }

  // vA on the boundary: it splits in two. Its halfedges counter-clockwise from he to the boundary
  // (ending with the exterior one leaving it) go to the new vertex vN; the cut (heT, heN2) joins
  // vA's boundary loop between heB (arriving at vA) and heBN (leaving it).
  Halfedge heB = vA.halfedge().twin();
  Halfedge heBN = heB.next();
  const size_t loopSlot = heFaceArr[heB.getIndex()];
  Halfedge heN1 = getNewEdgeTriple(true);
  Halfedge heN2 = heN1.twin();
  Vertex vN = getNewVertex();

  heNextArr[heT.getIndex()] = heBN.getIndex();
  heNextArr[heN2.getIndex()] = heT.getIndex();
  heNextArr[heN1.getIndex()] = heTNext.getIndex();
  heNextArr[heTPrev.getIndex()] = heN1.getIndex();
  heNextArr[heB.getIndex()] = heN2.getIndex();
  heVertexArr[heN1.getIndex()] = vB.getIndex();
  heVertexArr[heN2.getIndex()] = vA.getIndex();
  // Counter-clockwise: prevOrbitFace().twin() (the reference steps next().next().twin(), the same
  // on triangles). heBN is reached through the last face's side along the boundary.
  Halfedge heCurr = he;
  while (heCurr != heBN) {
    heVertexArr[heCurr.getIndex()] = vN.getIndex();
    heCurr = heCurr.prevOrbitFace().twin();
  }
  heVertexArr[heBN.getIndex()] = vN.getIndex();
  heFaceArr[heT.getIndex()] = loopSlot;
  heFaceArr[heN1.getIndex()] = fB;
  heFaceArr[heN2.getIndex()] = loopSlot;
  fHalfedgeArr[fB] = heN1.getIndex();
  vHalfedgeArr[vB.getIndex()] = heN1.getIndex();
  vHalfedgeArr[vN.getIndex()] = he.getIndex();
  nInteriorHalfedgesCount--; // heT became exterior
  ensureEdgeHasInteriorHalfedge(he.edge());

  std::tuple<Halfedge, Halfedge> result{he.edge().halfedge(), heN1};
  if (swapAB) std::swap(std::get<0>(result), std::get<1>(result));
  return result;
}

// ---- Removal

Vertex ManifoldSurfaceMesh::collapseEdgeTriangular(Edge e) {
  requireLive(this, "collapseEdgeTriangular", e);
  requireTrianglesBeside("collapseEdgeTriangular", e);

  // True when some path tip -> w -> tail other than around the edge's own triangles exists: the
  // collapse would then pinch the surface (the link condition).
  auto pinches = [](Halfedge heA0) {
    for (Halfedge he1 : heA0.tipVertex().outgoingHalfedges()) {
      for (Halfedge he2 : he1.tipVertex().outgoingHalfedges()) {
        const bool aroundFaceA = heA0.next() == he1 && he1.next() == he2;
        const bool aroundFaceB = he1.twin().next().twin() == heA0 && he2.twin().next().twin() == he1;
        if (!aroundFaceA && !aroundFaceB && he2.tipVertex() == heA0.vertex()) return true;
      }
    }
    return false;
  };
  // Around `from` by twin().next(), which reads no tails: the walk may rewrite them as it goes.
  auto reassignOutgoing = [&](Vertex from, Vertex to) {
    const size_t start = vHalfedgeArr[from.getIndex()];
    size_t h = start;
    do {
      heVertexArr[h] = to.getIndex();
      h = heNextArr[h ^ 1];
    } while (h != start);
  };

  if (e.isBoundary()) {
    // vA = heA0's tail merges into vB = its tip; fA = (vA, vB, vC) and the edge vC-vA disappear.
    Halfedge heA0 = e.halfedge();
    if (heA0.vertex().degree() == 2) heA0 = heA0.next().next(); // an ear: collapse its other boundary edge
    if (heA0.twin().next().next().next() == heA0.twin()) return Vertex(); // a boundary loop of three
    if (pinches(heA0)) return Vertex();

    Halfedge heA1 = heA0.next(), heA2 = heA1.next();
    Halfedge heC2 = heA2.twin(), heC0 = heC2.next(), heC1 = heC0.next();
    const size_t fA = heFaceArr[heA0.getIndex()], fC = heFaceArr[heC0.getIndex()];
    Vertex vA = heA0.vertex(), vB = heA1.vertex(), vC = heC0.vertex();
    Halfedge heB0 = heA0.twin();
    Halfedge heB0prev;
    for (Halfedge he : vB.incomingHalfedges()) {
      if (!he.isInterior()) {
        heB0prev = he;
        break;
      }
    }
    Halfedge heB0next = heB0.next();
    const size_t loopSlot = heFaceArr[heB0.getIndex()];
    const bool vCIsBoundary = vC.isBoundary();

    reassignOutgoing(vA, vB);
    heNextArr[heC1.getIndex()] = heA1.getIndex();
    heNextArr[heA1.getIndex()] = heC0.getIndex();
    heNextArr[heB0prev.getIndex()] = heB0next.getIndex();
    heFaceArr[heA1.getIndex()] = fC;
    if (!vCIsBoundary) vHalfedgeArr[vC.getIndex()] = heC0.getIndex();
    fHalfedgeArr[fC] = heC0.getIndex();
    fHalfedgeArr[loopSlot] = heB0next.getIndex(); // vB's halfedge along the boundary is untouched
    deleteEdgeTriple(heA0.edge());
    deleteEdgeTriple(heA2.edge());
    deleteElement(vA);
    deleteElement(Face(this, fA));
    return vB;
  }

  Halfedge heA0 = e.halfedge();
  if (heA0.vertex().isBoundary() && heA0.twin().vertex().isBoundary()) return Vertex();
  if (heA0.vertex().isBoundary()) heA0 = heA0.twin(); // remove the interior endpoint
  if (pinches(heA0)) return Vertex();
  const size_t degreeA = heA0.vertex().degree();
  if (degreeA < 3) {
    refuse("collapseEdgeTriangular", std::to_string(e),
           "its endpoint " + std::to_string(heA0.vertex()) + " is interior of degree " + std::to_string(degreeA) +
               ", collapsing needs degree 3 or more");
  }

  // fA = (vA, vB, vC) on heA0, fB = (vB, vA, vD) on its twin; vA merges into vB, and the edges
  // vC-vA, vA-vD disappear with fA, fB. Faces fC (across vC-vA) and fD (across vA-vD) take the
  // surviving sides vB-vC and vD-vB.
  Halfedge heA1 = heA0.next(), heA2 = heA1.next();
  Halfedge heB0 = heA0.twin(), heB1 = heB0.next(), heB2 = heB1.next();
  Halfedge heC2 = heA2.twin(), heC0 = heC2.next(), heC1 = heC0.next();
  const size_t fA = heFaceArr[heA0.getIndex()], fB = heFaceArr[heB0.getIndex()], fC = heFaceArr[heC0.getIndex()];
  Vertex vA = heA0.vertex(), vB = heB0.vertex(), vC = heC0.vertex();
  // Boundary status before any write (a boundary vertex keeps its halfedge along the boundary).
  const bool vBIsBoundary = vB.isBoundary(), vCIsBoundary = vC.isBoundary();

  if (degreeA > 3) {
    Halfedge heD1 = heB1.twin(), heD2 = heD1.next(), heD0 = heD2.next();
    const size_t fD = heFaceArr[heD0.getIndex()];
    Vertex vD = heD1.vertex();
    const bool vDIsBoundary = vD.isBoundary();
    reassignOutgoing(vA, vB);
    heNextArr[heD0.getIndex()] = heB2.getIndex();
    heNextArr[heB2.getIndex()] = heD2.getIndex();
    heNextArr[heC1.getIndex()] = heA1.getIndex();
    heNextArr[heA1.getIndex()] = heC0.getIndex();
    heFaceArr[heB2.getIndex()] = fD;
    heFaceArr[heA1.getIndex()] = fC;
    fHalfedgeArr[fC] = heC0.getIndex();
    fHalfedgeArr[fD] = heD0.getIndex();
    if (!vBIsBoundary) vHalfedgeArr[vB.getIndex()] = heA1.getIndex();
    if (!vCIsBoundary) vHalfedgeArr[vC.getIndex()] = heC0.getIndex();
    if (!vDIsBoundary) vHalfedgeArr[vD.getIndex()] = heB2.getIndex();
  } else {
    // Degree 3: fA, fB and fC are vA's whole star; fC becomes the triangle (vB, vC, vD).
    Vertex vD = heC1.vertex();
    const bool vDIsBoundary = vD.isBoundary();
    heNextArr[heA1.getIndex()] = heC0.getIndex();
    heNextArr[heC0.getIndex()] = heB2.getIndex();
    heNextArr[heB2.getIndex()] = heA1.getIndex();
    heFaceArr[heB2.getIndex()] = fC;
    heFaceArr[heA1.getIndex()] = fC;
    fHalfedgeArr[fC] = heC0.getIndex();
    if (!vBIsBoundary) vHalfedgeArr[vB.getIndex()] = heA1.getIndex();
    if (!vCIsBoundary) vHalfedgeArr[vC.getIndex()] = heC0.getIndex();
    if (!vDIsBoundary) vHalfedgeArr[vD.getIndex()] = heB2.getIndex();
  }
  deleteEdgeTriple(e);
  deleteEdgeTriple(heB1.edge());
  deleteEdgeTriple(heA2.edge());
  deleteElement(vA);
  deleteElement(Face(this, fA));
  deleteElement(Face(this, fB));
  return vB;
}

Face ManifoldSurfaceMesh::removeEdge(Edge e) {
  requireLive(this, "removeEdge", e);
  if (e.isBoundary()) refuse("removeEdge", std::to_string(e), "a boundary edge (not implemented)");

  // The sides of both faces but e, in order: fA's after e.halfedge(), then fB's after its twin.
  const Halfedge toRemove[2] = {e.halfedge(), e.halfedge().twin()};
  std::vector<size_t> ring;
  for (Halfedge heStart : toRemove) {
    for (Halfedge he = heStart.next(); he != heStart; he = he.next()) {
      if (he.edge() == e) return Face(); // e twice around the faces (also: the same face on both sides)
      ring.push_back(he.getIndex());
    }
  }
  const size_t keepFace = heFaceArr[toRemove[0].getIndex()];
  const size_t src = heVertexArr[toRemove[0].getIndex()], dst = heVertexArr[toRemove[1].getIndex()];
  const size_t altSrc = heNextArr[toRemove[1].getIndex()], altDst = heNextArr[toRemove[0].getIndex()];

  for (size_t i = 0; i < ring.size(); i++) {
    heNextArr[ring[i]] = ring[(i + 1) % ring.size()];
    heFaceArr[ring[i]] = keepFace;
  }
  if (vHalfedgeArr[src] / 2 == e.getIndex()) vHalfedgeArr[src] = altSrc;
  if (vHalfedgeArr[dst] / 2 == e.getIndex()) vHalfedgeArr[dst] = altDst;
  fHalfedgeArr[keepFace] = ring[0];
  deleteElement(toRemove[1].face());
  deleteEdgeTriple(e);
  return Face(this, keepFace);
}

Face ManifoldSurfaceMesh::removeVertex(Vertex v) {
  requireLive(this, "removeVertex", v);
  if (v.isBoundary()) refuse("removeVertex", std::to_string(v), "a boundary vertex (not implemented)");

  // The merged face must meet every edge and every vertex once: otherwise Face(), unchanged.
  std::unordered_set<size_t> uniqueEdges, uniqueVertices{v.getIndex()};
  std::vector<Halfedge> toRemove;
  for (Halfedge he : v.outgoingHalfedges()) {
    if (!uniqueEdges.insert(he.edge().getIndex()).second) return Face();
    toRemove.push_back(he);
  }
  // The far sides of v's faces, clockwise (outgoingHalfedges() turns clockwise; each face's run,
  // collected counter-clockwise, is reversed).
  std::vector<size_t> ring;
  for (Halfedge outgoingHe : toRemove) {
    const size_t runStart = ring.size();
    Halfedge ringHe = outgoingHe.next();
    while (true) {
      if (!uniqueEdges.insert(ringHe.edge().getIndex()).second) return Face();
      if (!uniqueVertices.insert(ringHe.vertex().getIndex()).second) return Face();
      ring.push_back(ringHe.getIndex());
      ringHe = ringHe.next();
      if (ringHe.next() == outgoingHe) break;
    }
    std::reverse(ring.begin() + runStart, ring.end());
  }
  // A vertex of degree 2 between two triangles on a double edge would leave a face of two sides
  // (the reference makes it; a face has three sides or more).
  if (ring.size() < 3) return Face();

  const size_t keepFace = heFaceArr[toRemove[0].getIndex()];
  const size_t n = ring.size();
  for (size_t i = 0; i < n; i++) {
    heNextArr[ring[i]] = ring[(i + n - 1) % n]; // the list runs clockwise
    heFaceArr[ring[i]] = keepFace;
  }
  for (Halfedge outHe : toRemove) {
    const size_t w = heVertexArr[outHe.getIndex() ^ 1];
    // Only when it is removed: a boundary neighbour keeps its halfedge along the boundary.
    if (vHalfedgeArr[w] == (outHe.getIndex() ^ 1)) vHalfedgeArr[w] = heNextArr[outHe.getIndex()];
  }
  fHalfedgeArr[keepFace] = ring[0];
  for (Halfedge he : toRemove) {
    const size_t f = heFaceArr[he.getIndex()];
    deleteEdgeTriple(he.edge());
    if (f != keepFace) deleteElement(Face(this, f));
  }
  deleteElement(v);
  return Face(this, keepFace);
}

bool ManifoldSurfaceMesh::removeFaceAlongBoundary(Face f) {
  requireLive(this, "removeFaceAlongBoundary", f);
  if (f.isBoundaryLoop()) refuse("removeFaceAlongBoundary", std::to_string(f), "the face is a boundary loop");

  Halfedge heB;
  size_t bCount = 0;
  for (Halfedge he : f.adjacentHalfedges()) {
    if (!he.twin().isInterior()) {
      bCount++;
      heB = he;
    }
  }
  if (bCount == 0) refuse("removeFaceAlongBoundary", std::to_string(f), "the face has no boundary edge");
  if (bCount > 1) return false; // ears and whole components: not implemented (as in the reference)

  // heB (u -> w) is the boundary side, heT its exterior twin. The other sides of f, heBNext ...
  // heBPrev, join the loop between heTPrev and heTNext.
  Halfedge heBNext = heB.next(), heBPrev = heB.prevOrbitFace();
  Halfedge heT = heB.twin(), heTNext = heT.next(), heTPrev = heT.prevOrbitVertex();
  const size_t loopSlot = heFaceArr[heT.getIndex()];
  // The corners strictly between w and u would become boundary vertices: they must not be
  // already (a bowtie). The reference checks heBPrev's tail only, which on a triangle is all.
  std::vector<Vertex> newBoundary;
  for (Halfedge he = heBNext.next(); he != heB; he = he.next()) {
    if (he.vertex().isBoundary()) return false;
    newBoundary.push_back(he.vertex());
  }

  const size_t degree = f.degree();
  for (Halfedge he : f.adjacentHalfedges()) {
    if (he != heB) heFaceArr[he.getIndex()] = loopSlot; // heB goes with its edge below
  }
  nInteriorHalfedgesCount -= degree - 1;
  heNextArr[heBPrev.getIndex()] = heTNext.getIndex();
  heNextArr[heTPrev.getIndex()] = heBNext.getIndex();
  vHalfedgeArr[heTNext.vertex().getIndex()] = heBPrev.getIndex() ^ 1;
  for (Vertex v : newBoundary) ensureVertexHasBoundaryHalfedge(v);
  fHalfedgeArr[loopSlot] = heTNext.getIndex();
  for (Halfedge he = heBNext; he != heTNext;) {
    Halfedge next = he.next(); // before the relabelling of he's edge
    ensureEdgeHasInteriorHalfedge(he.edge());
    he = next;
  }
  deleteElement(f);
  deleteEdgeTriple(heB.edge());
  return true;
}

} // namespace surface
} // namespace geometrycentral
