// VertexPositionGeometry immediate (single-element) methods: the single-element formulas of the
// cached kernels (src/geometry/kernels/), applied to one element and reading the input positions
// directly, so they see edits without a refresh. Like the reference, the area- and angle-based
// ones take triangles only (the cached embedded versions accept polygons).

#include "geometrycentral/surface/vertex_position_geometry.h"

#include "geometry/kernels/dihedral_angles.h"
#include "geometry/kernels/embedded_cotan_weights.h"
#include "geometry/kernels/embedded_lengths_areas_angles.h"
#include "geometry/kernels/mean_and_principal_curvatures.h"
#include "geometry/kernels/normals.h"
#include "geometry/quantity_checks.h"

namespace geometrycentral {
namespace surface {

double VertexPositionGeometry::edgeLength(Edge e) const {
  return edgeLengthAt(MeshView(mesh), vertexPositions.raw().data(), e.getIndex());
}

double VertexPositionGeometry::faceArea(Face f) const {
  MeshView view(mesh);
  requireTriangularFace(view, f.getIndex(), "faceArea");
  return faceAreaAt(view, vertexPositions.raw().data(), f.getIndex());
}

// Σ A_f / 3 over the faces at v's corners.
double VertexPositionGeometry::vertexDualArea(Vertex v) const {
  double area = 0.;
  for (Face f : v.adjacentFaces()) area += faceArea(f);
  return area / 3.;
}

double VertexPositionGeometry::cornerAngle(Corner c) const {
  MeshView view(mesh);
  requireTriangularFace(view, c.face().getIndex(), "cornerAngle");
  const Vector3* p = vertexPositions.raw().data();
  const size_t h = c.halfedge().getIndex();
  return cornerAngleBetween(p[view.tip(view.heNext[h])], p[view.tail(h)], p[view.tip(h)]);
}

double VertexPositionGeometry::halfedgeCotanWeight(Halfedge he) const {
  if (!he.isInterior()) return 0.;
  MeshView view(mesh);
  requireTriangularFace(view, he.face().getIndex(), "halfedgeCotanWeight");
  return halfedgeCotanWeightAt(view, vertexPositions.raw().data(), he.getIndex());
}

double VertexPositionGeometry::edgeCotanWeight(Edge e) const {
  MeshView view(mesh);
  for (Face f : e.adjacentFaces()) requireTriangularFace(view, f.getIndex(), "edgeCotanWeight");
  return edgeCotanWeightAt(view, vertexPositions.raw().data(), e.getIndex());
}

Vector3 VertexPositionGeometry::faceNormal(Face f) const {
  return faceNormalAt(MeshView(mesh), vertexPositions.raw().data(), f.getIndex());
}

Vector3 VertexPositionGeometry::halfedgeVector(Halfedge he) const {
  return vertexPositions[he.tipVertex()] - vertexPositions[he.tailVertex()];
}

double VertexPositionGeometry::edgeDihedralAngle(Edge e) const {
  MeshView view(mesh);
  const size_t partner = dihedralPartnerHalfedge(view, e.getIndex());
  if (partner == INVALID_IND) return 0.;
  const Vector3* p = vertexPositions.raw().data();
  const size_t h = view.edgeHalfedge(e.getIndex());
  return dihedralAngleBetween(faceNormalAt(view, p, view.heFace[h]), faceNormalAt(view, p, view.heFace[partner]),
                              p[view.tail(h)], p[view.tip(h)]);
}

// ¼ Σ β_e ℓ_e over the halfedges leaving v, as the cached version.
double VertexPositionGeometry::vertexMeanCurvature(Vertex v) const {
  double sum = 0.;
  for (Halfedge he : v.outgoingHalfedges()) sum += edgeDihedralAngle(he.edge()) * edgeLength(he.edge());
  return 0.25 * sum;
}

// 2π − Θ_v, and 0 at boundary vertices (checked before the faces, as in the reference).
double VertexPositionGeometry::vertexGaussianCurvature(Vertex v) const {
  if (v.isBoundary()) return 0.;
  double angleSum = 0.;
  for (Corner c : v.adjacentCorners()) angleSum += cornerAngle(c);
  return 2. * PI - angleSum;
}

double VertexPositionGeometry::vertexMinPrincipalCurvature(Vertex v) const {
  return principalCurvature(PrincipalCurvature::Min, vertexMeanCurvature(v), vertexGaussianCurvature(v),
                            vertexDualArea(v));
}

double VertexPositionGeometry::vertexMaxPrincipalCurvature(Vertex v) const {
  return principalCurvature(PrincipalCurvature::Max, vertexMeanCurvature(v), vertexGaussianCurvature(v),
                            vertexDualArea(v));
}

// ½ Σ w_e (p_v − p_j) over the edges (v, j), each once, as the cached version. (The reference
// walks the outgoing halfedges instead, which on a general mesh misses boundary edges that end at
// v; see docs/CONVENTIONS.md.)
Vector3 VertexPositionGeometry::vertexDualMeanCurvatureNormal(Vertex v) const {
  const Vector3 pv = vertexPositions[v];
  Vector3 sum = Vector3::zero();
  for (Edge e : v.adjacentEdges()) sum += edgeCotanWeight(e) * (pv - vertexPositions[e.otherVertex(v)]);
  return 0.5 * sum;
}

} // namespace surface
} // namespace geometrycentral
