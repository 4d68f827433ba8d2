// A compute function that throws leaves the cache as it was: the failed quantity's require count
// and buffer unchanged, its dependencies computed but not counted; refreshQuantities() recomputes
// every other required quantity and then rethrows the first error.

#include "test_support.h"

#include "geometrycentral/surface/meshio.h"
#include "geometrycentral/surface/vertex_position_geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

using namespace geometrycentral;
using namespace geometrycentral::surface;
using namespace meshq_test;

namespace {

// Positions with faceAreas and faceNormals made to fail on demand. The failing face areas first
// compute the face normals (a dependency, not counted) and overwrite their own buffer with
// garbage, so the test sees whether the cache restores it. Declaration order puts faceAreas
// (intrinsic interface) before faceNormals (embedded interface).
class FailingGeometry : public VertexPositionGeometry {
public:
  FailingGeometry(SurfaceMesh& surface, const VertexData<Vector3>& positions)
      : VertexPositionGeometry(surface, positions) {}
  bool failAreas = false;
  bool failNormals = false;
  bool areasNeedNormals = true; // the failing face areas compute the normals first
  int areaComputations = 0;
  bool normalsCounted() const { return faceNormalsQ.requireCount > 0; }
  bool areasComputed() const { return faceAreasQ.computed; }

protected:
  void computeFaceAreas() override {
    areaComputations++;
    if (!failAreas) return VertexPositionGeometry::computeFaceAreas();
    if (areasNeedNormals) faceNormalsQ.ensureHave();
    faceAreas = FaceData<double>(mesh, -1.);
    throw std::runtime_error("face areas failed");
  }
  void computeFaceNormals() override {
    if (failNormals) throw std::runtime_error("face normals failed");
    VertexPositionGeometry::computeFaceNormals();
  }
};

struct Failing {
  std::unique_ptr<SurfaceMesh> mesh;
  std::unique_ptr<FailingGeometry> geometry;
};
Failing makeFailing(const TestMesh& m) {
  Failing out;
  auto made = makeGeneral(m);
  out.mesh = std::move(std::get<0>(made));
  out.geometry.reset(new FailingGeometry(*out.mesh, std::get<1>(made)->inputVertexPositions.reinterpretTo(*out.mesh)));
  return out;
}

void scalePositions(VertexPositionGeometry& g, SurfaceMesh& mesh, double s) {
  for (Vertex v : mesh.vertices()) g.inputVertexPositions[v] *= s;
}

} // namespace

// The case of the issue: on a quad mesh the cotan Laplacian throws (triangles only). Afterwards
// nothing of it is counted, and a refresh still recomputes the polygon mass matrix: scaling
// positions by 2 multiplies every vertex area by 4.
TEST(CacheFailedRequire, TriangleOnlyOperatorOnQuadsIsNotCounted) {
  auto made = makeGeneral(torus(3., 1., 12, 8, false));
  SurfaceMesh& mesh = *std::get<0>(made);
  VertexPositionGeometry& g = *std::get<1>(made);
  g.requirePolygonVertexLumpedMassMatrix();
  const SparseMatrix<double> before = g.polygonVertexLumpedMassMatrix;
  EXPECT_THROW(g.requireCotanLaplacian(), std::runtime_error);
  EXPECT_EQ(g.cotanLaplacian.rows(), 0);
  EXPECT_THROW(g.unrequireCotanLaplacian(), std::logic_error); // the failed require left the count at 0
  scalePositions(g, mesh, 2.);
  EXPECT_NO_THROW(g.refreshQuantities());
  ASSERT_EQ(g.polygonVertexLumpedMassMatrix.rows(), before.rows());
  for (int i = 0; i < before.rows(); i++) {
    EXPECT_EQ(g.polygonVertexLumpedMassMatrix.coeff(i, i), 4. * before.coeff(i, i)) << "vertex " << i;
  }
}

TEST(CacheFailedRequire, RealPolygonMeshRefreshAfterFailedRequire) {
  MESHQ_REQUIRE_SHARED_MESHES();
  std::unique_ptr<SurfaceMesh> mesh;
  std::unique_ptr<VertexPositionGeometry> g;
  std::tie(mesh, g) = readSurfaceMesh(sharedMeshPath("dodecahedron_poly.obj"));
  g->requirePolygonVertexLumpedMassMatrix();
  const double m00 = g->polygonVertexLumpedMassMatrix.coeff(0, 0);
  EXPECT_THROW(g->requireCotanLaplacian(), std::runtime_error);
  scalePositions(*g, *mesh, 2.);
  EXPECT_NO_THROW(g->refreshQuantities());
  EXPECT_EQ(g->polygonVertexLumpedMassMatrix.coeff(0, 0), 4. * m00);
}

// A failed require: count unchanged, not computed, buffer as before (here: empty), the dependency
// it computed on the way stays computed but uncounted, so a purge frees it.
TEST(CacheFailedRequire, FailedRequireLeavesCountAndBufferAndCountsNoDependency) {
  Failing s = makeFailing(icosphere(1));
  FailingGeometry& g = *s.geometry;
  g.failAreas = true;
  EXPECT_THROW(g.requireFaceAreas(), std::runtime_error);
  EXPECT_FALSE(g.areasComputed());
  EXPECT_EQ(g.faceAreas.size(), 0u);
  EXPECT_EQ(g.faceNormals.size(), s.mesh->nFaces()); // computed on the way
  EXPECT_FALSE(g.normalsCounted());
  EXPECT_THROW(g.unrequireFaceAreas(), std::logic_error);
  g.purgeQuantities();
  EXPECT_EQ(g.faceNormals.size(), 0u);
  // Once the cause is gone, require works and counts once.
  g.failAreas = false;
  g.requireFaceAreas();
  EXPECT_TRUE(g.areasComputed());
  EXPECT_GT(g.faceAreas[s.mesh->face(0)], 0.);
  g.unrequireFaceAreas();
  EXPECT_THROW(g.unrequireFaceAreas(), std::logic_error);
}

// A recompute that fails puts the previous buffer back (the stale values, not the half-written
// garbage) and leaves the quantity not computed but still required, so it is retried.
TEST(CacheFailedRequire, FailedRecomputeRestoresThePreviousBuffer) {
  Failing s = makeFailing(icosphere(1));
  FailingGeometry& g = *s.geometry;
  g.requireFaceAreas();
  const FaceData<double> before = g.faceAreas;
  scalePositions(g, *s.mesh, 3.);
  g.failAreas = true;
  EXPECT_THROW(g.refreshQuantities(), std::runtime_error);
  EXPECT_FALSE(g.areasComputed());
  ASSERT_EQ(g.faceAreas.size(), before.size());
  for (Face f : s.mesh->faces()) EXPECT_EQ(g.faceAreas[f], before[f]);
  g.failAreas = false;
  const int computations = g.areaComputations;
  g.requireFaceAreas(); // retried because not computed
  EXPECT_EQ(g.areaComputations, computations + 1);
  for (Face f : s.mesh->faces()) EXPECT_NEAR(g.faceAreas[f], 9. * before[f], 1e-14 * 9. * before[f]);
  g.unrequireFaceAreas();
  g.unrequireFaceAreas(); // counted twice: the original require and this one
  EXPECT_THROW(g.unrequireFaceAreas(), std::logic_error);
}

// refreshQuantities() with two failing required quantities: every other required quantity is
// recomputed, before and after them in declaration order, and the first error is rethrown
// (faceAreas, of the intrinsic interface, is declared before faceNormals, of the embedded one).
TEST(CacheFailedRequire, RefreshRecomputesTheRestAndRethrowsTheFirstError) {
  Failing s = makeFailing(icosphere(1));
  FailingGeometry& g = *s.geometry;
  g.requireEdgeLengths();
  g.requireFaceAreas();
  g.requireVertexDualAreas(); // depends on the face areas: fails with them
  g.requireCornerAngles();
  g.requireEdgeCotanWeights();
  g.requireFaceNormals();
  g.requireVertexDualMeanCurvatureNormals();
  // Stretching x changes every one of these quantities.
  auto stretch = [](VertexPositionGeometry& geometry, SurfaceMesh& mesh) {
    for (Vertex v : mesh.vertices()) geometry.inputVertexPositions[v].x *= 2.;
  };
  stretch(g, *s.mesh);
  auto fresh = makeGeneral(icosphere(1));
  VertexPositionGeometry& f = *std::get<1>(fresh);
  stretch(f, *std::get<0>(fresh));
  f.requireEdgeLengths();
  f.requireFaceAreas();
  f.requireVertexDualAreas();
  f.requireCornerAngles();
  f.requireEdgeCotanWeights();
  f.requireFaceNormals();
  f.requireVertexDualMeanCurvatureNormals();

  g.failAreas = true;
  g.failNormals = true;
  g.areasNeedNormals = false; // else the areas would fail with the normals' error
  EXPECT_EQ(errorOf([&] { g.refreshQuantities(); }), "face areas failed");
  for (Edge e : s.mesh->edges()) {
    EXPECT_EQ(g.edgeLengths[e], f.edgeLengths[e.getIndex()]);
    EXPECT_EQ(g.edgeCotanWeights[e], f.edgeCotanWeights[e.getIndex()]);
  }
  for (Corner c : s.mesh->corners()) EXPECT_EQ(g.cornerAngles[c], f.cornerAngles[c.getIndex()]);
  for (Vertex v : s.mesh->vertices()) {
    EXPECT_EQ(g.vertexDualMeanCurvatureNormals[v], f.vertexDualMeanCurvatureNormals[v.getIndex()]);
  }
  // The failed ones are still required and are recomputed by the next refresh.
  g.failAreas = false;
  g.failNormals = false;
  EXPECT_NO_THROW(g.refreshQuantities());
  for (Face x : s.mesh->faces()) {
    EXPECT_EQ(g.faceAreas[x], f.faceAreas[x.getIndex()]);
    EXPECT_EQ(g.faceNormals[x], f.faceNormals[x.getIndex()]);
  }
  for (Vertex v : s.mesh->vertices()) EXPECT_EQ(g.vertexDualAreas[v], f.vertexDualAreas[v.getIndex()]);
}
