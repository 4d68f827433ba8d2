#pragma once
// SurfaceMesh: a general polygon mesh — boundary, non-manifold edges and vertices, and
// non-orientable surfaces are all allowed.
//
// Layout (arrays indexed by raw element index):
//   halfedges: next, tail vertex, face; on general meshes also edge, sibling, orientation and the
//              circular per-vertex outgoing / incoming lists;
//   vertices:  one outgoing halfedge; faces: one halfedge; edges (general meshes): one halfedge.
// ManifoldSurfaceMesh stores no edge arrays at all: twin(h) = h ^ 1 and edge(h) = h / 2.
//
// Enumeration (tangent frames and matrix layouts depend on it):
//   vertex i = input vertex i; face i = polygon i, f.halfedge() = the side poly[0] -> poly[1];
//   general meshes number halfedges face by face, side by side, and number edges (keyed by the
//   unordered vertex pair) at first encounter, e.halfedge() being that first halfedge;
//   v.halfedge() = the outgoing halfedge at v's last corner in input order.
// A general mesh has no exterior halfedges and no boundary loops: a boundary edge has a single
// halfedge, which is its own sibling.

#include "geometrycentral/surface/halfedge_element_types.h"
#include "geometrycentral/utilities/mesh_data.h"
#include "geometrycentral/utilities/utilities.h"

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <list>
#include <memory>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

namespace geometrycentral {
namespace surface {

struct FlatPolygons; // internal: src/mesh/polygon_source.h

class SurfaceMesh {
public:
  // Builds the mesh from polygons listed counter-clockwise. Throws std::runtime_error naming the
  // problem and the face/vertex indices: an index out of range, a face with fewer than three
  // vertices or a repeated vertex, an unreferenced vertex (the vertex count is max index + 1).
  SurfaceMesh(const std::vector<std::vector<size_t>>& polygons);
  // Same; declared for compatibility, throws "not implemented" when `twins` is non-empty.
  SurfaceMesh(const std::vector<std::vector<size_t>>& polygons,
              const std::vector<std::vector<std::tuple<size_t, size_t>>>& twins);
  // F×D integer matrix, one face per row (negative entries are rejected).
  template <typename T>
  SurfaceMesh(const Eigen::MatrixBase<T>& faces);
  // Internal: the readers' flat polygons (src/mesh/polygon_source.h), same checks and result.
  explicit SurfaceMesh(const FlatPolygons& polygons);

  virtual ~SurfaceMesh();
  SurfaceMesh(const SurfaceMesh&) = delete;
  SurfaceMesh& operator=(const SurfaceMesh&) = delete;
  SurfaceMesh(SurfaceMesh&&) = delete;
  SurfaceMesh& operator=(SurfaceMesh&&) = delete;

  // ---- Counts.
  size_t nHalfedges() const { return nHalfedgesCount; } // 2E on M, Σ face degrees on G
  size_t nInteriorHalfedges() const { return nInteriorHalfedgesCount; }
  size_t nExteriorHalfedges() const { return nHalfedgesCount - nInteriorHalfedgesCount; }
  size_t nCorners() const { return nInteriorHalfedgesCount; }
  size_t nVertices() const { return nVerticesCount; }
  size_t nInteriorVertices(); // O(V)
  size_t nEdges() const { return nEdgesCount; }
  size_t nFaces() const { return nFacesCount; }
  size_t nBoundaryLoops() const { return nBoundaryLoopsCount; } // 0 on general meshes

  // Buffer sizes (what MeshData allocates); equal to the counts after construction and after
  // compress(). Insertions grow them geometrically (doubling), so MeshData follows in amortised O(1).
  // Faces and boundary loops share one buffer: faces fill it from the front, loops from the back.
  size_t nHalfedgesCapacity() const { return heNextArr.size(); }
  size_t nCornersCapacity() const { return heNextArr.size(); } // corners share the halfedge buffers
  size_t nVerticesCapacity() const { return vHalfedgeArr.size(); }
  size_t nEdgesCapacity() const { return nEdgesCapacityCount; }
  size_t nFacesCapacity() const { return fHalfedgeArr.size() - nBoundaryLoopsFillCount; }
  size_t nBoundaryLoopsCapacity() const { return fHalfedgeArr.size() - nFacesFillCount; }
  // 1 + the largest raw index ever used since construction or the last compress() (dead slots
  // included); ranges scan [0, indexSize).
  size_t halfedgeIndexSize() const { return nHalfedgesFillCount; }
  size_t cornerIndexSize() const { return nHalfedgesFillCount; }
  size_t vertexIndexSize() const { return nVerticesFillCount; }
  size_t edgeIndexSize() const { return nEdgesFillCount; }
  size_t faceIndexSize() const { return nFacesFillCount; }
  size_t boundaryLoopIndexSize() const { return nBoundaryLoopsFillCount; }

  // ---- Properties.
  virtual bool hasBoundary(); // G: O(E) scan; M: nBoundaryLoops() > 0
  bool isTriangular();
  // V − E + F + B, boundary loops counted as faces (B = 0 on general meshes).
  int eulerCharacteristic() const;
  // Sum of the genera of the components: (2C − B − χ_open)/2 where χ_open = V − E + F. Unlike the
  // reference it is right with boundary (an annulus has genus 0) and with several components. On
  // a general mesh B is the number of connected pieces of the boundary-edge graph.
  int genus() const;
  // Components joined through edges (the reference miscounts general meshes with boundary).
  size_t nConnectedComponents() const;
  bool isEdgeManifold();
  bool isManifold();
  bool isOriented();
  VertexData<bool> getVertexBoundaryStatus();
  VertexData<bool> getVertexManifoldStatus();
  EdgeData<bool> getEdgeManifoldStatus();
  EdgeData<bool> getEdgeOrientedStatus(); // manifold and oriented
  bool usesImplicitTwin() const { return useImplicitTwinFlag; }

  // ---- Ranges over live elements, by increasing raw index.
  VertexSet vertices();
  HalfedgeSet halfedges(); // exterior ones included
  HalfedgeInteriorSet interiorHalfedges();
  HalfedgeExteriorSet exteriorHalfedges();
  CornerSet corners();
  EdgeSet edges();
  FaceSet faces();
  BoundaryLoopSet boundaryLoops();

  // Element by raw index (dense on a compressed mesh).
  Vertex vertex(size_t index);
  Halfedge halfedge(size_t index);
  Corner corner(size_t index);
  Edge edge(size_t index);
  Face face(size_t index);
  BoundaryLoop boundaryLoop(size_t index);

  // ---- Dense 0-based numberings, in iteration order.
  VertexData<size_t> getVertexIndices();
  VertexData<size_t> getInteriorVertexIndices(); // INVALID_IND on boundary vertices
  HalfedgeData<size_t> getHalfedgeIndices();
  CornerData<size_t> getCornerIndices();
  EdgeData<size_t> getEdgeIndices();
  FaceData<size_t> getFaceIndices();
  BoundaryLoopData<size_t> getBoundaryLoopIndices();

  // Dense vertex indices of each face, from f.halfedge().
  std::vector<std::vector<size_t>> getFaceVertexList();
  // F×D matrix with D = the first face's degree; throws on a face of another degree.
  template <typename T>
  Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> getFaceVertexMatrix();

  // The first edge around `a` that ends at `b`, else Edge().
  Edge connectingEdge(Vertex a, Vertex b);
  void printStatistics() const;

  // Exact deep copy, keeping the dynamic type (a manifold mesh copies to a manifold mesh).
  std::unique_ptr<SurfaceMesh> copy() const;
  virtual std::unique_ptr<SurfaceMesh> copyToSurfaceMesh() const;
  // Throws unless manifold and oriented; same vertex and face order.
  std::unique_ptr<ManifoldSurfaceMesh> toManifoldMesh();
  // Exhaustive invariant check; throws std::logic_error naming the first broken invariant.
  void validateConnectivity();

  // ---- Mutation (docs/MUTATION.md). Every edit keeps element handles and MeshData containers
  // valid: new elements get fresh slots (containers fill them with their default), removed ones
  // become dead slots that iteration skips. An edit that adds or removes elements clears
  // isCompressed() (flip() and invertOrientation() keep it, as in the reference); compress() renumbers
  // the live elements densely, keeping their relative order, permutes every container and
  // invalidates handles. Geometry caches do not follow by themselves: call refreshQuantities().

  // True when no element was added or removed since construction or the last compress(): raw
  // indices are then dense and the buffers exactly as large as the counts.
  bool isCompressed() const { return isCompressedFlag; }
  void compress();

  // Rotates a triangle–triangle edge inside its diamond. With h = e.halfedge() running a -> b in
  // face fa = (a, b, c) and its sibling in face fb on b, a, d: h becomes c -> d, fa = (c, d, b) and
  // fb = (d, c, a), fa.halfedge() = h and fb.halfedge() = its sibling; e keeps its index and its
  // halfedges, and a (b) that pointed to h (its sibling) points to the halfedge now leaving it in fb
  // (fa). Seen from the side where fa = (a, b, c) is counter-clockwise, each endpoint moves to the
  // next vertex of the diamond clockwise: the edge turns clockwise, as the reference's header says.
  // On a general mesh whose two faces disagree in orientation, fa is inverted, the diamond flipped
  // and fa inverted back (as the reference does), so they still disagree.
  // Returns false and changes nothing when the edge is a boundary edge, non-manifold, not between
  // two triangles, has an endpoint of degree 1 (both halfedges in one face), or — with
  // preventSelfEdges — when an edge c–d exists already or c == d (the reference refuses only the
  // former and makes a loop edge when c == d). Creates no element and keeps the mesh compressed.
  // Throws std::invalid_argument when e is not a live edge of this mesh (as do the edits below).
  bool flip(Edge e, bool preventSelfEdges = true);
  // General meshes only (a ManifoldSurfaceMesh throws std::runtime_error): reverses the face. Each
  // side runs the other way, f.halfedge() stays the same halfedge, so the face's vertex list reads
  // (v1, v0, v_{k-1}, ..., v2) for (v0, ..., v_{k-1}); each vertex of f then points to the side of f
  // leaving it. Keeps the mesh compressed.
  void invertOrientation(Face f);
  // General meshes only: adds a face on the same vertices and edges as f, in the same order (each
  // new halfedge right after its original in the sibling cycle); returns it.
  Face duplicateFace(Face f);
  // General meshes only: moves two distinct halfedges of one edge onto a new edge of their own and
  // returns it (its halfedge() is heA); the old edge keeps the others, its halfedge() being the first
  // of them along the sibling cycle from the old one. When heA and heB are the edge's only
  // halfedges, returns the edge and changes nothing. Throws std::invalid_argument naming the
  // halfedges when they are equal or on different edges.
  Edge separateToNewEdge(Halfedge heA, Halfedge heB);
  // Until every edge has at most two halfedges, peels e.halfedge() and its sibling off each edge of
  // three or more onto a new edge (no-op on M).
  virtual void separateNonmanifoldEdges();
  // Gives each edge-connected fan of faces around a vertex its own vertex; the mesh must be
  // edge-manifold (else std::runtime_error naming an edge of three or more faces). A vertex keeps
  // the fan of its lowest-index corner, the other fans get new vertices (in order of their first
  // corner; containers give them their default), and every vertex then points to its last corner.
  // Returns, per vertex after the split, the vertex it came from (itself for those kept). On M:
  // no change, each vertex its own parent.
  virtual VertexData<Vertex> separateNonmanifoldVertices();
  // Inverts faces so that maximal edge-connected sets of faces are consistently oriented: a
  // depth-first search over faces in index order (boundary and non-manifold edges do not connect)
  // inverts each face reached that disagrees with the face it is reached from. A non-orientable
  // piece keeps some disagreeing edges. No-op on M.
  virtual void greedilyOrientFaces();

  // Callbacks that keep containers valid under mutation (MeshData registers itself in these).
  // Expand: the element buffer grew to the given size. Permute (at compress()): new slot i takes
  // old slot p[i]; p.size() is the new buffer size. Corner data follows the halfedge lists,
  // boundary-loop data the face expansion list.
  std::list<std::function<void(size_t)>> vertexExpandCallbackList;
  std::list<std::function<void(size_t)>> faceExpandCallbackList;
  std::list<std::function<void(size_t)>> edgeExpandCallbackList;
  std::list<std::function<void(size_t)>> halfedgeExpandCallbackList;
  std::list<std::function<void(const std::vector<size_t>&)>> vertexPermuteCallbackList;
  std::list<std::function<void(const std::vector<size_t>&)>> facePermuteCallbackList;
  std::list<std::function<void(const std::vector<size_t>&)>> edgePermuteCallbackList;
  std::list<std::function<void(const std::vector<size_t>&)>> halfedgePermuteCallbackList;
  std::list<std::function<void(const std::vector<size_t>&)>> boundaryLoopPermuteCallbackList;
  std::list<std::function<void()>> compressCallbackList;
  // Callbacks run when the mesh is destroyed (MeshData detaches itself through these).
  std::list<std::function<void()>> meshDeleteCallbackList;

  // meshq extension: a counter raised by every edit (connectivity only), so that derived data can
  // tell whether it is stale.
  uint64_t modificationTick() const { return modificationTickCount; }

  // ---- Raw connectivity arrays, read-only, for kernels that sweep contiguous memory.
  // Indexed by raw halfedge index. On a manifold mesh edge / sibling / orientation are implicit
  // (rawHalfedgeEdges() is empty there; use h / 2, h ^ 1 and h even).
  const std::vector<size_t>& rawHalfedgeNext() const { return heNextArr; }
  const std::vector<size_t>& rawHalfedgeVertex() const { return heVertexArr; }
  const std::vector<size_t>& rawHalfedgeFace() const { return heFaceArr; }
  const std::vector<size_t>& rawHalfedgeEdge() const { return heEdgeArr; }
  const std::vector<size_t>& rawHalfedgeSibling() const { return heSiblingArr; }
  const std::vector<size_t>& rawVertexHalfedge() const { return vHalfedgeArr; }
  const std::vector<size_t>& rawFaceHalfedge() const { return fHalfedgeArr; }
  const std::vector<size_t>& rawEdgeHalfedge() const { return eHalfedgeArr; }

protected:
  SurfaceMesh(bool useImplicitTwin); // empty mesh, filled by a subclass or copy()

  void copyArraysTo(SurfaceMesh& target) const;

  // ---- Element storage for mutation (src/mesh/mesh_storage.cpp). New elements take the next
  // fill slot, growing the buffers geometrically and running the expand callbacks; their
  // connectivity entries are INVALID_IND until the caller sets them.
  Vertex getNewVertex();
  Halfedge getNewHalfedge(bool isInterior); // general meshes only
  Edge getNewEdge();                        // general meshes only
  // Two halfedges (h, h + 1) and their edge. On M they are each other's twins; on G the pair is a
  // sibling cycle of the new edge with h.orientation() true. onBoundary: h + 1 is exterior (M).
  Halfedge getNewEdgeTriple(bool onBoundary);
  Face getNewFace();
  BoundaryLoop getNewBoundaryLoop();
  void expandFaceStorage(); // doubles the shared face / boundary-loop buffer
  // Mark elements dead and update the counts (the caller has unlinked them).
  void deleteElement(Vertex v);
  void deleteElement(Halfedge h); // general meshes only
  void deleteElement(Edge e);     // general meshes only; on M deleteEdgeTriple
  void deleteEdgeTriple(Edge e);  // M: the edge and both its halfedges
  void deleteElement(Face f);
  void deleteElement(BoundaryLoop bl);
  void markModified() {
    modificationTickCount++;
    isCompressedFlag = false;
  }
  // General meshes: vertex outgoing / incoming lists (kept in halfedge-index order, as after
  // construction) and edge sibling cycles. O(vertex degree) and O(edge degree).
  void addToVertexLists(Halfedge h);
  void removeFromVertexLists(Halfedge h);
  void addToSiblingCycle(Halfedge h, Edge e); // sets edge and orientation, links after e.halfedge()
  void removeFromSiblingCycle(Halfedge h);    // re-points the edge's halfedge() if needed
  // G: recomputes orientation() along edge e's sibling cycle from e.halfedge()'s tail.
  void resetSiblingOrientations(size_t e);
  // G: rebuilds every vertex's outgoing and incoming lists from heVertex / heNext (O(H + V)).
  void rebuildVertexLists();
  // The one general-mesh construction, for each polygon source of src/mesh/polygon_source.h.
  template <typename Polygons>
  void buildGeneral(const Polygons& polygons);
  bool vertexFacesFormOneFan(size_t v) const; // G: edge-connected fan through v's edges

  // Halfedge arrays.
  std::vector<size_t> heNextArr;
  std::vector<size_t> heVertexArr;
  std::vector<size_t> heFaceArr; // on M, exterior halfedges hold their boundary loop's face slot
  // General-mesh arrays (empty on M).
  std::vector<size_t> heEdgeArr;
  std::vector<size_t> heSiblingArr;
  std::vector<char> heOrientArr;
  std::vector<size_t> heVertOutNextArr; // next halfedge in the tail vertex's outgoing list
  std::vector<size_t> heVertInNextArr;  // next halfedge in the tip vertex's incoming list
  std::vector<size_t> vHeOutStartArr;
  std::vector<size_t> vHeInStartArr;
  std::vector<size_t> eHalfedgeArr;
  // Vertex and face arrays. On M, boundary loops occupy the back of fHalfedgeArr.
  std::vector<size_t> vHalfedgeArr;
  std::vector<size_t> fHalfedgeArr;

  bool useImplicitTwinFlag;
  size_t nHalfedgesCount = 0;
  size_t nHalfedgesFillCount = 0;
  size_t nInteriorHalfedgesCount = 0;
  size_t nVerticesCount = 0;
  size_t nVerticesFillCount = 0;
  size_t nEdgesCount = 0;
  size_t nEdgesFillCount = 0;
  size_t nEdgesCapacityCount = 0;
  size_t nFacesCount = 0;
  size_t nFacesFillCount = 0;
  size_t nBoundaryLoopsCount = 0;
  size_t nBoundaryLoopsFillCount = 0;
  bool isCompressedFlag = true;
  uint64_t modificationTickCount = 0;
  // Sets the fill counts to the counts (construction and compress(): dense, tight buffers).
  void setFillCountsToCounts();

  size_t boundaryLoopIndToFaceInd(size_t bl) const { return fHalfedgeArr.size() - 1 - bl; }
  size_t faceIndToBoundaryLoopInd(size_t f) const { return fHalfedgeArr.size() - 1 - f; }

  friend class Vertex;
  friend class Halfedge;
  friend class Corner;
  friend class Edge;
  friend class Face;
  friend class BoundaryLoop;
  friend struct VertexRangeF;
  friend struct HalfedgeRangeF;
  friend struct HalfedgeInteriorRangeF;
  friend struct HalfedgeExteriorRangeF;
  friend struct CornerRangeF;
  friend struct EdgeRangeF;
  friend struct FaceRangeF;
  friend struct BoundaryLoopRangeF;
};

// Converts an integer matrix (one face per row) to a polygon list; negative entries throw.
template <typename T>
std::vector<std::vector<size_t>> polygonsFromMatrix(const Eigen::MatrixBase<T>& faces);

} // namespace surface
} // namespace geometrycentral

#include "geometrycentral/surface/surface_mesh.ipp"
