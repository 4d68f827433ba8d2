// Bunge et al.'s virtual-refinement operators: simplePolygonLaplacian and the two vertex masses.

#include "polygon_test_support.h"

#include "geometrycentral/surface/polygon_mesh_helpers.h"
#include "mesh/mesh_view.h"
#include "operators/polygon_corners.h"
#include "operators/polygon_virtual_refinement.h"

#include <gtest/gtest.h>

using namespace geometrycentral;
using namespace geometrycentral::surface;

namespace meshq_test {
namespace {

// Σ_i area(p_i, p_{i+1}, x)², the energy the virtual vertex minimises.
double fanEnergy(const Eigen::MatrixXd& poly, const Eigen::Vector3d& x) {
  double e = 0;
  for (Eigen::Index i = 0; i < poly.rows(); i++) {
    Eigen::Vector3d a = poly.row(i).transpose(), b = poly.row((i + 1) % poly.rows()).transpose();
    e += 0.25 * (b - a).cross(x - a).squaredNorm();
  }
  return e;
}

// On triangles the fan kernels are the P1 operators: the identity that lets a triangle mesh take the
// P1 kernels for the two masses (polygon_operators.cpp). The fan kernels are called directly here.
TEST(PolygonVirtualRefinement, FanKernelsEqualTriangleOperatorsOnTriangleMeshes) {
  for (const TestMesh& m : triangleTestMeshes()) {
    forBothModes(m, [](SurfaceMesh& mesh, VertexPositionGeometry& g) {
      const MeshView view(mesh);
      const PolygonCorners corners(view);
      const Vector3* positions = g.vertexPositions.raw().data();
      std::vector<double> weights(view.nHalfedges, 0.);
      computeVirtualVertexWeights(view, positions, weights.data());
      RealSparse stiffness, galerkin, lumped;
      assembleVirtualRefinementLaplacian(corners, positions, weights.data(), stiffness);
      assembleVirtualRefinementGalerkinMass(corners, positions, weights.data(), galerkin);
      assembleVirtualRefinementLumpedMass(corners, positions, weights.data(), lumped);
      g.requireCotanLaplacian();
      g.requireVertexGalerkinMassMatrix();
      g.requireVertexLumpedMassMatrix();
      EXPECT_LT(relativeDifference(stiffness, g.cotanLaplacian), 1e-10);
      EXPECT_LT(relativeDifference(galerkin, g.vertexGalerkinMassMatrix), 1e-10);
      EXPECT_LT(relativeDifference(lumped, g.vertexLumpedMassMatrix), 1e-10);

      // What the geometry serves: the Laplacian from the same kernel without a weight array, the
      // masses from the P1 kernels.
      g.requireSimplePolygonLaplacian();
      g.requireSimplePolygonVertexGalerkinMassMatrix();
      g.requireSimplePolygonVertexLumpedMassMatrix();
      EXPECT_EQ(relativeDifference(g.simplePolygonLaplacian, stiffness), 0.);
      EXPECT_LT(relativeDifference(g.simplePolygonVertexGalerkinMassMatrix, galerkin), 1e-10);
      EXPECT_LT(relativeDifference(g.simplePolygonVertexLumpedMassMatrix, lumped), 1e-10);
    });
  }
}

TEST(PolygonVirtualRefinement, LumpedMassIsTheGalerkinRowSums) {
  for (const TestMesh& m : polygonTestMeshes()) {
    forBothModes(m, [](SurfaceMesh&, VertexPositionGeometry& g) {
      g.requireSimplePolygonVertexGalerkinMassMatrix();
      g.requireSimplePolygonVertexLumpedMassMatrix();
      Eigen::VectorXd rowSums = dense(g.simplePolygonVertexGalerkinMassMatrix).rowwise().sum();
      Eigen::MatrixXd lumped = dense(g.simplePolygonVertexLumpedMassMatrix);
      EXPECT_LT((Eigen::MatrixXd(rowSums.asDiagonal()) - lumped).cwiseAbs().maxCoeff(), 1e-14 * rowSums.maxCoeff())
         ;
      EXPECT_EQ(g.simplePolygonVertexLumpedMassMatrix.nonZeros(), Eigen::Index(g.mesh.nVertices()));
    });
  }
}

TEST(PolygonVirtualRefinement, LaplacianIsSymmetricSemidefiniteWithConstantsInItsKernel) {
  for (const TestMesh& m : polygonTestMeshes()) {
    forBothModes(m, [](SurfaceMesh&, VertexPositionGeometry& g) {
      g.requireSimplePolygonLaplacian();
      const RealSparse& L = g.simplePolygonLaplacian;
      EXPECT_LT(relativeDifference(RealSparse(L.transpose()), L), 1e-15);
      Eigen::VectorXd spectrum = hermitianEigenvalues(L);
      EXPECT_GT(spectrum.minCoeff(), -1e-12 * spectrum.maxCoeff());
      EXPECT_LT((L * Eigen::VectorXd::Ones(L.cols())).cwiseAbs().maxCoeff(), 1e-12 * maxAbsEntry(L));
      // One zero eigenvalue per connected component (these surfaces are connected).
      EXPECT_GT(spectrum[1], 1e-6 * spectrum.maxCoeff());
    });
  }
}

// On a planar mesh the fan is a planar triangulation and P u is linear whenever u is (the weights
// are affine), so L u vanishes at every interior vertex.
TEST(PolygonVirtualRefinement, LinearPrecisionOnPlanarPolygons) {
  for (const TestMesh& m : {jitteredQuadGrid(6, 0.3), mixedPlanarMesh(6)}) {
    auto [mesh, g] = makeManifold(m);
    g->requireSimplePolygonLaplacian();
    Eigen::VectorXd u = (2. * coordinate(*g, 0) - 3. * coordinate(*g, 1)).array() + 0.5;
    Eigen::VectorXd Lu = g->simplePolygonLaplacian * u;
    size_t nInterior = 0;
    for (Vertex v : mesh->vertices()) {
      if (v.isBoundary()) continue;
      EXPECT_NEAR(Lu[v.getIndex()], 0., 1e-12) << "vertex " << v.getIndex();
      nInterior++;
    }
    EXPECT_GT(nInterior, 20u);
  }
}

// Each fan triangle's mass sums to its area, and on a planar mesh whose virtual vertices see their
// whole polygon the fans tile the polygons: the Galerkin entries sum to the area of [0,1]².
TEST(PolygonVirtualRefinement, GalerkinMassSumsToTheArea) {
  for (const TestMesh& m : {jitteredQuadGrid(6, 0.3), mixedPlanarMesh(6)}) {
    auto [mesh, g] = makeGeneral(m);
    g->requireSimplePolygonVertexGalerkinMassMatrix();
    EXPECT_NEAR(entrySum(g->simplePolygonVertexGalerkinMassMatrix), 1., 1e-13);
  }
}

// ---- The virtual vertex.

TEST(PolygonVirtualRefinement, TriangleWeightsAreExactlyOneThirdEvenFarFromTheOrigin) {
  // A bunny-sized triangle (edges ~1e-3) at 0.1 from the origin, and the same at 1e6.
  for (double offset : {0.1, 1e6}) {
    Eigen::MatrixXd tri(3, 3);
    tri << 0., 0., 0., 1.3e-3, 0.2e-3, 0.1e-3, 0.4e-3, 0.9e-3, -0.3e-3;
    tri.array() += offset;
    Eigen::VectorXd w = simplePolygonVirtualVertex(tri);
    EXPECT_LT((w - Eigen::VectorXd::Constant(3, 1. / 3.)).cwiseAbs().maxCoeff(), 1e-13) << "offset " << offset;
  }
}

// A regular polygon is symmetric under its rotations, and so is the least-norm choice: w = 1/d.
TEST(PolygonVirtualRefinement, RegularPolygonWeightsAreUniform) {
  for (int d : {4, 5, 6, 9}) {
    Eigen::MatrixXd poly(d, 3);
    for (int i = 0; i < d; i++) {
      double t = 2 * PI * i / d;
      // In the tilted plane spanned by (1, 1, 0)/√2 and (0, 0.6, 0.8), centred at (2, −1, 3).
      Eigen::Vector3d u(1 / std::sqrt(2.), 1 / std::sqrt(2.), 0.), v(0., 0.6, 0.8);
      poly.row(i) = (Eigen::Vector3d(2., -1., 3.) + std::cos(t) * u + std::sin(t) * v).transpose();
    }
    Eigen::VectorXd w = simplePolygonVirtualVertex(poly);
    EXPECT_LT((w - Eigen::VectorXd::Constant(d, 1. / d)).cwiseAbs().maxCoeff(), 1e-13) << "degree " << d;
  }
}

// For a non-planar polygon: Σ w = 1, and x = Σ w_i p_i is a stationary point of the fan energy.
TEST(PolygonVirtualRefinement, WeightsAreAffineAndMinimiseTheFanEnergy) {
  Eigen::MatrixXd poly(5, 3);
  poly << 0., 0., 0., 1., 0., 0.3, 1.4, 0.9, -0.2, 0.5, 1.5, 0.4, -0.3, 0.8, 0.;
  Eigen::VectorXd w = simplePolygonVirtualVertex(poly);
  EXPECT_NEAR(w.sum(), 1., 1e-14);
  Eigen::Vector3d x = poly.transpose() * w;
  const double h = 1e-4, e0 = fanEnergy(poly, x);
  for (int k = 0; k < 3; k++) {
    Eigen::Vector3d step = Eigen::Vector3d::Unit(k) * h;
    double ePlus = fanEnergy(poly, x + step), eMinus = fanEnergy(poly, x - step);
    EXPECT_NEAR((ePlus - eMinus) / (2 * h), 0., 1e-10) << "axis " << k; // gradient
    EXPECT_GT(ePlus + eMinus - 2 * e0, 0.) << "axis " << k;                // convex there
  }
}

TEST(PolygonVirtualRefinement, WeightsAreTranslationInvariant) {
  Eigen::MatrixXd poly(4, 3);
  poly << 0., 0., 0., 1., 0.1, 0.2, 1.1, 1., -0.1, -0.1, 0.9, 0.15;
  Eigen::VectorXd w = simplePolygonVirtualVertex(poly);
  Eigen::MatrixXd moved = poly.array() + 1e6;
  EXPECT_LT((simplePolygonVirtualVertex(moved) - w).cwiseAbs().maxCoeff(), 1e-8);
}

// The reference skips fan triangles whose doubled area is at most 1e-7, an absolute threshold that
// meshq keeps: a small enough copy of a mesh loses its stiffness (see docs/CONVENTIONS.md).
TEST(PolygonVirtualRefinement, AbsoluteFanAreaThresholdAsInTheReference) {
  TestMesh m = icosphere(1);
  // icosphere(1): 80 triangles on the unit sphere, so each fan triangle has doubled area ≈ 4π/120.
  for (double scale : {1e-2, 1e-4}) {
    TestMesh scaled = m;
    for (Vector3& p : scaled.positions) p *= scale;
    auto [mesh, g] = makeManifold(scaled);
    g->requireSimplePolygonLaplacian();
    g->requireSimplePolygonVertexGalerkinMassMatrix();
    double doubledFanArea = 4 * PI * scale * scale / 120.;
    if (doubledFanArea > 1e-7) {
      g->requireCotanLaplacian();
      EXPECT_LT(relativeDifference(g->simplePolygonLaplacian, g->cotanLaplacian), 1e-10) << scale;
    } else {
      EXPECT_EQ(maxAbsEntry(g->simplePolygonLaplacian), 0.) << scale;
    }
    EXPECT_GT(maxAbsEntry(g->simplePolygonVertexGalerkinMassMatrix), 0.) << scale; // the mass has no threshold
  }
}

} // namespace
} // namespace meshq_test
