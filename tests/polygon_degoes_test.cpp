// de Goes et al.'s polygon operators: Laplacian, gradient, divergence, lumped mass and the DEC.

#include "polygon_test_support.h"

#include "mesh/mesh_view.h"
#include "operators/polygon_corners.h"
#include "operators/polygon_degoes.h"

#include <gtest/gtest.h>

using namespace geometrycentral;
using namespace geometrycentral::surface;

namespace meshq_test {
namespace {

TEST(PolygonDeGoes, EqualsTriangleOperatorsOnTriangleMeshes) {
  for (const TestMesh& m : triangleTestMeshes()) {
    forBothModes(m, [](SurfaceMesh& mesh, VertexPositionGeometry& g) {
      g.requirePolygonLaplacian();
      g.requirePolygonVertexLumpedMassMatrix();
      g.requirePolygonDECOperators();
      g.requireCotanLaplacian();
      g.requireVertexLumpedMassMatrix();
      g.requireDECOperators();
      // The identity that lets a triangle mesh take the cotan kernel: checked on the polygon kernel.
      const PolygonCorners corners{MeshView(mesh)};
      g.requireFaceNormals();
      g.requireFaceAreas();
      RealSparse degoes;
      assemblePolygonLaplacian(corners, g.vertexPositions.raw().data(), g.faceNormals.raw().data(),
                               g.faceAreas.raw().data(), /*lambda=*/1., degoes);
      EXPECT_LT(relativeDifference(degoes, g.cotanLaplacian), 1e-10);
      EXPECT_LT(relativeDifference(g.polygonLaplacian, g.cotanLaplacian), 1e-10);
      EXPECT_LT(relativeDifference(g.polygonVertexLumpedMassMatrix, g.vertexLumpedMassMatrix), 1e-12);
      EXPECT_LT(relativeDifference(g.polygonHodge0, g.hodge0), 1e-12);
      EXPECT_LT(relativeDifference(g.polygonHodge0Inverse, g.hodge0Inverse), 1e-12);
      EXPECT_LT(relativeDifference(g.polygonHodge2, g.hodge2), 1e-12);
      EXPECT_LT(relativeDifference(g.polygonHodge2Inverse, g.hodge2Inverse), 1e-12);
      // On a triangle the stabilisation sees only exact 1-forms, which it leaves alone: L = div ∘ grad.
      g.requirePolygonGradientMatrix();
      g.requirePolygonDivergenceMatrix();
      RealSparse divGrad = g.polygonDivergenceMatrix * g.polygonGradientMatrix;
      EXPECT_LT(relativeDifference(divGrad, g.cotanLaplacian), 1e-10);
    });
  }
}

TEST(PolygonDeGoes, LaplacianIsD0TransposeHodge1D0) {
  for (const TestMesh& m : polygonTestMeshes()) {
    forBothModes(m, [](SurfaceMesh&, VertexPositionGeometry& g) {
      g.requirePolygonLaplacian();
      g.requirePolygonDECOperators();
      RealSparse composed = g.polygonD0.transpose() * g.polygonHodge1 * g.polygonD0;
      EXPECT_LT(relativeDifference(composed, g.polygonLaplacian), 1e-12);
    });
  }
}

TEST(PolygonDeGoes, LaplacianIsSymmetricSemidefiniteWithConstantsInItsKernel) {
  for (const TestMesh& m : polygonTestMeshes()) {
    forBothModes(m, [](SurfaceMesh&, VertexPositionGeometry& g) {
      g.requirePolygonLaplacian();
      const RealSparse& L = g.polygonLaplacian;
      EXPECT_LT(relativeDifference(RealSparse(L.transpose()), L), 1e-15);
      Eigen::VectorXd spectrum = hermitianEigenvalues(L);
      EXPECT_GT(spectrum.minCoeff(), -1e-12 * spectrum.maxCoeff());
      EXPECT_GT(spectrum[1], 1e-6 * spectrum.maxCoeff()); // connected: a one-dimensional kernel
      EXPECT_LT((L * Eigen::VectorXd::Ones(L.cols())).cwiseAbs().maxCoeff(), 1e-12 * maxAbsEntry(L));
    });
  }
}

// On planar polygons the gradient, sharp and flat are exact for linear functions, so L u = 0 at
// interior vertices and the Dirichlet energy uᵀ L u equals ∫|∇u|² = area · |a|² for u = a·p.
TEST(PolygonDeGoes, LinearPrecisionOnPlanarPolygons) {
  for (const TestMesh& m : {jitteredQuadGrid(6, 0.3), mixedPlanarMesh(6)}) {
    auto [mesh, g] = makeManifold(m);
    g->requirePolygonLaplacian();
    const double a[2] = {2., -3.};
    Eigen::VectorXd u = (a[0] * coordinate(*g, 0) + a[1] * coordinate(*g, 1)).array() + 0.5;
    Eigen::VectorXd Lu = g->polygonLaplacian * u;
    for (Vertex v : mesh->vertices()) {
      if (!v.isBoundary()) EXPECT_NEAR(Lu[v.getIndex()], 0., 1e-12) << "vertex " << v.getIndex();
    }
    EXPECT_NEAR(u.dot(Lu), totalArea(*g) * (a[0] * a[0] + a[1] * a[1]), 1e-12);
  }
}

// polygonGradientMatrix is −∇ (the reference's sign: n × e_i points into the face), so that
// divergence · gradient is the positive semidefinite Laplacian. On a planar face it is exact for a
// linear function a·p: −(a − (a·n) n).
TEST(PolygonDeGoes, GradientOfALinearFunctionIsMinusItsTangentialPart) {
  for (const TestMesh& m : {mixedPlanarMesh(5), cubeQuads(), gableHouse()}) {
    auto [mesh, g] = makeGeneral(m);
    g->requirePolygonGradientMatrix();
    g->requireFaceNormals();
    const Vector3 a{0.7, -1.3, 2.1};
    Eigen::VectorXd u = a.x * coordinate(*g, 0) + a.y * coordinate(*g, 1) + a.z * coordinate(*g, 2);
    Eigen::VectorXd grad = g->polygonGradientMatrix * u;
    for (Face f : mesh->faces()) {
      Vector3 n = g->faceNormals[f];
      Vector3 expected = -(a - dot(a, n) * n);
      for (int k = 0; k < 3; k++) EXPECT_NEAR(grad[3 * f.getIndex() + k], expected[k], 1e-12) << "face " << f;
    }
  }
}

TEST(PolygonDeGoes, DivergenceIsTheAreaWeightedTransposeOfTheGradient) {
  for (const TestMesh& m : polygonTestMeshes()) {
    forBothModes(m, [](SurfaceMesh&, VertexPositionGeometry& g) {
      g.requirePolygonGradientMatrix();
      g.requirePolygonDivergenceMatrix();
      g.requirePolygonLaplacian();
      g.requireFaceAreas();
      Eigen::VectorXd areas3(3 * g.mesh.nFaces());
      for (size_t f = 0; f < g.mesh.nFaces(); f++) areas3.segment<3>(3 * f).setConstant(g.faceAreas[f]);
      RealSparse expected = RealSparse(g.polygonGradientMatrix.transpose()) * areas3.asDiagonal();
      EXPECT_LT(relativeDifference(g.polygonDivergenceMatrix, expected), 1e-15);

      // div ∘ grad is the consistency part of the Laplacian: PSD, constants in the kernel, and
      // the stabilisation L − div ∘ grad is PSD as well.
      RealSparse divGrad = g.polygonDivergenceMatrix * g.polygonGradientMatrix;
      Eigen::VectorXd spectrum = hermitianEigenvalues(divGrad);
      EXPECT_GT(spectrum.minCoeff(), -1e-12 * spectrum.maxCoeff());
      EXPECT_LT((divGrad * Eigen::VectorXd::Ones(divGrad.cols())).cwiseAbs().maxCoeff(), 1e-12 * maxAbsEntry(divGrad))
         ;
      Eigen::VectorXd stabilisation = hermitianEigenvalues(RealSparse(g.polygonLaplacian - divGrad));
      EXPECT_GT(stabilisation.minCoeff(), -1e-12 * spectrum.maxCoeff());
    });
  }
}

TEST(PolygonDeGoes, LumpedMassSharesEachFaceEquallyAmongItsCorners) {
  for (const TestMesh& m : polygonTestMeshes()) {
    auto [mesh, g] = makeGeneral(m);
    g->requirePolygonVertexLumpedMassMatrix();
    EXPECT_NEAR(entrySum(g->polygonVertexLumpedMassMatrix), totalArea(*g), 1e-12 * totalArea(*g));
    EXPECT_EQ(g->polygonVertexLumpedMassMatrix.nonZeros(), Eigen::Index(mesh->nVertices()));
  }
  auto [cube, g] = makeManifold(cubeQuads());
  g->requirePolygonVertexLumpedMassMatrix();
  for (size_t v = 0; v < 8; v++) EXPECT_NEAR(g->polygonVertexLumpedMassMatrix.coeff(v, v), 3. / 4., 1e-15);
}

// 1-forms live on halfedges: d0 takes differences along each side, d1 sums a face's sides, so
// d1 d0 = 0; the exterior halfedges of a manifold mesh get empty rows.
TEST(PolygonDeGoes, DECStructure) {
  for (const TestMesh& m : {mixedPlanarMesh(4), gableHouse(), torus(3., 1., 8, 5, false)}) {
    forBothModes(m, [](SurfaceMesh&, VertexPositionGeometry& g) {
      g.requirePolygonDECOperators();
      SurfaceMesh& mesh = g.mesh;
      EXPECT_EQ(g.polygonD0.rows(), Eigen::Index(mesh.nHalfedges()));
      EXPECT_EQ(g.polygonD0.cols(), Eigen::Index(mesh.nVertices()));
      EXPECT_EQ(g.polygonD1.rows(), Eigen::Index(mesh.nFaces()));
      EXPECT_EQ(g.polygonD1.nonZeros(), Eigen::Index(mesh.nInteriorHalfedges()));
      EXPECT_EQ(maxAbsEntry(RealSparse(g.polygonD1 * g.polygonD0)), 0.);
      Eigen::VectorXd d1Values = Eigen::Map<const Eigen::VectorXd>(g.polygonD1.valuePtr(), g.polygonD1.nonZeros());
      EXPECT_TRUE((d1Values.array() == 1.).all());

      RealSparse d0Rows = g.polygonD0.transpose();
      for (Halfedge h : mesh.halfedges()) {
        Eigen::Index rowSize = d0Rows.col(h.getIndex()).nonZeros();
        EXPECT_EQ(rowSize, h.isInterior() ? 2 : 0) << " " << h;
      }

      RealSparse identityV(mesh.nVertices(), mesh.nVertices()), identityF(mesh.nFaces(), mesh.nFaces());
      identityV.setIdentity();
      identityF.setIdentity();
      EXPECT_LT(relativeDifference(RealSparse(g.polygonHodge0 * g.polygonHodge0Inverse), identityV), 1e-15);
      EXPECT_LT(relativeDifference(RealSparse(g.polygonHodge2 * g.polygonHodge2Inverse), identityF), 1e-15);
      g.requirePolygonVertexLumpedMassMatrix();
      EXPECT_LT(relativeDifference(g.polygonHodge0, g.polygonVertexLumpedMassMatrix), 1e-15);

      // Hodge1 is block diagonal (one block per face) and each block is positive definite.
      EXPECT_LT(relativeDifference(RealSparse(g.polygonHodge1.transpose()), g.polygonHodge1), 1e-15);
      Eigen::MatrixXd H1 = dense(g.polygonHodge1);
      for (Face f : mesh.faces()) {
        std::vector<Eigen::Index> sides;
        for (Halfedge h : f.adjacentHalfedges()) sides.push_back(h.getIndex());
        Eigen::MatrixXd block(sides.size(), sides.size());
        for (size_t i = 0; i < sides.size(); i++)
          for (size_t j = 0; j < sides.size(); j++) block(i, j) = H1(sides[i], sides[j]);
        EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(block).eigenvalues().minCoeff(), 0.) << f;
      }
      size_t blockEntries = 0;
      for (Face f : mesh.faces()) blockEntries += f.degree() * f.degree();
      EXPECT_EQ(size_t(g.polygonHodge1.nonZeros()), blockEntries);
    });
  }
}

} // namespace
} // namespace meshq_test
