// Quantities that do not depend on the mesh's scale (normals, angles, scaled angles, dihedral
// angles, tangent frames, cotan weights) come out the same for a mesh of coordinates 1e-150 or
// 1e150 as at unit scale, although squared norms of edge vectors and of their cross products
// leave the range of doubles there; lengths, areas and principal curvatures scale as they should.
// At ordinary scales the scale-safe kernels give the bits of the plain formulas.

#include "extrinsic_test_helpers.h"

#include "geometrycentral/surface/vertex_position_geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>

using namespace geometrycentral;
using namespace geometrycentral::surface;
using namespace meshq_test;

namespace {

TestMesh scaled(TestMesh m, double s) {
  for (Vector3& p : m.positions) p *= s;
  return m;
}

double maxDifference(const Vector3& a, const Vector3& b) { return norm(a - b); }

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

// Every scale-free quantity of `m` at scale s against scale 1, to 1e-12; `inRange` (|s| within
// 1e±150) also the vertex frames and scaled angles (which go through the squared lengths of planar
// edge vectors) and the areas (which must be representable).
void expectScaleFree(const TestMesh& m, double s, bool manifold, bool inRange) {
  const double tolerance = 1e-12;
  const bool withVertexFrames = inRange;
  MeshAndGeometry unitMade = build(m, manifold), bigMade = build(scaled(m, s), manifold);
  VertexPositionGeometry& a = *unitMade.geometry;
  VertexPositionGeometry& b = *bigMade.geometry;
  SurfaceMesh& mesh = *bigMade.mesh;
  const std::string where = "scale " + std::to_string(s);
  for (VertexPositionGeometry* g : {&a, &b}) {
    g->requireFaceNormals();
    g->requireVertexNormals();
    g->requireCornerAngles();
    g->requireEdgeDihedralAngles();
    g->requireFaceTangentBasis();
    g->requireEdgeLengths();
    g->requireFaceAreas();
    if (withVertexFrames) {
      g->requireCornerScaledAngles();
      g->requireVertexTangentBasis();
    }
  }
  for (size_t f = 0; f < mesh.nFaces(); f++) {
    EXPECT_LT(maxDifference(a.faceNormals[f], b.faceNormals[f]), tolerance) << where << " face " << f;
    for (int k = 0; k < 2; k++) {
      EXPECT_LT(maxDifference(a.faceTangentBasis[f][k], b.faceTangentBasis[f][k]), tolerance) << where << " face " << f;
    }
    if (inRange) {
      EXPECT_NEAR(b.faceAreas[f] / s / s, a.faceAreas[f], tolerance * a.faceAreas[f]) << where << " face " << f;
    }
    // The immediate agrees with the cached value bit for bit at this scale too.
    const Vector3 immediate = b.faceNormal(mesh.face(f));
    for (int k = 0; k < 3; k++) EXPECT_TRUE(sameBits(immediate[k], b.faceNormals[f][k])) << where << " face " << f;
  }
  for (size_t v = 0; v < mesh.nVertices(); v++) {
    EXPECT_LT(maxDifference(a.vertexNormals[v], b.vertexNormals[v]), tolerance) << where << " vertex " << v;
    if (!withVertexFrames) continue;
    for (int k = 0; k < 2; k++) {
      EXPECT_LT(maxDifference(a.vertexTangentBasis[v][k], b.vertexTangentBasis[v][k]), tolerance)
          << where << " vertex " << v;
    }
  }
  const bool triangular = mesh.isTriangular();
  for (Corner c : mesh.corners()) {
    EXPECT_NEAR(a.cornerAngles[c.getIndex()], b.cornerAngles[c], tolerance) << where << " corner " << c;
    if (withVertexFrames) EXPECT_NEAR(a.cornerScaledAngles[c.getIndex()], b.cornerScaledAngles[c], tolerance) << where;
    if (triangular) EXPECT_TRUE(sameBits(b.cornerAngle(c), b.cornerAngles[c])) << where;
  }
  for (size_t e = 0; e < mesh.nEdges(); e++) {
    EXPECT_NEAR(a.edgeDihedralAngles[e], b.edgeDihedralAngles[e], tolerance) << where << " edge " << e;
    EXPECT_TRUE(sameBits(b.edgeDihedralAngle(mesh.edge(e)), b.edgeDihedralAngles[e])) << where << " edge " << e;
    EXPECT_NEAR(b.edgeLengths[e] / s, a.edgeLengths[e], tolerance * a.edgeLengths[e]) << where << " edge " << e;
    EXPECT_TRUE(sameBits(b.edgeLength(mesh.edge(e)), b.edgeLengths[e])) << where << " edge " << e;
  }
}

} // namespace

TEST(ExtremeScale, ScaleFreeQuantitiesOnTriangleMeshes) {
  for (double s : {1e-150, 1e150}) {
    for (bool manifold : {true, false}) {
      expectScaleFree(icosphere(2), s, manifold, true);
      expectScaleFree(torus(3., 1., 16, 10), s, manifold, true);
      expectScaleFree(cylinder(1., 2., 12, 4), s, manifold, true); // boundary
    }
  }
}

TEST(ExtremeScale, ScaleFreeQuantitiesOnPolygonMeshes) {
  for (double s : {1e-150, 1e150}) {
    for (bool manifold : {true, false}) {
      expectScaleFree(torus(3., 1., 12, 8, false), s, manifold, true);
      expectScaleFree(cubeQuads(), s, manifold, true);
    }
  }
}

// Further out, where even a single squared coordinate leaves the range (1e-160: its square is
// below the subnormals' precision; 1e200: it overflows), normals, angles, dihedral angles and
// face frames still hold. (Vertex frames go through |z|² of planar edge vectors: not here.)
TEST(ExtremeScale, NormalsAndAnglesBeyondTheSquaredRange) {
  for (double s : {1e-160, 1e-200, 1e200, 1e300}) {
    expectScaleFree(icosphere(2), s, true, false);
    expectScaleFree(torus(3., 1., 12, 8, false), s, false, false);
  }
}

// Cotan weights are ratios of the corner terms: scale-free too, and the immediate agrees.
TEST(ExtremeScale, CotanWeights) {
  auto [unitMesh, a] = makeManifold(torus(3., 1., 16, 10));
  a->requireHalfedgeCotanWeights();
  for (double s : {1e-150, 1e150, 1e-200, 1e200}) {
    auto [mesh, b] = makeManifold(scaled(torus(3., 1., 16, 10), s));
    b->requireHalfedgeCotanWeights();
    for (Halfedge h : mesh->halfedges()) {
      const double w = a->halfedgeCotanWeights[h.getIndex()];
      EXPECT_NEAR(b->halfedgeCotanWeights[h], w, 1e-12 * (1. + std::fabs(w))) << s;
      EXPECT_TRUE(sameBits(b->halfedgeCotanWeight(h), b->halfedgeCotanWeights[h]));
    }
  }
}

// Principal curvatures (dimension 1/length) follow the scale: κ(s·M) = κ(M)/s.
TEST(ExtremeScale, PrincipalCurvaturesScaleInversely) {
  auto [unitMesh, a] = makeManifold(ellipsoid(2, 1., 1.5, 2.));
  a->requireVertexMinPrincipalCurvatures();
  a->requireVertexMaxPrincipalCurvatures();
  for (double s : {1e-150, 1e150}) {
    auto [mesh, b] = makeManifold(scaled(ellipsoid(2, 1., 1.5, 2.), s));
    b->requireVertexMinPrincipalCurvatures();
    b->requireVertexMaxPrincipalCurvatures();
    for (size_t v = 0; v < mesh->nVertices(); v++) {
      // The discriminant (H/A)² − K/A cancels near umbilics, so a relative 1e-16 change of the
      // positions (rounding when scaling) moves κ by more than that there.
      const double scale =
          std::fabs(a->vertexMaxPrincipalCurvatures[v]) + std::fabs(a->vertexMinPrincipalCurvatures[v]);
      EXPECT_NEAR(b->vertexMinPrincipalCurvatures[v] * s, a->vertexMinPrincipalCurvatures[v], 1e-9 * scale) << s;
      EXPECT_NEAR(b->vertexMaxPrincipalCurvatures[v] * s, a->vertexMaxPrincipalCurvatures[v], 1e-9 * scale) << s;
    }
  }
}

// At ordinary scales the kernels give the plain formulas' bits (the rescaled path only runs where
// a squared norm leaves the normal range): unit(cross), |p − q|, ½|cross|, ½ u·v / |u × v|.
TEST(ExtremeScale, OrdinaryScalesKeepThePlainFormulasBits) {
  auto check = [](const TestMesh& m) {
    auto [mesh, g] = makeManifold(m);
    g->requireFaceNormals();
    g->requireEdgeLengths();
    g->requireFaceAreas();
    g->requireHalfedgeCotanWeights();
    for (Face f : mesh->faces()) {
      const Halfedge h = f.halfedge();
      const Vector3 p0 = g->vertexPositions[h.tailVertex()], p1 = g->vertexPositions[h.tipVertex()],
                    p2 = g->vertexPositions[h.next().tipVertex()];
      Vector3 sum = Vector3::zero(); // the face normal's sum over corners (0 + −0 = +0 included)
      sum += cross(p1 - p0, p2 - p0);
      const Vector3 n = unit(sum);
      for (int k = 0; k < 3; k++) EXPECT_TRUE(sameBits(g->faceNormals[f][k], n[k]));
      EXPECT_TRUE(sameBits(g->faceAreas[f], 0.5 * norm(cross(p1 - p0, p2 - p0))));
    }
    for (Edge e : mesh->edges()) {
      const Halfedge h = e.halfedge();
      const Vector3 d = g->vertexPositions[h.tipVertex()] - g->vertexPositions[h.tailVertex()];
      EXPECT_TRUE(sameBits(g->edgeLengths[e], norm(d)));
    }
    for (Halfedge h : mesh->interiorHalfedges()) {
      const Vector3 u = g->vertexPositions[h.tailVertex()] - g->vertexPositions[h.next().tipVertex()];
      const Vector3 v = g->vertexPositions[h.tipVertex()] - g->vertexPositions[h.next().tipVertex()];
      EXPECT_TRUE(sameBits(g->halfedgeCotanWeights[h], 0.5 * dot(u, v) / norm(cross(u, v))));
    }
  };
  check(icosphere(3));
  check(torus(3., 1., 40, 20));
  check(scaled(ellipsoid(2, 1., 1.5, 2.), 1e-30));
  check(scaled(ellipsoid(2, 1., 1.5, 2.), 1e30));
}
