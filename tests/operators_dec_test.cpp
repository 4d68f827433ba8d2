// DEC operators (docs/QUANTITIES.md, Operators): exterior derivatives and Hodge stars.

#include "operators_test_helpers.h"

using namespace geometrycentral;
using namespace geometrycentral::surface;
using namespace meshq_test;

namespace {

// Runs body on triangle surfaces in both modes, and on non-manifold or non-orientable ones as
// general meshes.
template <typename BodyF>
void forDecSurfaces(BodyF body) {
  for (const TestMesh& surface : {tetrahedron(), icosphere(1), torus(3., 1., 12, 6), cylinder(1., 2., 10, 3),
                                  planarGrid(4, 3), twoComponents()}) {
    forBothModes(surface, body);
  }
  for (const TestMesh& surface : {mobiusStrip(12, 2), nonManifoldFan(4), bowtie()}) {
    auto [mesh, geometry] = makeGeneral(surface);
    body(static_cast<SurfaceMesh&>(*mesh), *geometry);
  }
}

} // namespace

TEST(OperatorsDEC, ExteriorDerivativesHaveTheReferenceOrientations) {
  forDecSurfaces([](SurfaceMesh& mesh, VertexPositionGeometry& geometry) {
    geometry.requireDECOperators();
    const RealSparse &d0 = geometry.d0, &d1 = geometry.d1;
    ASSERT_EQ(size_t(d0.rows()), mesh.nEdges());
    ASSERT_EQ(size_t(d0.cols()), mesh.nVertices());
    ASSERT_EQ(size_t(d1.rows()), mesh.nFaces());
    ASSERT_EQ(size_t(d1.cols()), mesh.nEdges());
    EXPECT_EQ(size_t(d0.nonZeros()), 2 * mesh.nEdges());
    EXPECT_EQ(size_t(d1.nonZeros()), 3 * mesh.nFaces());
    for (Edge e : mesh.edges()) {
      EXPECT_EQ(d0.coeff(e.getIndex(), e.halfedge().tailVertex().getIndex()), -1.);
      EXPECT_EQ(d0.coeff(e.getIndex(), e.halfedge().tipVertex().getIndex()), 1.);
    }
    // +1 where the side runs along its edge's halfedge(); on an oriented mesh that is the
    // reference's "the side is e.halfedge()".
    for (Face f : mesh.faces()) {
      for (Halfedge h : f.adjacentHalfedges()) {
        double sign = d1.coeff(f.getIndex(), h.edge().getIndex());
        EXPECT_EQ(sign, h.orientation() ? 1. : -1.);
        if (mesh.isOriented()) EXPECT_EQ(sign, h == h.edge().halfedge() ? 1. : -1.);
      }
    }
  });
}

TEST(OperatorsDEC, DerivativeOfDerivativeIsExactlyZero) {
  // Around a face each vertex is entered once and left once, so every entry of d1·d0 is 0 exactly.
  forDecSurfaces([](SurfaceMesh&, VertexPositionGeometry& geometry) {
    geometry.requireDECOperators();
    RealSparse product = geometry.d1 * geometry.d0;
    for (Eigen::Index k = 0; k < product.nonZeros(); k++) EXPECT_EQ(product.valuePtr()[k], 0.);
    Eigen::VectorXd d0One = geometry.d0 * Eigen::VectorXd::Ones(geometry.d0.cols());
    EXPECT_EQ(d0One.cwiseAbs().maxCoeff(), 0.);
  });
}

TEST(OperatorsDEC, DerivativeOfDerivativeVanishesWhereTheReferenceSignRuleBreaksIt) {
  // meshq deviation (docs/CONVENTIONS.md): on a non-manifold fan every side of the shared edge runs
  // 0 → 1, and on the Möbius strip the seam's two sides run the same way. The reference's rule
  // (−1 for every side but e.halfedge()) gives d1·d0 ≠ 0 there; the orientation rule keeps it 0.
  for (const TestMesh& surface : {nonManifoldFan(3), mobiusStrip(10, 2)}) {
    auto [mesh, geometry] = makeGeneral(surface);
    ASSERT_FALSE(mesh->isOriented());
    geometry->requireDECOperators();
    size_t sameWaySides = 0;
    for (Halfedge h : mesh->halfedges()) sameWaySides += h != h.edge().halfedge() && h.orientation();
    EXPECT_GT(sameWaySides, 0u);
    RealSparse product = geometry->d1 * geometry->d0;
    EXPECT_EQ(maxAbsEntry(product), 0.);
  }
}

TEST(OperatorsDEC, StokesTheoremOnOrientedSurfaces) {
  // Σ_f d1(f, e) is the boundary of the whole surface: 0 on interior edges of an oriented
  // surface, ±1 on boundary edges (+1 when e.halfedge() runs along the boundary with the faces).
  for (const TestMesh& surface : {icosphere(1), torus(3., 1., 8, 5), cylinder(1., 1., 8, 2), planarGrid(3, 3)}) {
    forBothModes(surface, [](SurfaceMesh& mesh, VertexPositionGeometry& geometry) {
      geometry.requireDECOperators();
      Eigen::RowVectorXd total = Eigen::RowVectorXd::Ones(mesh.nFaces()) * geometry.d1;
      for (Edge e : mesh.edges()) {
        double expected = 0;
        if (e.isBoundary()) expected = e.halfedge().isInterior() ? 1. : -1.;
        EXPECT_EQ(total[e.getIndex()], expected);
      }
    });
  }
}

TEST(OperatorsDEC, CotanLaplacianFactorsThroughTheHodgeStar) {
  // L = d0ᵀ ⋆1 d0: the coboundary form of the cotan Laplacian.
  forDecSurfaces([](SurfaceMesh&, VertexPositionGeometry& geometry) {
    geometry.requireDECOperators();
    geometry.requireCotanLaplacian();
    RealSparse factored = RealSparse(geometry.d0.transpose()) * geometry.hodge1 * geometry.d0;
    EXPECT_LE(relativeDifference(factored, geometry.cotanLaplacian), 1e-14);
  });
}

TEST(OperatorsDEC, HodgeStarsAreTheDualAreaRatios) {
  forDecSurfaces([](SurfaceMesh& mesh, VertexPositionGeometry& geometry) {
    geometry.requireDECOperators();
    geometry.requireVertexDualAreas();
    geometry.requireEdgeCotanWeights();
    geometry.requireFaceAreas();
    for (size_t i : {size_t(0), mesh.nVertices() - 1}) {
      EXPECT_EQ(geometry.hodge0.coeff(i, i), geometry.vertexDualAreas[i]);
      EXPECT_EQ(geometry.hodge0Inverse.coeff(i, i), 1. / geometry.vertexDualAreas[i]);
    }
    for (Edge e : mesh.edges()) {
      size_t i = e.getIndex();
      EXPECT_EQ(geometry.hodge1.coeff(i, i), geometry.edgeCotanWeights[e]);
      EXPECT_EQ(geometry.hodge1Inverse.coeff(i, i), 1. / geometry.edgeCotanWeights[e]);
    }
    for (Face f : mesh.faces()) {
      size_t i = f.getIndex();
      EXPECT_EQ(geometry.hodge2.coeff(i, i), 1. / geometry.faceAreas[f]);
      EXPECT_NEAR(geometry.hodge2Inverse.coeff(i, i), geometry.faceAreas[f], 1e-15 * geometry.faceAreas[f]);
    }
    for (const RealSparse* m : {&geometry.hodge0, &geometry.hodge0Inverse, &geometry.hodge1, &geometry.hodge1Inverse,
                                &geometry.hodge2, &geometry.hodge2Inverse}) {
      EXPECT_EQ(m->nonZeros(), m->rows()); // diagonal, every entry stored
    }
    double area = totalArea(geometry);
    EXPECT_NEAR(entrySum(geometry.hodge0), area, 1e-13 * area);
    EXPECT_NEAR(entrySum(geometry.hodge2Inverse), area, 1e-13 * area);
  });
}

TEST(OperatorsDEC, InverseHodgeOneIsInfiniteOnZeroCotanWeights) {
  // The grid's diagonals face two right angles: w_e = 0 exactly, so ⋆1⁻¹ = +inf there (as the
  // reference), finite elsewhere.
  auto [mesh, geometry] = makeManifold(planarGrid(3, 2));
  geometry->requireDECOperators();
  geometry->requireEdgeCotanWeights();
  size_t nInfinite = 0;
  for (Edge e : mesh->edges()) {
    double inverse = geometry->hodge1Inverse.coeff(e.getIndex(), e.getIndex());
    bool diagonal = e.firstVertex().getIndex() / 4 != e.secondVertex().getIndex() / 4 &&
                    e.firstVertex().getIndex() % 4 != e.secondVertex().getIndex() % 4;
    if (diagonal) {
      EXPECT_EQ(geometry->edgeCotanWeights[e], 0.);
      EXPECT_EQ(inverse, std::numeric_limits<double>::infinity());
      nInfinite++;
    } else {
      EXPECT_TRUE(std::isfinite(inverse));
    }
  }
  EXPECT_EQ(nInfinite, 6u);
}
