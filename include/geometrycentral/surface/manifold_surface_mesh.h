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
  // containers stay valid; new vertices get the containers' default (position (0, 0, 0)).

  // Adds a vertex on the edge, raising the degree of its faces by one. Returns the halfedge along
  // the old edge's direction whose tail is the new vertex, with he.edge().halfedge() == he.
  Halfedge insertVertexAlongEdge(Edge e);
  // Splits the edge and the triangles beside it. Returns the halfedge leaving the new vertex in
  // the direction of e.halfedge().
  Halfedge splitEdgeTriangular(Edge e);
  // Adds a vertex inside the face and connects it to every corner. Returns the new vertex.
  Vertex insertVertex(Face f);
  // Splits the face of heA and heB (same face, different non-adjacent tails) along a new edge
  // from heA.vertex() to heB.vertex(); returns its halfedge leaving heA.vertex(), whose twin's face
  // is the new face.
  Halfedge connectVertices(Halfedge heA, Halfedge heB);
  // Cuts the mesh along an interior edge, leaving two boundary edges (a new boundary loop, or
  // merged loops). Returns the halfedges where e.halfedge() and its twin were.
  std::tuple<Halfedge, Halfedge> separateEdge(Edge e);
  // Collapses the edge of a triangle mesh; returns the surviving vertex, or Vertex() when the
  // collapse would make the mesh non-manifold (the mesh is then unchanged).
  Vertex collapseEdgeTriangular(Edge e);
  // Removes the vertex and its edges, leaving one face (a boundary vertex keeps a boundary edge);
  // returns it, or Face() when that is impossible (the mesh is then unchanged).
  Face removeVertex(Vertex v);
  // Mirrors the edge: its halfedges exchange sides. Returns e.halfedge().
  Halfedge switchHalfedgeSides(Edge e);
  // Removes an interior edge, merging its two faces; returns the merged face, or Face() when
  // impossible (the same face on both sides).
  Face removeEdge(Edge e);
  // Removes a face with edges on the boundary, growing the hole; false when impossible (ears, a
  // whole component).
  bool removeFaceAlongBoundary(Face f);
  // Fan-triangulates a face from f.halfedge().vertex(); returns all resulting faces (f first).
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
};

} // namespace surface
} // namespace geometrycentral
