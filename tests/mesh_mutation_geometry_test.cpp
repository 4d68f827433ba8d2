// Quantities after edits: refreshQuantities() on an edited mesh (with dead elements, and after
// compress()) against a geometry built fresh from the edited mesh's faces and positions.
// Vertex and face numberings agree (dense, same order), so per-vertex and per-face values and the
// vertex operators compare entry by entry; edges are matched by their endpoints.

#include "geometrycentral/surface/manifold_surface_mesh.h"
#include "geometrycentral/surface/vertex_position_geometry.h"

#include "test_support.h"

#include <gtest/gtest.h>

#include <map>
#include <random>

using namespace geometrycentral;
using namespace geometrycentral::surface;

namespace {

// A seeded mix of splits (new vertex at the midpoint), flips and collapses (surviving vertex at
// the midpoint) on a closed triangle mesh.
void randomEdits(ManifoldSurfaceMesh& mesh, VertexPositionGeometry& geometry, int nEdits, unsigned seed) {
  std::mt19937 rng(seed);
  for (int k = 0; k < nEdits; k++) {
    std::uniform_int_distribution<size_t> pick(0, mesh.nEdgesCapacity() - 1);
    Edge e = mesh.edge(pick(rng));
    if (e.getIndex() >= mesh.edgeIndexSize() || e.isDead()) continue;
    Vector3 a = geometry.vertexPositions[e.firstVertex()], b = geometry.vertexPositions[e.secondVertex()];
    switch (rng() % 3) {
    case 0: {
      Halfedge h = mesh.splitEdgeTriangular(e);
      geometry.vertexPositions[h.vertex()] = (a + b) / 2;
      break;
    }
    case 1:
      mesh.flip(e);
      break;
    default: {
      Vertex v = mesh.collapseEdgeTriangular(e);
      if (v != Vertex()) geometry.vertexPositions[v] = (a + b) / 2;
    }
    }
  }
  mesh.validateConnectivity();
}

struct Fresh {
  std::unique_ptr<ManifoldSurfaceMesh> mesh;
  std::unique_ptr<VertexPositionGeometry> geometry;
};

Fresh freshFrom(ManifoldSurfaceMesh& mesh, VertexPositionGeometry& geometry) {
  Fresh out;
  out.mesh.reset(new ManifoldSurfaceMesh(mesh.getFaceVertexList()));
  VertexData<Vector3> positions(*out.mesh);
  size_t i = 0;
  for (Vertex v : mesh.vertices()) positions[i++] = geometry.vertexPositions[v];
  out.geometry.reset(new VertexPositionGeometry(*out.mesh, positions));
  return out;
}

double relativeError(double a, double b) { return std::abs(a - b) / std::max(1., std::max(std::abs(a), std::abs(b))); }

void expectSameQuantities(ManifoldSurfaceMesh& mesh, VertexPositionGeometry& g, Fresh& fresh) {
  VertexPositionGeometry& f = *fresh.geometry;
  for (VertexPositionGeometry* x : {&g, &f}) {
    x->requireVertexGaussianCurvatures();
    x->requireVertexDualAreas();
    x->requireFaceAreas();
    x->requireFaceNormals();
    x->requireEdgeLengths();
    x->requireEdgeCotanWeights();
    x->requireCotanLaplacian();
    x->requireVertexLumpedMassMatrix();
  }
  g.refreshQuantities();
  ASSERT_EQ(mesh.nVertices(), fresh.mesh->nVertices());
  ASSERT_EQ(mesh.nFaces(), fresh.mesh->nFaces());
  // Per vertex: the same dense order; sums around a vertex may run in another order.
  const Eigen::VectorXd K = g.vertexGaussianCurvatures.toVector(), Kf = f.vertexGaussianCurvatures.toVector();
  const Eigen::VectorXd A = g.vertexDualAreas.toVector(), Af = f.vertexDualAreas.toVector();
  for (Eigen::Index i = 0; i < K.size(); i++) {
    EXPECT_LT(relativeError(K[i], Kf[i]), 1e-12) << "K at vertex " << i;
    EXPECT_LT(relativeError(A[i], Af[i]), 1e-12) << "dual area at vertex " << i;
  }
  // Per face: same faces, same f.halfedge(), so bit for bit.
  const Eigen::VectorXd FA = g.faceAreas.toVector(), FAf = f.faceAreas.toVector();
  EXPECT_EQ(FA, FAf);
  // Per edge, matched by endpoints (dense vertex indices).
  VertexData<size_t> vi = mesh.getVertexIndices();
  std::map<std::pair<size_t, size_t>, double> freshLength, freshCotan;
  for (Edge e : fresh.mesh->edges()) {
    const std::pair<size_t, size_t> key = std::minmax(e.firstVertex().getIndex(), e.secondVertex().getIndex());
    freshLength[key] = f.edgeLengths[e];
    freshCotan[key] = f.edgeCotanWeights[e];
  }
  for (Edge e : mesh.edges()) {
    const std::pair<size_t, size_t> key = std::minmax(vi[e.firstVertex()], vi[e.secondVertex()]);
    ASSERT_EQ(freshLength.count(key), 1u);
    EXPECT_EQ(g.edgeLengths[e], freshLength[key]);
    EXPECT_LT(relativeError(g.edgeCotanWeights[e], freshCotan[key]), 1e-12);
  }
  EXPECT_LT(Eigen::MatrixXd(g.cotanLaplacian - f.cotanLaplacian).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT(Eigen::MatrixXd(g.vertexLumpedMassMatrix - f.vertexLumpedMassMatrix).cwiseAbs().maxCoeff(), 1e-14);
}

} // namespace

TEST(MeshMutationGeometry, RefreshAfterEditsEqualsFreshGeometry) {
  auto [mesh, geometry] = meshq_test::makeManifold(meshq_test::icosphere(2));
  geometry->requireVertexGaussianCurvatures(); // required before the edits: refresh must follow them
  randomEdits(*mesh, *geometry, 400, 11);
  ASSERT_FALSE(mesh->isCompressed());
  {
    Fresh fresh = freshFrom(*mesh, *geometry);
    expectSameQuantities(*mesh, *geometry, fresh);
  }
  // Gauss–Bonnet on the edited closed surface: Σ K = 2π χ.
  EXPECT_NEAR(geometry->vertexGaussianCurvatures.toVector().sum(), 2 * M_PI * mesh->eulerCharacteristic(), 1e-9);
  mesh->compress();
  geometry->refreshQuantities();
  Fresh fresh = freshFrom(*mesh, *geometry);
  expectSameQuantities(*mesh, *geometry, fresh);
}

TEST(MeshMutationGeometry, RefreshAfterMovingVertices) {
  auto [mesh, geometry] = meshq_test::makeManifold(meshq_test::icosphere(2));
  geometry->requireFaceAreas();
  geometry->requireCotanLaplacian();
  for (Vertex v : mesh->vertices()) geometry->inputVertexPositions[v] *= 2.;
  geometry->refreshQuantities();
  Fresh fresh = freshFrom(*mesh, *geometry);
  fresh.geometry->requireFaceAreas();
  fresh.geometry->requireCotanLaplacian();
  EXPECT_EQ(geometry->faceAreas.toVector(), fresh.geometry->faceAreas.toVector()); // same summation order
  EXPECT_LT(Eigen::MatrixXd(geometry->cotanLaplacian - fresh.geometry->cotanLaplacian).cwiseAbs().maxCoeff(), 1e-12);
}
