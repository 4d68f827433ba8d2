// Operators on degenerate and unusual input: zero-area and needle triangles, lone triangles,
// several components. Nothing may crash; non-finite entries appear only where the formulas put
// them (docs/CONVENTIONS.md: cotan weights of a zero-area triangle are ±inf or NaN, ⋆2 = 1/A_f), i.e. only
// in entries between elements of a degenerate face.

#include "operators_test_helpers.h"

using namespace geometrycentral;
using namespace geometrycentral::surface;
using namespace meshq_test;

namespace {

// A triangle fan (a, c, d), (c, b, d) over the segment a–b with c its midpoint, plus the flat
// triangle (a, b, c): collinear, zero area.
TestMesh withCollinearTriangle() {
  return {{{0, 2, 3}, {2, 1, 3}, {0, 1, 2}}, {{0, 0, 0}, {2, 0, 0}, {1, 0, 0}, {1, 1, 0}}};
}
// A strip of two triangles whose third vertex repeats the position of another: a needle with a
// zero-length edge 2–3.
TestMesh withNeedleTriangle() {
  return {{{0, 1, 2}, {1, 3, 2}, {0, 2, 4}}, {{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, 1, 0}, {-0.5, 1, 0}}};
}

std::vector<bool> degenerateFaces(SurfaceMesh& mesh, IntrinsicGeometryInterface& geometry) {
  geometry.requireFaceAreas();
  std::vector<bool> flags(mesh.nFaces());
  for (Face f : mesh.faces()) flags[f.getIndex()] = geometry.faceAreas[f] == 0.;
  return flags;
}

// Every non-finite stored entry (i, j) has related(i, j) true.
template <typename T, typename RelatedF>
::testing::AssertionResult nonFiniteOnlyWhere(const Eigen::SparseMatrix<T>& m, RelatedF related) {
  for (Eigen::Index j = 0; j < m.outerSize(); j++) {
    for (typename Eigen::SparseMatrix<T>::InnerIterator it(m, j); it; ++it) {
      if (!std::isfinite(std::abs(it.value())) && !related(size_t(it.row()), size_t(j))) {
        return ::testing::AssertionFailure() << "non-finite entry (" << it.row() << ", " << j << ")";
      }
    }
  }
  return ::testing::AssertionSuccess();
}

template <typename T>
bool allFinite(const Eigen::SparseMatrix<T>& m) {
  return nonFiniteOnlyWhere(m, [](size_t, size_t) { return false; });
}

} // namespace

TEST(OperatorsDegenerate, ZeroAreaTrianglesConfineNonFiniteEntriesToTheirOwnElements) {
  for (const TestMesh& surface : {withCollinearTriangle(), withNeedleTriangle()}) {
    forBothModes(surface, [](SurfaceMesh& mesh, VertexPositionGeometry& g) {
      std::vector<bool> degenerate = degenerateFaces(mesh, g);
      ASSERT_EQ(std::count(degenerate.begin(), degenerate.end(), true), 1);
      std::vector<bool> badVertex(mesh.nVertices()), badEdge(mesh.nEdges());
      for (Face f : mesh.faces()) {
        if (!degenerate[f.getIndex()]) continue;
        for (Vertex v : f.adjacentVertices()) badVertex[v.getIndex()] = true;
        for (Edge e : f.adjacentEdges()) badEdge[e.getIndex()] = true;
      }
      g.requireCotanLaplacian();
      g.requireVertexConnectionLaplacian();
      g.requireFaceConnectionLaplacian();
      g.requireCrouzeixRaviartLaplacian();
      g.requireCrouzeixRaviartConnectionLaplacian();
      g.requireVertexLumpedMassMatrix();
      g.requireVertexGalerkinMassMatrix();
      g.requireFaceGalerkinMassMatrix();
      g.requireCrouzeixRaviartMassMatrix();
      g.requireDECOperators();
      auto vertices = [&](size_t i, size_t j) { return badVertex[i] && badVertex[j]; };
      auto edges = [&](size_t a, size_t b) { return badEdge[a] && badEdge[b]; };
      auto faces = [&](size_t f, size_t h) { return f != h && (degenerate[f] || degenerate[h]); };
      EXPECT_FALSE(allFinite(g.cotanLaplacian)); // the flat face's cotangents are ±inf or NaN
      EXPECT_TRUE(nonFiniteOnlyWhere(g.cotanLaplacian, vertices));
      EXPECT_TRUE(nonFiniteOnlyWhere(g.vertexConnectionLaplacian, vertices));
      EXPECT_TRUE(nonFiniteOnlyWhere(g.crouzeixRaviartLaplacian, edges));
      EXPECT_TRUE(nonFiniteOnlyWhere(g.crouzeixRaviartConnectionLaplacian, edges));
      EXPECT_TRUE(nonFiniteOnlyWhere(g.faceConnectionLaplacian, faces));
      EXPECT_TRUE(nonFiniteOnlyWhere(g.hodge1, edges));
      // Areas stay finite, so do the mass matrices; ⋆2 = 1/A is +inf on the flat face and its
      // inverse 0 there.
      for (const RealSparse* m : {&g.vertexLumpedMassMatrix, &g.vertexGalerkinMassMatrix, &g.faceGalerkinMassMatrix,
                                  &g.crouzeixRaviartMassMatrix, &g.hodge0, &g.hodge2Inverse, &g.d0, &g.d1}) {
        EXPECT_TRUE(allFinite(*m));
      }
      for (Face f : mesh.faces()) {
        double star = g.hodge2.coeff(f.getIndex(), f.getIndex());
        EXPECT_EQ(std::isinf(star), degenerate[f.getIndex()]);
        if (degenerate[f.getIndex()]) EXPECT_EQ(g.hodge2Inverse.coeff(f.getIndex(), f.getIndex()), 0.);
      }
    });
  }
}

TEST(OperatorsDegenerate, SmallAndDisconnectedMeshesGiveFiniteOperators) {
  for (const TestMesh& surface : {singleTriangle(), twoComponents(), tetrahedron()}) {
    forBothModes(surface, [](SurfaceMesh& mesh, VertexPositionGeometry& g) {
      g.requireCotanLaplacian();
      g.requireVertexConnectionLaplacian();
      g.requireFaceConnectionLaplacian();
      g.requireCrouzeixRaviartConnectionLaplacian();
      g.requireVertexGalerkinMassMatrix();
      g.requireDECOperators();
      EXPECT_TRUE(allFinite(g.cotanLaplacian));
      EXPECT_TRUE(allFinite(g.vertexConnectionLaplacian));
      EXPECT_TRUE(allFinite(g.faceConnectionLaplacian));
      EXPECT_TRUE(allFinite(g.crouzeixRaviartConnectionLaplacian));
      EXPECT_TRUE(allFinite(g.vertexGalerkinMassMatrix));
      EXPECT_TRUE(allFinite(g.hodge1));
      EXPECT_EQ(size_t(g.faceConnectionLaplacian.rows()), mesh.nFaces());
    });
  }
  // A lone triangle: no two-sided edge, so its face connection Laplacian is the 1×1 zero.
  auto [mesh, geometry] = makeGeneral(singleTriangle());
  geometry->requireFaceConnectionLaplacian();
  EXPECT_EQ(geometry->faceConnectionLaplacian.nonZeros(), 1);
  EXPECT_EQ(geometry->faceConnectionLaplacian.coeff(0, 0), Complex(0.));
}

TEST(OperatorsDegenerate, NonManifoldEdgesKeepTheScalarOperatorsFinite) {
  // Three or more faces on one edge: its cotan weight sums every face, the CR and DEC operators
  // are assembled per face, and nothing is NaN.
  for (int nFaces : {3, 5}) {
    auto [mesh, g] = makeGeneral(nonManifoldFan(nFaces));
    g->requireCotanLaplacian();
    g->requireCrouzeixRaviartLaplacian();
    g->requireCrouzeixRaviartConnectionLaplacian();
    g->requireVertexGalerkinMassMatrix();
    g->requireDECOperators();
    g->requireEdgeCotanWeights();
    for (const RealSparse* m :
         {&g->cotanLaplacian, &g->crouzeixRaviartLaplacian, &g->vertexGalerkinMassMatrix, &g->hodge1, &g->d0, &g->d1}) {
      EXPECT_TRUE(allFinite(*m));
    }
    EXPECT_TRUE(allFinite(g->crouzeixRaviartConnectionLaplacian));
    EXPECT_TRUE(exactlyHermitian(g->crouzeixRaviartConnectionLaplacian));
    Edge spine = mesh->connectingEdge(mesh->vertex(0), mesh->vertex(1));
    EXPECT_EQ(-g->cotanLaplacian.coeff(0, 1), g->edgeCotanWeights[spine]);
  }
}
