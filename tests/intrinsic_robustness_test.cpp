// Invariances (rigid motions, a translation by 1e5, uniform scaling) and degenerate input (zero
// area, zero-length edges, needles, lengths violating the triangle inequality, empty meshes,
// polygon faces): no crash, and NaN/inf only where the formulas force them.

#include "intrinsic_test_helpers.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <limits>

using namespace geometrycentral;
using namespace geometrycentral::surface;
using namespace meshq_test;

namespace {

double saddle(double x, double y) { return x * x - y * y; }

// Rotation about the axis (1, 2, 3) by 0.7 rad, then a translation.
std::vector<Vector3> rigidlyMoved(const std::vector<Vector3>& positions, Vector3 translation) {
  std::vector<Vector3> out;
  for (const Vector3& p : positions) out.push_back(p.rotateAround(Vector3{1., 2., 3.}, 0.7) + translation);
  return out;
}

// The quantities that must not change under a motion of the lengths' source (angles, scaled
// angles, curvatures, cotan weights, transports), compared with absolute tolerance `tol`.
void expectSameShapeQuantities(EdgeLengthGeometry& a, EdgeLengthGeometry& b, double tol) {
  for (EdgeLengthGeometry* g : {&a, &b}) {
    g->requireCornerAngles();
    g->requireCornerScaledAngles();
    g->requireHalfedgeCotanWeights();
    g->requireVertexGaussianCurvatures();
    g->requireFaceGaussianCurvatures();
    g->requireTransportVectorsAcrossHalfedge();
    g->requireTransportVectorsAlongHalfedge();
  }
  SurfaceMesh& mesh = a.mesh;
  for (Corner c : mesh.corners()) {
    EXPECT_NEAR(a.cornerAngles[c], b.cornerAngles[c], tol);
    EXPECT_NEAR(a.cornerScaledAngles[c], b.cornerScaledAngles[c], tol);
  }
  for (Halfedge h : mesh.halfedges()) {
    EXPECT_NEAR(a.halfedgeCotanWeights[h], b.halfedgeCotanWeights[h], tol);
    if (a.transportVectorsAcrossHalfedge[h].isDefined()) {
      EXPECT_LT(distance(a.transportVectorsAcrossHalfedge[h], b.transportVectorsAcrossHalfedge[h]), tol);
    }
    EXPECT_LT(distance(a.transportVectorsAlongHalfedge[h], b.transportVectorsAlongHalfedge[h]), tol);
  }
  for (Vertex v : mesh.vertices()) EXPECT_NEAR(a.vertexGaussianCurvatures[v], b.vertexGaussianCurvatures[v], tol);
  for (Face f : mesh.faces()) EXPECT_NEAR(a.faceGaussianCurvatures[f], b.faceGaussianCurvatures[f], tol);
}

// Areas and vectors relative to their size.
void expectSameSizes(EdgeLengthGeometry& a, EdgeLengthGeometry& b, double areaFactor, double lengthFactor,
                     double relTol) {
  for (EdgeLengthGeometry* g : {&a, &b}) {
    g->requireFaceAreas();
    g->requireVertexDualAreas();
    g->requireHalfedgeVectorsInFace();
    g->requireHalfedgeVectorsInVertex();
    g->requireShapeLengthScale();
    g->requireMeshLengthScale();
  }
  SurfaceMesh& mesh = a.mesh;
  for (Face f : mesh.faces()) EXPECT_NEAR(b.faceAreas[f], areaFactor * a.faceAreas[f], relTol * b.faceAreas[f]);
  for (Vertex v : mesh.vertices()) {
    EXPECT_NEAR(b.vertexDualAreas[v], areaFactor * a.vertexDualAreas[v], relTol * b.vertexDualAreas[v]);
  }
  for (Halfedge h : mesh.halfedges()) {
    double length = b.edgeLengths[h.edge()];
    if (h.isInterior()) {
      EXPECT_LT(distance(b.halfedgeVectorsInFace[h], lengthFactor * a.halfedgeVectorsInFace[h]), relTol * length);
    }
    EXPECT_LT(distance(b.halfedgeVectorsInVertex[h], lengthFactor * a.halfedgeVectorsInVertex[h]), relTol * length);
  }
  EXPECT_NEAR(b.shapeLengthScale, lengthFactor * a.shapeLengthScale, relTol * b.shapeLengthScale);
  EXPECT_NEAR(b.meshLengthScale, lengthFactor * a.meshLengthScale, relTol * b.meshLengthScale);
}

bool allFinite(const MeshData<Halfedge, Vector2>& data, SurfaceMesh& mesh) {
  for (Halfedge h : mesh.halfedges()) {
    if (!data[h].isFinite()) return false;
  }
  return true;
}

} // namespace

// A rotation about the origin changes nothing beyond rounding.
TEST(IntrinsicRobustness, RotationInvariance) {
  for (const TestMesh& m : {icosphere(2), torus(3., 1., 16, 8), heightField(6, 6, saddle)}) {
    IntrinsicSurface<ManifoldSurfaceMesh> s = intrinsicManifold(m);
    EdgeLengthGeometry moved(*s.mesh, edgeLengthsOf(*s.mesh, rigidlyMoved(m.positions, Vector3::zero())));
    expectSameShapeQuantities(*s.geometry, moved, 1e-12);
    expectSameSizes(*s.geometry, moved, 1., 1., 1e-12);
  }
}

// Translated by 1e5 the coordinates keep about 16 − 5 digits of the offsets between vertices, so
// lengths (≈ 0.1 to 1 here) carry an error up to about 1e5 · 2⁻⁵³ / ℓ ≈ 1e-10 relative; every
// quantity agrees with the untranslated one to that level (tolerances 1e-9).
TEST(IntrinsicRobustness, FarTranslationLosesOnlyTheOffsetDigits) {
  const Vector3 far{1e5, -1e5, 1e5};
  for (const TestMesh& m : {icosphere(2), torus(3., 1., 16, 8), heightField(6, 6, saddle)}) {
    for (bool manifold : {false, true}) {
      std::unique_ptr<SurfaceMesh> mesh(manifold ? new ManifoldSurfaceMesh(m.polygons) : new SurfaceMesh(m.polygons));
      EdgeLengthGeometry original(*mesh, edgeLengthsOf(*mesh, m.positions));
      EdgeLengthGeometry moved(*mesh, edgeLengthsOf(*mesh, rigidlyMoved(m.positions, far)));
      expectSameShapeQuantities(original, moved, 1e-9);
      expectSameSizes(original, moved, 1., 1., 1e-9);
    }
  }
}

// Scaling every length by s: angles, scaled angles, curvatures, cotan weights and transports are
// unchanged, areas scale by s², vectors and length scales by s.
TEST(IntrinsicRobustness, UniformScaleInvariance) {
  for (double s : {1e-3, 3.7, 1e4}) {
    SCOPED_TRACE(s);
    TestMesh m = torus(3., 1., 16, 8);
    IntrinsicSurface<SurfaceMesh> a = intrinsicGeneral(m);
    for (Vector3& p : m.positions) p *= s;
    EdgeLengthGeometry b(*a.mesh, edgeLengthsOf(*a.mesh, m.positions));
    expectSameShapeQuantities(*a.geometry, b, 1e-12);
    expectSameSizes(*a.geometry, b, s * s, s, 1e-13);
  }
}

// A collinear (zero-area) triangle among good ones, A(0,0) B(1,0) C(2,0) D(1,1), faces ABD, BCD
// and the flat ACB: its area is exactly 0 and its angles 0, 0, π (no NaN); only its cotan
// weights (and those of its edges) are infinite, as ½cot of 0 and π are. Everything else is finite.
TEST(IntrinsicRobustness, ZeroAreaTriangle) {
  TestMesh m{{{0, 1, 3}, {1, 2, 3}, {0, 2, 1}}, {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {1, 1, 0}}};
  for (bool manifold : {false, true}) {
    SCOPED_TRACE(manifold ? "manifold" : "general");
    std::unique_ptr<SurfaceMesh> mesh(manifold ? new ManifoldSurfaceMesh(m.polygons) : new SurfaceMesh(m.polygons));
    EdgeLengthGeometry g(*mesh, edgeLengthsOf(*mesh, m.positions));
    g.requireFaceAreas();
    g.requireCornerAngles();
    g.requireHalfedgeCotanWeights();
    g.requireEdgeCotanWeights();
    g.requireVertexGaussianCurvatures();
    g.requireFaceGaussianCurvatures();
    g.requireTransportVectorsAcrossHalfedge();
    g.requireTransportVectorsAlongHalfedge();
    Face flat = mesh->face(2);
    EXPECT_EQ(g.faceAreas[flat], 0.);
    EXPECT_EQ(g.faceArea(flat), 0.);
    for (Corner c : flat.adjacentCorners()) {
      double expected = c.vertex().getIndex() == 1 ? PI : 0.;
      EXPECT_EQ(g.cornerAngles[c], expected);
    }
    for (Halfedge h : mesh->interiorHalfedges()) {
      EXPECT_EQ(std::isinf(g.halfedgeCotanWeights[h]), h.face() == flat) << h;
      EXPECT_FALSE(std::isnan(g.halfedgeCotanWeights[h])) << h;
    }
    for (Edge e : mesh->edges()) {
      bool onFlat = false;
      for (Face f : e.adjacentFaces()) onFlat |= f == flat;
      EXPECT_EQ(std::isinf(g.edgeCotanWeights[e]), onFlat) << e;
    }
    for (Vertex v : mesh->vertices()) EXPECT_TRUE(std::isfinite(g.vertexGaussianCurvatures[v]));
    for (Face f : mesh->faces()) EXPECT_TRUE(std::isfinite(g.faceGaussianCurvatures[f]));
    EXPECT_TRUE(allFinite(g.transportVectorsAlongHalfedge, *mesh));
    for (Halfedge h : mesh->halfedges()) {
      if (!h.edge().isBoundary()) EXPECT_TRUE(g.transportVectorsAcrossHalfedge[h].isFinite()) << h;
    }
  }
}

// Two coincident vertices make an edge of length 0: the triangle has area 0, and the angles at
// the ends of that edge are 0/0 — undefined, NaN. NaN then reaches exactly what is built on those
// corners (the two vertices' angle sums, curvatures, scaled angles and frames beyond angle 0);
// the third corner is 0 and the other faces stay finite.
TEST(IntrinsicRobustness, ZeroLengthEdge) {
  // Triangle (0, 1, 2) with p1 = p0, inside a fan around vertex 3 so the rest is well shaped.
  TestMesh m{{{0, 1, 2}, {0, 3, 1}, {1, 3, 2}, {2, 3, 0}}, {{0, 0, 0}, {0, 0, 0}, {1, 0, 0}, {0.3, 0.3, 1}}};
  IntrinsicSurface<ManifoldSurfaceMesh> s = intrinsicManifold(m);
  EdgeLengthGeometry& g = *s.geometry;
  g.requireFaceAreas();
  g.requireCornerAngles();
  g.requireVertexGaussianCurvatures();
  g.requireHalfedgeVectorsInVertex();
  Face needle = s.mesh->face(0);
  EXPECT_EQ(g.faceAreas[needle], 0.);
  for (Corner c : s.mesh->corners()) {
    bool touchesZeroEdge = c.vertex().getIndex() <= 1 && (c.halfedge().tipVertex().getIndex() <= 1 ||
                                                          c.halfedge().next().next().vertex().getIndex() <= 1);
    EXPECT_EQ(std::isnan(g.cornerAngles[c]), touchesZeroEdge) << c;
  }
  EXPECT_EQ(g.cornerAngles[needle.halfedge().next().next().corner()], 0.);
  // At vertices 0 and 1 only v.halfedge() has a direction (angle 0 by definition).
  for (Vertex v : s.mesh->vertices()) {
    EXPECT_EQ(std::isnan(g.vertexGaussianCurvatures[v]), v.getIndex() <= 1) << v;
    for (Halfedge h : v.outgoingHalfedges()) {
      EXPECT_EQ(g.halfedgeVectorsInVertex[h].isFinite(), v.getIndex() > 1 || h == v.halfedge()) << h;
    }
  }
}

// A needle with legs 1 and 1 − 10⁻⁷ and base 1.1·10⁻⁷: Heron's s − a and the law of cosines'
// 1 − cos θ both cancel about 8 digits (acos would leave the apex angle with an error near 1e-9,
// and the angle sum off by ~6e-11). Kahan's arrangements keep full precision: the area and the
// apex angle match long-double evaluations (accurate to ~1e-11 here), and the angles sum to π.
TEST(IntrinsicRobustness, NeedleKeepsItsDigits) {
  const double a = 1., b = 1. - 1e-7, c = 1.1e-7;
  SurfaceMesh mesh({{0, 1, 2}});
  EdgeData<double> lengths(mesh);
  for (Edge e : mesh.edges()) {
    size_t i = e.halfedge().tailVertex().getIndex(), j = e.halfedge().tipVertex().getIndex();
    lengths[e] = (i + j == 1) ? a : (i + j == 2 ? b : c); // edges 01, 02, 12
  }
  EdgeLengthGeometry g(mesh, lengths);
  g.requireFaceAreas();
  g.requireCornerAngles();
  long double la = a, lb = b, lc = c, ls = (la + lb + lc) / 2;
  long double longArea = std::sqrt(ls * (ls - la) * (ls - lb) * (ls - lc));
  double area = double(longArea);
  // The angle at vertex 0 (sides a, b), as atan2(sin, cos) = atan2(4A, a² + b² − c²).
  double apex = double(std::atan2(4 * longArea, la * la + lb * lb - lc * lc));
  EXPECT_NEAR(g.faceAreas[mesh.face(0)], area, 1e-9 * area);
  double sum = 0.;
  for (Corner k : mesh.corners()) {
    if (k.vertex().getIndex() == 0) EXPECT_NEAR(g.cornerAngles[k], apex, 1e-9 * apex);
    sum += g.cornerAngles[k];
  }
  EXPECT_NEAR(sum, PI, 4e-16);
}

// A 179.99° sliver and a triangle whose law-of-cosines argument rounds past −1: the clamp keeps
// every angle defined, and the angles sum to π.
TEST(IntrinsicRobustness, NearlyFlatCornersAreClamped) {
  const double t = 1e-4 * PI / 180.; // the two small angles, so the large one is 180° − 2e-4°
  for (std::array<double, 3> l :
       {std::array<double, 3>{1., 1., 2. * std::cos(t)}, std::array<double, 3>{0.1, 0.2, 0.1 + 0.2}}) {
    SurfaceMesh mesh({{0, 1, 2}});
    EdgeData<double> lengths(mesh);
    for (Edge e : mesh.edges()) lengths[e] = l[e.getIndex()];
    EdgeLengthGeometry g(mesh, lengths);
    g.requireCornerAngles();
    g.requireFaceAreas();
    double sum = 0.;
    for (Corner k : mesh.corners()) {
      EXPECT_TRUE(g.cornerAngles[k] >= 0. && g.cornerAngles[k] <= PI) << g.cornerAngles[k];
      sum += g.cornerAngles[k];
    }
    EXPECT_NEAR(sum, PI, 1e-6);
    EXPECT_GE(g.faceAreas[mesh.face(0)], 0.);
  }
}

// Intrinsic lengths that no triangle has (1, 1, 3): area 0, angles 0, 0, π (clamped), infinite
// cotan weights — defined values, never NaN.
TEST(IntrinsicRobustness, ImpossibleLengths) {
  SurfaceMesh mesh({{0, 1, 2}});
  EdgeData<double> lengths(mesh);
  for (Edge e : mesh.edges()) lengths[e] = e.getIndex() == 0 ? 3. : 1.;
  EdgeLengthGeometry g(mesh, lengths);
  g.requireFaceAreas();
  g.requireCornerAngles();
  g.requireHalfedgeCotanWeights();
  EXPECT_EQ(g.faceAreas[mesh.face(0)], 0.);
  double sum = 0.;
  for (Corner k : mesh.corners()) sum += g.cornerAngles[k];
  EXPECT_EQ(sum, PI);
  for (Halfedge h : mesh.halfedges()) EXPECT_TRUE(std::isinf(g.halfedgeCotanWeights[h]));
}

// An EdgeLengthGeometry built without lengths (all 0) and an empty mesh: nothing crashes; the
// mean edge length of a mesh without edges is 0/0.
TEST(IntrinsicRobustness, AllZeroLengthsAndEmptyMesh) {
  IntrinsicSurface<ManifoldSurfaceMesh> s = intrinsicManifold(icosphere(1));
  EdgeLengthGeometry zero(*s.mesh);
  zero.requireTransportVectorsAlongHalfedge();
  zero.requireTransportVectorsAcrossHalfedge();
  zero.requireFaceGaussianCurvatures();
  zero.requireShapeLengthScale();
  EXPECT_EQ(zero.shapeLengthScale, 0.);
  for (Face f : s.mesh->faces()) EXPECT_EQ(zero.faceAreas[f], 0.);

  for (bool manifold : {false, true}) {
    std::vector<std::vector<size_t>> none;
    std::unique_ptr<SurfaceMesh> mesh(manifold ? new ManifoldSurfaceMesh(none) : new SurfaceMesh(none));
    EdgeLengthGeometry g(*mesh);
    g.requireTransportVectorsAlongHalfedge();
    g.requireTransportVectorsAcrossHalfedge();
    g.requireFaceGaussianCurvatures();
    g.requireVertexGaussianCurvatures();
    g.requireShapeLengthScale();
    g.requireMeshLengthScale();
    EXPECT_EQ(g.shapeLengthScale, 0.);
    EXPECT_TRUE(std::isnan(g.meshLengthScale));
  }
}

// Polygon faces: every quantity that needs triangles throws std::runtime_error naming itself and
// the face (the cached ones and the immediates); the intrinsic geometry has no polygon areas, so
// everything built on them throws too.
TEST(IntrinsicRobustness, PolygonFacesThrowNamingTheQuantity) {
  for (bool manifold : {false, true}) {
    TestMesh m = cubeQuads();
    std::unique_ptr<SurfaceMesh> mesh(manifold ? new ManifoldSurfaceMesh(m.polygons) : new SurfaceMesh(m.polygons));
    EdgeLengthGeometry g(*mesh, edgeLengthsOf(*mesh, m.positions));
    auto expectThrowNaming = [](const std::function<void()>& call, const std::string& quantity) {
      try {
        call();
        ADD_FAILURE() << quantity << " did not throw";
      } catch (const std::runtime_error& error) {
        EXPECT_EQ(std::string(error.what()), quantity + ": faces must be triangular (face 0 has degree 4)");
      }
    };
    expectThrowNaming([&] { g.requireFaceAreas(); }, "faceAreas");
    expectThrowNaming([&] { g.requireCornerAngles(); }, "cornerAngles");
    expectThrowNaming([&] { g.requireHalfedgeCotanWeights(); }, "halfedgeCotanWeights");
    expectThrowNaming([&] { g.requireEdgeCotanWeights(); }, "edgeCotanWeights");
    expectThrowNaming([&] { g.requireVertexDualAreas(); }, "faceAreas");
    expectThrowNaming([&] { g.requireVertexGaussianCurvatures(); }, "cornerAngles");
    expectThrowNaming([&] { g.requireFaceGaussianCurvatures(); }, "faceGaussianCurvatures");
    expectThrowNaming([&] { g.requireHalfedgeVectorsInFace(); }, "halfedgeVectorsInFace");
    expectThrowNaming([&] { g.requireTransportVectorsAcrossHalfedge(); }, "transportVectorsAcrossHalfedge");
    expectThrowNaming([&] { g.requireTransportVectorsAlongHalfedge(); }, "cornerAngles");
    expectThrowNaming([&] { g.requireShapeLengthScale(); }, "faceAreas");
    expectThrowNaming([&] { g.faceArea(mesh->face(0)); }, "faceArea");
    expectThrowNaming([&] { g.cornerAngle(mesh->corner(0)); }, "cornerAngle");
    expectThrowNaming([&] { g.faceCircumradius(mesh->face(0)); }, "faceCircumradius");
    expectThrowNaming([&] { g.halfedgeCotanWeight(mesh->halfedge(0)); }, "halfedgeCotanWeight");
    g.requireMeshLengthScale(); // lengths only: fine on polygons
    EXPECT_GT(g.meshLengthScale, 0.);

    // With positions, angles exist on polygons: the per-vertex quantities work, the
    // triangle-only face quantities still throw.
    VertexPositionGeometry positions(*mesh);
    for (Vertex v : mesh->vertices()) positions.inputVertexPositions[v] = m.positions[v.getIndex()];
    positions.requireVertexGaussianCurvatures();
    positions.requireCornerScaledAngles();
    positions.requireVertexDualAreas();
    for (Vertex v : mesh->vertices()) EXPECT_NEAR(positions.vertexGaussianCurvatures[v], PI / 2., 1e-14);
    expectThrowNaming([&] { positions.requireFaceGaussianCurvatures(); }, "faceGaussianCurvatures");
    expectThrowNaming([&] { positions.requireHalfedgeVectorsInFace(); }, "halfedgeVectorsInFace");
    expectThrowNaming([&] { positions.requireTransportVectorsAcrossHalfedge(); }, "transportVectorsAcrossHalfedge");
  }
}
