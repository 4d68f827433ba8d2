// Element storage under mutation: new slots, dead slots, the general mesh's vertex lists and
// sibling cycles, and compress().
//
// Buffers grow by a factor of 5/4 (at least 16 slots): geometric, so an insertion costs amortised
// O(1) and containers are copied O(1) times per element, while the unused tail stays below a
// quarter of the buffer. Every growth runs the element kind's expand callbacks (MeshData resizes
// there). compress() keeps the relative order of the live elements of each kind and shrinks every
// buffer to the element count.
//
// A growth copies each array into a fresh allocation. Of an edit sequence's time, that memory's
// first touch (a page fault and the kernel's zeroing per 4 KiB page) costs more than the copy
// itself, so fresh buffers of 4 MiB or more are advised for huge pages before their first write
// (utilities/memory_advice.h), and the arrays of one element kind, which grow together, are
// copied concurrently, one per thread. compress() writes each permuted array once, renumbered in
// the same pass, into fresh memory advised the same way.

#include "geometrycentral/surface/surface_mesh.h"
#include "geometrycentral/utilities/memory_advice.h"

#include <algorithm>
#include <exception>
#include <initializer_list>
#include <stdexcept>

namespace geometrycentral {
namespace surface {

namespace {

size_t grownCapacity(size_t capacity) { return std::max(capacity + capacity / 4, capacity + 16); }

// Below this many bytes per array a growth stays on the calling thread (waking the team costs
// more than the copy).
constexpr size_t kConcurrentGrowthBytes = size_t(4) << 20;

// Resizes to exactly `size` slots (std::vector::resize alone may double the allocation), filling
// new slots with `value`, in a fresh allocation advised for huge pages before its first write.
template <typename T>
void growTo(std::vector<T>& array, size_t size, T value) {
  std::vector<T> grown;
  grown.reserve(size);
  adviseHugePages(grown.data(), size * sizeof(T));
  grown.insert(grown.end(), array.begin(), array.end());
  grown.resize(size, value);
  array.swap(grown);
}

// growTo(*array, size, INVALID_IND) for each array, one array per thread when they are large. When
// an allocation fails (std::bad_alloc), every array is cut back to its old size (which never
// reallocates) and the exception is rethrown: the mesh stays as it was.
void growAllTo(std::initializer_list<std::vector<size_t>*> arrays, size_t size) {
  std::vector<std::vector<size_t>*> list(arrays);
  std::vector<size_t> oldSizes;
  for (const std::vector<size_t>* array : list) oldSizes.push_back(array->size());
  std::exception_ptr failure;
  const long long n = static_cast<long long>(list.size());
#pragma omp parallel for schedule(dynamic, 1) if (n > 1 && size * sizeof(size_t) >= kConcurrentGrowthBytes)
  for (long long i = 0; i < n; i++) {
    try {
      growTo(*list[i], size, INVALID_IND);
    } catch (...) {
#pragma omp critical(meshq_grow_failure)
      if (!failure) failure = std::current_exception();
    }
  }
  if (!failure) return;
  for (size_t i = 0; i < list.size(); i++) list[i]->resize(oldSizes[i]);
  std::rethrow_exception(failure);
}

// A buffer of exactly n slots for a pass that writes every slot in order: reserved (nothing
// written yet) and advised for huge pages.
template <typename T>
std::vector<T> freshOutput(size_t n) {
  std::vector<T> out;
  out.reserve(n);
  adviseHugePages(out.data(), n * sizeof(T));
  return out;
}

// out[i] = in[newToOld[i]], in a buffer of exactly the new size.
template <typename T>
std::vector<T> permuted(const std::vector<T>& in, const std::vector<size_t>& newToOld) {
  std::vector<T> out = freshOutput<T>(newToOld.size());
  for (size_t i : newToOld) out.push_back(in[i]);
  return out;
}

// out[i] = oldToNew[in[newToOld[i]]] (INVALID_IND stays): an index array permuted and renumbered
// in one pass.
std::vector<size_t> permutedRenumbered(const std::vector<size_t>& in, const std::vector<size_t>& newToOld,
                                       const std::vector<size_t>& oldToNew) {
  std::vector<size_t> out = freshOutput<size_t>(newToOld.size());
  for (size_t i : newToOld) {
    const size_t x = in[i];
    out.push_back(x == INVALID_IND ? INVALID_IND : oldToNew[x]);
  }
  return out;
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
    if (useImplicitTwinFlag) {
      growAllTo({&vHalfedgeArr}, capacity);
    } else {
      growAllTo({&vHalfedgeArr, &vHeOutStartArr, &vHeInStartArr}, capacity);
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
    // heOrientArr first: when a growth below fails, the others are cut back and it alone stays
    // longer, beyond every index in use.
    growTo(heOrientArr, capacity, char(0));
    growAllTo({&heNextArr, &heVertexArr, &heFaceArr, &heEdgeArr, &heSiblingArr, &heVertOutNextArr, &heVertInNextArr},
              capacity);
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
    const size_t capacity = grownCapacity(nEdgesCapacityCount);
    growAllTo({&eHalfedgeArr}, capacity);
    nEdgesCapacityCount = capacity;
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
    growAllTo({&heNextArr, &heVertexArr, &heFaceArr}, capacity);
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
  // Every kind's map first (no element lives or dies while compressing), so that each array is
  // permuted by its own kind's map and renumbered by its values' kind's map in one pass.
  std::vector<size_t> heNewToOld, heOldToNew, vNewToOld, vOldToNew, eNewToOld, eOldToNew;
  // Halfedges (on M, dead in twin pairs, so the pairs and hence the edges keep their layout).
  liveSlots(nHalfedgesFillCount, [&](size_t h) { return heNextArr[h] != INVALID_IND; }, heNewToOld, heOldToNew);
  liveSlots(nVerticesFillCount, [&](size_t v) { return vHalfedgeArr[v] != INVALID_IND; }, vNewToOld, vOldToNew);
  if (!useImplicitTwinFlag) {
    liveSlots(nEdgesFillCount, [&](size_t e) { return eHalfedgeArr[e] != INVALID_IND; }, eNewToOld, eOldToNew);
  }
  // Faces, then boundary loops: the faces take slots [0, F), the loops [F, F + B) in their old
  // slot order, so loop indices (slot size − 1 − bl) keep their relative order.
  const size_t oldFaceSlots = fHalfedgeArr.size(), firstLoopSlot = oldFaceSlots - nBoundaryLoopsFillCount;
  std::vector<size_t> slotNewToOld, slotOldToNew(oldFaceSlots, INVALID_IND);
  for (size_t s = 0; s < oldFaceSlots; s++) {
    if ((s < nFacesFillCount || s >= firstLoopSlot) && fHalfedgeArr[s] != INVALID_IND) {
      slotOldToNew[s] = slotNewToOld.size();
      slotNewToOld.push_back(s);
    }
  }

  heNextArr = permutedRenumbered(heNextArr, heNewToOld, heOldToNew);
  heVertexArr = permutedRenumbered(heVertexArr, heNewToOld, vOldToNew);
  heFaceArr = permutedRenumbered(heFaceArr, heNewToOld, slotOldToNew);
  if (!useImplicitTwinFlag) {
    heEdgeArr = permutedRenumbered(heEdgeArr, heNewToOld, eOldToNew);
    heSiblingArr = permutedRenumbered(heSiblingArr, heNewToOld, heOldToNew);
    heOrientArr = permuted(heOrientArr, heNewToOld);
    heVertOutNextArr = permutedRenumbered(heVertOutNextArr, heNewToOld, heOldToNew);
    heVertInNextArr = permutedRenumbered(heVertInNextArr, heNewToOld, heOldToNew);
  }
  runCallbacks(halfedgePermuteCallbackList, heNewToOld);

  if (useImplicitTwinFlag) {
    std::vector<size_t> edgeNewToOld(heNewToOld.size() / 2);
    for (size_t e = 0; e < edgeNewToOld.size(); e++) edgeNewToOld[e] = heNewToOld[2 * e] / 2;
    nEdgesCapacityCount = edgeNewToOld.size();
    runCallbacks(edgePermuteCallbackList, edgeNewToOld);
  } else {
    eHalfedgeArr = permutedRenumbered(eHalfedgeArr, eNewToOld, heOldToNew);
    nEdgesCapacityCount = eNewToOld.size();
    runCallbacks(edgePermuteCallbackList, eNewToOld);
  }

  {
    fHalfedgeArr = permutedRenumbered(fHalfedgeArr, slotNewToOld, heOldToNew);
    const size_t nF = nFacesCount, nBL = nBoundaryLoopsCount;
    std::vector<size_t> faceNewToOld(slotNewToOld.begin(), slotNewToOld.begin() + nF);
    std::vector<size_t> loopNewToOld(nBL);
    for (size_t j = 0; j < nBL; j++) loopNewToOld[nBL - 1 - j] = oldFaceSlots - 1 - slotNewToOld[nF + j];
    nFacesFillCount = nF;
    nBoundaryLoopsFillCount = nBL;
    runCallbacks(facePermuteCallbackList, faceNewToOld);
    runCallbacks(boundaryLoopPermuteCallbackList, loopNewToOld);
  }

  vHalfedgeArr = permutedRenumbered(vHalfedgeArr, vNewToOld, heOldToNew);
  if (!useImplicitTwinFlag) {
    vHeOutStartArr = permutedRenumbered(vHeOutStartArr, vNewToOld, heOldToNew);
    vHeInStartArr = permutedRenumbered(vHeInStartArr, vNewToOld, heOldToNew);
  }
  runCallbacks(vertexPermuteCallbackList, vNewToOld);

  setFillCountsToCounts();
  modificationTickCount++;
  for (auto& f : compressCallbackList) f();
}

} // namespace surface
} // namespace geometrycentral
