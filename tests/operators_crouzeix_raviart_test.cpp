// Crouzeix–Raviart operators (docs/QUANTITIES.md, Operators): nonconforming P1 elements at edge midpoints.

#include "operators_test_helpers.h"

#include <iostream>

using namespace geometrycentral;
using namespace geometrycentral::surface;
using namespace meshq_test;

namespace {

double saddle(double x, double y) { return x * x - y * y; }

// Values of f at the edge midpoints.
template <typename F>
Eigen::VectorXd atMidpoints(SurfaceMesh& mesh, VertexPositionGeometry& geometry, F f) {
  Eigen::VectorXd u(mesh.nEdges());
  for (Edge e : mesh.edges()) {
    Vector3 mid = (geometry.vertexPositions[e.firstVertex()] + geometry.vertexPositions[e.secondVertex()]) / 2.;
    u[e.getIndex()] = f(mid);
  }
  return u;
}

} // namespace

TEST(OperatorsCrouzeixRaviart, LaplacianIsSymmetricWithConstantsInItsNullSpace) {
  for (const TestMesh& surface : {icosphere(2), torus(3., 1., 16, 8), cylinder(1., 2., 12, 4), planarGrid(5, 4)}) {
    forBothModes(surface, [](SurfaceMesh& mesh, VertexPositionGeometry& geometry) {
      geometry.requireCrouzeixRaviartLaplacian();
      const RealSparse& L = geometry.crouzeixRaviartLaplacian;
      ASSERT_EQ(size_t(L.rows()), mesh.nEdges());
      // The diagonal plus, per face, its three pairs of edges in both orders.
      EXPECT_EQ(size_t(L.nonZeros()), mesh.nEdges() + 6 * mesh.nFaces());
      EXPECT_TRUE(exactlyHermitian(L));
      Eigen::VectorXd rowSums = L * Eigen::VectorXd::Ones(L.cols());
      Eigen::VectorXd rowAbs = L.cwiseAbs() * Eigen::VectorXd::Ones(L.cols());
      for (Eigen::Index i = 0; i < L.rows(); i++) EXPECT_LE(std::abs(rowSums[i]), 1e-14 * rowAbs[i]);
    });
  }
}

TEST(OperatorsCrouzeixRaviart, LaplacianIsPositiveSemidefiniteEvenOffDelaunay) {
  // Per triangle the stiffness is a Gram matrix of gradients, so PSD without any Delaunay
  // condition (the saddle and the thin kite have negative cotan weights); null space = constants.
  TestMesh kite{{{0, 1, 2}, {0, 2, 3}}, {{0, 0, 0}, {1, -0.2, 0}, {2, 0, 0}, {1, 0.2, 0}}};
  for (const TestMesh& surface : {heightField(6, 6, saddle), kite, torus(3., 1.5, 9, 5), twoComponents()}) {
    auto [mesh, geometry] = makeGeneral(surface);
    geometry->requireCrouzeixRaviartLaplacian();
    Eigen::VectorXd lambda = hermitianEigenvalues(geometry->crouzeixRaviartLaplacian);
    double norm = lambda.cwiseAbs().maxCoeff();
    EXPECT_GE(lambda[0], -1e-10 * norm);
    size_t nZero = 0;
    for (Eigen::Index k = 0; k < lambda.size(); k++) nZero += std::abs(lambda[k]) <= 1e-10 * norm;
    EXPECT_EQ(nZero, mesh->nConnectedComponents());
  }
}

TEST(OperatorsCrouzeixRaviart, LinearFunctionsAreReproducedExactly) {
  // u = 1 + 2x − 3y sampled at midpoints is its own CR interpolant: uᵀLu = ∫|∇u|² = 13·A, and
  // (Lu)_e = 0 at interior edges (the two faces' flux through e cancel).
  for (const TestMesh& surface : {planarGrid(6, 5), annulus(0.4, 1.2, 15, 4)}) {
    forBothModes(surface, [](SurfaceMesh& mesh, VertexPositionGeometry& geometry) {
      geometry.requireCrouzeixRaviartLaplacian();
      Eigen::VectorXd u = atMidpoints(mesh, geometry, [](Vector3 p) { return 1. + 2. * p.x - 3. * p.y; });
      Eigen::VectorXd Lu = geometry.crouzeixRaviartLaplacian * u;
      double area = totalArea(geometry);
      EXPECT_NEAR(u.dot(Lu), 13. * area, 1e-12 * 13. * area);
      double scale = maxAbsEntry(geometry.crouzeixRaviartLaplacian) * u.cwiseAbs().maxCoeff();
      for (Edge e : mesh.edges()) {
        if (!e.isBoundary()) EXPECT_LE(std::abs(Lu[e.getIndex()]), 1e-13 * scale);
      }
    });
  }
}

TEST(OperatorsCrouzeixRaviart, MassMatrixIsTheMidpointRuleExactForQuadratics) {
  // Σ_e M_ee u(m_e) = Σ_f A_f/3 Σ_{e∈f} u(m_e), the edge-midpoint rule, exact for quadratics:
  // on the unit square ∫x² = 1/3, ∫xy = 1/4, ∫y² − x = −1/6.
  forBothModes(planarGrid(5, 3), [](SurfaceMesh& mesh, VertexPositionGeometry& geometry) {
    geometry.requireCrouzeixRaviartMassMatrix();
    Eigen::VectorXd mass = geometry.crouzeixRaviartMassMatrix.diagonal();
    EXPECT_NEAR(mass.dot(atMidpoints(mesh, geometry, [](Vector3 p) { return p.x * p.x; })), 1. / 3., 1e-14);
    EXPECT_NEAR(mass.dot(atMidpoints(mesh, geometry, [](Vector3 p) { return p.x * p.y; })), 1. / 4., 1e-14);
    EXPECT_NEAR(mass.dot(atMidpoints(mesh, geometry, [](Vector3 p) { return p.y * p.y - p.x; })), -1. / 6., 1e-14);
    geometry.requireFaceAreas();
    for (Edge e : mesh.edges()) {
      double expected = 0;
      for (Face f : e.adjacentFaces()) expected += geometry.faceAreas[f] / 3.;
      EXPECT_NEAR(mass[e.getIndex()], expected, 1e-16);
    }
  });
}

TEST(OperatorsCrouzeixRaviart, SphereSpectrumApproachesSphericalHarmonicEigenvalues) {
  // L x = λ M x with the (diagonal) CR mass on icospheres: λ → l(l+1), error per level.
  std::vector<double> expected = {0.};
  for (int l = 1; l <= 3; l++) expected.insert(expected.end(), 2 * l + 1, l * (l + 1.));
  std::vector<double> errors;
  for (int level = 0; level <= 2; level++) {
    auto [mesh, geometry] = makeManifold(icosphere(level));
    geometry->requireCrouzeixRaviartLaplacian();
    geometry->requireCrouzeixRaviartMassMatrix();
    Eigen::VectorXd scale = Eigen::VectorXd(geometry->crouzeixRaviartMassMatrix.diagonal()).cwiseSqrt().cwiseInverse();
    Eigen::MatrixXd A = scale.asDiagonal() * dense(geometry->crouzeixRaviartLaplacian) * scale.asDiagonal();
    Eigen::VectorXd lambda = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(A, Eigen::EigenvaluesOnly).eigenvalues();
    EXPECT_NEAR(lambda[0], 0., 1e-9);
    double worst = 0;
    for (size_t k = 1; k < expected.size(); k++) worst = std::max(worst, std::abs(lambda[k] / expected[k] - 1.));
    errors.push_back(worst);
    std::cout << "  icosphere level " << level << " (" << mesh->nEdges() << " edges): max relative error of the "
              << "l = 1..3 CR eigenvalues " << worst << "\n";
  }
  // Observed: 0.508, 0.0932, 0.0231 — a factor ≈ 4 per level once resolved, second order in h.
  for (size_t l = 1; l < errors.size(); l++) EXPECT_LT(errors[l], errors[l - 1] / 3.5);
  EXPECT_LT(errors.back(), 0.03);
}
