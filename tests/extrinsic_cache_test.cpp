// Cache behaviour of the extrinsic and embedded quantities, and independence of the results from
// the number of threads.

#include "extrinsic_test_helpers.h"

#include "geometrycentral/utilities/parallel.h"

#include <gtest/gtest.h>

#include <cstring>

using namespace geometrycentral;
using namespace geometrycentral::surface;
using namespace meshq_test;

namespace {

template <typename E, typename T>
bool bitwiseEqual(const MeshData<E, T>& a, const MeshData<E, T>& b) {
  return a.size() == b.size() && std::memcmp(a.raw().data(), b.raw().data(), a.size() * sizeof(T)) == 0;
}

} // namespace

TEST(ExtrinsicCache, DependenciesAreComputedOnDemandAndPurgedWhenUnrequired) {
  MeshAndGeometry s = build(torus(3., 1., 24, 12), true);
  VertexPositionGeometry& g = *s.geometry;
  g.requireVertexMeanCurvatures();
  // The dihedral angles and edge lengths were computed for it, without being required.
  EXPECT_EQ(g.edgeDihedralAngles.size(), s.mesh->nEdges());
  EXPECT_EQ(g.faceNormals.size(), s.mesh->nFaces());
  g.purgeQuantities();
  EXPECT_EQ(g.edgeDihedralAngles.size(), 0u);
  EXPECT_EQ(g.faceNormals.size(), 0u);
  EXPECT_EQ(g.vertexMeanCurvatures.size(), s.mesh->nVertices());
  // The input positions are never purged.
  EXPECT_EQ(g.vertexPositions.size(), s.mesh->nVertices());
  g.unrequireVertexMeanCurvatures();
  g.purgeQuantities();
  EXPECT_EQ(g.vertexMeanCurvatures.size(), 0u);
  EXPECT_EQ(g.vertexPositions.size(), s.mesh->nVertices());
  EXPECT_THROW(g.unrequireVertexMeanCurvatures(), std::logic_error);
}

TEST(ExtrinsicCache, RefreshFollowsMovedVerticesThroughTheWholeChain) {
  MeshAndGeometry s = build(icosphere(2), true);
  VertexPositionGeometry& g = *s.geometry;
  g.requireVertexTangentBasis();
  g.requireVertexPrincipalCurvatureDirections();
  g.requireVertexDualMeanCurvatureNormals();
  // Reflecting through the plane x = 0 flips the orientation: normals flip their x, and so on.
  for (Vertex v : s.mesh->vertices()) g.inputVertexPositions[v].x *= -1.;
  g.refreshQuantities();
  MeshAndGeometry fresh = build(icosphere(2), true);
  for (Vertex v : fresh.mesh->vertices()) fresh.geometry->inputVertexPositions[v].x *= -1.;
  VertexPositionGeometry& f = *fresh.geometry;
  f.requireVertexTangentBasis();
  f.requireVertexPrincipalCurvatureDirections();
  f.requireVertexDualMeanCurvatureNormals();
  EXPECT_TRUE(bitwiseEqual(g.vertexTangentBasis, f.vertexTangentBasis));
  EXPECT_TRUE(bitwiseEqual(g.vertexPrincipalCurvatureDirections, f.vertexPrincipalCurvatureDirections));
  EXPECT_TRUE(bitwiseEqual(g.vertexDualMeanCurvatureNormals, f.vertexDualMeanCurvatureNormals));
}

TEST(ExtrinsicCache, CopiesAreIndependent) {
  MeshAndGeometry s = build(icosphere(1), true);
  std::unique_ptr<VertexPositionGeometry> copy = s.geometry->copy();
  s.geometry->requireFaceNormals();
  copy->inputVertexPositions[0] = Vector3{5., 0., 0.};
  copy->requireFaceNormals();
  EXPECT_NE(copy->faceNormals[s.mesh->vertex(0).halfedge().face()],
            s.geometry->faceNormals[s.mesh->vertex(0).halfedge().face()]);
}

TEST(ExtrinsicKernels, ResultsDoNotDependOnTheThreadCount) {
  for (bool manifold : {false, true}) {
    std::vector<std::unique_ptr<MeshAndGeometry>> runs;
    for (int threads : {1, 2, 3}) {
      setNumThreads(threads);
      runs.emplace_back(new MeshAndGeometry(build(torus(3., 1., 60, 30), manifold)));
      VertexPositionGeometry& g = *runs.back()->geometry;
      g.requireVertexMeanCurvatures();
      g.requireVertexMaxPrincipalCurvatures();
      g.requireVertexNormals();
      g.requireVertexTangentBasis();
      g.requireFaceTangentBasis();
      g.requireVertexPrincipalCurvatureDirections();
      g.requireFacePrincipalCurvatureDirections();
      g.requireVertexDualMeanCurvatureNormals();
      g.requireEdgeCotanWeights();
      g.requireHalfedgeCotanWeights();
      g.requireCornerAngles();
      g.requireFaceAreas();
    }
    setNumThreads(0);
    VertexPositionGeometry& a = *runs[0]->geometry;
    for (size_t i = 1; i < runs.size(); i++) {
      VertexPositionGeometry& b = *runs[i]->geometry;
      EXPECT_TRUE(bitwiseEqual(a.vertexMeanCurvatures, b.vertexMeanCurvatures));
      EXPECT_TRUE(bitwiseEqual(a.vertexMaxPrincipalCurvatures, b.vertexMaxPrincipalCurvatures));
      EXPECT_TRUE(bitwiseEqual(a.vertexNormals, b.vertexNormals));
      EXPECT_TRUE(bitwiseEqual(a.vertexTangentBasis, b.vertexTangentBasis));
      EXPECT_TRUE(bitwiseEqual(a.faceTangentBasis, b.faceTangentBasis));
      EXPECT_TRUE(bitwiseEqual(a.vertexPrincipalCurvatureDirections, b.vertexPrincipalCurvatureDirections));
      EXPECT_TRUE(bitwiseEqual(a.facePrincipalCurvatureDirections, b.facePrincipalCurvatureDirections));
      EXPECT_TRUE(bitwiseEqual(a.vertexDualMeanCurvatureNormals, b.vertexDualMeanCurvatureNormals));
      EXPECT_TRUE(bitwiseEqual(a.edgeCotanWeights, b.edgeCotanWeights));
      EXPECT_TRUE(bitwiseEqual(a.halfedgeCotanWeights, b.halfedgeCotanWeights));
      EXPECT_TRUE(bitwiseEqual(a.cornerAngles, b.cornerAngles));
      EXPECT_TRUE(bitwiseEqual(a.faceAreas, b.faceAreas));
    }
  }
}
