// EdgeLengthGeometry immediate (single-element) methods: the cached formulas of
// geometry/kernels/triangle_from_lengths.h applied to one element, reading the input lengths
// directly (so they see edits without a refresh).

#include "geometrycentral/surface/edge_length_geometry.h"

#include "geometry/kernels/triangle_from_lengths.h"

#include <array>
#include <stdexcept>
#include <string>

namespace geometrycentral {
namespace surface {

namespace {

// The lengths of the sides h, next(h), next(next(h)) of h's face; throws like the cached
// quantities when the face is not a triangle.
std::array<double, 3> triangleSideLengths(const EdgeData<double>& lengths, Halfedge h, const char* quantity) {
  Halfedge h1 = h.next();
  Halfedge h2 = h1.next();
  if (h2.next() != h) {
    throw std::runtime_error(std::string(quantity) + ": faces must be triangular (face " +
                             std::to_string(h.face().getIndex()) + " has degree " + std::to_string(h.face().degree()) +
                             ")");
  }
  return {lengths[h.edge()], lengths[h1.edge()], lengths[h2.edge()]};
}

} // namespace

double EdgeLengthGeometry::faceArea(Face f) const {
  std::array<double, 3> l = triangleSideLengths(edgeLengths, f.halfedge(), "faceArea");
  return triangleAreaFromLengths(l[0], l[1], l[2]);
}

// Σ A_f / 3 over the incident faces.
double EdgeLengthGeometry::vertexDualArea(Vertex v) const {
  double area = 0.;
  for (Face f : v.adjacentFaces()) area += faceArea(f);
  return area / 3.;
}

// Sides: the corner's halfedge, the one before it, and opposite them the one after it.
double EdgeLengthGeometry::cornerAngle(Corner c) const {
  std::array<double, 3> l = triangleSideLengths(edgeLengths, c.halfedge(), "cornerAngle");
  return triangleAngleFromLengths(l[0], l[2], l[1]);
}

// 0 on exterior halfedges.
double EdgeLengthGeometry::halfedgeCotanWeight(Halfedge he) const {
  if (!he.isInterior()) return 0.;
  std::array<double, 3> l = triangleSideLengths(edgeLengths, he, "halfedgeCotanWeight");
  return halfCotanFromLengths(l[0], l[1], l[2], triangleAreaFromLengths(l[0], l[1], l[2]));
}

double EdgeLengthGeometry::edgeCotanWeight(Edge e) const {
  double sum = 0.;
  for (Halfedge he : e.adjacentInteriorHalfedges()) sum += halfedgeCotanWeight(he);
  return sum;
}

// 2π − Σ θ at interior vertices, 0 at boundary vertices (checked first, as in the reference).
double EdgeLengthGeometry::vertexGaussianCurvature(Vertex v) const {
  if (v.isBoundary()) return 0.;
  double angleSum = 0.;
  for (Corner c : v.adjacentCorners()) angleSum += cornerAngle(c);
  return 2. * PI - angleSum;
}

double EdgeLengthGeometry::faceCircumradius(Face f) const {
  std::array<double, 3> l = triangleSideLengths(edgeLengths, f.halfedge(), "faceCircumradius");
  return triangleCircumradiusFromLengths(l[0], l[1], l[2], triangleAreaFromLengths(l[0], l[1], l[2]));
}

} // namespace surface
} // namespace geometrycentral
