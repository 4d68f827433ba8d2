// Vertex operators: cotan Laplacian, lumped and Galerkin mass matrices (docs/QUANTITIES.md, Operators), checked
// against exact identities of P1 finite elements, analytic spectra and Poisson solutions.

#include "operators_test_helpers.h"

#include "geometrycentral/numerical/linear_algebra_utilities.h"

#include <Eigen/SparseCholesky>

#include <iostream>

using namespace geometrycentral;
using namespace geometrycentral::surface;
using namespace meshq_test;

namespace {

std::vector<TestMesh> triangleSurfaces() {
  return {
      icosphere(2),     torus(3., 1., 24, 12),   cylinder(1., 2., 16, 6),
      planarGrid(6, 5), annulus(0.5, 1., 20, 4), heightField(7, 6, [](double x, double y) { return x * x - y * y; })};
}

// Integral of a linear function a + b·x + c·y times another over the polygonal domain, by the
// exact rule on triangles: ∫_T uv = A/12 (Σ u_i v_i + Σ_i u_i Σ_j v_j).
double exactIntegralOfProduct(SurfaceMesh& mesh, VertexPositionGeometry& geometry, const Eigen::VectorXd& u,
                              const Eigen::VectorXd& v) {
  geometry.requireFaceAreas();
  double total = 0;
  for (Face f : mesh.faces()) {
    double uv = 0, su = 0, sv = 0;
    for (Vertex w : f.adjacentVertices()) {
      uv += u[w.getIndex()] * v[w.getIndex()];
      su += u[w.getIndex()];
      sv += v[w.getIndex()];
    }
    total += geometry.faceAreas[f] / 12. * (uv + su * sv);
  }
  return total;
}

} // namespace

TEST(OperatorsVertex, CotanLaplacianIsSymmetricWithZeroRowSumsAndEdgeWeightsOffTheDiagonal) {
  for (const TestMesh& surface : triangleSurfaces()) {
    forBothModes(surface, [](SurfaceMesh& mesh, VertexPositionGeometry& geometry) {
      geometry.requireCotanLaplacian();
      geometry.requireEdgeCotanWeights();
      const RealSparse& L = geometry.cotanLaplacian;
      ASSERT_EQ(size_t(L.rows()), mesh.nVertices());
      ASSERT_EQ(size_t(L.cols()), mesh.nVertices());
      EXPECT_EQ(size_t(L.nonZeros()), mesh.nVertices() + 2 * mesh.nEdges()); // no multi-edges here
      EXPECT_TRUE(exactlyHermitian(L));
      for (Edge e : mesh.edges()) {
        size_t i = e.firstVertex().getIndex(), j = e.secondVertex().getIndex();
        EXPECT_EQ(L.coeff(i, j), -geometry.edgeCotanWeights[e]);
      }
      // Rows sum to zero up to the rounding of the diagonal's sum.
      Eigen::VectorXd rowSums = L * Eigen::VectorXd::Ones(L.cols());
      Eigen::VectorXd rowAbs = L.cwiseAbs() * Eigen::VectorXd::Ones(L.cols());
      for (Eigen::Index i = 0; i < L.rows(); i++) EXPECT_LE(std::abs(rowSums[i]), 1e-14 * rowAbs[i]);
    });
  }
}

TEST(OperatorsVertex, CotanLaplacianIsPositiveSemidefiniteWithConstantsInItsNullSpace) {
  // The P1 stiffness matrix is PSD on any mesh of non-degenerate triangles, Delaunay or not (the
  // saddle and the coarse torus have obtuse pairs); its null space is the locally constant functions.
  struct Case {
    TestMesh surface;
    size_t nComponents;
  };
  std::vector<Case> cases = {{icosphere(2), 1},
                             {planarGrid(8, 8), 1},
                             {torus(3., 1.5, 10, 5), 1},
                             {heightField(8, 8, [](double x, double y) { return x * x - y * y; }), 1},
                             {twoComponents(), 2}};
  for (const Case& c : cases) {
    auto [mesh, geometry] = makeGeneral(c.surface);
    geometry->requireCotanLaplacian();
    const RealSparse& L = geometry->cotanLaplacian;
    Eigen::VectorXd lambda = hermitianEigenvalues(L);
    double norm = lambda.cwiseAbs().maxCoeff();
    EXPECT_GE(lambda[0], -1e-10 * norm);
    size_t nZero = 0;
    for (Eigen::Index k = 0; k < lambda.size(); k++) nZero += std::abs(lambda[k]) <= 1e-10 * norm;
    EXPECT_EQ(nZero, c.nComponents);
  }
}

TEST(OperatorsVertex, CotanLaplacianIsAnMMatrixOnDelaunayMeshesOnly) {
  // Delaunay (opposite angles sum ≤ π): every off-diagonal entry ≤ 0.
  for (const TestMesh& surface : {icosphere(2), planarGrid(5, 5)}) {
    auto [mesh, geometry] = makeGeneral(surface);
    geometry->requireCotanLaplacian();
    const RealSparse& L = geometry->cotanLaplacian;
    for (Eigen::Index j = 0; j < L.outerSize(); j++) {
      for (RealSparse::InnerIterator it(L, j); it; ++it) {
        if (it.row() != it.col()) EXPECT_LE(it.value(), 1e-15);
      }
    }
  }
  // A quad split along its long diagonal (opposite angles 2·60°+ > π) gets a positive entry.
  TestMesh kite{{{0, 1, 2}, {0, 2, 3}}, {{0, 0, 0}, {1, -0.2, 0}, {2, 0, 0}, {1, 0.2, 0}}};
  auto [mesh, geometry] = makeManifold(kite);
  geometry->requireCotanLaplacian();
  EXPECT_GT(geometry->cotanLaplacian.coeff(0, 2), 0.);
}

TEST(OperatorsVertex, LinearFunctionsAreHarmonicAndHaveExactDirichletEnergyOnFlatMeshes) {
  // P1 elements reproduce linear u = 1 + 2x − 3y: (Lu)_i = 0 at interior vertices, uᵀLu = ∫|∇u|² = 13·A.
  for (const TestMesh& surface : {planarGrid(7, 5), annulus(0.4, 1.3, 17, 5)}) {
    forBothModes(surface, [](SurfaceMesh& mesh, VertexPositionGeometry& geometry) {
      geometry.requireCotanLaplacian();
      Eigen::VectorXd u(mesh.nVertices());
      for (Vertex v : mesh.vertices()) {
        Vector3 p = geometry.vertexPositions[v];
        u[v.getIndex()] = 1. + 2. * p.x - 3. * p.y;
      }
      Eigen::VectorXd Lu = geometry.cotanLaplacian * u;
      double scale = maxAbsEntry(geometry.cotanLaplacian) * u.cwiseAbs().maxCoeff();
      for (Vertex v : mesh.vertices()) {
        if (!v.isBoundary()) EXPECT_LE(std::abs(Lu[v.getIndex()]), 1e-13 * scale);
      }
      EXPECT_NEAR(u.dot(Lu), 13. * totalArea(geometry), 1e-12 * 13. * totalArea(geometry));
    });
  }
}

TEST(OperatorsVertex, GalerkinMassIntegratesProductsOfLinearFunctionsExactly) {
  // uᵀMv = ∫ uv for P1 u, v; on the unit square ∫x² = 1/3, ∫xy = 1/4, ∫1 = 1, ∫x = 1/2.
  forBothModes(planarGrid(6, 4), [](SurfaceMesh& mesh, VertexPositionGeometry& geometry) {
    geometry.requireVertexGalerkinMassMatrix();
    geometry.requireVertexLumpedMassMatrix();
    Eigen::VectorXd one = Eigen::VectorXd::Ones(mesh.nVertices()), x(mesh.nVertices()), y(mesh.nVertices());
    for (Vertex v : mesh.vertices()) {
      x[v.getIndex()] = geometry.vertexPositions[v].x;
      y[v.getIndex()] = geometry.vertexPositions[v].y;
    }
    const RealSparse& M = geometry.vertexGalerkinMassMatrix;
    EXPECT_NEAR(x.dot(M * x), 1. / 3., 1e-14);
    EXPECT_NEAR(x.dot(M * y), 1. / 4., 1e-14);
    EXPECT_NEAR(one.dot(M * x), 1. / 2., 1e-14);
    EXPECT_NEAR(one.dot(M * one), 1., 1e-14);
    // The lumped mass integrates linear functions exactly too (the centroid rule), not products.
    EXPECT_NEAR(one.dot(geometry.vertexLumpedMassMatrix * x), 1. / 2., 1e-14);
    EXPECT_GT(std::abs(x.dot(geometry.vertexLumpedMassMatrix * x) - 1. / 3.), 1e-4);
  });
  // Same on a curved surface against the exact per-triangle rule.
  auto [mesh, geometry] = makeManifold(icosphere(1));
  geometry->requireVertexGalerkinMassMatrix();
  Eigen::VectorXd u = Eigen::VectorXd::LinSpaced(mesh->nVertices(), -1., 2.), v = u.array().square();
  EXPECT_NEAR(u.dot(geometry->vertexGalerkinMassMatrix * v), exactIntegralOfProduct(*mesh, *geometry, u, v), 1e-13);
}

TEST(OperatorsVertex, MassMatricesSumToTheArea) {
  for (const TestMesh& surface : triangleSurfaces()) {
    forBothModes(surface, [](SurfaceMesh& mesh, VertexPositionGeometry& geometry) {
      geometry.requireVertexLumpedMassMatrix();
      geometry.requireVertexGalerkinMassMatrix();
      geometry.requireFaceGalerkinMassMatrix();
      geometry.requireCrouzeixRaviartMassMatrix();
      geometry.requireVertexDualAreas();
      double area = totalArea(geometry), tol = 1e-13 * area;
      EXPECT_NEAR(entrySum(geometry.vertexLumpedMassMatrix), area, tol);
      EXPECT_NEAR(entrySum(geometry.vertexGalerkinMassMatrix), area, tol);
      EXPECT_NEAR(entrySum(geometry.faceGalerkinMassMatrix), area, tol);
      EXPECT_NEAR(entrySum(geometry.crouzeixRaviartMassMatrix), area, tol);
      // Diagonal layouts, and the Galerkin rows summing to the lumped diagonal.
      EXPECT_EQ(size_t(geometry.vertexLumpedMassMatrix.nonZeros()), mesh.nVertices());
      EXPECT_EQ(size_t(geometry.faceGalerkinMassMatrix.nonZeros()), mesh.nFaces());
      EXPECT_EQ(size_t(geometry.crouzeixRaviartMassMatrix.nonZeros()), mesh.nEdges());
      EXPECT_EQ(size_t(geometry.vertexGalerkinMassMatrix.nonZeros()), mesh.nVertices() + 2 * mesh.nEdges());
      Eigen::VectorXd rowSums = geometry.vertexGalerkinMassMatrix * Eigen::VectorXd::Ones(mesh.nVertices());
      for (Vertex v : mesh.vertices()) {
        EXPECT_EQ(geometry.vertexLumpedMassMatrix.coeff(v.getIndex(), v.getIndex()), geometry.vertexDualAreas[v]);
        EXPECT_NEAR(rowSums[v.getIndex()], geometry.vertexDualAreas[v], 1e-14 * geometry.vertexDualAreas[v]);
      }
      EXPECT_TRUE(exactlyHermitian(geometry.vertexGalerkinMassMatrix));
    });
  }
}

TEST(OperatorsVertex, PolygonMeshesKeepTheDiagonalMassesAndRejectTheRest) {
  // One third of each face per vertex even on quads, so the lumped mass sums to 4/3 of the area.
  auto [mesh, geometry] = makeManifold(cubeQuads());
  geometry->requireVertexLumpedMassMatrix();
  geometry->requireFaceGalerkinMassMatrix();
  geometry->requireCrouzeixRaviartMassMatrix();
  EXPECT_NEAR(entrySum(geometry->vertexLumpedMassMatrix), 8., 1e-14);
  EXPECT_NEAR(entrySum(geometry->faceGalerkinMassMatrix), 6., 1e-14);
  EXPECT_NEAR(entrySum(geometry->crouzeixRaviartMassMatrix), 8., 1e-14); // each face counted by 4 edges / 3
  auto expectThrowNaming = [&](const char* name, auto require) {
    try {
      require();
      ADD_FAILURE() << name << " did not throw on quads";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("triangular"), std::string::npos) << e.what();
    }
  };
  expectThrowNaming("cotanLaplacian", [&] { geometry->requireCotanLaplacian(); });
  expectThrowNaming("vertexGalerkinMassMatrix", [&] { geometry->requireVertexGalerkinMassMatrix(); });
  expectThrowNaming("vertexConnectionLaplacian", [&] { geometry->requireVertexConnectionLaplacian(); });
  expectThrowNaming("faceConnectionLaplacian", [&] { geometry->requireFaceConnectionLaplacian(); });
  expectThrowNaming("crouzeixRaviartLaplacian", [&] { geometry->requireCrouzeixRaviartLaplacian(); });
  expectThrowNaming("crouzeixRaviartConnectionLaplacian",
                    [&] { geometry->requireCrouzeixRaviartConnectionLaplacian(); });
  expectThrowNaming("DECOperators", [&] { geometry->requireDECOperators(); });
}

TEST(OperatorsVertex, PoissonSolveReproducesAQuadraticOnAGrid) {
  // −Δu = −4 for u = x² + y², Dirichlet data on the boundary: L_II u_I = M_I f − L_IB u_B. On the
  // uniform right-triangle grid the cotan weights are the 5-point stencil, exact for quadratics,
  // and the Galerkin mass rows of interior vertices sum to h², so the solve is exact.
  for (int n : {4, 9, 16}) {
    auto [mesh, geometry] = makeManifold(planarGrid(n, n));
    geometry->requireCotanLaplacian();
    geometry->requireVertexGalerkinMassMatrix();
    size_t nV = mesh->nVertices();
    Eigen::VectorXd u(nV), f = Eigen::VectorXd::Constant(nV, -4.);
    Vector<bool> interior(nV);
    for (Vertex v : mesh->vertices()) {
      Vector3 p = geometry->vertexPositions[v];
      u[v.getIndex()] = p.x * p.x + p.y * p.y;
      interior[v.getIndex()] = !v.isBoundary();
    }
    BlockDecompositionResult<double> blocks = blockDecomposeSquare(geometry->cotanLaplacian, interior);
    Eigen::VectorXd uI, uB, rhsI, rhsB;
    decomposeVector(blocks, u, uI, uB);
    decomposeVector(blocks, Eigen::VectorXd(geometry->vertexGalerkinMassMatrix * f), rhsI, rhsB);
    Eigen::SimplicialLDLT<RealSparse> solver(blocks.AA);
    Eigen::VectorXd solved = solver.solve(rhsI - blocks.AB * uB);
    EXPECT_LE((solved - uI).cwiseAbs().maxCoeff(), 1e-12) << "grid " << n;
  }
}

TEST(OperatorsVertex, PoissonSolveConvergesQuadraticallyOnAnUnstructuredAnnulus) {
  // Same problem on the annulus 0.5 ≤ r ≤ 1 with u = r², refined by halving h.
  std::vector<double> errors;
  for (int level = 0; level < 3; level++) {
    int k = 1 << level;
    auto [mesh, geometry] = makeManifold(annulus(0.5, 1., 24 * k, 4 * k));
    geometry->requireCotanLaplacian();
    geometry->requireVertexGalerkinMassMatrix();
    size_t nV = mesh->nVertices();
    Eigen::VectorXd u(nV), f = Eigen::VectorXd::Constant(nV, -4.);
    Vector<bool> interior(nV);
    for (Vertex v : mesh->vertices()) {
      u[v.getIndex()] = norm2(geometry->vertexPositions[v]);
      interior[v.getIndex()] = !v.isBoundary();
    }
    BlockDecompositionResult<double> blocks = blockDecomposeSquare(geometry->cotanLaplacian, interior);
    Eigen::VectorXd uI, uB, rhsI, rhsB;
    decomposeVector(blocks, u, uI, uB);
    decomposeVector(blocks, Eigen::VectorXd(geometry->vertexGalerkinMassMatrix * f), rhsI, rhsB);
    Eigen::SimplicialLDLT<RealSparse> solver(blocks.AA);
    errors.push_back((solver.solve(rhsI - blocks.AB * uB) - uI).cwiseAbs().maxCoeff());
  }
  for (size_t l = 1; l < errors.size(); l++) {
    double rate = std::log2(errors[l - 1] / errors[l]);
    std::cout << "  annulus Poisson: level " << l << " max error " << errors[l] << ", rate " << rate << "\n";
    EXPECT_GE(rate, 1.8); // observed ≈ 2.0 (second order)
  }
}

TEST(OperatorsVertex, SphereSpectrumApproachesSphericalHarmonicEigenvalues) {
  // Generalised problem L x = λ M x on icospheres of the unit sphere: λ → l(l+1) = 0, 2, 6, 12 with
  // multiplicities 1, 3, 5, 7. Error per level (max relative over l = 1..3), Galerkin mass.
  std::vector<double> expected = {0.};
  for (int l = 1; l <= 3; l++) expected.insert(expected.end(), 2 * l + 1, l * (l + 1.));
  std::vector<double> errors;
  for (int level = 1; level <= 3; level++) {
    auto [mesh, geometry] = makeManifold(icosphere(level));
    geometry->requireCotanLaplacian();
    geometry->requireVertexGalerkinMassMatrix();
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(
        dense(geometry->cotanLaplacian), dense(geometry->vertexGalerkinMassMatrix), Eigen::EigenvaluesOnly);
    const Eigen::VectorXd& lambda = solver.eigenvalues();
    EXPECT_NEAR(lambda[0], 0., 1e-9);
    double worst = 0;
    for (size_t k = 1; k < expected.size(); k++) worst = std::max(worst, std::abs(lambda[k] / expected[k] - 1.));
    errors.push_back(worst);
    std::cout << "  icosphere level " << level << " (" << mesh->nVertices() << " vertices): max relative error of "
              << "the l = 1..3 eigenvalues " << worst << "\n";
  }
  // Observed: 0.354, 0.0840, 0.0206 (worst at l = 3) — a factor ≈ 4.1 per level, second order in h.
  for (size_t l = 1; l < errors.size(); l++) EXPECT_LT(errors[l], errors[l - 1] / 3.8);
  EXPECT_LT(errors.back(), 0.025);
}

TEST(OperatorsVertex, GeneralAndManifoldMeshesGiveTheSameScalarOperators) {
  for (const TestMesh& surface : {cylinder(1., 2., 12, 4), icosphere(1)}) {
    auto [gMesh, gGeometry] = makeGeneral(surface);
    auto [mMesh, mGeometry] = makeManifold(surface);
    for (auto* g : {gGeometry.get(), mGeometry.get()}) {
      g->requireCotanLaplacian();
      g->requireVertexGalerkinMassMatrix();
      g->requireCrouzeixRaviartLaplacian();
    }
    EXPECT_TRUE(samePattern(gGeometry->cotanLaplacian, mGeometry->cotanLaplacian));
    EXPECT_LE(relativeDifference(gGeometry->cotanLaplacian, mGeometry->cotanLaplacian), 1e-14);
    EXPECT_TRUE(samePattern(gGeometry->vertexGalerkinMassMatrix, mGeometry->vertexGalerkinMassMatrix));
    EXPECT_LE(relativeDifference(gGeometry->vertexGalerkinMassMatrix, mGeometry->vertexGalerkinMassMatrix), 1e-14);
    // Edge numbering may differ between the modes, so compare the CR spectra.
    Eigen::VectorXd gl = hermitianEigenvalues(gGeometry->crouzeixRaviartLaplacian);
    Eigen::VectorXd ml = hermitianEigenvalues(mGeometry->crouzeixRaviartLaplacian);
    EXPECT_LE((gl - ml).cwiseAbs().maxCoeff(), 1e-12 * ml.cwiseAbs().maxCoeff());
  }
}

TEST(OperatorsVertex, OperatorsFollowTheCacheRules) {
  auto [mesh, geometry] = makeManifold(icosphere(1));
  geometry->requireCotanLaplacian();
  EXPECT_EQ(size_t(geometry->cotanLaplacian.rows()), mesh->nVertices());
  geometry->unrequireCotanLaplacian();
  geometry->purgeQuantities();
  EXPECT_EQ(geometry->cotanLaplacian.rows(), 0);
  EXPECT_THROW(geometry->unrequireCotanLaplacian(), std::logic_error);

  geometry->requireDECOperators();
  EXPECT_EQ(size_t(geometry->d0.rows()), mesh->nEdges());
  EXPECT_EQ(size_t(geometry->d0.cols()), mesh->nVertices());
  geometry->purgeQuantities(); // still required: kept
  EXPECT_EQ(size_t(geometry->d0.rows()), mesh->nEdges());
  geometry->unrequireDECOperators();
  geometry->purgeQuantities();
  for (RealSparse* m : {&geometry->hodge0, &geometry->hodge0Inverse, &geometry->hodge1, &geometry->hodge1Inverse,
                        &geometry->hodge2, &geometry->hodge2Inverse, &geometry->d0, &geometry->d1}) {
    EXPECT_EQ(m->rows(), 0);
  }

  // After moving a vertex, refreshQuantities() recomputes a required operator.
  geometry->requireCotanLaplacian();
  RealSparse before = geometry->cotanLaplacian;
  geometry->vertexPositions[size_t(0)] *= 1.1;
  geometry->refreshQuantities();
  EXPECT_GT(relativeDifference(geometry->cotanLaplacian, before), 1e-3);
}
