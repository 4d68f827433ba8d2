// de Goes et al.'s vertex connection Laplacian (complex, in the vertexTangentBasis frames).

#include "polygon_test_support.h"

#include <gtest/gtest.h>

using namespace geometrycentral;
using namespace geometrycentral::surface;

namespace meshq_test {
namespace {

// A constant vector w of the plane z = 0, written in each vertex's tangent frame as a complex number.
Eigen::VectorXcd constantFieldInVertexFrames(VertexPositionGeometry& g, const Vector3& w) {
  g.requireVertexTangentBasis();
  Eigen::VectorXcd x(g.mesh.nVertices());
  for (size_t v = 0; v < g.mesh.nVertices(); v++) {
    x[v] = Complex(dot(w, g.vertexTangentBasis[v][0]), dot(w, g.vertexTangentBasis[v][1]));
  }
  return x;
}

// Hermitian on every mesh, by construction (½z at (i, j), ½z̄ at (j, i)).
TEST(PolygonConnectionLaplacian, Hermitian) {
  std::vector<TestMesh> meshes = polygonTestMeshes();
  for (const TestMesh& m : triangleTestMeshes()) meshes.push_back(m);
  for (const TestMesh& m : meshes) {
    forBothModes(m, [](SurfaceMesh&, VertexPositionGeometry& g) {
      g.requirePolygonVertexConnectionLaplacian();
      const ComplexSparse& L = g.polygonVertexConnectionLaplacian;
      ASSERT_EQ(L.rows(), Eigen::Index(g.mesh.nVertices()));
      EXPECT_TRUE(dense(L).allFinite());
      EXPECT_LT(relativeDifference(ComplexSparse(L.adjoint()), L), 1e-15);
    });
  }
}

// Positive semidefinite where every 2×2 block of the per-face transport is a rotation, i.e. where
// each vertex's area-weighted normal (the transport's) equals its angle-weighted one (the frame's):
// planar meshes, and meshes whose vertex stars are symmetric (the Platonic solids).
TEST(PolygonConnectionLaplacian, PositiveSemidefiniteWhereTheNormalsAgree) {
  for (const TestMesh& m : {mixedPlanarMesh(5), jitteredQuadGrid(5, 0.3), planarGrid(4, 5), cubeQuads(), octahedron(),
                            icosahedron()}) {
    forBothModes(m, [](SurfaceMesh&, VertexPositionGeometry& g) {
      g.requirePolygonVertexConnectionLaplacian();
      Eigen::VectorXd spectrum = hermitianEigenvalues(g.polygonVertexConnectionLaplacian);
      EXPECT_GT(spectrum.minCoeff(), -1e-12 * spectrum.maxCoeff());
    });
  }
}

// Elsewhere it need not be (the reference's formula, which meshq follows, drops the
// anti-conformal part of the other blocks): an open triangulated cylinder has a negative
// eigenvalue well beyond rounding, which shrinks under refinement (observed: −1.3e-3, −1.6e-4,
// −2.1e-5 against a largest eigenvalue of ~8, a factor 8 per halving of the mesh size).
TEST(PolygonConnectionLaplacian, IndefiniteOnIrregularCurvedMeshes) {
  std::vector<double> smallest;
  for (int n : {10, 20, 40}) {
    auto [mesh, g] = makeManifold(cylinder(1., 2., n, 2 * n / 5));
    g->requirePolygonVertexConnectionLaplacian();
    Eigen::VectorXd spectrum = hermitianEigenvalues(g->polygonVertexConnectionLaplacian);
    EXPECT_LT(spectrum.minCoeff(), -1e-6 * spectrum.maxCoeff()) << n;
    smallest.push_back(spectrum.minCoeff());
  }
  EXPECT_LT(std::fabs(smallest[1]), 0.25 * std::fabs(smallest[0]));
  EXPECT_LT(std::fabs(smallest[2]), 0.25 * std::fabs(smallest[1]));
}

// On a planar mesh every vertex frame lies in the plane and transport is the identity, so a
// constant vector field is parallel: L x = 0 at every vertex, boundary included (each face's
// matrix annihilates it on its own).
TEST(PolygonConnectionLaplacian, ConstantFieldIsInTheKernelOnPlanarMeshes) {
  for (const TestMesh& m : {mixedPlanarMesh(5), jitteredQuadGrid(5, 0.3), planarGrid(4, 5)}) {
    forBothModes(m, [](SurfaceMesh&, VertexPositionGeometry& g) {
      g.requirePolygonVertexConnectionLaplacian();
      const ComplexSparse& L = g.polygonVertexConnectionLaplacian;
      Eigen::VectorXcd x = constantFieldInVertexFrames(g, Vector3{0.6, -0.8, 0.});
      EXPECT_LT((L * x).cwiseAbs().maxCoeff(), 1e-12 * maxAbsEntry(L));
      // A non-constant field is not in the kernel.
      Eigen::VectorXcd y = x;
      y[0] *= Complex(0., 1.);
      EXPECT_GT((L * y).cwiseAbs().maxCoeff(), 1e-3 * maxAbsEntry(L));
    });
  }
}

// On a planar triangle mesh the polygon Laplacian is the cotan Laplacian and, at interior
// vertices, the extrinsic vertex frames are the intrinsic ones (x-axis along v.halfedge(), angle
// sums 2π), so the two connection Laplacians agree there. (At boundary vertices the intrinsic
// frames use angles rescaled to sum to π, and on curved meshes the transports differ.)
TEST(PolygonConnectionLaplacian, EqualsTheTriangleOneBetweenInteriorVerticesOfAPlanarMesh) {
  TestMesh m = planarGrid(5, 5);
  for (size_t v = 0; v < m.positions.size(); v++) {
    double x = m.positions[v].x, y = m.positions[v].y;
    if (x > 0 && x < 1 && y > 0 && y < 1) m.positions[v] += Vector3{0.04 * jitter(v), 0.04 * jitter(v + 99), 0.};
  }
  auto [mesh, g] = makeManifold(m);
  g->requirePolygonVertexConnectionLaplacian();
  g->requireVertexConnectionLaplacian();
  Eigen::MatrixXcd polygon = dense(g->polygonVertexConnectionLaplacian), triangle = dense(g->vertexConnectionLaplacian);
  const double scale = triangle.cwiseAbs().maxCoeff();
  size_t compared = 0;
  for (Vertex a : mesh->vertices()) {
    EXPECT_NEAR(polygon(a.getIndex(), a.getIndex()).real(), triangle(a.getIndex(), a.getIndex()).real(), 1e-10 * scale);
    for (Vertex b : mesh->vertices()) {
      if (a.isBoundary() || b.isBoundary() || a == b) continue;
      EXPECT_LT(std::abs(polygon(a.getIndex(), b.getIndex()) - triangle(a.getIndex(), b.getIndex())), 1e-10 * scale)
          << a << " " << b;
      compared++;
    }
  }
  EXPECT_GT(compared, 100u);
}

// meshq's frames on a general mesh follow the manifold rule (docs/CONVENTIONS.md), so on a closed manifold
// mesh both modes give the same matrix.
TEST(PolygonConnectionLaplacian, GeneralAndManifoldModesAgreeOnClosedMeshes) {
  for (const TestMesh& m : {quadSphere(3), gableHouse(), torus(3., 1., 10, 6, false), icosphere(1)}) {
    auto [gMesh, general] = makeGeneral(m);
    auto [mMesh, manifold] = makeManifold(m);
    general->requirePolygonVertexConnectionLaplacian();
    manifold->requirePolygonVertexConnectionLaplacian();
    EXPECT_LT(relativeDifference(general->polygonVertexConnectionLaplacian, manifold->polygonVertexConnectionLaplacian),
              1e-12);
  }
}

// The connection (Bochner) Laplacian of tangent fields on the unit sphere has eigenvalues
// l(l+1) − 1 for l ≥ 1, with real multiplicity 2(2l+1), i.e. complex multiplicity 2l+1: 1 (×3),
// 5 (×5), 11 (×7). With the lumped polygon mass on the quad sphere the discrete spectrum converges
// to them at second order.
TEST(PolygonConnectionLaplacian, SpectrumConvergesOnTheQuadSphere) {
  std::vector<double> errors;
  for (int n : {4, 8}) {
    auto [mesh, g] = makeManifold(quadSphere(n));
    g->requirePolygonVertexConnectionLaplacian();
    g->requirePolygonVertexLumpedMassMatrix();
    Eigen::VectorXd lambda = eigenvaluesWithLumpedMass(g->polygonVertexConnectionLaplacian, g->polygonVertexLumpedMassMatrix);
    double error = 0;
    size_t k = 0;
    for (int l = 1; l <= 3; l++) {
      for (int copy = 0; copy < 2 * l + 1; copy++, k++) error = std::max(error, std::fabs(lambda[k] / (l * (l + 1) - 1) - 1.));
    }
    errors.push_back(error);
  }
  // Observed: 0.058 at n = 4, 0.013 at n = 8 (ratio 0.22: order 2.2).
  EXPECT_LT(errors[0], 0.07);
  EXPECT_LT(errors[1], 0.3 * errors[0]);
}

} // namespace
} // namespace meshq_test
