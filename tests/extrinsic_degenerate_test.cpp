// Degenerate input: zero-area and needle triangles, slivers, vertices whose faces all vanish,
// non-manifold and non-orientable meshes, several components, an empty mesh. Nothing may crash,
// and NaN / inf appear only where the definitions put them: the normal (and so the tangent basis)
// of a face without area, cotan weights of such a face, pointwise curvatures where A* = 0, and
// tangent-space quantities at vertices without a frame (general meshes).

#include "extrinsic_test_helpers.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace geometrycentral;
using namespace geometrycentral::surface;
using namespace meshq_test;

namespace {

// Requires every extrinsic/embedded quantity that the mesh's face degrees allow.
void requireEverything(VertexPositionGeometry& g) {
  g.requireEdgeLengths();
  g.requireFaceAreas();
  g.requireCornerAngles();
  g.requireEdgeDihedralAngles();
  g.requireVertexMeanCurvatures();
  g.requireVertexMinPrincipalCurvatures();
  g.requireVertexMaxPrincipalCurvatures();
  g.requireFaceNormals();
  g.requireVertexNormals();
  g.requireFaceTangentBasis();
  g.requireVertexTangentBasis();
  g.requireVertexPrincipalCurvatureDirections();
  if (g.mesh.isTriangular()) {
    g.requireHalfedgeCotanWeights();
    g.requireEdgeCotanWeights();
    g.requireFacePrincipalCurvatureDirections();
    g.requireVertexDualMeanCurvatureNormals();
  }
}

// A triangle strip over 0—1—2 with apex 3, closed below by the collinear triangle (0, 2, 1).
TestMesh stripWithCollinearTriangle() {
  TestMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {1, 1, 0.5}};
  m.polygons = {{0, 1, 3}, {1, 2, 3}, {0, 2, 1}};
  return m;
}

} // namespace

TEST(ExtrinsicDegenerate, ZeroAreaTriangleOnlySpoilsItsOwnNormal) {
  for (bool manifold : {false, true}) {
    MeshAndGeometry s = build(stripWithCollinearTriangle(), manifold);
    VertexPositionGeometry& g = *s.geometry;
    requireEverything(g);
    Face flat = s.mesh->face(2);
    EXPECT_EQ(g.faceAreas[flat], 0.);
    EXPECT_FALSE(g.faceNormals[flat].isDefined());
    EXPECT_FALSE(g.faceTangentBasis[flat][0].isDefined());
    // Its angles are 0, 0 and π, exactly as the geometry says.
    for (Corner c : flat.adjacentCorners()) {
      double expected = c.vertex().getIndex() == 1 ? PI : 0.;
      EXPECT_NEAR(g.cornerAngles[c], expected, 1e-15);
    }
    // Its edges have no measurable dihedral angle (0); everything at the vertices stays finite.
    for (Edge e : flat.adjacentEdges()) EXPECT_EQ(g.edgeDihedralAngles[e], 0.);
    for (Vertex v : s.mesh->vertices()) {
      EXPECT_TRUE(std::isfinite(g.vertexMeanCurvatures[v])) << v;
      EXPECT_NEAR(g.vertexNormals[v].norm(), 1., 1e-15) << v;
      EXPECT_TRUE(g.vertexTangentBasis[v][0].isFinite()) << v;
      EXPECT_TRUE(g.vertexPrincipalCurvatureDirections[v].isFinite()) << v;
      EXPECT_TRUE(std::isfinite(g.vertexMinPrincipalCurvatures[v])) << v;
    }
    // Cotan weights of the flat face are ±inf (½ cot 0, ½ cot π), as the formula gives; the other
    // faces' weights are finite.
    for (Halfedge h : s.mesh->interiorHalfedges()) {
      if (h.face() == flat) EXPECT_FALSE(std::isfinite(g.halfedgeCotanWeights[h]));
      else EXPECT_TRUE(std::isfinite(g.halfedgeCotanWeights[h]));
    }
    // The normal of the apex vertex comes from the two real faces only.
    EXPECT_TRUE(g.vertexNormals[3].isFinite());
  }
}

TEST(ExtrinsicDegenerate, CoincidentVerticesGiveZeroLengthsAndFiniteAngles) {
  TestMesh m;
  m.positions = {{0, 0, 0}, {0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}};
  m.polygons = {{0, 1, 3}, {1, 2, 3}};
  for (bool manifold : {false, true}) {
    MeshAndGeometry s = build(m, manifold);
    VertexPositionGeometry& g = *s.geometry;
    requireEverything(g);
    Edge needle = s.mesh->connectingEdge(s.mesh->vertex(0), s.mesh->vertex(1));
    EXPECT_EQ(g.edgeLengths[needle], 0.);
    EXPECT_EQ(g.faceAreas[0], 0.);
    EXPECT_FALSE(g.faceNormals[0].isDefined());
    for (Corner c : s.mesh->corners()) {
      EXPECT_GE(g.cornerAngles[c], 0.);
      EXPECT_LE(g.cornerAngles[c], PI);
    }
    EXPECT_EQ(g.edgeDihedralAngles[needle], 0.);
    for (Vertex v : s.mesh->vertices()) {
      EXPECT_TRUE(std::isfinite(g.vertexMeanCurvatures[v])) << v;
      // Vertex 0 lies on the vanished face only: it has no normal, and its angle sum is 0, so its
      // frame is undefined too (left to the frame's own NaN rules, not checked here).
      bool onlyDegenerate = v.getIndex() == 0;
      EXPECT_EQ(g.vertexNormals[v].isFinite(), !onlyDegenerate) << v;
      if (!onlyDegenerate) EXPECT_TRUE(g.vertexPrincipalCurvatureDirections[v].isFinite()) << v;
    }
    EXPECT_NO_THROW(g.edgeDihedralAngle(needle));
    EXPECT_EQ(g.faceArea(s.mesh->face(0)), 0.);
  }
}

TEST(ExtrinsicDegenerate, SliverAnglesAreAccurate) {
  // An isosceles sliver with apex angle π − 2ε: atan2 keeps the tiny base angles ε to full
  // relative accuracy (the acos of a dot product would lose about half the digits).
  for (double eps : {1e-4, 1e-8, 1e-12}) {
    TestMesh m;
    m.positions = {{-1, 0, 0}, {1, 0, 0}, {0, std::tan(eps), 0}};
    m.polygons = {{0, 1, 2}};
    MeshAndGeometry s = build(m, true);
    VertexPositionGeometry& g = *s.geometry;
    g.requireCornerAngles();
    for (Corner c : s.mesh->corners()) {
      double expected = c.vertex().getIndex() == 2 ? PI - 2. * eps : eps;
      EXPECT_NEAR(g.cornerAngles[c], expected, 4e-16 * expected) << eps;
    }
  }
}

TEST(ExtrinsicDegenerate, VerticesWithoutAreaGiveUndefinedPointwiseCurvature) {
  // A lone collinear triangle: A* = 0, H_v = 0 and K_v = 0 (boundary), so H = K = 0/0.
  TestMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {3, 0, 0}};
  m.polygons = {{0, 1, 2}};
  MeshAndGeometry s = build(m, true);
  VertexPositionGeometry& g = *s.geometry;
  requireEverything(g);
  for (Vertex v : s.mesh->vertices()) {
    EXPECT_EQ(g.vertexMeanCurvatures[v], 0.);
    EXPECT_TRUE(std::isnan(g.vertexMinPrincipalCurvatures[v]));
    EXPECT_TRUE(std::isnan(g.vertexMaxPrincipalCurvatures[v]));
    // No face has a normal, so neither has any vertex.
    EXPECT_FALSE(g.vertexNormals[v].isDefined());
  }
}

TEST(ExtrinsicDegenerate, NonManifoldAndNonOrientableMeshesComputeWithoutCrashing) {
  for (const TestMesh& m : {nonManifoldFan(5), bowtie(), hourglass(), flippedFaceTet(), mobiusStrip(12, 3),
                            twoComponents()}) {
    MeshAndGeometry s = build(m, false);
    VertexPositionGeometry& g = *s.geometry;
    requireEverything(g);
    for (Edge e : s.mesh->edges()) {
      EXPECT_TRUE(std::isfinite(g.edgeDihedralAngles[e]));
      if (!e.isManifold() || e.isBoundary()) EXPECT_EQ(g.edgeDihedralAngles[e], 0.);
    }
    for (Face f : s.mesh->faces()) EXPECT_NEAR(g.faceNormals[f].norm(), 1., 1e-15);
    for (Vertex v : s.mesh->vertices()) {
      EXPECT_TRUE(std::isfinite(g.vertexMeanCurvatures[v]));
      EXPECT_TRUE(g.vertexDualMeanCurvatureNormals[v].isFinite());
      // Where the vertex has a frame the intrinsic tangent quantities are finite, elsewhere NaN;
      // the tangent basis is finite everywhere (built from the normal where there is no frame).
      bool frame = g.vertexPrincipalCurvatureDirections[v].isDefined();
      EXPECT_TRUE(g.vertexTangentBasis[v][0].isFinite() && g.vertexTangentBasis[v][1].isFinite());
      if (frame) EXPECT_TRUE(g.vertexPrincipalCurvatureDirections[v].isFinite());
    }
  }
}

TEST(ExtrinsicDegenerate, MoebiusStripFramesExistAwayFromTheSeam) {
  // The strip is a general mesh whose faces cannot all be oriented alike: the vertices on the
  // seam (where the listed orientations disagree) have no frame; the others do.
  MeshAndGeometry s = build(mobiusStrip(12, 3), false);
  VertexPositionGeometry& g = *s.geometry;
  g.requireVertexPrincipalCurvatureDirections();
  size_t withFrame = 0, without = 0;
  for (Vertex v : s.mesh->vertices()) (g.vertexPrincipalCurvatureDirections[v].isDefined() ? withFrame : without)++;
  EXPECT_GT(withFrame, 0u);
  EXPECT_GT(without, 0u);
}

TEST(ExtrinsicDegenerate, EmptyMeshGivesEmptyQuantities) {
  for (bool manifold : {false, true}) {
    MeshAndGeometry s = build(TestMesh{}, manifold);
    VertexPositionGeometry& g = *s.geometry;
    requireEverything(g);
    EXPECT_EQ(g.vertexMeanCurvatures.size(), 0u);
    EXPECT_EQ(g.faceNormals.size(), 0u);
  }
}

TEST(ExtrinsicDegenerate, IsolatedVerticesAreRejectedByTheMesh) {
  // Geometry never sees an isolated vertex: mesh construction refuses unreferenced vertices.
  EXPECT_THROW(SurfaceMesh(std::vector<std::vector<size_t>>{{0, 1, 3}}), std::runtime_error);
}
