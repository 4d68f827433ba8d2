#pragma once
// The element handles of a surface mesh — Vertex, Halfedge, Corner, Edge, Face, BoundaryLoop —
// their navigation ranges, and the per-element container aliases (VertexData<T>, ...).
// Method bodies live in surface_mesh.ipp (they read the mesh's arrays).

#include "geometrycentral/utilities/element.h"
#include "geometrycentral/utilities/element_iterators.h"
#include "geometrycentral/utilities/utilities.h"

#include <array>
#include <cstddef>
#include <functional>
#include <iostream>
#include <string>

namespace geometrycentral {

template <typename E, typename T>
class MeshData;

namespace surface {

class SurfaceMesh;
class ManifoldSurfaceMesh;

class Vertex;
class Halfedge;
class Corner;
class Edge;
class Face;
class BoundaryLoop;

template <typename T>
using VertexData = MeshData<Vertex, T>;
template <typename T>
using HalfedgeData = MeshData<Halfedge, T>;
template <typename T>
using CornerData = MeshData<Corner, T>;
template <typename T>
using EdgeData = MeshData<Edge, T>;
template <typename T>
using FaceData = MeshData<Face, T>;
template <typename T>
using BoundaryLoopData = MeshData<BoundaryLoop, T>;

// ---- Walks (see element_iterators.h for the navigator protocol; defined in surface_mesh.ipp).

// A walk over a cycle of halfedges, from a first halfedge until it returns there. The policy P
// gives the step, which states to yield, and what to yield.
template <typename P>
struct HalfedgeCycleNavigator;

struct VertexOutgoingHalfedgePolicy;
struct VertexIncomingHalfedgePolicy;
struct VertexAdjacentCornerPolicy;
struct VertexAdjacentFacePolicy;
struct EdgeAdjacentHalfedgePolicy;
struct EdgeAdjacentInteriorHalfedgePolicy;
struct EdgeAdjacentFacePolicy;
struct FaceAdjacentHalfedgePolicy;
struct FaceAdjacentVertexPolicy;
struct FaceAdjacentEdgePolicy;
struct FaceAdjacentCornerPolicy;

// Each incident edge of a vertex once. M: one per outgoing halfedge. G: the outgoing list then the
// incoming list, keeping halfedges that are their edge's halfedge().
template <typename ResultT>
struct VertexAdjacentEdgeNavigator;

// Faces across each side of a face: for every side, the faces of its other interior siblings.
struct FaceAdjacentFaceNavigator;

template <typename P>
using HalfedgeCycleSet = NavigationSetBase<HalfedgeCycleNavigator<P>>;

// ---- Element types.

class Vertex : public Element<Vertex, SurfaceMesh> {
public:
  using Element<Vertex, SurfaceMesh>::Element;
  Vertex() {}

  // Outgoing halfedge at the vertex's last corner in input order; on a manifold mesh, a boundary
  // vertex instead gets the interior halfedge leaving it along the boundary.
  Halfedge halfedge() const;
  Corner corner() const;
  bool isDead() const;

  bool isBoundary() const;
  bool isManifold() const;
  bool isManifoldAndOriented() const;
  size_t degree() const;     // incident edges
  size_t faceDegree() const; // face incidences

  HalfedgeCycleSet<VertexOutgoingHalfedgePolicy> outgoingHalfedges() const;
  HalfedgeCycleSet<VertexIncomingHalfedgePolicy> incomingHalfedges() const;
  NavigationSetBase<VertexAdjacentEdgeNavigator<Vertex>> adjacentVertices() const;
  HalfedgeCycleSet<VertexAdjacentCornerPolicy> adjacentCorners() const;
  NavigationSetBase<VertexAdjacentEdgeNavigator<Edge>> adjacentEdges() const;
  HalfedgeCycleSet<VertexAdjacentFacePolicy> adjacentFaces() const;
};

class Halfedge : public Element<Halfedge, SurfaceMesh> {
public:
  using Element<Halfedge, SurfaceMesh>::Element;
  Halfedge() {}

  Halfedge twin() const;    // M: the opposite halfedge; G: same as sibling()
  Halfedge sibling() const; // next halfedge of the same edge (itself on a lone boundary halfedge)
  Halfedge next() const;    // next side of the face, counter-clockwise
  Vertex vertex() const;    // tail
  Vertex tailVertex() const;
  Vertex tipVertex() const;
  Edge edge() const;
  Face face() const; // on M, an exterior halfedge's face is its boundary loop
  Corner corner() const;
  Halfedge nextOutgoingNeighbor() const; // M: twin().next()
  Halfedge nextIncomingNeighbor() const; // M: next().twin()
  Halfedge prevOrbitFace() const;        // the previous side of the face, O(degree)
  Halfedge prevOrbitVertex() const;      // same result, found around the tail vertex
  bool isInterior() const;
  bool orientation() const; // true iff it points the same way as its edge's halfedge()
  bool isDead() const;
};

class Corner : public Element<Corner, SurfaceMesh> {
public:
  using Element<Corner, SurfaceMesh>::Element;
  Corner() {}

  Halfedge halfedge() const; // the halfedge with the same index, leaving the corner's vertex
  Vertex vertex() const;
  Face face() const;
  bool isDead() const;
};

class Edge : public Element<Edge, SurfaceMesh> {
public:
  using Element<Edge, SurfaceMesh>::Element;
  Edge() {}

  Halfedge halfedge() const;
  Vertex firstVertex() const;  // tail of halfedge()
  Vertex secondVertex() const; // tip of halfedge()
  Vertex otherVertex(Vertex v) const;
  std::array<Vertex, 2> adjacentVertices() const;
  // {h.next(), h.next().next(), s.next(), s.next().next()} for h = halfedge(), s = its sibling.
  // Throws on boundary, non-manifold and non-triangular edges.
  std::array<Halfedge, 4> diamondBoundary() const;
  bool isBoundary() const;
  bool isManifold() const;
  bool isOriented() const;
  bool isDead() const;
  size_t degree() const; // interior halfedges

  HalfedgeCycleSet<EdgeAdjacentHalfedgePolicy> adjacentHalfedges() const;
  HalfedgeCycleSet<EdgeAdjacentInteriorHalfedgePolicy> adjacentInteriorHalfedges() const;
  HalfedgeCycleSet<EdgeAdjacentFacePolicy> adjacentFaces() const;
};

class Face : public Element<Face, SurfaceMesh> {
public:
  using Element<Face, SurfaceMesh>::Element;
  Face() {}

  Halfedge halfedge() const; // the side poly[0] -> poly[1] of the input polygon
  BoundaryLoop asBoundaryLoop() const;
  bool isBoundaryLoop() const;
  bool isTriangle() const;
  size_t degree() const;
  bool isDead() const;

  HalfedgeCycleSet<FaceAdjacentVertexPolicy> adjacentVertices() const;
  HalfedgeCycleSet<FaceAdjacentHalfedgePolicy> adjacentHalfedges() const;
  HalfedgeCycleSet<FaceAdjacentCornerPolicy> adjacentCorners() const;
  HalfedgeCycleSet<FaceAdjacentEdgePolicy> adjacentEdges() const;
  NavigationSetBase<FaceAdjacentFaceNavigator> adjacentFaces() const;
};

class BoundaryLoop : public Element<BoundaryLoop, SurfaceMesh> {
public:
  using Element<BoundaryLoop, SurfaceMesh>::Element;
  BoundaryLoop() {}

  Halfedge halfedge() const; // an exterior halfedge of the loop
  Face asFace() const;
  bool isDead() const;
  size_t degree() const;

  HalfedgeCycleSet<FaceAdjacentVertexPolicy> adjacentVertices() const;
  HalfedgeCycleSet<FaceAdjacentHalfedgePolicy> adjacentHalfedges() const;
  HalfedgeCycleSet<FaceAdjacentEdgePolicy> adjacentEdges() const;
};

// ---- Mesh-wide ranges: live elements by increasing raw index.

struct VertexRangeF {
  using Etype = Vertex;
  using ParentMeshT = SurfaceMesh;
  static bool elementOkay(const SurfaceMesh& mesh, size_t ind);
};
struct HalfedgeRangeF {
  using Etype = Halfedge;
  using ParentMeshT = SurfaceMesh;
  static bool elementOkay(const SurfaceMesh& mesh, size_t ind);
};
struct HalfedgeInteriorRangeF {
  using Etype = Halfedge;
  using ParentMeshT = SurfaceMesh;
  static bool elementOkay(const SurfaceMesh& mesh, size_t ind);
};
struct HalfedgeExteriorRangeF {
  using Etype = Halfedge;
  using ParentMeshT = SurfaceMesh;
  static bool elementOkay(const SurfaceMesh& mesh, size_t ind);
};
struct CornerRangeF {
  using Etype = Corner;
  using ParentMeshT = SurfaceMesh;
  static bool elementOkay(const SurfaceMesh& mesh, size_t ind);
};
struct EdgeRangeF {
  using Etype = Edge;
  using ParentMeshT = SurfaceMesh;
  static bool elementOkay(const SurfaceMesh& mesh, size_t ind);
};
struct FaceRangeF {
  using Etype = Face;
  using ParentMeshT = SurfaceMesh;
  static bool elementOkay(const SurfaceMesh& mesh, size_t ind);
};
struct BoundaryLoopRangeF {
  using Etype = BoundaryLoop;
  using ParentMeshT = SurfaceMesh;
  static bool elementOkay(const SurfaceMesh& mesh, size_t ind);
};

using VertexSet = RangeSetBase<VertexRangeF>;
using HalfedgeSet = RangeSetBase<HalfedgeRangeF>;
using HalfedgeInteriorSet = RangeSetBase<HalfedgeInteriorRangeF>;
using HalfedgeExteriorSet = RangeSetBase<HalfedgeExteriorRangeF>;
using CornerSet = RangeSetBase<CornerRangeF>;
using EdgeSet = RangeSetBase<EdgeRangeF>;
using FaceSet = RangeSetBase<FaceRangeF>;
using BoundaryLoopSet = RangeSetBase<BoundaryLoopRangeF>;

} // namespace surface
} // namespace geometrycentral

namespace std {
template <>
struct hash<geometrycentral::surface::Vertex> {
  size_t operator()(const geometrycentral::surface::Vertex& e) const { return std::hash<size_t>{}(e.getIndex()); }
};
template <>
struct hash<geometrycentral::surface::Halfedge> {
  size_t operator()(const geometrycentral::surface::Halfedge& e) const { return std::hash<size_t>{}(e.getIndex()); }
};
template <>
struct hash<geometrycentral::surface::Corner> {
  size_t operator()(const geometrycentral::surface::Corner& e) const { return std::hash<size_t>{}(e.getIndex()); }
};
template <>
struct hash<geometrycentral::surface::Edge> {
  size_t operator()(const geometrycentral::surface::Edge& e) const { return std::hash<size_t>{}(e.getIndex()); }
};
template <>
struct hash<geometrycentral::surface::Face> {
  size_t operator()(const geometrycentral::surface::Face& e) const { return std::hash<size_t>{}(e.getIndex()); }
};
template <>
struct hash<geometrycentral::surface::BoundaryLoop> {
  size_t operator()(const geometrycentral::surface::BoundaryLoop& e) const {
    return std::hash<size_t>{}(e.getIndex());
  }
};

// "v_12", "he_3", "c_7", "e_0", "f_5", "bl_0" (declared in std, as in the reference).
std::ostream& operator<<(std::ostream& out, const geometrycentral::surface::Vertex& e);
std::ostream& operator<<(std::ostream& out, const geometrycentral::surface::Halfedge& e);
std::ostream& operator<<(std::ostream& out, const geometrycentral::surface::Corner& e);
std::ostream& operator<<(std::ostream& out, const geometrycentral::surface::Edge& e);
std::ostream& operator<<(std::ostream& out, const geometrycentral::surface::Face& e);
std::ostream& operator<<(std::ostream& out, const geometrycentral::surface::BoundaryLoop& e);
std::string to_string(const geometrycentral::surface::Vertex& e);
std::string to_string(const geometrycentral::surface::Halfedge& e);
std::string to_string(const geometrycentral::surface::Corner& e);
std::string to_string(const geometrycentral::surface::Edge& e);
std::string to_string(const geometrycentral::surface::Face& e);
std::string to_string(const geometrycentral::surface::BoundaryLoop& e);
} // namespace std
