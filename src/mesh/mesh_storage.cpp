// Element storage under mutation: new slots, dead slots, the general mesh's vertex lists and
// sibling cycles, and compress().
//
// Buffers grow by a factor of 5/4 (at least 16 slots): geometric, so an insertion costs amortised
// O(1) and containers are copied O(1) times per element, while the unused tail stays below a
// quarter of the buffer. Every growth runs the element kind's expand callbacks (MeshData resizes
// there). compress() keeps the relative order of the live elements of each kind and shrinks every
// buffer to the element count.

#include "geometrycentral/surface/surface_mesh.h"

#include <algorithm>
#include <stdexcept>

namespace geometrycentral {
namespace surface {

namespace {

size_t grownCapacity(size_t capacity) { return std::max(capacity + capacity / 4, capacity + 16); }

// Resizes to exactly `size` slots (std::vector::resize alone may double the allocation), filling
// new slots with `value`.
template <typename T>
void growTo(std::vector<T>& array, size_t size, T value) {
  array.reserve(size);
  array.resize(size, value);
}

// out[i] = in[newToOld[i]], in a buffer of exactly the new size.
template <typename T>
std::vector<T> permuted(const std::vector<T>& in, const std::vector<size_t>& newToOld) {
  std::vector<T> out(newToOld.size());
  for (size_t i = 0; i < newToOld.size(); i++) out[i] = in[newToOld[i]];
  return out;
}

// Replaces every index x (other than INVALID_IND) by oldToNew[x].
void renumber(std::vector<size_t>& values, const std::vector<size_t>& oldToNew) {
  for (size_t& x : values) {
    if (x != INVALID_IND) x = oldToNew[x];
  }
}

// The live slots of [0, fill) in order (new -> old) and the inverse map (old -> new).
template <typename IsLive>
void liveSlots(size_t fill, IsLive isLive, std::vector<size_t>& newToOld, std::vector<size_t>& oldToNew) {
  newToOld.clear();
  oldToNew.assign(fill, INVALID_IND);
  for (size_t i = 0; i < fill; i++) {
    if (!isLive(i)) continue;
    oldToNew[i] = newToOld.size();
    newToOld.push_back(i);
  }
}

template <typename Callbacks, typename Argument>
void runCallbacks(Callbacks& callbacks, const Argument& argument) {
  for (auto& f : callbacks) f(argument);
}

} // namespace

void SurfaceMesh::setFillCountsToCounts() {
  nHalfedgesFillCount = nHalfedgesCount;
  nVerticesFillCount = nVerticesCount;
  nEdgesFillCount = nEdgesCount;
  nEdgesCapacityCount = nEdgesCount;
  nFacesFillCount = nFacesCount;
  nBoundaryLoopsFillCount = nBoundaryLoopsCount;
  isCompressedFlag = true;
}

// ---- New elements

Vertex SurfaceMesh::getNewVertex() {
  if (nVerticesFillCount == vHalfedgeArr.size()) {
    const size_t capacity = grownCapacity(vHalfedgeArr.size());
    growTo(vHalfedgeArr, capacity, INVALID_IND);
    if (!useImplicitTwinFlag) {
      growTo(vHeOutStartArr, capacity, INVALID_IND);
      growTo(vHeInStartArr, capacity, INVALID_IND);
    }
    runCallbacks(vertexExpandCallbackList, capacity);
  }
  nVerticesCount++;
  markModified();
  return Vertex(this, nVerticesFillCount++);
}

Halfedge SurfaceMesh::getNewHalfedge(bool isInterior) {
  if (useImplicitTwinFlag) throw std::logic_error("getNewHalfedge: a manifold mesh creates halfedges in twin pairs");
  if (nHalfedgesFillCount == heNextArr.size()) {
    const size_t capacity = grownCapacity(heNextArr.size());
    for (std::vector<size_t>* array : {&heNextArr, &heVertexArr, &heFaceArr, &heEdgeArr, &heSiblingArr,
                                       &heVertOutNextArr, &heVertInNextArr}) {
      growTo(*array, capacity, INVALID_IND);
    }
    growTo(heOrientArr, capacity, char(0));
    runCallbacks(halfedgeExpandCallbackList, capacity);
  }
  nHalfedgesCount++;
  if (isInterior) nInteriorHalfedgesCount++;
  markModified();
  return Halfedge(this, nHalfedgesFillCount++);
}

Edge SurfaceMesh::getNewEdge() {
  if (useImplicitTwinFlag) throw std::logic_error("getNewEdge: a manifold mesh creates edges with their halfedges");
  if (nEdgesFillCount == nEdgesCapacityCount) {
    nEdgesCapacityCount = grownCapacity(nEdgesCapacityCount);
    growTo(eHalfedgeArr, nEdgesCapacityCount, INVALID_IND);
    runCallbacks(edgeExpandCallbackList, nEdgesCapacityCount);
  }
  nEdgesCount++;
  markModified();
  return Edge(this, nEdgesFillCount++);
}

Halfedge SurfaceMesh::getNewEdgeTriple(bool onBoundary) {
  if (!useImplicitTwinFlag) {
    Halfedge h = getNewHalfedge(true);
    Halfedge t = getNewHalfedge(!onBoundary);
    Edge e = getNewEdge();
    heEdgeArr[h.getIndex()] = heEdgeArr[t.getIndex()] = e.getIndex();
    heSiblingArr[h.getIndex()] = t.getIndex();
    heSiblingArr[t.getIndex()] = h.getIndex();
    heOrientArr[h.getIndex()] = 1;
    heOrientArr[t.getIndex()] = 0;
    eHalfedgeArr[e.getIndex()] = h.getIndex();
    return h;
  }
  // Implicit twins: halfedges 2e and 2e + 1 belong to edge e, so both buffers grow together.
  if (nHalfedgesFillCount + 2 > heNextArr.size()) {
    const size_t capacity = 2 * grownCapacity(heNextArr.size() / 2);
    for (std::vector<size_t>* array : {&heNextArr, &heVertexArr, &heFaceArr}) growTo(*array, capacity, INVALID_IND);
    nEdgesCapacityCount = capacity / 2;
    runCallbacks(halfedgeExpandCallbackList, capacity);
    runCallbacks(edgeExpandCallbackList, nEdgesCapacityCount);
  }
  const size_t h = nHalfedgesFillCount;
  nHalfedgesFillCount += 2;
  nHalfedgesCount += 2;
  nInteriorHalfedgesCount += onBoundary ? 1 : 2;
  nEdgesFillCount++;
  nEdgesCount++;
  markModified();
  return Halfedge(this, h);
}

void SurfaceMesh::expandFaceStorage() {
  const size_t oldSize = fHalfedgeArr.size(), newSize = grownCapacity(oldSize), shift = newSize - oldSize;
  growTo(fHalfedgeArr, newSize, INVALID_IND);
  // Boundary loop bl lives in slot size − 1 − bl: move the loops to the new back.
  for (size_t bl = 0; bl < nBoundaryLoopsFillCount; bl++) {
    fHalfedgeArr[newSize - 1 - bl] = fHalfedgeArr[oldSize - 1 - bl];
    fHalfedgeArr[oldSize - 1 - bl] = INVALID_IND;
  }
  if (useImplicitTwinFlag && nBoundaryLoopsFillCount > 0) { // exterior halfedges name their loop's slot
    for (size_t h = 0; h < nHalfedgesFillCount; h++) {
      if (heNextArr[h] != INVALID_IND && heFaceArr[h] != INVALID_IND && heFaceArr[h] >= nFacesFillCount) {
        heFaceArr[h] += shift;
      }
    }
  }
  runCallbacks(faceExpandCallbackList, newSize);
}

Face SurfaceMesh::getNewFace() {
  if (nFacesFillCount + nBoundaryLoopsFillCount == fHalfedgeArr.size()) expandFaceStorage();
  nFacesCount++;
  markModified();
  return Face(this, nFacesFillCount++);
}

BoundaryLoop SurfaceMesh::getNewBoundaryLoop() {
  if (!useImplicitTwinFlag) throw std::logic_error("getNewBoundaryLoop: a general mesh has no boundary loops");
  if (nFacesFillCount + nBoundaryLoopsFillCount == fHalfedgeArr.size()) expandFaceStorage();
  nBoundaryLoopsCount++;
  markModified();
  return BoundaryLoop(this, nBoundaryLoopsFillCount++);
}

// ---- Dead elements

void SurfaceMesh::deleteElement(Vertex v) {
  vHalfedgeArr[v.getIndex()] = INVALID_IND;
  if (!useImplicitTwinFlag) vHeOutStartArr[v.getIndex()] = vHeInStartArr[v.getIndex()] = INVALID_IND;
  nVerticesCount--;
  markModified();
}

void SurfaceMesh::deleteElement(Halfedge h) {
  if (useImplicitTwinFlag) throw std::logic_error("deleteElement(Halfedge): a manifold mesh deletes edge triples");
  for (std::vector<size_t>* array : {&heNextArr, &heVertexArr, &heFaceArr, &heEdgeArr, &heSiblingArr,
                                     &heVertOutNextArr, &heVertInNextArr}) {
    (*array)[h.getIndex()] = INVALID_IND;
  }
  heOrientArr[h.getIndex()] = 0;
  nHalfedgesCount--;
  nInteriorHalfedgesCount--; // every halfedge of a general mesh is interior
  markModified();
}

void SurfaceMesh::deleteElement(Edge e) {
  if (useImplicitTwinFlag) throw std::logic_error("deleteElement(Edge): a manifold mesh deletes edge triples");
  eHalfedgeArr[e.getIndex()] = INVALID_IND;
  nEdgesCount--;
  markModified();
}

void SurfaceMesh::deleteEdgeTriple(Edge e) {
  if (!useImplicitTwinFlag) throw std::logic_error("deleteEdgeTriple: only for manifold meshes");
  for (size_t h : {2 * e.getIndex(), 2 * e.getIndex() + 1}) {
    // Interior: the face slot is a face, not a boundary loop (the face itself may be dead already).
    if (heFaceArr[h] < nFacesFillCount) nInteriorHalfedgesCount--;
    heNextArr[h] = heVertexArr[h] = heFaceArr[h] = INVALID_IND;
  }
  nHalfedgesCount -= 2;
  nEdgesCount--;
  markModified();
}

void SurfaceMesh::deleteElement(Face f) {
  fHalfedgeArr[f.getIndex()] = INVALID_IND;
  nFacesCount--;
  markModified();
}

void SurfaceMesh::deleteElement(BoundaryLoop bl) {
  fHalfedgeArr[boundaryLoopIndToFaceInd(bl.getIndex())] = INVALID_IND;
  nBoundaryLoopsCount--;
  markModified();
}

// ---- General meshes: vertex lists and sibling cycles

namespace {

// Inserts x into the circular list through next[] that starts at its smallest member `start`,
// keeping increasing order from start; returns the new start.
size_t insertSorted(std::vector<size_t>& next, size_t start, size_t x) {
  if (start == INVALID_IND) {
    next[x] = x;
    return x;
  }
  size_t p = start;
  if (x < start) {
    while (next[p] != start) p = next[p]; // the largest member precedes x
  } else {
    while (next[p] != start && next[p] < x) p = next[p];
  }
  next[x] = next[p];
  next[p] = x;
  return std::min(start, x);
}

// Unlinks x from the circular list through next[] that starts at `start`; returns the new start
// (INVALID_IND when the list becomes empty).
size_t unlink(std::vector<size_t>& next, size_t start, size_t x) {
  size_t p = x;
  while (next[p] != x) p = next[p];
  const size_t after = next[x];
  next[x] = INVALID_IND;
  if (p == x) return INVALID_IND;
  next[p] = after;
  if (start != x) return start;
  // The new start is the smallest member, which follows the largest one: walk once round.
  size_t smallest = after;
  for (size_t q = next[after]; q != after; q = next[q]) smallest = std::min(smallest, q);
  return smallest;
}

} // namespace

void SurfaceMesh::addToVertexLists(Halfedge h) {
  const size_t tail = heVertexArr[h.getIndex()], tip = heVertexArr[heNextArr[h.getIndex()]];
  vHeOutStartArr[tail] = insertSorted(heVertOutNextArr, vHeOutStartArr[tail], h.getIndex());
  vHeInStartArr[tip] = insertSorted(heVertInNextArr, vHeInStartArr[tip], h.getIndex());
}

void SurfaceMesh::removeFromVertexLists(Halfedge h) {
  const size_t tail = heVertexArr[h.getIndex()], tip = heVertexArr[heNextArr[h.getIndex()]];
  const size_t nextOut = heVertOutNextArr[h.getIndex()];
  vHeOutStartArr[tail] = unlink(heVertOutNextArr, vHeOutStartArr[tail], h.getIndex());
  vHeInStartArr[tip] = unlink(heVertInNextArr, vHeInStartArr[tip], h.getIndex());
  if (vHalfedgeArr[tail] == h.getIndex()) vHalfedgeArr[tail] = nextOut == h.getIndex() ? INVALID_IND : nextOut;
}

void SurfaceMesh::addToSiblingCycle(Halfedge h, Edge e) {
  heEdgeArr[h.getIndex()] = e.getIndex();
  const size_t first = eHalfedgeArr[e.getIndex()];
  if (first == INVALID_IND) {
    eHalfedgeArr[e.getIndex()] = h.getIndex();
    heSiblingArr[h.getIndex()] = h.getIndex();
    heOrientArr[h.getIndex()] = 1;
    return;
  }
  heSiblingArr[h.getIndex()] = heSiblingArr[first];
  heSiblingArr[first] = h.getIndex();
  heOrientArr[h.getIndex()] = heVertexArr[h.getIndex()] == heVertexArr[first];
}

void SurfaceMesh::removeFromSiblingCycle(Halfedge h) {
  const size_t e = heEdgeArr[h.getIndex()];
  size_t p = h.getIndex();
  while (heSiblingArr[p] != h.getIndex()) p = heSiblingArr[p];
  if (p == h.getIndex()) return; // alone on its edge: the caller deletes or refills the edge
  heSiblingArr[p] = heSiblingArr[h.getIndex()];
  heSiblingArr[h.getIndex()] = h.getIndex();
  if (eHalfedgeArr[e] != h.getIndex()) return;
  // The edge's halfedge moves on; orientation() is relative to it.
  const size_t first = p;
  eHalfedgeArr[e] = first;
  if (heOrientArr[first]) return;
  size_t q = first;
  do {
    heOrientArr[q] = !heOrientArr[q];
    q = heSiblingArr[q];
  } while (q != first);
}

// ---- compress()

void SurfaceMesh::compress() {
  if (isCompressedFlag) return;
  std::vector<size_t> newToOld, oldToNew;

  // Halfedges (on M, dead in twin pairs, so the pairs and hence the edges keep their layout).
  liveSlots(nHalfedgesFillCount, [&](size_t h) { return heNextArr[h] != INVALID_IND; }, newToOld, oldToNew);
  heNextArr = permuted(heNextArr, newToOld);
  heVertexArr = permuted(heVertexArr, newToOld);
  heFaceArr = permuted(heFaceArr, newToOld);
  renumber(heNextArr, oldToNew);
  renumber(vHalfedgeArr, oldToNew);
  renumber(fHalfedgeArr, oldToNew);
  if (!useImplicitTwinFlag) {
    heEdgeArr = permuted(heEdgeArr, newToOld);
    heSiblingArr = permuted(heSiblingArr, newToOld);
    heOrientArr = permuted(heOrientArr, newToOld);
    heVertOutNextArr = permuted(heVertOutNextArr, newToOld);
    heVertInNextArr = permuted(heVertInNextArr, newToOld);
    for (std::vector<size_t>* array :
         {&heSiblingArr, &heVertOutNextArr, &heVertInNextArr, &vHeOutStartArr, &vHeInStartArr, &eHalfedgeArr}) {
      renumber(*array, oldToNew);
    }
  }
  runCallbacks(halfedgePermuteCallbackList, newToOld);
  if (useImplicitTwinFlag) {
    std::vector<size_t> edgeNewToOld(newToOld.size() / 2);
    for (size_t e = 0; e < edgeNewToOld.size(); e++) edgeNewToOld[e] = newToOld[2 * e] / 2;
    nEdgesCapacityCount = edgeNewToOld.size();
    runCallbacks(edgePermuteCallbackList, edgeNewToOld);
  } else {
    liveSlots(nEdgesFillCount, [&](size_t e) { return eHalfedgeArr[e] != INVALID_IND; }, newToOld, oldToNew);
    eHalfedgeArr = permuted(eHalfedgeArr, newToOld);
    renumber(heEdgeArr, oldToNew);
    nEdgesCapacityCount = newToOld.size();
    runCallbacks(edgePermuteCallbackList, newToOld);
  }

  // Faces, then boundary loops: the faces take slots [0, F), the loops [F, F + B) in their old
  // slot order, so loop indices (slot size − 1 − bl) keep their relative order.
  {
    const size_t oldSize = fHalfedgeArr.size(), firstLoopSlot = oldSize - nBoundaryLoopsFillCount;
    std::vector<size_t> slotNewToOld, slotOldToNew(oldSize, INVALID_IND);
    for (size_t s = 0; s < oldSize; s++) {
      if ((s < nFacesFillCount || s >= firstLoopSlot) && fHalfedgeArr[s] != INVALID_IND) {
        slotOldToNew[s] = slotNewToOld.size();
        slotNewToOld.push_back(s);
      }
    }
    fHalfedgeArr = permuted(fHalfedgeArr, slotNewToOld);
    renumber(heFaceArr, slotOldToNew);
    const size_t nF = nFacesCount, nBL = nBoundaryLoopsCount;
    std::vector<size_t> faceNewToOld(slotNewToOld.begin(), slotNewToOld.begin() + nF);
    std::vector<size_t> loopNewToOld(nBL);
    for (size_t j = 0; j < nBL; j++) loopNewToOld[nBL - 1 - j] = oldSize - 1 - slotNewToOld[nF + j];
    nFacesFillCount = nF;
    nBoundaryLoopsFillCount = nBL;
    runCallbacks(facePermuteCallbackList, faceNewToOld);
    runCallbacks(boundaryLoopPermuteCallbackList, loopNewToOld);
  }

  liveSlots(nVerticesFillCount, [&](size_t v) { return vHalfedgeArr[v] != INVALID_IND; }, newToOld, oldToNew);
  vHalfedgeArr = permuted(vHalfedgeArr, newToOld);
  if (!useImplicitTwinFlag) {
    vHeOutStartArr = permuted(vHeOutStartArr, newToOld);
    vHeInStartArr = permuted(vHeInStartArr, newToOld);
  }
  renumber(heVertexArr, oldToNew);
  runCallbacks(vertexPermuteCallbackList, newToOld);

  setFillCountsToCounts();
  modificationTickCount++;
  for (auto& f : compressCallbackList) f();
}

} // namespace surface
} // namespace geometrycentral
