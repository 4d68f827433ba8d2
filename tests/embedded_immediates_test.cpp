// VertexPositionGeometry's immediate (single-element) methods against the cached quantities, on
// triangle, polygon, boundary, non-manifold and non-orientable meshes.

#include "extrinsic_test_helpers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

using namespace geometrycentral;
using namespace geometrycentral::surface;
using namespace meshq_test;

namespace {

// Two triangles and two quads: mixed degrees.
TestMesh mixedDegrees() {
  TestMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0.1}, {1, 1, 0}, {0, 1, 0.2}, {2, 0.5, 0.3}, {2, 1.5, -0.1}, {0.5, 2, 0.4}};
  m.polygons = {{0, 1, 2}, {0, 2, 3}, {1, 4, 5, 2}, {3, 2, 5, 6}};
  return m;
}

std::vector<std::pair<std::string, TestMesh>> meshes() {
  return {{"icosphere", icosphere(2)},        {"cylinder", cylinder(1., 2., 8, 3)},
          {"torus quads", torus(3., 1., 8, 6, false)}, {"mixed degrees", mixedDegrees()},
          {"saddle", heightField(5, 5, [](double x, double y) { return x * x - y * y; })},
          {"moebius", mobiusStrip(10, 2)},   {"fan", nonManifoldFan(3)},
          {"bowtie", bowtie()},              {"flipped tet", flippedFaceTet()}};
}

bool allFacesTriangles(Vertex v) {
  for (Face f : v.adjacentFaces()) {
    if (!f.isTriangle()) return false;
  }
  return true;
}

// The message of the exception `call` throws, or "" if it does not throw.
std::string thrownMessage(const std::function<void()>& call) {
  try {
    call();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

template <typename Data>
double scaleOf(const Data& data) {
  double s = 0.;
  for (size_t i = 0; i < data.size(); i++) {
    if (std::isfinite(data[i])) s = std::max(s, std::fabs(data[i]));
  }
  return s;
}

} // namespace

TEST(ExtrinsicImmediates, EqualTheCachedQuantities) {
  for (const auto& named : meshes()) {
    for (bool manifold : {false, true}) {
      MeshAndGeometry s;
      try {
        s = build(named.second, manifold);
      } catch (const std::runtime_error&) {
        continue; // not a manifold mesh
      }
      SCOPED_TRACE(named.first + (manifold ? " (manifold)" : " (general)"));
      VertexPositionGeometry& g = *s.geometry;
      SurfaceMesh& mesh = *s.mesh;
      bool triangular = mesh.isTriangular();
      g.requireEdgeLengths();
      g.requireFaceAreas();
      g.requireCornerAngles();
      g.requireFaceNormals();
      g.requireEdgeDihedralAngles();
      g.requireVertexMeanCurvatures();
      g.requireVertexGaussianCurvatures();
      g.requireVertexDualAreas();
      g.requireVertexMinPrincipalCurvatures();
      g.requireVertexMaxPrincipalCurvatures();
      if (triangular) {
        g.requireHalfedgeCotanWeights();
        g.requireEdgeCotanWeights();
        g.requireVertexDualMeanCurvatureNormals();
      }

      // Same formula, same bits.
      for (Edge e : mesh.edges()) {
        EXPECT_EQ(g.edgeLength(e), g.edgeLengths[e]);
        EXPECT_EQ(g.edgeDihedralAngle(e), g.edgeDihedralAngles[e]);
        if (triangular) EXPECT_EQ(g.edgeCotanWeight(e), g.edgeCotanWeights[e]);
      }
      for (Face f : mesh.faces()) {
        EXPECT_EQ(g.faceNormal(f), g.faceNormals[f]);
        if (f.isTriangle()) EXPECT_EQ(g.faceArea(f), g.faceAreas[f]);
      }
      for (Corner c : mesh.corners()) {
        if (c.face().isTriangle()) EXPECT_EQ(g.cornerAngle(c), g.cornerAngles[c]);
      }
      for (Halfedge h : mesh.halfedges()) {
        EXPECT_EQ(g.halfedgeVector(h), g.inputVertexPositions[h.tipVertex()] - g.inputVertexPositions[h.tailVertex()]);
        if (triangular) EXPECT_EQ(g.halfedgeCotanWeight(h), g.halfedgeCotanWeights[h]);
      }

      // Sums taken in another order: equal to rounding.
      double hScale = scaleOf(g.vertexMeanCurvatures), kScale = scaleOf(g.vertexGaussianCurvatures);
      double aScale = scaleOf(g.vertexDualAreas);
      for (Vertex v : mesh.vertices()) {
        EXPECT_NEAR(g.vertexMeanCurvature(v), g.vertexMeanCurvatures[v], 1e-14 * hScale);
        if (v.isBoundary() || allFacesTriangles(v)) {
          EXPECT_NEAR(g.vertexGaussianCurvature(v), g.vertexGaussianCurvatures[v], 1e-14 * std::max(kScale, 1.));
        }
        if (!allFacesTriangles(v)) continue;
        EXPECT_NEAR(g.vertexDualArea(v), g.vertexDualAreas[v], 1e-15 * aScale);
        // √(H² − K) amplifies rounding when H² ≈ K, so κ is compared at 1e-6 relative.
        double kMin = g.vertexMinPrincipalCurvatures[v], kMax = g.vertexMaxPrincipalCurvatures[v];
        EXPECT_NEAR(g.vertexMinPrincipalCurvature(v), kMin, 1e-6 * std::max(1., std::fabs(kMin)));
        EXPECT_NEAR(g.vertexMaxPrincipalCurvature(v), kMax, 1e-6 * std::max(1., std::fabs(kMax)));
        if (triangular) {
          Vector3 cached = g.vertexDualMeanCurvatureNormals[v];
          EXPECT_NEAR((g.vertexDualMeanCurvatureNormal(v) - cached).norm(), 0., 1e-14 * std::max(1., cached.norm()));
        }
      }
    }
  }
}

TEST(ExtrinsicImmediates, TriangleOnlyMethodsThrowOnPolygonsNamingTheMethod) {
  for (bool manifold : {false, true}) {
    MeshAndGeometry s = build(mixedDegrees(), manifold);
    VertexPositionGeometry& g = *s.geometry;
    Face quad = s.mesh->face(2);
    EXPECT_EQ(thrownMessage([&] { g.faceArea(quad); }), "faceArea: faces must be triangular (face 2 has degree 4)");
    EXPECT_EQ(thrownMessage([&] { g.cornerAngle(quad.halfedge().corner()); }),
              "cornerAngle: faces must be triangular (face 2 has degree 4)");
    EXPECT_EQ(thrownMessage([&] { g.halfedgeCotanWeight(quad.halfedge()); }),
              "halfedgeCotanWeight: faces must be triangular (face 2 has degree 4)");
    EXPECT_EQ(thrownMessage([&] { g.edgeCotanWeight(quad.halfedge().edge()); }),
              "edgeCotanWeight: faces must be triangular (face 2 has degree 4)");
    Vertex v5 = s.mesh->vertex(5); // a boundary vertex of two quads
    EXPECT_NE(thrownMessage([&] { g.vertexDualArea(v5); }), "");
    EXPECT_NE(thrownMessage([&] { g.vertexMinPrincipalCurvature(v5); }), "");
    // The polygon-ready immediates work everywhere.
    EXPECT_NO_THROW(g.faceNormal(quad));
    EXPECT_NO_THROW(g.vertexMeanCurvature(v5));
    EXPECT_NO_THROW(g.edgeDihedralAngle(quad.halfedge().edge()));
    // K = 0 at boundary vertices is decided before the faces are looked at (as the reference).
    EXPECT_EQ(g.vertexGaussianCurvature(v5), 0.);
  }
}

TEST(ExtrinsicImmediates, SeeEditsWithoutARefresh) {
  MeshAndGeometry s = build(icosphere(1), true);
  VertexPositionGeometry& g = *s.geometry;
  g.requireFaceAreas();
  g.requireVertexMeanCurvatures();
  Vertex v = s.mesh->vertex(0);
  Face f = v.halfedge().face();
  double cachedArea = g.faceAreas[f], cachedH = g.vertexMeanCurvatures[v];
  g.inputVertexPositions[v] *= 1.5;
  EXPECT_EQ(g.faceAreas[f], cachedArea); // caches are stale until refreshQuantities()
  EXPECT_EQ(g.vertexMeanCurvatures[v], cachedH);
  EXPECT_NE(g.faceArea(f), cachedArea);
  EXPECT_NE(g.vertexMeanCurvature(v), cachedH);
  g.refreshQuantities();
  EXPECT_EQ(g.faceArea(f), g.faceAreas[f]);
  EXPECT_NEAR(g.vertexMeanCurvature(v), g.vertexMeanCurvatures[v], 1e-15);
}

// The reference's immediate vertexDualMeanCurvatureNormal walks v's outgoing halfedges, which on a
// general mesh skips a boundary edge that ends at v; meshq sums over the incident edges as the
// cached quantity does (docs/CONVENTIONS.md).
TEST(ExtrinsicImmediates, MeanCurvatureNormalCountsBoundaryEdgesOnGeneralMeshes) {
  MeshAndGeometry s = build(singleTriangle(), false);
  VertexPositionGeometry& g = *s.geometry;
  g.requireVertexDualMeanCurvatureNormals();
  for (Vertex v : s.mesh->vertices()) {
    EXPECT_NEAR((g.vertexDualMeanCurvatureNormal(v) - g.vertexDualMeanCurvatureNormals[v]).norm(), 0., 1e-16);
  }
  // Right angle at p0 = 0, 45° at p1 = (1, 0, 0) and p2 = (0, 1, 0): w_01 = w_02 = ½ cot 45° = ½,
  // w_12 = ½ cot 90° = 0. At vertex 1, whose edge from 0 points into it, HN = ½ · ½ (p1 − p0).
  EXPECT_NEAR((g.vertexDualMeanCurvatureNormal(s.mesh->vertex(1)) - Vector3{0.25, 0., 0.}).norm(), 0., 1e-16);
  EXPECT_NEAR((g.vertexDualMeanCurvatureNormal(s.mesh->vertex(0)) - Vector3{-0.25, -0.25, 0.}).norm(), 0., 1e-16);
}
