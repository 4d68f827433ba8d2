#pragma once
// SurfacePoint: a point on a mesh surface, given as one of
//   - a vertex v;
//   - a point on an edge e at parameter tEdge ∈ [0, 1]: (1 − t) p_a + t p_b, where a = tail and
//     b = tip of e.halfedge();
//   - a point in a triangular face f with barycentric coordinates faceCoords = (α, β, γ),
//     α + β + γ = 1, of the corners f.halfedge().vertex(), .next().vertex(), .next().next().vertex()
//     (in that order: corner 0, 1, 2).
// The three kinds are converted into one another with inSomeFace(), inFace(f) and inEdge(e);
// interpolate() evaluates vertex data linearly at the point.
//
// Faces must be triangles: the operations that read a face's corners (inSomeFace, inFace,
// interpolate, nearestVertex, validate) throw std::logic_error naming the face otherwise.
// Errors (a point not on the requested element, a bad point in validate) are std::logic_error
// with a message that prints the point ("[SurfacePoint: type=Edge, edge= e_3 tEdge= 1.5]") and the
// problem, as in the reference. Where meshq differs from geometry-central (vertex-to-edge
// conversion, sibling orientation on general meshes, adjacency), see docs/CONVENTIONS.md.

#include "geometrycentral/surface/surface_mesh.h"
#include "geometrycentral/utilities/vector3.h"

#include <iostream>
#include <limits>
#include <stdexcept>
#include <string>

namespace geometrycentral {
namespace surface {

enum class SurfacePointType { Vertex = 0, Edge, Face };

struct SurfacePoint {
  // The default point has type Vertex and a null vertex; validate() rejects it.
  SurfacePoint();
  SurfacePoint(Vertex v);
  SurfacePoint(Edge e, double tEdge);
  // A point at parameter tHalfedge from he's tail to its tip: tEdge = tHalfedge if he runs the same
  // way as its edge's halfedge(), else 1 − tHalfedge.
  SurfacePoint(Halfedge he, double tHalfedge);
  SurfacePoint(Face f, Vector3 faceCoords);

  SurfacePointType type = SurfacePointType::Vertex;
  Vertex vertex = Vertex();                                    // type Vertex
  Edge edge = Edge();                                          // type Edge
  double tEdge = std::numeric_limits<double>::quiet_NaN();     // type Edge
  Face face = Face();                                          // type Face
  Vector3 faceCoords = Vector3::undefined();                   // type Face

  // The same point as a face point, in some face containing it: a face point is returned as is; a
  // vertex point goes to v.halfedge().face(), an edge point to the face of the first interior
  // halfedge of the edge, starting from e.halfedge() (coordinates 0 except at the element's corners).
  SurfacePoint inSomeFace() const;
  // The same point as a face point of f. Throws if the point is neither f itself, nor on one of
  // f's sides, nor at one of its corners.
  SurfacePoint inFace(Face f) const;
  // The same point as an edge point of e: a vertex point at e's tail gives t = 0, at its tip t = 1.
  // Throws if the point is neither on e nor at one of its ends (face points always throw).
  SurfacePoint inEdge(Edge e) const;
  // The vertex nearest in parameter: the tail of e.halfedge() when tEdge < ½, else the tip; in a
  // face, the corner of the largest barycentric coordinate (the first on ties).
  Vertex nearestVertex() const;

  // The linear interpolation of vertex data: data[v]; (1 − t) data[a] + t data[b];
  // α data[i] + β data[j] + γ data[k]. T must support T + T and double * T. Exact for any data
  // that is an affine function of position, up to rounding.
  template <typename T>
  T interpolate(const VertexData<T>& data) const;

  // Throws std::logic_error if the point is malformed: a null or dead element, a non-finite tEdge
  // or tEdge outside [−1e-4, 1 + 1e-4], non-finite barycentrics, one below −1e-4 or a sum above
  // 1 + 1e-4 (the reference's tolerances), or a non-triangular face. (The sum is not required to
  // reach 1, as in the reference: callers may pass slightly short coordinates.)
  void validate() const;

  // Same type, same element and the same parameter, compared exactly.
  bool operator==(const SurfacePoint& other) const;
  bool operator!=(const SurfacePoint& other) const;
};

// True iff some face contains both points (in its closure: at a corner, on a side, or inside). So
// a point is adjacent to itself, two vertices are adjacent iff they share a face, and two edges iff
// they are sides of one face.
bool checkAdjacent(const SurfacePoint& pA, const SurfacePoint& pB);

// Same type and same element (the parameters may differ).
bool onSameElement(const SurfacePoint& pA, const SurfacePoint& pB);

// A face containing both points (the first found around pA's element), or Face() if there is none.
Face sharedFace(const SurfacePoint& pA, const SurfacePoint& pB);

// The edge containing both points (vertex and edge points only: both ends for two vertices, the
// edge itself, or an edge and one of its ends), or Edge() if there is none.
Edge sharedEdge(const SurfacePoint& pA, const SurfacePoint& pB);

// "[SurfacePoint: type=Vertex, vertex= v_3]", "[SurfacePoint: type=Edge, edge= e_3 tEdge= 0.25]",
// "[SurfacePoint: type=Face, face= f_3 faceCoords= <0.2, 0.3, 0.5>]" (the reference's format).
std::ostream& operator<<(std::ostream& output, const SurfacePoint& p);

// ---- Template definition.

namespace surface_point_detail {
[[noreturn]] void throwNonTriangular(const char* operation, Face f);
} // namespace surface_point_detail

template <typename T>
inline T SurfacePoint::interpolate(const VertexData<T>& data) const {
  switch (type) {
  case SurfacePointType::Vertex:
    return data[vertex];
  case SurfacePointType::Edge: {
    const Halfedge h = edge.halfedge();
    return (1. - tEdge) * data[h.tailVertex()] + tEdge * data[h.tipVertex()];
  }
  case SurfacePointType::Face: {
    const Halfedge h0 = face.halfedge();
    const Halfedge h1 = h0.next();
    const Halfedge h2 = h1.next();
    if (h2.next() != h0) surface_point_detail::throwNonTriangular("SurfacePoint::interpolate", face);
    return faceCoords.x * data[h0.vertex()] + faceCoords.y * data[h1.vertex()] + faceCoords.z * data[h2.vertex()];
  }
  }
  throw std::logic_error("SurfacePoint::interpolate: invalid point type");
}

} // namespace surface
} // namespace geometrycentral

namespace std {
std::string to_string(geometrycentral::surface::SurfacePoint p);
} // namespace std
