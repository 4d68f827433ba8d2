// Mutations of a SurfaceMesh: edge flips (general and manifold meshes) and the general-mesh edits
// that repair non-manifold or inconsistently oriented input (invert, duplicate, separate, orient).
//
// Conventions kept by every edit here (validateConnectivity() checks them):
// - G: each vertex's outgoing and incoming lists stay circular and in increasing halfedge order
//   (removeFromVertexLists before a halfedge's tail or next() changes, addToVertexLists after);
//   h.orientation() is true iff h leaves the same vertex as h.edge().halfedge(), so an edit that
//   reverses halfedges recomputes the orientations of their sibling cycles.
// - Which halfedge each vertex, face and edge points to afterwards, which slots new elements take
//   and the order of sibling cycles follow geometry-central, so that an edit sequence followed by
//   compress() numbers the elements as it does.

#include "geometrycentral/surface/surface_mesh.h"

#include "mesh/disjoint_sets.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace geometrycentral {
namespace surface {

namespace {

const char* prefixOf(Halfedge) { return "he"; }
const char* prefixOf(Edge) { return "e"; }
const char* prefixOf(Face) { return "f"; }

size_t indexSizeOf(const SurfaceMesh& mesh, Halfedge) { return mesh.halfedgeIndexSize(); }
size_t indexSizeOf(const SurfaceMesh& mesh, Edge) { return mesh.edgeIndexSize(); }
size_t indexSizeOf(const SurfaceMesh& mesh, Face) { return mesh.faceIndexSize(); }

// "f_12", "he_3", "e_null".
template <typename E>
std::string nameOf(E e) {
  return std::string(prefixOf(e)) + "_" + (e.getIndex() == INVALID_IND ? "null" : std::to_string(e.getIndex()));
}

// Throws std::invalid_argument "op(f_12): ..." unless e is a live element of `mesh`.
template <typename E>
void requireLive(const SurfaceMesh& mesh, const char* op, E e) {
  if (e.getMesh() != &mesh || e.getIndex() >= indexSizeOf(mesh, e) || e.isDead()) {
    throw std::invalid_argument(std::string(op) + "(" + nameOf(e) + "): not a live element of this mesh" +
                                (e.getMesh() != &mesh && e.getMesh() != nullptr ? " (it belongs to another mesh)" : ""));
  }
}

// True when an edge joins a and b. On M: a's outgoing halfedges by twin().next(), whose twins' tails
// are a's neighbours (the incoming halfedges connectingEdge() also walks are those twins).
bool areAdjacent(SurfaceMesh& mesh, Vertex a, Vertex b) {
  if (!mesh.usesImplicitTwin()) return mesh.connectingEdge(a, b) != Edge();
  const std::vector<size_t>& next = mesh.rawHalfedgeNext();
  const std::vector<size_t>& tail = mesh.rawHalfedgeVertex();
  const size_t start = mesh.rawVertexHalfedge()[a.getIndex()];
  size_t h = start;
  do {
    if (tail[h ^ 1] == b.getIndex()) return true;
    h = next[h ^ 1];
  } while (h != start);
  return false;
}

std::runtime_error generalMeshOnly(const std::string& call, const std::string& why) {
  return std::runtime_error(call + ": " + why + " (use a general SurfaceMesh)");
}

} // namespace

void SurfaceMesh::resetSiblingOrientations(size_t e) {
  const size_t first = eHalfedgeArr[e], tail = heVertexArr[first];
  size_t h = first;
  do {
    heOrientArr[h] = heVertexArr[h] == tail;
    h = heSiblingArr[h];
  } while (h != first);
}

void SurfaceMesh::rebuildVertexLists() {
  // One pass in increasing halfedge order appends each halfedge to its tail's outgoing list and
  // its tip's incoming list; closing the lists afterwards makes them circular, start = smallest.
  std::fill(vHeOutStartArr.begin(), vHeOutStartArr.end(), INVALID_IND);
  std::fill(vHeInStartArr.begin(), vHeInStartArr.end(), INVALID_IND);
  std::vector<size_t> lastOut(vHalfedgeArr.size(), INVALID_IND), lastIn(vHalfedgeArr.size(), INVALID_IND);
  for (size_t h = 0; h < nHalfedgesFillCount; h++) {
    if (heNextArr[h] == INVALID_IND) continue;
    const size_t tail = heVertexArr[h], tip = heVertexArr[heNextArr[h]];
    (lastOut[tail] == INVALID_IND ? vHeOutStartArr[tail] : heVertOutNextArr[lastOut[tail]]) = h;
    (lastIn[tip] == INVALID_IND ? vHeInStartArr[tip] : heVertInNextArr[lastIn[tip]]) = h;
    lastOut[tail] = lastIn[tip] = h;
  }
  for (size_t v = 0; v < vHalfedgeArr.size(); v++) {
    if (lastOut[v] != INVALID_IND) heVertOutNextArr[lastOut[v]] = vHeOutStartArr[v];
    if (lastIn[v] != INVALID_IND) heVertInNextArr[lastIn[v]] = vHeInStartArr[v];
  }
}

// ---- flip

bool SurfaceMesh::flip(Edge e, bool preventSelfEdges) {
  requireLive(*this, "flip", e);
  if (e.isBoundary()) return false;

  // The diamond: face fa = (a, b, c) through a1 = e.halfedge() (a -> b), fb through its sibling b1.
  const Halfedge a1 = e.halfedge(), a2 = a1.next(), a3 = a2.next();
  if (a3.next() != a1) return false; // fa is not a triangle
  const Halfedge b1 = a1.sibling(), b2 = b1.next(), b3 = b2.next();
  if (b3.next() != b1) return false; // fb is not a triangle
  if (b1.sibling() != a1) return false; // three or more faces on the edge
  if (a2 == b1 || b2 == a1) return false; // an endpoint of degree 1 (both halfedges in one face)

  // The vertices opposite the edge, whatever the faces' orientations. preventSelfEdges refuses an
  // edge c–d that exists already (the reference's test) or would be a loop (c == d).
  const Vertex c = a3.vertex(), d = b3.vertex();
  if (preventSelfEdges && (c == d || areAdjacent(*this, c, d))) return false;

  // A loop edge (a == b, from an earlier flip without preventSelfEdges) has no direction: both its
  // halfedges count as aligned, and inverting a face cannot change that, so it is flipped as if its
  // faces agreed (the combinatorial rotation below is valid either way).
  const bool isLoop = a1.vertex() == a1.tipVertex();
  if (a1.orientation() == b1.orientation() && !isLoop) {
    // G only (on M siblings are twins, oriented oppositely): the faces disagree. As the reference
    // does, invert fa, flip the now consistent diamond (which cannot fail: the tests above do not
    // depend on fa's orientation), and invert fa again; a1 stays in fa.
    const Face fa = a1.face();
    invertOrientation(fa);
    flip(e, false);
    invertOrientation(fa);
    return true;
  }

  const size_t ia1 = a1.getIndex(), ia2 = a2.getIndex(), ia3 = a3.getIndex();
  const size_t ib1 = b1.getIndex(), ib2 = b2.getIndex(), ib3 = b3.getIndex();
  const size_t va = a1.vertex().getIndex(), vb = b1.vertex().getIndex();
  const size_t fa = a1.face().getIndex(), fb = b1.face().getIndex();
  // a and b lose a1 and b1 as outgoing halfedges; c and d keep theirs (a3 and b3 still leave them).
  const bool aLeavesByA1 = vHalfedgeArr[va] == ia1, bLeavesByB1 = vHalfedgeArr[vb] == ib1;
  if (!useImplicitTwinFlag) {
    removeFromVertexLists(a1);
    removeFromVertexLists(b1);
  }
  if (aLeavesByA1) vHalfedgeArr[va] = ib2;
  if (bLeavesByB1) vHalfedgeArr[vb] = ia2;
  fHalfedgeArr[fa] = ia1;
  fHalfedgeArr[fb] = ib1;
  // fa = (c, d, b): a1 (c -> d), b3 (d -> b), a2 (b -> c); fb = (d, c, a): b1, a3, b2.
  heNextArr[ia1] = ib3;
  heNextArr[ib3] = ia2;
  heNextArr[ia2] = ia1;
  heNextArr[ib1] = ia3;
  heNextArr[ia3] = ib2;
  heNextArr[ib2] = ib1;
  heVertexArr[ia1] = c.getIndex();
  heVertexArr[ib1] = d.getIndex();
  heFaceArr[ia3] = fb;
  heFaceArr[ib3] = fa;
  if (!useImplicitTwinFlag) {
    addToVertexLists(a1);
    addToVertexLists(b1);
    // a1 (still e.halfedge()) and b1 run opposite ways, so their orientations stay, except on a
    // loop c -> c (only without preventSelfEdges), where both leave c and so count as aligned.
    if (c == d || isLoop) resetSiblingOrientations(e.getIndex());
  }
  modificationTickCount++; // no element added or removed: the mesh stays compressed
  return true;
}

// ---- General-mesh edits

void SurfaceMesh::invertOrientation(Face f) {
  requireLive(*this, "invertOrientation", f);
  if (useImplicitTwinFlag) {
    throw generalMeshOnly("invertOrientation(" + nameOf(f) + ")", "a ManifoldSurfaceMesh is consistently oriented");
  }
  // Sides h_0 .. h_{k-1} from f.halfedge(), tails v_0 .. v_{k-1}. Reversed, h_i runs v_{i+1} -> v_i
  // and is followed by h_{i-1}; f.halfedge() stays h_0 and each v_{i+1} points to h_i, as in the
  // reference.
  std::vector<size_t> sides, tails;
  for (Halfedge h : f.adjacentHalfedges()) {
    sides.push_back(h.getIndex());
    tails.push_back(h.vertex().getIndex());
  }
  for (size_t h : sides) removeFromVertexLists(Halfedge(this, h));
  const size_t k = sides.size();
  for (size_t i = 0; i < k; i++) {
    heVertexArr[sides[i]] = tails[(i + 1) % k];
    vHalfedgeArr[tails[(i + 1) % k]] = sides[i];
    heNextArr[sides[i]] = sides[(i + k - 1) % k];
  }
  for (size_t h : sides) addToVertexLists(Halfedge(this, h));
  for (size_t h : sides) resetSiblingOrientations(heEdgeArr[h]);
  modificationTickCount++; // no element added or removed: the mesh stays compressed
}

Face SurfaceMesh::duplicateFace(Face f) {
  requireLive(*this, "duplicateFace", f);
  if (useImplicitTwinFlag) {
    throw generalMeshOnly("duplicateFace(" + nameOf(f) + ")", "a face on the same edges makes them non-manifold");
  }
  std::vector<size_t> sides;
  for (Halfedge h : f.adjacentHalfedges()) sides.push_back(h.getIndex());
  const Face copy = getNewFace();
  std::vector<size_t> copies;
  for (size_t old : sides) {
    const size_t h = getNewHalfedge(true).getIndex();
    heVertexArr[h] = heVertexArr[old];
    heFaceArr[h] = copy.getIndex();
    heEdgeArr[h] = heEdgeArr[old];
    heOrientArr[h] = heOrientArr[old]; // same direction on the same edge
    heSiblingArr[h] = heSiblingArr[old]; // right after the original in its sibling cycle
    heSiblingArr[old] = h;
    copies.push_back(h);
  }
  for (size_t i = 0; i < copies.size(); i++) heNextArr[copies[i]] = copies[(i + 1) % copies.size()];
  fHalfedgeArr[copy.getIndex()] = copies[0];
  for (size_t h : copies) addToVertexLists(Halfedge(this, h));
  return copy;
}

Edge SurfaceMesh::separateToNewEdge(Halfedge heA, Halfedge heB) {
  const std::string call = "separateToNewEdge(" + nameOf(heA) + ", " + nameOf(heB) + ")";
  requireLive(*this, "separateToNewEdge", heA);
  requireLive(*this, "separateToNewEdge", heB);
  if (useImplicitTwinFlag) throw generalMeshOnly(call, "every edge of a ManifoldSurfaceMesh has two halfedges already");
  if (heA.edge() != heB.edge()) {
    throw std::invalid_argument(call + ": the halfedges lie on different edges (" + nameOf(heA.edge()) + " and " +
                                nameOf(heB.edge()) + ")");
  }
  if (heA == heB) throw std::invalid_argument(call + ": the two halfedges must be distinct");
  const Edge e = heA.edge();
  if (e.degree() <= 2) return e; // already only these two: nothing to separate

  const Edge fresh = getNewEdge();
  // e keeps its other halfedges; its halfedge() becomes the first of them along the sibling cycle.
  for (Halfedge h : e.adjacentHalfedges()) {
    if (h != heA && h != heB) {
      eHalfedgeArr[e.getIndex()] = h.getIndex();
      break;
    }
  }
  removeFromSiblingCycle(heA);
  removeFromSiblingCycle(heB);
  resetSiblingOrientations(e.getIndex());
  const size_t a = heA.getIndex(), b = heB.getIndex();
  heEdgeArr[a] = heEdgeArr[b] = fresh.getIndex();
  heSiblingArr[a] = b;
  heSiblingArr[b] = a;
  eHalfedgeArr[fresh.getIndex()] = a;
  resetSiblingOrientations(fresh.getIndex());
  return fresh;
}

void SurfaceMesh::separateNonmanifoldEdges() {
  // Peel e.halfedge() and its sibling off onto a new edge until at most two halfedges remain (the
  // reference's policy). New edges have two halfedges each, so the edges existing now suffice.
  const size_t nEdgesBefore = nEdgesFillCount;
  for (size_t i = 0; i < nEdgesBefore; i++) {
    if (eHalfedgeArr[i] == INVALID_IND) continue;
    const Edge e(this, i);
    while (!e.isManifold()) separateToNewEdge(e.halfedge(), e.halfedge().sibling());
  }
}

VertexData<Vertex> SurfaceMesh::separateNonmanifoldVertices() {
  for (Edge e : edges()) {
    if (!e.isManifold()) {
      throw std::runtime_error("separateNonmanifoldVertices: " + nameOf(e) + " has " + std::to_string(e.degree()) +
                               " faces; the mesh must be edge-manifold (call separateNonmanifoldEdges() first)");
    }
  }
  // Corners (one per halfedge) that meet across an interior edge at the same vertex share a fan:
  // siblings running the same way share their tails and their tips, opposite ones swap them.
  DisjointSets fans(nHalfedgesFillCount);
  for (Edge e : edges()) {
    if (e.isBoundary()) continue;
    const Halfedge hA = e.halfedge(), hB = hA.sibling();
    if (hA.orientation() == hB.orientation()) {
      fans.merge(hA.getIndex(), hB.getIndex());
      fans.merge(hA.next().getIndex(), hB.next().getIndex());
    } else {
      fans.merge(hA.next().getIndex(), hB.getIndex());
      fans.merge(hA.getIndex(), hB.next().getIndex());
    }
  }
  // Corners in index order: a vertex keeps its first fan; each later fan gets a new vertex. Every
  // vertex ends up pointing to its last corner.
  VertexData<Vertex> parents(*this);
  std::vector<size_t> fanVertex(nHalfedgesFillCount, INVALID_IND);
  std::vector<char> kept(nVerticesFillCount, 0);
  const size_t nHalfedgesNow = nHalfedgesFillCount;
  for (size_t h = 0; h < nHalfedgesNow; h++) {
    if (heNextArr[h] == INVALID_IND) continue;
    const size_t fan = fans.find(h), original = heVertexArr[h];
    if (fanVertex[fan] == INVALID_IND) {
      if (kept[original]) {
        const Vertex added = getNewVertex();
        fanVertex[fan] = added.getIndex();
        parents[added] = Vertex(this, original);
      } else {
        kept[original] = 1;
        fanVertex[fan] = original;
        parents[Vertex(this, original)] = Vertex(this, original);
      }
    }
    heVertexArr[h] = fanVertex[fan];
    vHalfedgeArr[fanVertex[fan]] = h;
  }
  if (!useImplicitTwinFlag) rebuildVertexLists();
  modificationTickCount++;
  return parents;
}

void SurfaceMesh::greedilyOrientFaces() {
  // Depth-first over faces in index order (a stack, as the reference): a face reached across a
  // manifold edge that the two faces run the same way is inverted to agree with the face it was
  // reached from. Boundary and non-manifold edges do not connect.
  std::vector<char> reached(nFacesFillCount, 0);
  std::vector<size_t> stack;
  for (size_t seed = 0; seed < nFacesFillCount; seed++) {
    if (fHalfedgeArr[seed] == INVALID_IND || reached[seed]) continue;
    reached[seed] = 1;
    stack.push_back(seed);
    while (!stack.empty()) {
      const Face f(this, stack.back());
      stack.pop_back();
      for (Halfedge h : f.adjacentHalfedges()) {
        const Edge e = h.edge();
        if (e.isBoundary() || !e.isManifold()) continue;
        const Face g = h.sibling().face();
        if (reached[g.getIndex()]) continue;
        if (!e.isOriented()) invertOrientation(g);
        reached[g.getIndex()] = 1;
        stack.push_back(g.getIndex());
      }
    }
  }
}

} // namespace surface
} // namespace geometrycentral
