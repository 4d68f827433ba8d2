#pragma once
// ManifoldSurfaceMesh: an oriented manifold polygon mesh, possibly with boundary.
//
// Implicit-twin layout: twin(h) = h ^ 1, edge(h) = h / 2, e.halfedge() = 2e, orientation() = h even.
// Edges are numbered in order of first encounter (faces in order, sides in order); the side that
// creates edge e is halfedge 2e, its reverse 2e + 1 (exterior when no face claims it). Exterior
// halfedges form the boundary loops, which are numbered by scanning halfedges in index order.

#include "geometrycentral/surface/surface_mesh.h"

namespace geometrycentral {
namespace surface {

class ManifoldSurfaceMesh : public SurfaceMesh {
public:
  ManifoldSurfaceMesh(); // empty mesh
  // Builds from counter-clockwise polygons. Besides SurfaceMesh's checks, throws
  // std::runtime_error naming the elements on: a non-manifold edge (three or more faces), an
  // inconsistently oriented face, a non-orientable surface (Möbius strip), a vertex whose faces
  // form several fans (bowtie / hourglass) or that lies on the boundary twice.
  ManifoldSurfaceMesh(const std::vector<std::vector<size_t>>& polygons);
  // twins[f][s] = (g, r): side s of face f (from its vertex s to s + 1) is glued to side r of face
  // g; (INVALID_IND, INVALID_IND) marks a boundary side. Allows several edges between one pair of
  // vertices (Δ-complexes).
  ManifoldSurfaceMesh(const std::vector<std::vector<size_t>>& polygons,
                      const std::vector<std::vector<std::tuple<size_t, size_t>>>& twins);
  template <typename T>
  ManifoldSurfaceMesh(const Eigen::MatrixBase<T>& faces) : ManifoldSurfaceMesh(polygonsFromMatrix(faces)) {}
  // Internal: the readers' flat polygons (src/mesh/polygon_source.h), same checks and result.
  explicit ManifoldSurfaceMesh(const FlatPolygons& polygons);

  bool hasBoundary() override { return nBoundaryLoops() > 0; }

  // ---- Mutation (docs/MUTATION.md), besides SurfaceMesh::flip() and compress(). Handles and
  // containers stay valid; new vertices get the containers' default (position (0, 0, 0)). New
  // elements take the next free index of their kind (faces, edges and vertices in the order each
  // operation names them), so an edit sequence followed by compress() numbers the mesh as the
  // reference does. Invariants kept: e.halfedge() is interior; a boundary vertex's halfedge() is
  // the interior halfedge leaving it along the boundary (its twin is exterior). Every operation
  // throws std::logic_error naming the element when it is dead or of another mesh, and
  // std::runtime_error naming it for a call the operation does not allow (the mesh unchanged).

  // Adds a vertex on the edge, raising the degree of its faces by one. Returns the halfedge along
  // e.halfedge()'s direction whose tail is the new vertex: e.halfedge() itself, now from the new
  // vertex to e's old tip. The old tail's side is a new edge (its halfedge() leaving the old tail).
  Halfedge insertVertexAlongEdge(Edge e);
  // Splits the edge and the triangles beside it (one on a boundary edge): the new vertex joins the
  // opposite corners, so V, E, F grow by 1, 3, 2 (1, 2, 1 on the boundary). Returns the halfedge
  // leaving the new vertex in the direction of e.halfedge() (e.halfedge() itself). Throws when a
  // face beside the edge is not a triangle.
  Halfedge splitEdgeTriangular(Edge e);
  // Adds a vertex inside the face and connects it to every corner: the face becomes d triangles
  // (f is the one on f.halfedge()). Returns the new vertex, whose halfedge() runs to the tail of
  // f's old halfedge(). Throws on a boundary loop's face.
  Vertex insertVertex(Face f);
  // Splits the face of heA and heB (same interior face, distinct non-adjacent halfedges, distinct
  // tails) along a new edge from heA.vertex() to heB.vertex(); returns its halfedge leaving
  // heA.vertex(), which stays in the old face (with heB) and is its new halfedge(), while its twin's
  // face is the new face (with heA). Throws otherwise.
  Halfedge connectVertices(Halfedge heA, Halfedge heB);
  // Cuts the mesh along an interior edge, leaving two boundary edges. When neither endpoint is on
  // the boundary the two form a new boundary loop (E + 1, B + 1); when one endpoint is, that
  // vertex is split in two and the cut joins its boundary loop (V + 1, E + 1). Returns the interior
  // halfedges of the two boundary edges: the first on e.halfedge()'s face, the second on its twin's.
  // Throws on a boundary edge and when both endpoints are on the boundary (as the reference: cutting
  // there would merge two loops or split a component, which is not implemented). Polygons are
  // fine (the reference's vertex split walks triangles only).
  std::tuple<Halfedge, Halfedge> separateEdge(Edge e);
  // Collapses the edge of a triangle mesh: one endpoint (the tail of e.halfedge(), or the tip when
  // the tail is on the boundary and the edge interior) merges into the other, which is returned; the
  // triangles beside the edge and one of their other edges each disappear (V − 1, E − 3, F − 2;
  // E − 2, F − 1 on a boundary edge). On a boundary edge whose tail has degree 2 it collapses the
  // ear's other boundary edge instead (the ear's apex merges into e.halfedge()'s tail). Returns
  // Vertex(), the mesh unchanged, when the collapse would not be manifold: an interior edge with
  // both endpoints on the boundary, endpoints with a common neighbour besides the edge's
  // triangles' corners, a boundary loop of three edges. Throws when a face beside the edge is not a
  // triangle, or the vertex to remove is interior of degree below 3.
  Vertex collapseEdgeTriangular(Edge e);
  // Removes an interior vertex and its edges, merging its faces into one (the face of
  // v.halfedge()), which is returned; Face() when that is impossible (the mesh is then unchanged):
  // an edge or a vertex would occur twice on the merged face, or it would have fewer than three
  // sides (the reference makes such a face). Throws on a boundary vertex (not implemented, as in
  // the reference).
  Face removeVertex(Vertex v);
  // Mirrors an interior edge: its two halfedges exchange places (e.halfedge() then runs the other
  // way, in the other face; also for a spike, both of whose halfedges lie in one face); vertex and
  // face halfedge() follow. Returns e.halfedge(). Keeps the mesh compressed (no element is created
  // or removed). Throws on a boundary edge, whose e.halfedge() would become exterior.
  Halfedge switchHalfedgeSides(Edge e);
  // Removes an interior edge, merging its two faces into the face of e.halfedge(), which is
  // returned; Face() when impossible (the same face on both sides, or e occurring twice around
  // them). Throws on a boundary edge (not implemented, as in the reference).
  Face removeEdge(Edge e);
  // Removes a face with exactly one edge on the boundary, growing the hole; returns false (the mesh
  // unchanged) when that is impossible: another vertex of the face is on the boundary (the result
  // would be a bowtie; the reference checks only the corner before the boundary edge, which on a
  // triangle is the same), or the face has two or more boundary edges (ears and whole components
  // are not implemented, as in the reference). Throws on a face with no boundary edge.
  bool removeFaceAlongBoundary(Face f);
  // Fan-triangulates a face from f.halfedge().vertex(); returns all resulting faces (f first, then
  // the new ones in fan order from f.halfedge(); f ends as the last triangle of the fan). A triangle
  // is returned as is. Throws on a boundary loop's face, and when the fan's apex recurs on the face
  // (a degenerate face; the fan would join the apex to itself).
  std::vector<Face> triangulate(Face f);

  // No-ops: a manifold mesh is edge-manifold, vertex-manifold and oriented.
  void separateNonmanifoldEdges() override {}
  VertexData<Vertex> separateNonmanifoldVertices() override;
  void greedilyOrientFaces() override {}

  std::unique_ptr<ManifoldSurfaceMesh> copy() const;
  std::unique_ptr<SurfaceMesh> copyToSurfaceMesh() const override;

private:
  // twinSide[s]: the side glued to side s (sides numbered face by face), or INVALID_IND. Taken by
  // value and reused as scratch, so construction holds one side-sized array less at its peak.
  template <typename Polygons>
  void buildFromTwinSides(const Polygons& polygons, size_t nVertices, std::vector<size_t> twinSide);

  // Mutation helpers (src/mesh/manifold_mesh_mutation.cpp).
  // switchHalfedgeSides without its checks, also on a boundary edge (where it may make e.halfedge()
  // exterior: the caller restores the invariant).
  void exchangeHalfedgeSides(Edge e);
  // Restores e.halfedge() interior when an edit made it exterior; true when it had to.
  bool ensureEdgeHasInteriorHalfedge(Edge e);
  // Turns a boundary vertex's halfedge() to the interior one along the boundary.
  void ensureVertexHasBoundaryHalfedge(Vertex v);
};

} // namespace surface
} // namespace geometrycentral
