// SurfacePoint: conversions between vertex, edge and face points, validation, adjacency, printing.
// Conventions are stated in the header (include/geometrycentral/surface/surface_point.h).

#include "geometrycentral/surface/surface_point.h"

#include <array>
#include <cmath>
#include <sstream>

namespace geometrycentral {
namespace surface {

namespace surface_point_detail {
void throwNonTriangular(const char* operation, Face f) {
  throw std::logic_error(std::string(operation) + ": face " + std::to_string(f) + " has degree " +
                         std::to_string(f.degree()) + "; surface points need triangular faces");
}
} // namespace surface_point_detail

namespace {

// The three sides of a triangle, h[i] leaving corner i; throws naming the face if it is not one.
std::array<Halfedge, 3> triangleSides(Face f, const char* operation) {
  const Halfedge h0 = f.halfedge();
  const Halfedge h1 = h0.next();
  const Halfedge h2 = h1.next();
  if (h2.next() != h0) surface_point_detail::throwNonTriangular(operation, f);
  return {{h0, h1, h2}};
}

// The face point of corner i of a triangle.
SurfacePoint cornerPoint(Face f, int i) {
  Vector3 bary = Vector3::zero();
  bary[i] = 1.;
  return SurfacePoint(f, bary);
}

// The face point of the point at parameter tEdge of e, on the side sides[i] of a triangle (the side
// from corner i to corner i + 1). The side may run either way along e.
SurfacePoint sidePoint(Face f, const std::array<Halfedge, 3>& sides, int i, double tEdge) {
  const double s = sides[i].orientation() ? tEdge : 1. - tEdge; // parameter from corner i to corner i + 1
  Vector3 bary = Vector3::zero();
  bary[i] = 1. - s;
  bary[(i + 1) % 3] = s;
  return SurfacePoint(f, bary);
}

// A handle that names a live element of its mesh (the checks read the mesh only when the index is
// in range).
template <typename E>
bool isLive(const E& e, size_t indexSize) {
  return e.getMesh() != nullptr && e.getIndex() < indexSize && !e.isDead();
}

// Whether the closure of face f (corners, sides, interior) contains the point.
bool faceContains(Face f, const SurfacePoint& p) {
  switch (p.type) {
  case SurfacePointType::Vertex:
    for (Vertex v : f.adjacentVertices())
      if (v == p.vertex) return true;
    return false;
  case SurfacePointType::Edge:
    for (Edge e : f.adjacentEdges())
      if (e == p.edge) return true;
    return false;
  case SurfacePointType::Face:
    return f == p.face;
  }
  return false;
}

} // namespace

SurfacePoint::SurfacePoint() : type(SurfacePointType::Vertex) {}
SurfacePoint::SurfacePoint(Vertex v) : type(SurfacePointType::Vertex), vertex(v) {}
SurfacePoint::SurfacePoint(Edge e, double tEdge_) : type(SurfacePointType::Edge), edge(e), tEdge(tEdge_) {}
SurfacePoint::SurfacePoint(Halfedge he, double tHalfedge)
    : type(SurfacePointType::Edge), edge(he.edge()), tEdge(he.orientation() ? tHalfedge : 1. - tHalfedge) {}
SurfacePoint::SurfacePoint(Face f, Vector3 faceCoords_) : type(SurfacePointType::Face), face(f), faceCoords(faceCoords_) {}

SurfacePoint SurfacePoint::inSomeFace() const {
  switch (type) {
  case SurfacePointType::Vertex: {
    const Face f = vertex.halfedge().face();
    return inFace(f);
  }
  case SurfacePointType::Edge:
    for (Halfedge h : edge.adjacentInteriorHalfedges()) return inFace(h.face());
    throw std::logic_error("SurfacePoint::inSomeFace: " + std::to_string(*this) + " is on an edge without faces");
  case SurfacePointType::Face:
    return *this;
  }
  throw std::logic_error("SurfacePoint::inSomeFace: invalid point type");
}

SurfacePoint SurfacePoint::inFace(Face f) const {
  switch (type) {
  case SurfacePointType::Vertex: {
    const std::array<Halfedge, 3> sides = triangleSides(f, "SurfacePoint::inFace");
    for (int i = 0; i < 3; i++)
      if (sides[i].vertex() == vertex) return cornerPoint(f, i);
    break;
  }
  case SurfacePointType::Edge: {
    const std::array<Halfedge, 3> sides = triangleSides(f, "SurfacePoint::inFace");
    for (int i = 0; i < 3; i++)
      if (sides[i].edge() == edge) return sidePoint(f, sides, i, tEdge);
    break;
  }
  case SurfacePointType::Face:
    if (face == f) return *this;
    break;
  }
  throw std::logic_error("SurfacePoint::inFace: " + std::to_string(*this) + " is not in face " + std::to_string(f));
}

SurfacePoint SurfacePoint::inEdge(Edge e) const {
  switch (type) {
  case SurfacePointType::Vertex:
    if (vertex == e.firstVertex()) return SurfacePoint(e, 0.);
    if (vertex == e.secondVertex()) return SurfacePoint(e, 1.);
    break;
  case SurfacePointType::Edge:
    if (edge == e) return *this;
    break;
  case SurfacePointType::Face:
    break;
  }
  throw std::logic_error("SurfacePoint::inEdge: " + std::to_string(*this) + " is not on edge " + std::to_string(e));
}

Vertex SurfacePoint::nearestVertex() const {
  switch (type) {
  case SurfacePointType::Vertex:
    return vertex;
  case SurfacePointType::Edge:
    return tEdge < .5 ? edge.firstVertex() : edge.secondVertex();
  case SurfacePointType::Face: {
    const std::array<Halfedge, 3> sides = triangleSides(face, "SurfacePoint::nearestVertex");
    if (faceCoords.x >= faceCoords.y && faceCoords.x >= faceCoords.z) return sides[0].vertex();
    if (faceCoords.y >= faceCoords.z) return sides[1].vertex();
    return sides[2].vertex();
  }
  }
  throw std::logic_error("SurfacePoint::nearestVertex: invalid point type");
}

void SurfacePoint::validate() const {
  const double EPS = 1e-4; // the reference's tolerance on parameters and coordinates
  auto fail = [this](const std::string& problem) {
    throw std::logic_error("SurfacePoint::validate: " + std::to_string(*this) + ": " + problem);
  };
  switch (type) {
  case SurfacePointType::Vertex:
    if (!isLive(vertex, vertex.getMesh() ? vertex.getMesh()->vertexIndexSize() : 0))
      fail("the vertex is null, out of range or deleted");
    return;
  case SurfacePointType::Edge:
    if (!isLive(edge, edge.getMesh() ? edge.getMesh()->edgeIndexSize() : 0))
      fail("the edge is null, out of range or deleted");
    if (!std::isfinite(tEdge)) fail("tEdge is not finite");
    if (tEdge < -EPS || tEdge > 1. + EPS) fail("tEdge = " + std::to_string(tEdge) + " is outside [0, 1]");
    return;
  case SurfacePointType::Face: {
    if (!isLive(face, face.getMesh() ? face.getMesh()->faceIndexSize() : 0))
      fail("the face is null, out of range, deleted or a boundary loop");
    if (!face.isTriangle()) fail("the face has degree " + std::to_string(face.degree()) + ", not 3");
    if (!isfinite(faceCoords)) fail("the barycentric coordinates are not finite");
    for (int i = 0; i < 3; i++)
      if (faceCoords[i] < -EPS)
        fail("barycentric coordinate " + std::to_string(i) + " = " + std::to_string(faceCoords[i]) + " is negative");
    const double sum = faceCoords.x + faceCoords.y + faceCoords.z;
    if (sum > 1. + EPS) fail("the barycentric coordinates sum to " + std::to_string(sum) + " > 1");
    return;
  }
  }
  fail("invalid point type");
}

bool SurfacePoint::operator==(const SurfacePoint& other) const {
  if (type != other.type) return false;
  switch (type) {
  case SurfacePointType::Vertex:
    return vertex == other.vertex;
  case SurfacePointType::Edge:
    return edge == other.edge && tEdge == other.tEdge;
  case SurfacePointType::Face:
    return face == other.face && faceCoords == other.faceCoords;
  }
  return false;
}
bool SurfacePoint::operator!=(const SurfacePoint& other) const { return !(*this == other); }

Face sharedFace(const SurfacePoint& pA, const SurfacePoint& pB) {
  switch (pA.type) {
  case SurfacePointType::Vertex:
    for (Face f : pA.vertex.adjacentFaces())
      if (faceContains(f, pB)) return f;
    break;
  case SurfacePointType::Edge:
    for (Face f : pA.edge.adjacentFaces())
      if (faceContains(f, pB)) return f;
    break;
  case SurfacePointType::Face:
    if (faceContains(pA.face, pB)) return pA.face;
    break;
  }
  return Face();
}

bool checkAdjacent(const SurfacePoint& pA, const SurfacePoint& pB) { return sharedFace(pA, pB) != Face(); }

bool onSameElement(const SurfacePoint& pA, const SurfacePoint& pB) {
  if (pA.type != pB.type) return false;
  switch (pA.type) {
  case SurfacePointType::Vertex:
    return pA.vertex == pB.vertex;
  case SurfacePointType::Edge:
    return pA.edge == pB.edge;
  case SurfacePointType::Face:
    return pA.face == pB.face;
  }
  return false;
}

Edge sharedEdge(const SurfacePoint& pA, const SurfacePoint& pB) {
  using T = SurfacePointType;
  if (pA.type == T::Face || pB.type == T::Face) return Edge();
  if (pA.type == T::Edge && pB.type == T::Edge) return pA.edge == pB.edge ? pA.edge : Edge();
  if (pA.type == T::Edge || pB.type == T::Edge) { // an edge and a vertex
    const Edge e = pA.type == T::Edge ? pA.edge : pB.edge;
    const Vertex v = pA.type == T::Vertex ? pA.vertex : pB.vertex;
    return (e.firstVertex() == v || e.secondVertex() == v) ? e : Edge();
  }
  if (pA.vertex == pB.vertex) return Edge();
  for (Edge e : pA.vertex.adjacentEdges())
    if (e.otherVertex(pA.vertex) == pB.vertex) return e;
  return Edge();
}

std::ostream& operator<<(std::ostream& output, const SurfacePoint& p) {
  switch (p.type) {
  case SurfacePointType::Vertex:
    output << "[SurfacePoint: type=Vertex, vertex= " << p.vertex << "]";
    break;
  case SurfacePointType::Edge:
    output << "[SurfacePoint: type=Edge, edge= " << p.edge << " tEdge= " << p.tEdge << "]";
    break;
  case SurfacePointType::Face:
    output << "[SurfacePoint: type=Face, face= " << p.face << " faceCoords= " << p.faceCoords << "]";
    break;
  }
  return output;
}

} // namespace surface
} // namespace geometrycentral

std::string std::to_string(geometrycentral::surface::SurfacePoint p) {
  std::ostringstream output;
  output << p;
  return output.str();
}
