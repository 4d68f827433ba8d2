// Connection Laplacians (docs/QUANTITIES.md, Operators): at vertices, at faces and at edge midpoints (Crouzeix–Raviart).
// Checked for Hermitian symmetry, definiteness, flat surfaces (where they are the scalar operator
// in a parallel frame), the curvature seen on the sphere, and general-mesh behaviour (docs/CONVENTIONS.md).

#include "operators_test_helpers.h"

#include <iostream>

using namespace geometrycentral;
using namespace geometrycentral::surface;
using namespace meshq_test;

namespace {

// The unit-weight graph Laplacian with the pattern of a complex matrix (−1 off the diagonal).
RealSparse unitWeightLaplacianOfPattern(const ComplexSparse& m) {
  RealSparse graph(m.rows(), m.cols());
  std::vector<Eigen::Triplet<double>> triplets;
  for (Eigen::Index j = 0; j < m.outerSize(); j++) {
    for (ComplexSparse::InnerIterator it(m, j); it; ++it) {
      if (it.row() == it.col()) continue;
      triplets.emplace_back(it.row(), j, -1.);
      triplets.emplace_back(j, j, 1.);
    }
  }
  graph.setFromTriplets(triplets.begin(), triplets.end());
  return graph;
}

// max |C_ij − x_i S_ij conj(x_j)| relative to max |S|: C is S seen in the frames x.
double distanceFromScalarInFrames(const ComplexSparse& connection, const RealSparse& scalar,
                                  const Eigen::VectorXcd& x) {
  ComplexSparse expected = x.asDiagonal() * scalar.cast<Complex>() * x.conjugate().asDiagonal();
  return relativeDifference(connection, expected);
}

// Vertices without a tangent frame (NaN halfedge vectors at v.halfedge()).
std::vector<bool> framelessVertices(SurfaceMesh& mesh, IntrinsicGeometryInterface& geometry) {
  geometry.requireHalfedgeVectorsInVertex();
  std::vector<bool> frameless(mesh.nVertices());
  for (Vertex v : mesh.vertices()) frameless[v.getIndex()] = !isfinite(geometry.halfedgeVectorsInVertex[v.halfedge()]);
  return frameless;
}

// Lowest eigenvalues of L x = λ M x for Hermitian L and diagonal positive M.
Eigen::VectorXd lumpedGeneralizedEigenvalues(const ComplexSparse& L, const RealSparse& M) {
  Eigen::VectorXd scale = Eigen::VectorXd(M.diagonal()).cwiseSqrt().cwiseInverse();
  Eigen::MatrixXcd A = scale.cast<Complex>().asDiagonal() * dense(L) * scale.cast<Complex>().asDiagonal();
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd>(A, Eigen::EigenvaluesOnly).eigenvalues();
}

} // namespace

TEST(OperatorsConnection, VertexConnectionLaplacianIsHermitianWithTheCotanMagnitudes) {
  for (const TestMesh& surface :
       {icosphere(2), torus(3., 1., 18, 9), cylinder(1., 2., 14, 5), annulus(0.5, 1., 18, 3)}) {
    forBothModes(surface, [](SurfaceMesh& mesh, VertexPositionGeometry& geometry) {
      geometry.requireVertexConnectionLaplacian();
      geometry.requireCotanLaplacian();
      const ComplexSparse& L = geometry.vertexConnectionLaplacian;
      const RealSparse& S = geometry.cotanLaplacian;
      EXPECT_EQ(size_t(L.nonZeros()), mesh.nVertices() + 2 * mesh.nEdges());
      EXPECT_TRUE(samePattern(L, S));
      EXPECT_TRUE(exactlyHermitian(L));
      // Same diagonal, and each coupling is the cotan weight times a unit rotation.
      for (Eigen::Index k = 0; k < L.nonZeros(); k++) {
        Complex c = L.valuePtr()[k];
        double s = S.valuePtr()[k];
        ASSERT_TRUE(isfinite(c));
        EXPECT_NEAR(std::abs(c), std::abs(s), 1e-15 * std::abs(s) + 1e-300);
      }
      for (Eigen::Index i = 0; i < L.rows(); i++) EXPECT_EQ(L.coeff(i, i), Complex(S.coeff(i, i)));
    });
  }
}

TEST(OperatorsConnection, VertexConnectionLaplacianIsPositiveSemidefiniteWithNonNegativeWeights) {
  for (const TestMesh& surface : {icosphere(2), planarGrid(6, 6)}) {
    forBothModes(surface, [](SurfaceMesh&, VertexPositionGeometry& geometry) {
      geometry.requireVertexConnectionLaplacian();
      geometry.requireEdgeCotanWeights();
      ASSERT_GE(geometry.edgeCotanWeights.toVector().minCoeff(), 0.); // Delaunay
      Eigen::VectorXd lambda = hermitianEigenvalues(geometry.vertexConnectionLaplacian);
      EXPECT_GE(lambda[0], -1e-10 * lambda.cwiseAbs().maxCoeff());
    });
  }
}

TEST(OperatorsConnection, OnFlatToriEveryConnectionLaplacianIsTheScalarOneInAParallelFrame) {
  // Zero curvature everywhere (angle sums 2π, no boundary): transport is path independent, so a
  // parallel unit field x exists on each component and L_conn = diag(x)·L·diag(x)ᴴ. Two components.
  FlatTorus flat = flatTorus(9, 7, 1.3, 0.4, 2);
  IntrinsicGeometryInterface& geometry = *flat.geometry;
  geometry.requireVertexConnectionLaplacian();
  geometry.requireCotanLaplacian();
  geometry.requireFaceConnectionLaplacian();
  geometry.requireVertexGaussianCurvatures();
  ASSERT_LE(geometry.vertexGaussianCurvatures.toVector().cwiseAbs().maxCoeff(), 1e-12);

  Eigen::VectorXcd x = parallelField(geometry.vertexConnectionLaplacian, geometry.cotanLaplacian);
  EXPECT_LE(distanceFromScalarInFrames(geometry.vertexConnectionLaplacian, geometry.cotanLaplacian, x), 1e-12);
  EXPECT_LE((geometry.vertexConnectionLaplacian * x).cwiseAbs().maxCoeff(),
            1e-12 * maxAbsEntry(geometry.cotanLaplacian));

  // Faces: unit weights across every edge (each face has three neighbours).
  RealSparse dual = unitWeightLaplacianOfPattern(geometry.faceConnectionLaplacian);
  Eigen::VectorXcd y = parallelField(geometry.faceConnectionLaplacian, dual);
  EXPECT_LE(distanceFromScalarInFrames(geometry.faceConnectionLaplacian, dual, y), 1e-12);
  for (Eigen::Index f = 0; f < dual.rows(); f++) EXPECT_EQ(geometry.faceConnectionLaplacian.coeff(f, f), 3.);
}

TEST(OperatorsConnection, CrouzeixRaviartFramesFollowTheEdgeHalfedgeOnFlatMeshes) {
  // On a planar mesh (boundary included: no angle scaling is involved) the world vector 1 reads
  // x_e = conj(unit(p_tip − p_tail)) in the frame of e along e.halfedge(); it is parallel, so the
  // CR connection Laplacian is the CR Laplacian in these frames.
  for (const TestMesh& surface : {planarGrid(5, 4), annulus(0.5, 1., 13, 3)}) {
    forBothModes(surface, [](SurfaceMesh& mesh, VertexPositionGeometry& geometry) {
      geometry.requireCrouzeixRaviartConnectionLaplacian();
      geometry.requireCrouzeixRaviartLaplacian();
      Eigen::VectorXcd x(mesh.nEdges());
      for (Edge e : mesh.edges()) {
        Vector3 d = geometry.vertexPositions[e.secondVertex()] - geometry.vertexPositions[e.firstVertex()];
        x[e.getIndex()] = std::conj(Complex(d.x, d.y) / std::hypot(d.x, d.y));
      }
      const ComplexSparse& L = geometry.crouzeixRaviartConnectionLaplacian;
      EXPECT_TRUE(samePattern(L, geometry.crouzeixRaviartLaplacian));
      EXPECT_LE(distanceFromScalarInFrames(L, geometry.crouzeixRaviartLaplacian, x), 1e-12);
      EXPECT_LE((L * x).cwiseAbs().maxCoeff(), 1e-12 * maxAbsEntry(geometry.crouzeixRaviartLaplacian));
    });
  }
}

TEST(OperatorsConnection, OnTheSphereTheVertexConnectionSpectrumApproachesTheRoughLaplacian) {
  // The rough Laplacian ∇*∇ on tangent fields of the unit sphere has eigenvalues l(l+1) − 1 = 1, 5, …
  // (Weitzenböck: Hodge = ∇*∇ + K), the first with complex multiplicity 3. No parallel field exists,
  // so unlike the scalar Laplacian there is no zero eigenvalue. Lumped mass; error per level.
  std::vector<double> errors;
  for (int level = 1; level <= 3; level++) {
    auto [mesh, geometry] = makeManifold(icosphere(level));
    geometry->requireVertexConnectionLaplacian();
    geometry->requireVertexLumpedMassMatrix();
    Eigen::VectorXd lambda =
        lumpedGeneralizedEigenvalues(geometry->vertexConnectionLaplacian, geometry->vertexLumpedMassMatrix);
    double worst = 0;
    for (int k = 0; k < 3; k++) worst = std::max(worst, std::abs(lambda[k] - 1.));
    for (int k = 3; k < 8; k++) worst = std::max(worst, std::abs(lambda[k] / 5. - 1.));
    errors.push_back(worst);
    std::cout << "  icosphere level " << level << ": lowest connection eigenvalues " << lambda[0] << ", " << lambda[3]
              << "; max relative error " << worst << "\n";
  }
  // Observed: 0.0693, 0.0181, 0.00455 (worst at the l = 2 cluster) — a factor ≈ 4 per level.
  for (size_t l = 1; l < errors.size(); l++) EXPECT_LT(errors[l], errors[l - 1] / 3.5);
  EXPECT_LT(errors.back(), 0.006);
}

TEST(OperatorsConnection, GeneralMeshesMatchManifoldMeshesUpToTheChoiceOfFrames) {
  // docs/CONVENTIONS.md: on a general mesh meshq computes the vertex connection Laplacian (the reference
  // throws). Frames agree where v.halfedge() does; elsewhere they differ by a rotation per vertex,
  // so magnitudes and the spectrum agree.
  for (const TestMesh& surface : {icosphere(1), cylinder(1., 1.5, 9, 3), annulus(0.5, 1., 10, 2)}) {
    auto [gMesh, gGeometry] = makeGeneral(surface);
    auto [mMesh, mGeometry] = makeManifold(surface);
    gGeometry->requireVertexConnectionLaplacian();
    mGeometry->requireVertexConnectionLaplacian();
    const ComplexSparse &G = gGeometry->vertexConnectionLaplacian, &M = mGeometry->vertexConnectionLaplacian;
    ASSERT_TRUE(samePattern(G, M));
    for (Eigen::Index k = 0; k < G.nonZeros(); k++) {
      EXPECT_NEAR(std::abs(G.valuePtr()[k]), std::abs(M.valuePtr()[k]), 1e-13 * maxAbsEntry(M));
    }
    Eigen::VectorXd gl = hermitianEigenvalues(G), ml = hermitianEigenvalues(M);
    EXPECT_LE((gl - ml).cwiseAbs().maxCoeff(), 1e-12 * ml.cwiseAbs().maxCoeff());
    // Where both meshes pick the same outgoing edge at both ends, the entry is the same.
    size_t nCompared = 0;
    for (Edge e : gMesh->edges()) {
      Vertex a = e.firstVertex(), b = e.secondVertex();
      auto sameStart = [&](Vertex v) {
        Vertex g = gMesh->vertex(v.getIndex()).halfedge().tipVertex();
        Vertex m = mMesh->vertex(v.getIndex()).halfedge().tipVertex();
        return g.getIndex() == m.getIndex();
      };
      if (!sameStart(a) || !sameStart(b) || a.isBoundary() || b.isBoundary()) continue;
      EXPECT_LE(std::abs(G.coeff(a.getIndex(), b.getIndex()) - M.coeff(a.getIndex(), b.getIndex())),
                1e-13 * maxAbsEntry(M));
      nCompared++;
    }
    EXPECT_GT(nCompared, 0u);
  }
}

TEST(OperatorsConnection, VertexConnectionLaplacianIsNaNExactlyWhereAVertexHasNoFrame) {
  // Non-manifold vertices have no tangent frame (docs/CONVENTIONS.md): the entries coupling them are NaN, the
  // diagonal stays Σ w_e, and the rows and columns of the framed vertices form a finite Hermitian
  // matrix. Manifold general meshes, boundary included, have no NaN at all.
  for (const TestMesh& surface : {bowtie(), hourglass(), nonManifoldFan(3), twoComponents(), cylinder(1., 1., 8, 2)}) {
    auto [mesh, geometry] = makeGeneral(surface);
    geometry->requireVertexConnectionLaplacian();
    geometry->requireCotanLaplacian();
    std::vector<bool> frameless = framelessVertices(*mesh, *geometry);
    const ComplexSparse& L = geometry->vertexConnectionLaplacian;
    EXPECT_TRUE(samePattern(L, geometry->cotanLaplacian));
    size_t nFrameless = std::count(frameless.begin(), frameless.end(), true);
    EXPECT_EQ(nFrameless > 0, !mesh->isManifold());
    std::vector<Eigen::Index> framed;
    for (Eigen::Index i = 0; i < L.rows(); i++) {
      if (!frameless[i]) framed.push_back(i);
    }
    for (Eigen::Index j = 0; j < L.outerSize(); j++) {
      for (ComplexSparse::InnerIterator it(L, j); it; ++it) {
        bool expectNaN = it.row() != it.col() && (frameless[it.row()] || frameless[j]);
        EXPECT_EQ(std::isnan(it.value().real()), expectNaN) << "entry (" << it.row() << ", " << j << ")";
        if (it.row() == it.col()) EXPECT_EQ(it.value(), Complex(geometry->cotanLaplacian.coeff(j, j)));
      }
    }
    Eigen::MatrixXcd full = dense(L), framedBlock(framed.size(), framed.size());
    for (size_t a = 0; a < framed.size(); a++) {
      for (size_t b = 0; b < framed.size(); b++) framedBlock(a, b) = full(framed[a], framed[b]);
    }
    EXPECT_TRUE(framedBlock.allFinite());
    EXPECT_EQ(framedBlock, framedBlock.adjoint());
  }
}

TEST(OperatorsConnection, FaceConnectionLaplacianCouplesFacesAcrossTwoSidedEdgesOnly) {
  // Unit weights: the diagonal counts the sides shared with another face, the couplings are unit
  // rotations, and the matrix is Hermitian and positive semidefinite. On a general mesh meshq
  // treats boundary and non-manifold edges as on a manifold mesh (they couple nothing); the
  // reference writes NaN on the diagonal of every boundary face there (docs/CONVENTIONS.md).
  auto check = [](SurfaceMesh& mesh, IntrinsicGeometryInterface& geometry) {
    geometry.requireFaceConnectionLaplacian();
    const ComplexSparse& L = geometry.faceConnectionLaplacian;
    size_t twoSided = 0;
    for (Edge e : mesh.edges()) twoSided += e.isManifold() && !e.isBoundary();
    EXPECT_EQ(size_t(L.nonZeros()), mesh.nFaces() + 2 * twoSided);
    EXPECT_TRUE(exactlyHermitian(L));
    for (Face f : mesh.faces()) {
      double shared = 0;
      for (Halfedge h : f.adjacentHalfedges()) shared += h.edge().isManifold() && !h.edge().isBoundary();
      EXPECT_EQ(L.coeff(f.getIndex(), f.getIndex()), Complex(shared));
    }
    for (Eigen::Index j = 0; j < L.outerSize(); j++) {
      for (ComplexSparse::InnerIterator it(L, j); it; ++it) {
        ASSERT_TRUE(isfinite(it.value()));
        if (it.row() != j) EXPECT_NEAR(std::abs(it.value()), 1., 1e-15);
      }
    }
    Eigen::VectorXd lambda = hermitianEigenvalues(L);
    EXPECT_GE(lambda[0], -1e-12);
  };
  for (const TestMesh& surface : {icosphere(1), cylinder(1., 2., 8, 3), planarGrid(4, 3)}) {
    forBothModes(surface, check);
    // Faces and their frames (x-axis along f.halfedge()) are numbered alike in both modes.
    auto [gMesh, gGeometry] = makeGeneral(surface);
    auto [mMesh, mGeometry] = makeManifold(surface);
    gGeometry->requireFaceConnectionLaplacian();
    mGeometry->requireFaceConnectionLaplacian();
    EXPECT_TRUE(samePattern(gGeometry->faceConnectionLaplacian, mGeometry->faceConnectionLaplacian));
    EXPECT_LE(relativeDifference(gGeometry->faceConnectionLaplacian, mGeometry->faceConnectionLaplacian), 1e-14);
  }
  for (const TestMesh& surface : {nonManifoldFan(3), bowtie(), hourglass()}) {
    auto [mesh, geometry] = makeGeneral(surface);
    check(*mesh, *geometry);
  }
}

TEST(OperatorsConnection, CrouzeixRaviartConnectionLaplacianIsHermitianAndPositiveSemidefinite) {
  // A true FEM stiffness (per triangle a PSD 3×3 block in rotated frames): PSD even on
  // non-Delaunay meshes such as the saddle.
  for (const TestMesh& surface :
       {icosphere(1), cylinder(1., 2., 9, 3), heightField(6, 5, [](double x, double y) { return x * x - y * y; })}) {
    forBothModes(surface, [](SurfaceMesh&, VertexPositionGeometry& geometry) {
      geometry.requireCrouzeixRaviartConnectionLaplacian();
      geometry.requireCrouzeixRaviartLaplacian();
      const ComplexSparse& L = geometry.crouzeixRaviartConnectionLaplacian;
      EXPECT_TRUE(exactlyHermitian(L));
      EXPECT_TRUE(samePattern(L, geometry.crouzeixRaviartLaplacian));
      for (Eigen::Index k = 0; k < L.nonZeros(); k++) {
        EXPECT_NEAR(std::abs(L.valuePtr()[k]), std::abs(geometry.crouzeixRaviartLaplacian.valuePtr()[k]),
                    1e-13 * maxAbsEntry(geometry.crouzeixRaviartLaplacian));
      }
      Eigen::VectorXd lambda = hermitianEigenvalues(L);
      EXPECT_GE(lambda[0], -1e-10 * lambda.cwiseAbs().maxCoeff());
    });
  }
}
