// Cache behaviour of the intrinsic quantities (counts, purge, refresh, copies), immediate methods
// against the cached values, EdgeLengthGeometry against VertexPositionGeometry on the same mesh,
// and bitwise independence from the thread count.

#include "intrinsic_test_helpers.h"

#include "geometrycentral/surface/meshio.h"
#include "geometrycentral/utilities/parallel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>

using namespace geometrycentral;
using namespace geometrycentral::surface;
using namespace meshq_test;

namespace {

double saddle(double x, double y) { return x * x - y * y; }

// Every intrinsic quantity this suite covers, each as "require it, then compare it" on two
// geometries of the same mesh. `compare(name, a, b, scale)` receives the two containers.
template <typename Compare>
void forEachIntrinsicQuantity(IntrinsicGeometryInterface& a, IntrinsicGeometryInterface& b, Compare compare) {
  auto both = [&](auto require) {
    require(a);
    require(b);
  };
  both([](IntrinsicGeometryInterface& g) { g.requireEdgeLengths(); });
  compare("edgeLengths", a.edgeLengths, b.edgeLengths, 0.);
  both([](IntrinsicGeometryInterface& g) { g.requireFaceAreas(); });
  compare("faceAreas", a.faceAreas, b.faceAreas, 0.);
  both([](IntrinsicGeometryInterface& g) { g.requireVertexDualAreas(); });
  compare("vertexDualAreas", a.vertexDualAreas, b.vertexDualAreas, 0.);
  both([](IntrinsicGeometryInterface& g) { g.requireCornerAngles(); });
  compare("cornerAngles", a.cornerAngles, b.cornerAngles, PI);
  both([](IntrinsicGeometryInterface& g) { g.requireVertexAngleSums(); });
  compare("vertexAngleSums", a.vertexAngleSums, b.vertexAngleSums, 2. * PI);
  both([](IntrinsicGeometryInterface& g) { g.requireCornerScaledAngles(); });
  compare("cornerScaledAngles", a.cornerScaledAngles, b.cornerScaledAngles, PI);
  both([](IntrinsicGeometryInterface& g) { g.requireHalfedgeCotanWeights(); });
  compare("halfedgeCotanWeights", a.halfedgeCotanWeights, b.halfedgeCotanWeights, 1.);
  both([](IntrinsicGeometryInterface& g) { g.requireEdgeCotanWeights(); });
  compare("edgeCotanWeights", a.edgeCotanWeights, b.edgeCotanWeights, 1.);
  both([](IntrinsicGeometryInterface& g) { g.requireVertexGaussianCurvatures(); });
  compare("vertexGaussianCurvatures", a.vertexGaussianCurvatures, b.vertexGaussianCurvatures, 2. * PI);
  both([](IntrinsicGeometryInterface& g) { g.requireFaceGaussianCurvatures(); });
  compare("faceGaussianCurvatures", a.faceGaussianCurvatures, b.faceGaussianCurvatures, PI);
  both([](IntrinsicGeometryInterface& g) { g.requireHalfedgeVectorsInFace(); });
  compare("halfedgeVectorsInFace", a.halfedgeVectorsInFace, b.halfedgeVectorsInFace, 0.);
  both([](IntrinsicGeometryInterface& g) { g.requireTransportVectorsAcrossHalfedge(); });
  compare("transportVectorsAcrossHalfedge", a.transportVectorsAcrossHalfedge, b.transportVectorsAcrossHalfedge, 1.);
  both([](IntrinsicGeometryInterface& g) { g.requireHalfedgeVectorsInVertex(); });
  compare("halfedgeVectorsInVertex", a.halfedgeVectorsInVertex, b.halfedgeVectorsInVertex, 0.);
  both([](IntrinsicGeometryInterface& g) { g.requireTransportVectorsAlongHalfedge(); });
  compare("transportVectorsAlongHalfedge", a.transportVectorsAlongHalfedge, b.transportVectorsAlongHalfedge, 1.);
}

double magnitude(double x) { return std::fabs(x); }
double magnitude(const Vector2& z) { return z.norm(); }
double difference(double x, double y) { return std::fabs(x - y); }
double difference(const Vector2& x, const Vector2& y) { return (x - y).norm(); }
bool bothNaN(double x, double y) { return std::isnan(x) && std::isnan(y); }
bool bothNaN(const Vector2& x, const Vector2& y) { return !x.isDefined() && !y.isDefined(); }

// Element-wise: |a − b| ≤ tol · max(|b|, the quantity's largest |b|, scale); NaN only against NaN.
struct RelativeCompare {
  double tolerance;
  template <typename E, typename T>
  void operator()(const char* name, const MeshData<E, T>& a, const MeshData<E, T>& b, double scale) const {
    SCOPED_TRACE(name);
    ASSERT_EQ(a.size(), b.size());
    auto va = a.toVector(), vb = b.toVector();
    for (Eigen::Index i = 0; i < vb.size(); i++) {
      if (std::isfinite(magnitude(vb[i]))) scale = std::max(scale, magnitude(vb[i]));
    }
    size_t nBad = 0;
    for (Eigen::Index i = 0; i < vb.size(); i++) {
      if (bothNaN(va[i], vb[i])) continue;
      if (!(difference(va[i], vb[i]) <= tolerance * scale) && nBad++ < 3) {
        ADD_FAILURE() << "dense index " << i << ": " << va[i] << " vs " << vb[i];
      }
    }
  }
};

// Bitwise equality of the buffers.
struct BitwiseCompare {
  template <typename E, typename T>
  void operator()(const char* name, const MeshData<E, T>& a, const MeshData<E, T>& b, double) const {
    ASSERT_EQ(a.size(), b.size()) << name;
    EXPECT_EQ(std::memcmp(a.raw().data(), b.raw().data(), a.size() * sizeof(T)), 0) << name;
  }
};

} // namespace

TEST(IntrinsicCaches, RequireCountsAndPurge) {
  IntrinsicSurface<ManifoldSurfaceMesh> s = intrinsicManifold(icosphere(1));
  EdgeLengthGeometry& g = *s.geometry;
  EXPECT_EQ(g.faceAreas.size(), 0u);
  g.requireFaceAreas();
  EXPECT_EQ(g.faceAreas.size(), s.mesh->nFaces());
  g.unrequireFaceAreas();
  EXPECT_EQ(g.faceAreas.size(), s.mesh->nFaces()); // still cached
  g.purgeQuantities();
  EXPECT_EQ(g.faceAreas.size(), 0u);
  EXPECT_THROW(g.unrequireFaceAreas(), std::logic_error);

  // Dependencies are computed on demand without being counted: the purge frees them but keeps
  // what is required, and the input lengths are never freed.
  g.requireCornerScaledAngles();
  EXPECT_EQ(g.cornerAngles.size(), s.mesh->nHalfedges());
  EXPECT_EQ(g.vertexAngleSums.size(), s.mesh->nVertices());
  g.purgeQuantities();
  EXPECT_EQ(g.cornerAngles.size(), 0u);
  EXPECT_EQ(g.vertexAngleSums.size(), 0u);
  EXPECT_EQ(g.cornerScaledAngles.size(), s.mesh->nHalfedges());
  EXPECT_EQ(g.edgeLengths.size(), s.mesh->nEdges());

  // Scalars: −1 until computed, and a purge leaves the value.
  EXPECT_EQ(g.meshLengthScale, -1.);
  g.requireMeshLengthScale();
  double scale = g.meshLengthScale;
  EXPECT_GT(scale, 0.);
  g.unrequireMeshLengthScale();
  g.purgeQuantities();
  EXPECT_EQ(g.meshLengthScale, scale);
}

// Editing the input lengths: cached values stay stale until refreshQuantities(); immediates see
// the edit at once.
TEST(IntrinsicCaches, RefreshAfterEditingLengths) {
  IntrinsicSurface<SurfaceMesh> s = intrinsicGeneral(icosphere(1));
  EdgeLengthGeometry& g = *s.geometry;
  g.requireFaceAreas();
  g.requireVertexGaussianCurvatures();
  g.requireHalfedgeVectorsInVertex();
  Face f = s.mesh->face(0);
  Vertex v = s.mesh->vertex(0);
  const double area = g.faceAreas[f];
  const double curvature = g.vertexGaussianCurvatures[v];
  const Vector2 vector = g.halfedgeVectorsInVertex[v.halfedge()];

  // Uniform scaling by 2: areas ×4, curvature unchanged, vectors ×2.
  for (Edge e : s.mesh->edges()) g.inputEdgeLengths[e] *= 2.;
  EXPECT_EQ(g.faceAreas[f], area);
  EXPECT_NEAR(g.faceArea(f), 4. * area, 1e-14);
  g.refreshQuantities();
  EXPECT_NEAR(g.faceAreas[f], 4. * area, 1e-14);
  EXPECT_NEAR(g.vertexGaussianCurvatures[v], curvature, 1e-14);
  EXPECT_LT(distance(g.halfedgeVectorsInVertex[v.halfedge()], 2. * vector), 1e-14);

  // A non-uniform edit changes the curvature at the edge's ends.
  Edge e0 = v.halfedge().edge();
  g.inputEdgeLengths[e0] *= 1.1;
  EXPECT_NE(g.vertexGaussianCurvature(v), g.vertexGaussianCurvatures[v]);
  g.refreshQuantities();
  EXPECT_EQ(g.vertexGaussianCurvature(v), g.vertexGaussianCurvatures[v]);
  EXPECT_GT(std::fabs(g.vertexGaussianCurvatures[v] - curvature), 1e-3);
}

// Moving vertices of a VertexPositionGeometry, then refreshing, gives the new values.
TEST(IntrinsicCaches, RefreshAfterMovingVertices) {
  auto [mesh, geometry] = makeManifold(icosphere(2));
  geometry->requireVertexGaussianCurvatures();
  geometry->requireTransportVectorsAlongHalfedge();
  Vertex v = mesh->vertex(3);
  const double before = geometry->vertexGaussianCurvatures[v];
  geometry->inputVertexPositions[v] *= 1.2; // pull one vertex outwards: its cone sharpens
  geometry->refreshQuantities();
  EXPECT_GT(geometry->vertexGaussianCurvatures[v], before + 1e-3);
  EdgeLengthGeometry reference(*mesh, edgeLengthsOf(*mesh, geometry->inputVertexPositions));
  reference.requireVertexGaussianCurvatures();
  EXPECT_NEAR(geometry->vertexGaussianCurvatures[v], reference.vertexGaussianCurvatures[v], 1e-12);
}

// copy() holds the same input but no caches, and is independent of the original.
TEST(IntrinsicCaches, CopiesAreIndependent) {
  IntrinsicSurface<ManifoldSurfaceMesh> s = intrinsicManifold(torus(2., 0.5, 12, 6));
  EdgeLengthGeometry& g = *s.geometry;
  g.requireVertexGaussianCurvatures();
  std::unique_ptr<EdgeLengthGeometry> copy = g.copy();
  EXPECT_EQ(copy->vertexGaussianCurvatures.size(), 0u);
  copy->requireVertexGaussianCurvatures();
  for (Vertex v : s.mesh->vertices()) EXPECT_EQ(copy->vertexGaussianCurvatures[v], g.vertexGaussianCurvatures[v]);

  for (Edge e : s.mesh->edges()) copy->inputEdgeLengths[e] *= 1. + 0.01 * (e.getIndex() % 3);
  copy->refreshQuantities();
  size_t nChanged = 0;
  for (Vertex v : s.mesh->vertices()) nChanged += copy->vertexGaussianCurvatures[v] != g.vertexGaussianCurvatures[v];
  EXPECT_GT(nChanged, 0u);
  EdgeLengthGeometry fresh(*s.mesh, edgeLengthsOf(*s.mesh, torus(2., 0.5, 12, 6).positions));
  fresh.requireVertexGaussianCurvatures();
  for (Vertex v : s.mesh->vertices()) EXPECT_EQ(g.vertexGaussianCurvatures[v], fresh.vertexGaussianCurvatures[v]);
}

// The EdgeLengthGeometry immediates equal the cached values: bitwise where the same formula runs
// in the same order, to rounding where the order of a sum differs (dual areas, angle defect).
TEST(IntrinsicCaches, ImmediatesEqualCachedValues) {
  for (const TestMesh& m : {icosphere(2), planarGrid(4, 3), heightField(5, 5, saddle), cylinder(1., 1., 8, 2)}) {
    for (bool manifold : {false, true}) {
      SCOPED_TRACE(manifold ? "manifold" : "general");
      std::unique_ptr<SurfaceMesh> mesh(manifold ? new ManifoldSurfaceMesh(m.polygons) : new SurfaceMesh(m.polygons));
      EdgeLengthGeometry g(*mesh, edgeLengthsOf(*mesh, m.positions));
      g.requireFaceAreas();
      g.requireVertexDualAreas();
      g.requireCornerAngles();
      g.requireHalfedgeCotanWeights();
      g.requireEdgeCotanWeights();
      g.requireVertexGaussianCurvatures();
      for (Face f : mesh->faces()) {
        EXPECT_EQ(g.faceArea(f), g.faceAreas[f]);
        Halfedge h = f.halfedge();
        double a = g.edgeLengths[h.edge()], b = g.edgeLengths[h.next().edge()],
               c = g.edgeLengths[h.next().next().edge()];
        EXPECT_NEAR(g.faceCircumradius(f), a * b * c / (4. * g.faceAreas[f]), 1e-14 * g.faceCircumradius(f));
      }
      for (Vertex v : mesh->vertices()) {
        EXPECT_NEAR(g.vertexDualArea(v), g.vertexDualAreas[v], 1e-15 * g.vertexDualAreas[v]);
        EXPECT_NEAR(g.vertexGaussianCurvature(v), g.vertexGaussianCurvatures[v], 1e-14);
      }
      for (Corner c : mesh->corners()) EXPECT_EQ(g.cornerAngle(c), g.cornerAngles[c]);
      for (Halfedge h : mesh->halfedges()) EXPECT_EQ(g.halfedgeCotanWeight(h), g.halfedgeCotanWeights[h]);
      for (Edge e : mesh->edges()) EXPECT_EQ(g.edgeCotanWeight(e), g.edgeCotanWeights[e]);
    }
  }
}

// Built from a VertexPositionGeometry's own edge lengths, an EdgeLengthGeometry gives every
// intrinsic quantity the position geometry gives (which computes lengths, areas, angles and cotan
// weights from positions instead), to 1e-12 relative to each quantity's size.
TEST(IntrinsicCaches, EdgeLengthGeometryEqualsVertexPositionGeometry) {
  auto check = [](SurfaceMesh& mesh, VertexPositionGeometry& positions) {
    positions.requireEdgeLengths();
    EdgeLengthGeometry lengths(mesh, positions.edgeLengths);
    forEachIntrinsicQuantity(lengths, positions, RelativeCompare{1e-12});
    positions.requireShapeLengthScale();
    positions.requireMeshLengthScale();
    lengths.requireShapeLengthScale();
    lengths.requireMeshLengthScale();
    EXPECT_NEAR(lengths.shapeLengthScale, positions.shapeLengthScale, 1e-12 * positions.shapeLengthScale);
    EXPECT_EQ(lengths.meshLengthScale, positions.meshLengthScale);
  };
  for (const TestMesh& m : {icosphere(3), torus(3., 1., 24, 10), heightField(8, 8, saddle), annulus(0.3, 1., 16, 4),
                            ellipsoid(2, 1., 2., 0.5)}) {
    {
      auto [mesh, geometry] = makeGeneral(m);
      check(*mesh, *geometry);
    }
    {
      auto [mesh, geometry] = makeManifold(m);
      check(*mesh, *geometry);
    }
  }
  if (!sharedMeshesAvailable()) return;
  for (const std::string name : {"spot.obj", "cat_head.obj", "bob_small.ply"}) {
    SCOPED_TRACE(name);
    auto [mesh, geometry] = readManifoldSurfaceMesh(sharedMeshPath(name));
    check(*mesh, *geometry);
  }
}

// The length-based kernels (EdgeLengthGeometry) give the same bits on 1 and 2 threads (each loop
// writes only its own elements and no sum is split between threads). parallel_determinism_test
// checks the same for VertexPositionGeometry.
TEST(IntrinsicCaches, ResultsDoNotDependOnThreadCount) {
  for (bool manifold : {false, true}) {
    SCOPED_TRACE(manifold ? "manifold" : "general");
    TestMesh m = icosphere(5);
    std::unique_ptr<SurfaceMesh> mesh(manifold ? new ManifoldSurfaceMesh(m.polygons) : new SurfaceMesh(m.polygons));
    EdgeData<double> lengths = edgeLengthsOf(*mesh, m.positions);
    setNumThreads(1);
    EdgeLengthGeometry serial(*mesh, lengths);
    forEachIntrinsicQuantity(serial, serial, [](const char*, auto&, auto&, double) {});
    setNumThreads(2);
    EdgeLengthGeometry parallel(*mesh, lengths);
    forEachIntrinsicQuantity(parallel, serial, BitwiseCompare{});
    setNumThreads(0);
  }
}
