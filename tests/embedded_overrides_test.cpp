// The embedded overrides of the intrinsic quantities (edge lengths, face areas, corner angles,
// cotan weights), computed from positions: agreement with the edge-length formulas, polygons,
// and robustness far from the origin.

#include "extrinsic_test_helpers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <memory>
#include <vector>

using namespace geometrycentral;
using namespace geometrycentral::surface;
using namespace meshq_test;

namespace {

template <typename E>
double maxAbs(const MeshData<E, double>& data) {
  double m = 0.;
  for (size_t i = 0; i < data.size(); i++) m = std::max(m, std::fabs(data[i]));
  return m;
}

// |a − b| ≤ tol · max|b| at every live element of the range.
template <typename Range, typename E>
void expectAgreement(Range range, const MeshData<E, double>& a, const MeshData<E, double>& b, double tol) {
  double scale = std::max(maxAbs(b), 1e-300);
  for (E x : range) EXPECT_NEAR(a[x], b[x], tol * scale) << x;
}

double wavyHeight(double x, double y) { return 0.3 * std::sin(3. * x) * std::cos(2. * y); }

} // namespace

TEST(ExtrinsicOverrides, AgreeWithTheEdgeLengthFormulas) {
  for (const TestMesh& m : {icosphere(2), torus(2., 0.7, 12, 8), cylinder(1., 2., 8, 3), heightField(6, 5, wavyHeight),
                            mobiusStrip(12, 2), nonManifoldFan(4)}) {
    for (bool manifold : {false, true}) {
      MeshAndGeometry s;
      try {
        s = build(m, manifold);
      } catch (const std::runtime_error&) {
        ASSERT_TRUE(manifold); // the Möbius strip and the fan are not manifold meshes
        continue;
      }
      VertexPositionGeometry& g = *s.geometry;
      std::unique_ptr<EdgeLengthGeometry> elg = edgeLengthTwin(g);
      g.requireFaceAreas();
      g.requireCornerAngles();
      g.requireHalfedgeCotanWeights();
      g.requireEdgeCotanWeights();
      elg->requireFaceAreas();
      elg->requireCornerAngles();
      elg->requireHalfedgeCotanWeights();
      elg->requireEdgeCotanWeights();
      // within 1e-6 of the edge-length versions (observed: 1e-14 on these meshes).
      expectAgreement(s.mesh->faces(), g.faceAreas, elg->faceAreas, 1e-12);
      expectAgreement(s.mesh->corners(), g.cornerAngles, elg->cornerAngles, 1e-12);
      expectAgreement(s.mesh->halfedges(), g.halfedgeCotanWeights, elg->halfedgeCotanWeights, 1e-12);
      expectAgreement(s.mesh->edges(), g.edgeCotanWeights, elg->edgeCotanWeights, 1e-12);
    }
  }
}

TEST(ExtrinsicOverrides, EdgeLengthsAreDistancesAndExteriorCotanWeightsZero) {
  MeshAndGeometry s = build(cylinder(1., 2., 8, 3), true);
  VertexPositionGeometry& g = *s.geometry;
  g.requireEdgeLengths();
  g.requireHalfedgeCotanWeights();
  for (Edge e : s.mesh->edges()) {
    EXPECT_EQ(g.edgeLengths[e], (g.inputVertexPositions[e.firstVertex()] - g.inputVertexPositions[e.secondVertex()]).norm());
  }
  for (Halfedge h : s.mesh->exteriorHalfedges()) EXPECT_EQ(g.halfedgeCotanWeights[h], 0.);
}

// Edge cotan weights on a manifold mesh whose halfedge weights are already computed are their
// pairwise sums, taken from the held quantity: the same bits as a fresh geometry's, which sums a
// scratch copy of the same halfedge weights.
TEST(ExtrinsicOverrides, EdgeCotanWeightsFromHeldHalfedgeWeightsAreTheSameBits) {
  for (const TestMesh& m : {icosphere(2), cylinder(1., 2., 8, 3), heightField(6, 5, wavyHeight)}) {
    MeshAndGeometry held = build(m, true), fresh = build(m, true);
    held.geometry->requireHalfedgeCotanWeights();
    held.geometry->requireEdgeCotanWeights();
    fresh.geometry->requireEdgeCotanWeights();
    const VertexPositionGeometry& g = *held.geometry;
    for (Edge e : held.mesh->edges()) {
      const double a = g.edgeCotanWeights[e], b = fresh.geometry->edgeCotanWeights[e.getIndex()];
      EXPECT_EQ(std::memcmp(&a, &b, sizeof(double)), 0) << e << ": " << a << " against " << b;
      EXPECT_EQ(a, g.halfedgeCotanWeights[e.halfedge()] + g.halfedgeCotanWeights[e.halfedge().twin()]) << e;
    }
  }
}

// Corner angles, scaled corner angles (position and edge-length geometries) and halfedge cotan
// weights fill an uninitialised buffer: the slots of exterior halfedges must still hold +0, as in
// a zero-filled buffer. The buffers' memory is first poisoned (a freed block of the same size,
// which the allocator hands out again), so a slot left unwritten shows.
TEST(ExtrinsicOverrides, ExteriorCornerAndHalfedgeSlotsHoldZero) {
  MeshAndGeometry s = build(cylinder(1., 2., 8, 3), true);
  VertexPositionGeometry& g = *s.geometry;
  std::unique_ptr<EdgeLengthGeometry> elg = edgeLengthTwin(g);
  const size_t nSlots = s.mesh->nHalfedgesCapacity();
  auto poisonThen = [nSlots](const std::function<void()>& require) {
    {
      std::vector<double> poison(nSlots, -1.25);
      __asm__ __volatile__("" : : "r"(poison.data()) : "memory"); // the writes happen: freed poisoned
    }
    require();
  };
  poisonThen([&] { g.requireCornerAngles(); });
  poisonThen([&] { g.requireCornerScaledAngles(); });
  poisonThen([&] { g.requireHalfedgeCotanWeights(); });
  poisonThen([&] { elg->requireCornerAngles(); });
  poisonThen([&] { elg->requireCornerScaledAngles(); });
  size_t nExterior = 0;
  for (Halfedge h : s.mesh->exteriorHalfedges()) {
    nExterior++;
    for (const double* values : {g.cornerAngles.raw().data(), g.cornerScaledAngles.raw().data(),
                                 g.halfedgeCotanWeights.raw().data(), elg->cornerAngles.raw().data(),
                                 elg->cornerScaledAngles.raw().data()}) {
      const double zero = 0., value = values[h.getIndex()];
      EXPECT_EQ(std::memcmp(&value, &zero, sizeof(double)), 0) << h << ": " << value;
    }
  }
  EXPECT_EQ(nExterior, 16u); // two boundary circles of 8 edges
}

TEST(ExtrinsicOverrides, AreasAndAnglesWorkOnPolygons) {
  for (bool manifold : {false, true}) {
    MeshAndGeometry c = build(cubeQuads(), manifold);
    c.geometry->requireFaceAreas();
    c.geometry->requireCornerAngles();
    c.geometry->requireVertexGaussianCurvatures();
    for (Face f : c.mesh->faces()) EXPECT_NEAR(c.geometry->faceAreas[f], 1., 1e-15);
    for (Corner k : c.mesh->corners()) EXPECT_NEAR(c.geometry->cornerAngles[k], PI / 2., 1e-15);
    // Three right angles at every corner: K_v = 2π − 3π/2 = π/2, Σ = 4π.
    for (Vertex v : c.mesh->vertices()) EXPECT_NEAR(c.geometry->vertexGaussianCurvatures[v], PI / 2., 1e-14);
  }
  // A regular hexagon of circumradius 1: area 3√3/2, interior angles 2π/3.
  TestMesh hex;
  for (int k = 0; k < 6; k++) hex.positions.push_back({std::cos(PI * k / 3.), std::sin(PI * k / 3.), 0.});
  hex.polygons = {{0, 1, 2, 3, 4, 5}};
  MeshAndGeometry h = build(hex, true);
  h.geometry->requireFaceAreas();
  h.geometry->requireCornerAngles();
  EXPECT_NEAR(h.geometry->faceAreas[0], 1.5 * std::sqrt(3.), 1e-15);
  for (Corner k : h.mesh->corners()) EXPECT_NEAR(h.geometry->cornerAngles[k], 2. * PI / 3., 1e-15);
}

TEST(ExtrinsicOverrides, NonPlanarPolygonAreaIsTheVectorArea) {
  TestMesh m;
  m.positions = {{0, 0, 0}, {2, 0, 0.3}, {2, 1, -0.2}, {0, 1, 0.4}, {-1, 0.5, 1.}};
  m.polygons = {{0, 1, 2, 3, 4}};
  MeshAndGeometry s = build(m, true);
  s.geometry->requireFaceAreas();
  Vector3 vectorArea = Vector3::zero();
  for (size_t i = 0; i < 5; i++) vectorArea += 0.5 * cross(m.positions[i], m.positions[(i + 1) % 5]);
  EXPECT_NEAR(s.geometry->faceAreas[0], vectorArea.norm(), 1e-15);
}

TEST(ExtrinsicOverrides, CotanWeightsThrowOnPolygonsNamingTheQuantity) {
  MeshAndGeometry c = build(cubeQuads(), true);
  for (auto require : {&VertexPositionGeometry::requireHalfedgeCotanWeights, &VertexPositionGeometry::requireEdgeCotanWeights}) {
    EXPECT_THROW(((*c.geometry).*require)(), std::runtime_error);
  }
  try {
    c.geometry->requireEdgeCotanWeights();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "edgeCotanWeights: faces must be triangular (face 0 has degree 4)");
  }
}

TEST(ExtrinsicOverrides, RigidMotionsFarFromTheOriginKeepAreasAndAngles) {
  // Translating by 1e5 and rotating: areas are evaluated relative to a face vertex and angles by
  // atan2, so the values stay accurate to ~1e-16 · |p| / h rather than losing the offset's digits.
  TestMesh m = heightField(6, 6, wavyHeight);
  MeshAndGeometry a = build(m, true);
  MeshAndGeometry b = build(transformed(m, 1., Vector3{1e5, 1e5, -1e5}), true);
  for (MeshAndGeometry* s : {&a, &b}) {
    s->geometry->requireFaceAreas();
    s->geometry->requireCornerAngles();
    s->geometry->requireEdgeCotanWeights();
    s->geometry->requireVertexMeanCurvatures();
  }
  for (Face f : a.mesh->faces()) {
    EXPECT_NEAR(b.geometry->faceAreas[f.getIndex()], a.geometry->faceAreas[f], 1e-9 * a.geometry->faceAreas[f]);
  }
  for (Corner k : a.mesh->corners()) EXPECT_NEAR(b.geometry->cornerAngles[k.getIndex()], a.geometry->cornerAngles[k], 1e-9);
  for (Edge e : a.mesh->edges()) EXPECT_NEAR(b.geometry->edgeCotanWeights[e.getIndex()], a.geometry->edgeCotanWeights[e], 1e-8);
  for (Vertex v : a.mesh->vertices()) {
    EXPECT_NEAR(b.geometry->vertexMeanCurvatures[v.getIndex()], a.geometry->vertexMeanCurvatures[v], 1e-9);
  }
}

TEST(ExtrinsicOverrides, RefreshAfterMovingVerticesRecomputesFromThePositions) {
  MeshAndGeometry s = build(icosphere(1), true);
  VertexPositionGeometry& g = *s.geometry;
  g.requireFaceAreas();
  g.requireVertexMeanCurvatures();
  double area0 = g.faceAreas[0];
  double h0 = g.vertexMeanCurvatures[0];
  for (Vertex v : s.mesh->vertices()) g.inputVertexPositions[v] *= 2.;
  g.refreshQuantities();
  EXPECT_NEAR(g.faceAreas[0], 4. * area0, 1e-14);
  EXPECT_NEAR(g.vertexMeanCurvatures[0], 2. * h0, 1e-14);
}
