// The polygon operators on degenerate faces, under rigid motions and scaling, and across thread counts.

#include "polygon_test_support.h"

#include "geometrycentral/utilities/parallel.h"

#include <gtest/gtest.h>

using namespace geometrycentral;
using namespace geometrycentral::surface;

namespace meshq_test {
namespace {

// Every polygon operator, computed once.
struct PolygonOperators {
  RealSparse simpleLaplacian, simpleGalerkin, simpleLumped, laplacian, gradient, divergence, lumped;
  RealSparse d0, d1, hodge0, hodge0Inverse, hodge1, hodge2, hodge2Inverse;
  ComplexSparse connection;

  std::vector<const RealSparse*> real() const {
    return {&simpleLaplacian, &simpleGalerkin, &simpleLumped, &laplacian, &gradient, &divergence, &lumped,
            &d0,              &d1,             &hodge0,       &hodge0Inverse, &hodge1, &hodge2,    &hodge2Inverse};
  }
};

PolygonOperators computeAll(VertexPositionGeometry& g) {
  g.requireSimplePolygonLaplacian();
  g.requireSimplePolygonVertexGalerkinMassMatrix();
  g.requireSimplePolygonVertexLumpedMassMatrix();
  g.requirePolygonLaplacian();
  g.requirePolygonGradientMatrix();
  g.requirePolygonDivergenceMatrix();
  g.requirePolygonVertexLumpedMassMatrix();
  g.requirePolygonVertexConnectionLaplacian();
  g.requirePolygonDECOperators();
  return {g.simplePolygonLaplacian, g.simplePolygonVertexGalerkinMassMatrix, g.simplePolygonVertexLumpedMassMatrix,
          g.polygonLaplacian,       g.polygonGradientMatrix,                 g.polygonDivergenceMatrix,
          g.polygonVertexLumpedMassMatrix, g.polygonD0, g.polygonD1, g.polygonHodge0, g.polygonHodge0Inverse,
          g.polygonHodge1, g.polygonHodge2, g.polygonHodge2Inverse, g.polygonVertexConnectionLaplacian};
}

// A non-planar mixed mesh: mixedPlanarMesh lifted onto a gentle bump.
TestMesh bumpyMixedMesh(int n) {
  TestMesh m = mixedPlanarMesh(n);
  for (Vector3& p : m.positions) p.z = 0.3 * std::sin(3 * p.x) * std::cos(2 * p.y);
  return m;
}

template <typename S>
bool bitwiseEqual(const Eigen::SparseMatrix<S>& a, const Eigen::SparseMatrix<S>& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols() || a.nonZeros() != b.nonZeros()) return false;
  for (Eigen::Index k = 0; k < a.nonZeros(); k++) {
    if (a.innerIndexPtr()[k] != b.innerIndexPtr()[k] || !(a.valuePtr()[k] == b.valuePtr()[k])) return false;
  }
  return std::equal(a.outerIndexPtr(), a.outerIndexPtr() + a.outerSize() + 1, b.outerIndexPtr());
}

TEST(PolygonRobustness, BitwiseIdenticalForAnyThreadCount) {
  for (const TestMesh& m : {bumpyMixedMesh(8), quadSphere(6)}) {
    setNumThreads(1);
    auto [mesh1, g1] = makeManifold(m);
    PolygonOperators serial = computeAll(*g1);
    setNumThreads(3);
    auto [mesh3, g3] = makeManifold(m);
    PolygonOperators parallel = computeAll(*g3);
    setNumThreads(0);
    for (size_t k = 0; k < serial.real().size(); k++) EXPECT_TRUE(bitwiseEqual(*serial.real()[k], *parallel.real()[k])) << k;
    EXPECT_TRUE(bitwiseEqual(serial.connection, parallel.connection));
  }
}

// Rotating the mesh leaves every scalar operator unchanged; scaling by s multiplies Laplacians by
// 1 (dimensionless in 2D), masses by s², the gradient by 1/s and the divergence by s.
TEST(PolygonRobustness, RigidMotionAndScaling) {
  TestMesh m = bumpyMixedMesh(5);
  auto [mesh, g] = makeGeneral(m);
  PolygonOperators original = computeAll(*g);

  const double s = 3.;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1., 2., -0.5).normalized()).toRotationMatrix();
  TestMesh moved = m;
  for (Vector3& p : moved.positions) {
    Eigen::Vector3d q = s * (R * Eigen::Vector3d(p.x, p.y, p.z));
    p = Vector3{q.x(), q.y(), q.z()};
  }
  auto [movedMesh, movedGeometry] = makeGeneral(moved);
  PolygonOperators after = computeAll(*movedGeometry);

  EXPECT_LT(relativeDifference(after.simpleLaplacian, original.simpleLaplacian), 1e-12);
  EXPECT_LT(relativeDifference(after.laplacian, original.laplacian), 1e-12);
  EXPECT_LT(relativeDifference(after.hodge1, original.hodge1), 1e-12);
  EXPECT_LT(relativeDifference(after.simpleGalerkin, RealSparse(s * s * original.simpleGalerkin)), 1e-12);
  EXPECT_LT(relativeDifference(after.lumped, RealSparse(s * s * original.lumped)), 1e-12);
  // The gradient's rows are world-space vectors, which rotate: compare lengths per face and vertex.
  Eigen::MatrixXd G0 = dense(original.gradient), G1 = dense(after.gradient);
  for (size_t f = 0; f < mesh->nFaces(); f++) {
    Eigen::MatrixXd block = R * G0.middleRows(3 * f, 3) / s;
    EXPECT_LT((G1.middleRows(3 * f, 3) - block).cwiseAbs().maxCoeff(), 1e-12 * G0.cwiseAbs().maxCoeff()) << f;
  }
}

// Renumbering the vertices renumbers the rows and columns of the vertex operators, nothing else.
TEST(PolygonRobustness, VertexRenumberingPermutesTheOperators) {
  TestMesh m = bumpyMixedMesh(4);
  const size_t n = m.positions.size();
  std::vector<size_t> newIndex(n);
  for (size_t v = 0; v < n; v++) newIndex[v] = (7 * v + 3) % n; // a bijection: gcd(7, n) = 1
  ASSERT_NE(n % 7, 0u);
  TestMesh renumbered = m;
  for (size_t v = 0; v < n; v++) renumbered.positions[newIndex[v]] = m.positions[v];
  for (auto& poly : renumbered.polygons)
    for (size_t& v : poly) v = newIndex[v];

  auto [mesh, g] = makeManifold(m);
  auto [mesh2, g2] = makeManifold(renumbered);
  PolygonOperators a = computeAll(*g), b = computeAll(*g2);
  Eigen::PermutationMatrix<Eigen::Dynamic> P(n);
  for (size_t v = 0; v < n; v++) P.indices()[v] = int(newIndex[v]);
  for (auto [before, after] : {std::make_pair(&a.simpleLaplacian, &b.simpleLaplacian),
                               std::make_pair(&a.simpleGalerkin, &b.simpleGalerkin),
                               std::make_pair(&a.laplacian, &b.laplacian), std::make_pair(&a.lumped, &b.lumped)}) {
    RealSparse permuted = P * (*before) * P.transpose();
    EXPECT_LT(relativeDifference(*after, permuted), 1e-14);
  }
}

// Positions far from the origin: the virtual-refinement operators only use position differences
// formed corner by corner, so moving the mesh by 1e6 changes them only by the rounding of the
// moved coordinates themselves (about 1e-10 of a unit-size cell).
TEST(PolygonRobustness, VirtualRefinementIsAccurateFarFromTheOrigin) {
  TestMesh m = bumpyMixedMesh(5);
  TestMesh far = m;
  for (Vector3& p : far.positions) p += Vector3{1e6, -2e6, 5e5};
  auto [mesh, g] = makeManifold(m);
  auto [farMesh, farGeometry] = makeManifold(far);
  g->requireSimplePolygonLaplacian();
  g->requireSimplePolygonVertexGalerkinMassMatrix();
  farGeometry->requireSimplePolygonLaplacian();
  farGeometry->requireSimplePolygonVertexGalerkinMassMatrix();
  EXPECT_LT(relativeDifference(farGeometry->simplePolygonLaplacian, g->simplePolygonLaplacian), 1e-7);
  EXPECT_LT(relativeDifference(farGeometry->simplePolygonVertexGalerkinMassMatrix, g->simplePolygonVertexGalerkinMassMatrix),
            1e-7);
}

// A unit square glued along its bottom edge to a zero-area quad whose four corners lie on the x-axis.
TestMesh squareWithCollapsedQuad() {
  return {{{0, 1, 2, 3}, {1, 0, 4, 5}}, {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.3, 0, 0}, {0.7, 0, 0}}};
}

// The collapsed quad contributes nothing to the virtual-refinement operators (its fan triangles
// have no area), so they are the square's alone and finite everywhere.
TEST(PolygonRobustness, ZeroAreaFaceVirtualRefinementStaysFinite) {
  forBothModes(squareWithCollapsedQuad(), [](SurfaceMesh&, VertexPositionGeometry& g) {
    PolygonOperators ops = computeAll(g);
    auto [squareMesh, square] = makeGeneral(TestMesh{{{0, 1, 2, 3}}, {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}});
    square->requireSimplePolygonLaplacian();
    square->requireSimplePolygonVertexGalerkinMassMatrix();
    Eigen::MatrixXd L = dense(ops.simpleLaplacian), M = dense(ops.simpleGalerkin);
    EXPECT_TRUE(L.allFinite());
    EXPECT_TRUE(M.allFinite());
    EXPECT_LT((L.topLeftCorner(4, 4) - dense(square->simplePolygonLaplacian)).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_LT((M.topLeftCorner(4, 4) - dense(square->simplePolygonVertexGalerkinMassMatrix)).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_EQ(L.bottomRows(2).cwiseAbs().maxCoeff(), 0.);
    EXPECT_EQ(M.bottomRows(2).cwiseAbs().maxCoeff(), 0.);
  });
}

// de Goes et al.'s operators divide by the face area and use the face normal (NaN for a zero-area
// face, docs/CONVENTIONS.md), as in the reference: NaN exactly on the pairs of the collapsed face's corners,
// finite elsewhere; the lumped mass is 0 at the corners only it touches, whose inverse is inf.
TEST(PolygonRobustness, ZeroAreaFaceDeGoesNaNOnlyOnItsCorners) {
  forBothModes(squareWithCollapsedQuad(), [](SurfaceMesh&, VertexPositionGeometry& g) {
    PolygonOperators ops = computeAll(g);
    const std::vector<bool> inCollapsed = {true, true, false, false, true, true};
    Eigen::MatrixXd L = dense(ops.laplacian);
    for (int i = 0; i < 6; i++) {
      for (int j = 0; j < 6; j++) {
        bool pair = inCollapsed[i] && inCollapsed[j];
        EXPECT_EQ(std::isnan(L(i, j)), pair) << i << " " << j;
      }
    }
    Eigen::MatrixXd G = dense(ops.gradient);
    EXPECT_TRUE(G.topRows(3).allFinite());
    EXPECT_TRUE(G.bottomRows(3).hasNaN());

    Eigen::VectorXd mass = dense(ops.lumped).diagonal(), inverse = dense(ops.hodge0Inverse).diagonal();
    EXPECT_TRUE(mass.allFinite());
    for (int v : {4, 5}) {
      EXPECT_EQ(mass[v], 0.);
      EXPECT_TRUE(std::isinf(inverse[v]));
    }
    Eigen::VectorXd hodge2 = dense(ops.hodge2).diagonal();
    EXPECT_TRUE(std::isfinite(hodge2[0]));
    EXPECT_TRUE(std::isinf(hodge2[1]));
  });
}

// A pentagon with two coincident corners (a zero-length side) still has an area and a normal:
// every operator is finite.
TEST(PolygonRobustness, ZeroLengthSideStaysFinite) {
  TestMesh m = {{{0, 1, 2, 3, 4}, {1, 0, 5}},
                {{0, 0, 0}, {1, 0, 0}, {1, 1, 0.2}, {1, 1, 0.2}, {0, 1, 0}, {0.5, -0.8, 0.1}}};
  forBothModes(m, [](SurfaceMesh&, VertexPositionGeometry& g) {
    PolygonOperators ops = computeAll(g);
    for (const RealSparse* op : ops.real()) EXPECT_TRUE(dense(*op).allFinite());
  });
}

} // namespace
} // namespace meshq_test
