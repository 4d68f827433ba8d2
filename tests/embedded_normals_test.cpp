// Face and vertex normals, dihedral angles, tangent bases and mean-curvature normals.

#include "extrinsic_test_helpers.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace geometrycentral;
using namespace geometrycentral::surface;
using namespace meshq_test;

namespace {

Vector3 centroid(const TestMesh& m) {
  Vector3 c = Vector3::zero();
  for (const Vector3& p : m.positions) c += p;
  return c / double(m.positions.size());
}

// Σ over corners of (p_{i+1} − p_i) × (p_{i+2} − p_i), the face-normal formula written out.
Vector3 cornerCrossSum(const std::vector<Vector3>& p) {
  Vector3 s = Vector3::zero();
  size_t d = p.size();
  for (size_t i = 0; i < d; i++) s += cross(p[(i + 1) % d] - p[i], p[(i + 2) % d] - p[i]);
  return s;
}

void expectOrthonormalRightHanded(const std::array<Vector3, 2>& basis, const Vector3& normal, double tol) {
  EXPECT_NEAR(basis[0].norm(), 1., tol);
  EXPECT_NEAR(basis[1].norm(), 1., tol);
  EXPECT_NEAR(dot(basis[0], basis[1]), 0., tol);
  EXPECT_NEAR(dot(basis[0], normal), 0., tol);
  EXPECT_NEAR((cross(basis[0], basis[1]) - normal).norm(), 0., tol);
}

} // namespace

// ---- Face normals

TEST(ExtrinsicFaceNormals, FaceAndVertexNormalsAreUnitAndOutwardOnClosedConvexMeshes) {
  for (const TestMesh& m : {tetrahedron(), cubeQuads(), octahedron(), icosphere(2), uvSphere(6, 9),
                            ellipsoid(2, 1., 2., 0.5)}) {
    for (bool manifold : {false, true}) {
      MeshAndGeometry s = build(m, manifold);
      s.geometry->requireFaceNormals();
      s.geometry->requireVertexNormals();
      Vector3 c = centroid(m);
      for (Face f : s.mesh->faces()) {
        Vector3 n = s.geometry->faceNormals[f];
        EXPECT_NEAR(n.norm(), 1., 1e-14);
        Vector3 p = s.geometry->inputVertexPositions[f.halfedge().vertex()];
        EXPECT_GT(dot(n, p - c), 0.);
      }
      for (Vertex v : s.mesh->vertices()) {
        Vector3 n = s.geometry->vertexNormals[v];
        EXPECT_NEAR(n.norm(), 1., 1e-14);
        EXPECT_GT(dot(n, s.geometry->inputVertexPositions[v] - c), 0.);
      }
    }
  }
}

TEST(ExtrinsicFaceNormals, CubeNormalsAreTheAxes) {
  MeshAndGeometry c = build(cubeQuads(), true);
  c.geometry->requireFaceNormals();
  for (Face f : c.mesh->faces()) {
    Vector3 n = c.geometry->faceNormals[f];
    double largest = std::max({std::fabs(n.x), std::fabs(n.y), std::fabs(n.z)});
    EXPECT_EQ(largest, 1.);
    EXPECT_EQ(std::fabs(n.x) + std::fabs(n.y) + std::fabs(n.z), 1.);
  }
}

TEST(ExtrinsicFaceNormals, PolygonsUseTheSumOfCornerCrossProducts) {
  // A non-planar quad and pentagon: the normal is unit(Σ corner cross products); for the quad that
  // sum is 4× the vector area ½Σ p_i × p_{i+1}, for the pentagon it is not parallel to it.
  TestMesh m;
  m.positions = {{0, 0, 0}, {2, 0, 0.3}, {2, 1, -0.2}, {0, 1, 0.4}, {3, 2, 0.5}, {1, 3, -0.6}, {-1, 2, 0.1}};
  m.polygons = {{0, 1, 2, 3}, {3, 2, 4, 5, 6}};
  MeshAndGeometry s = build(m, true);
  s.geometry->requireFaceNormals();
  for (Face f : s.mesh->faces()) {
    std::vector<Vector3> p;
    Vector3 vectorArea = Vector3::zero();
    for (Vertex v : f.adjacentVertices()) p.push_back(s.geometry->inputVertexPositions[v]);
    for (size_t i = 0; i < p.size(); i++) vectorArea += 0.5 * cross(p[i], p[(i + 1) % p.size()]);
    Vector3 expected = unit(cornerCrossSum(p));
    EXPECT_NEAR((s.geometry->faceNormals[f] - expected).norm(), 0., 1e-15);
    if (p.size() == 4) {
      EXPECT_NEAR((cornerCrossSum(p) - 4. * vectorArea).norm(), 0., 1e-14);
    } else {
      EXPECT_GT(cross(expected, unit(vectorArea)).norm(), 1e-3);
    }
  }
}

// ---- Vertex normals

TEST(ExtrinsicVertexNormals, AngleWeightedAndRadialOnSpheres) {
  std::vector<double> errors;
  for (int level = 1; level <= 5; level++) {
    MeshAndGeometry s = build(icosphere(level, 3.), true);
    s.geometry->requireVertexNormals();
    double err = 0.;
    for (Vertex v : s.mesh->vertices()) {
      Vector3 n = s.geometry->vertexNormals[v];
      EXPECT_NEAR(n.norm(), 1., 1e-14);
      err = std::max(err, (n - unit(s.geometry->inputVertexPositions[v])).norm());
    }
    errors.push_back(err);
  }
  // The icosahedron (level 1 here is its first subdivision) is symmetric enough for exact normals
  // (3e-16); after that the worst deviation from radial is 1.0e-2, 5.2e-3, 2.6e-3, 1.3e-3: first
  // order (rate 1.0), set by the irregular vertices.
  EXPECT_LT(errors[0], 1e-14);
  for (size_t i = 2; i < errors.size(); i++) EXPECT_GT(observedOrder(errors[i - 1], errors[i]), 0.95);
}

TEST(ExtrinsicVertexNormals, CubeCornersPointAlongTheDiagonal) {
  for (bool manifold : {false, true}) {
    MeshAndGeometry c = build(cubeQuads(), manifold);
    c.geometry->requireVertexNormals();
    for (Vertex v : c.mesh->vertices()) {
      Vector3 outward = unit(c.geometry->inputVertexPositions[v] - Vector3::constant(0.5));
      EXPECT_NEAR((c.geometry->vertexNormals[v] - outward).norm(), 0., 1e-15);
    }
  }
}

TEST(ExtrinsicVertexNormals, WeightsAreTheCornerAngles) {
  // Two faces at vertex 0 with corner angles π/2 (in z = 0) and π/4 (in x = 0, facing −x after
  // orientation): N = unit(π/2 · n1 + π/4 · n2).
  TestMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 1, 1}};
  m.polygons = {{0, 1, 2}, {0, 2, 3}};
  MeshAndGeometry s = build(m, true);
  s.geometry->requireVertexNormals();
  s.geometry->requireFaceNormals();
  Vector3 n1 = s.geometry->faceNormals[0], n2 = s.geometry->faceNormals[1];
  Vector3 expected = unit(PI / 2. * n1 + PI / 4. * n2);
  EXPECT_NEAR((s.geometry->vertexNormals[0] - expected).norm(), 0., 1e-15);
}

// ---- Dihedral angles

TEST(ExtrinsicDihedralAngles, ConvexEdgesArePositiveWithTheExactTurningAngle) {
  struct Case {
    TestMesh mesh;
    double beta;
  };
  // β = π − interior dihedral angle: tetrahedron π − acos(1/3), octahedron π − acos(−1/3), cube π/2.
  for (const Case& c : {Case{tetrahedron(), PI - std::acos(1. / 3.)}, Case{octahedron(), PI - std::acos(-1. / 3.)},
                        Case{cubeQuads(), PI / 2.}}) {
    for (bool manifold : {false, true}) {
      MeshAndGeometry s = build(c.mesh, manifold);
      s.geometry->requireEdgeDihedralAngles();
      for (Edge e : s.mesh->edges()) EXPECT_NEAR(s.geometry->edgeDihedralAngles[e], c.beta, 1e-14);
    }
  }
}

TEST(ExtrinsicDihedralAngles, ConcaveEdgesAreNegative) {
  // Two triangles hinged on the x-axis with upward normals: a valley (z = |y|, sign = 1) is concave,
  // β < 0; a ridge (z = −|y|, sign = −1) is convex, β > 0. The normals (0, ∓1, 1)/√2 meet at 90°.
  for (double sign : {1., -1.}) {
    TestMesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0.5, 1, sign}, {0.5, -1, sign}};
    m.polygons = {{0, 1, 2}, {1, 0, 3}};
    MeshAndGeometry s = build(m, true);
    s.geometry->requireEdgeDihedralAngles();
    Edge shared = s.mesh->connectingEdge(s.mesh->vertex(0), s.mesh->vertex(1));
    EXPECT_NEAR(s.geometry->edgeDihedralAngles[shared], -sign * PI / 2., 1e-15);
  }
}

TEST(ExtrinsicDihedralAngles, BoundaryAndNonManifoldEdgesAreZero) {
  MeshAndGeometry fan = build(nonManifoldFan(3), false);
  fan.geometry->requireEdgeDihedralAngles();
  for (Edge e : fan.mesh->edges()) EXPECT_EQ(fan.geometry->edgeDihedralAngles[e], 0.);
  for (bool manifold : {false, true}) {
    MeshAndGeometry c = build(cylinder(1., 1., 6, 2), manifold);
    c.geometry->requireEdgeDihedralAngles();
    for (Edge e : c.mesh->edges()) {
      if (e.isBoundary()) EXPECT_EQ(c.geometry->edgeDihedralAngles[e], 0.);
      else EXPECT_GE(c.geometry->edgeDihedralAngles[e], -1e-15);
    }
  }
}

// ---- Tangent bases

TEST(ExtrinsicTangentBases, FaceBasesAreOrthonormalAndMatchHalfedgeVectorsInFace) {
  for (const TestMesh& m : {icosphere(2), torus(2., 0.7, 12, 8), cylinder(1., 2., 8, 3), heightField(5, 5, nullptr)}) {
    for (bool manifold : {false, true}) {
      MeshAndGeometry s = build(m, manifold);
      VertexPositionGeometry& g = *s.geometry;
      g.requireFaceTangentBasis();
      g.requireFaceNormals();
      g.requireHalfedgeVectorsInFace();
      for (Face f : s.mesh->faces()) {
        const auto& b = g.faceTangentBasis[f];
        expectOrthonormalRightHanded(b, g.faceNormals[f], 1e-14);
        // A flat triangle's frame is an isometry: every side's 2D vector maps to its 3D vector.
        for (Halfedge h : f.adjacentHalfedges()) {
          Vector2 z = g.halfedgeVectorsInFace[h];
          Vector3 world = z.x * b[0] + z.y * b[1];
          EXPECT_NEAR((world - g.halfedgeVector(h)).norm(), 0., 1e-13);
        }
      }
    }
  }
}

TEST(ExtrinsicTangentBases, FaceBasesWorkOnPolygonsAlongTheFirstHalfedge) {
  for (bool manifold : {false, true}) {
    MeshAndGeometry c = build(cubeQuads(), manifold);
    c.geometry->requireFaceTangentBasis();
    c.geometry->requireFaceNormals();
    for (Face f : c.mesh->faces()) {
      const auto& b = c.geometry->faceTangentBasis[f];
      expectOrthonormalRightHanded(b, c.geometry->faceNormals[f], 1e-15);
      EXPECT_NEAR((b[0] - c.geometry->halfedgeVector(f.halfedge())).norm(), 0., 1e-15); // unit cube sides
    }
  }
}

TEST(ExtrinsicTangentBases, VertexBasesAreOrthonormalAndFollowTheVertexFrame) {
  for (const TestMesh& m : {icosphere(2), torus(2., 0.7, 12, 8), cylinder(1., 2., 8, 3), heightField(5, 5, nullptr),
                            annulus(0.5, 1., 12, 2)}) {
    MeshAndGeometry s = build(m, true);
    VertexPositionGeometry& g = *s.geometry;
    g.requireVertexTangentBasis();
    g.requireVertexNormals();
    g.requireHalfedgeVectorsInVertex();
    for (Vertex v : s.mesh->vertices()) {
      const auto& b = g.vertexTangentBasis[v];
      expectOrthonormalRightHanded(b, g.vertexNormals[v], 1e-14);
      // At a boundary vertex the angles are scaled to span π (docs/CONVENTIONS.md), so the frame is not close
      // to an isometry there and the edges disagree about X.
      if (v.isBoundary()) continue;
      // X ≈ the projection of v.halfedge(): on these meshes within 0.1 rad.
      Vector3 first = unit(g.halfedgeVector(v.halfedge()).removeComponent(g.vertexNormals[v]));
      EXPECT_GT(dot(b[0], first), std::cos(0.1));
      // And every outgoing halfedge, expressed in the frame, points near its projected direction.
      for (Halfedge h : v.outgoingHalfedges()) {
        Vector2 z = unit(g.halfedgeVectorsInVertex[h]);
        Vector3 world = z.x * b[0] + z.y * b[1];
        Vector3 actual = unit(g.halfedgeVector(h).removeComponent(g.vertexNormals[v]));
        EXPECT_GT(dot(world, actual), std::cos(0.2));
      }
    }
  }
}

TEST(ExtrinsicTangentBases, PlanarFramesAreExact) {
  // On a flat disk the vertex frames are isometric at interior vertices: the basis reproduces
  // every outgoing edge exactly.
  MeshAndGeometry s = build(planarGrid(4, 4), true);
  VertexPositionGeometry& g = *s.geometry;
  g.requireVertexTangentBasis();
  g.requireHalfedgeVectorsInVertex();
  for (Vertex v : s.mesh->vertices()) {
    if (v.isBoundary()) continue;
    const auto& b = g.vertexTangentBasis[v];
    EXPECT_NEAR((b[0] - unit(g.halfedgeVector(v.halfedge()))).norm(), 0., 1e-14);
    for (Halfedge h : v.outgoingHalfedges()) {
      Vector2 z = g.halfedgeVectorsInVertex[h];
      EXPECT_NEAR((z.x * b[0] + z.y * b[1] - g.halfedgeVector(h)).norm(), 0., 1e-14);
    }
  }
}

// docs/CONVENTIONS.md: on a general mesh the bases follow the manifold rule. On the same surface, both mesh
// kinds give the same world direction for every halfedge (frames may start at different
// halfedges at boundary vertices; the world directions do not depend on that).
TEST(ExtrinsicTangentBases, GeneralMeshesFollowTheManifoldRule) {
  for (const TestMesh& m : {icosphere(2), torus(2., 0.7, 12, 8), cylinder(1., 2., 8, 3), heightField(5, 5, nullptr),
                            annulus(0.5, 1., 12, 2)}) {
    MeshAndGeometry gm = build(m, false), mm = build(m, true);
    for (MeshAndGeometry* s : {&gm, &mm}) {
      s->geometry->requireVertexTangentBasis();
      s->geometry->requireFaceTangentBasis();
      s->geometry->requireHalfedgeVectorsInVertex();
    }
    for (Face f : gm.mesh->faces()) {
      for (int k = 0; k < 2; k++) {
        EXPECT_NEAR((gm.geometry->faceTangentBasis[f][k] - mm.geometry->faceTangentBasis[f.getIndex()][k]).norm(), 0.,
                    1e-15);
      }
    }
    auto worldDirection = [](VertexPositionGeometry& g, Halfedge h) {
      const auto& b = g.vertexTangentBasis[h.vertex()];
      Vector2 z = unit(g.halfedgeVectorsInVertex[h]);
      return z.x * b[0] + z.y * b[1];
    };
    for (Halfedge hg : gm.mesh->halfedges()) {
      Halfedge hm = mm.mesh->connectingEdge(mm.mesh->vertex(hg.tailVertex().getIndex()),
                                            mm.mesh->vertex(hg.tipVertex().getIndex()))
                        .halfedge();
      if (hm.vertex().getIndex() != hg.vertex().getIndex()) hm = hm.twin();
      EXPECT_NEAR((worldDirection(*gm.geometry, hg) - worldDirection(*mm.geometry, hm)).norm(), 0., 1e-12);
    }
  }
}

TEST(ExtrinsicTangentBases, GeneralMeshesUseTheNormalsBasisWhereTheVertexHasNoFrame) {
  // Vertices without one consistently oriented fan: the bowtie's shared vertex, the ends of the
  // fan's three-face edge, the hourglass apex, the corners of the tetrahedron's flipped face. The
  // intrinsic frame (and so the principal directions) is NaN there; the tangent basis is the
  // normal's buildTangentBasis(), and elsewhere it is unchanged (the manifold rule).
  struct Case {
    TestMesh mesh;
    std::vector<size_t> withoutFrame;
  };
  for (const Case& c : {Case{bowtie(), {0}}, Case{nonManifoldFan(3), {0, 1}}, Case{hourglass(), {0}},
                        Case{flippedFaceTet(), {0, 1, 3}}}) {
    MeshAndGeometry s = build(c.mesh, false);
    VertexPositionGeometry& g = *s.geometry;
    g.requireVertexTangentBasis();
    g.requireVertexPrincipalCurvatureDirections();
    g.requireVertexNormals();
    for (Vertex v : s.mesh->vertices()) {
      bool hasFrame = std::find(c.withoutFrame.begin(), c.withoutFrame.end(), v.getIndex()) == c.withoutFrame.end();
      EXPECT_EQ(g.vertexPrincipalCurvatureDirections[v].isDefined(), hasFrame) << v;
      ASSERT_TRUE(g.vertexNormals[v].isFinite()) << v;
      expectOrthonormalRightHanded(g.vertexTangentBasis[v], g.vertexNormals[v], 1e-14);
      if (!hasFrame) {
        std::array<Vector3, 2> expected = g.vertexNormals[v].buildTangentBasis();
        EXPECT_EQ(g.vertexTangentBasis[v][0], expected[0]) << v;
        EXPECT_EQ(g.vertexTangentBasis[v][1], expected[1]) << v;
      }
    }
  }
}

// ---- Mean-curvature normals

TEST(ExtrinsicMeanCurvatureNormals, SphereGivesOutwardHTimesDualArea) {
  const double r = 1.7;
  std::vector<double> errors;
  for (int n : {8, 16, 32, 64}) {
    MeshAndGeometry s = build(uvSphere(n, 2 * n, r), true);
    VertexPositionGeometry& g = *s.geometry;
    g.requireVertexDualMeanCurvatureNormals();
    g.requireVertexDualAreas();
    double meanErr = 0.;
    for (Vertex v : s.mesh->vertices()) {
      Vector3 expected = g.vertexDualAreas[v] / r * unit(g.inputVertexPositions[v]);
      Vector3 hn = g.vertexDualMeanCurvatureNormals[v];
      EXPECT_GT(dot(hn, g.inputVertexPositions[v]), 0.); // outward
      meanErr += (hn - expected).norm() / g.vertexDualAreas[v] * r;
    }
    errors.push_back(meanErr / s.mesh->nVertices());
  }
  // Observed mean relative errors 3.1e-2, 1.0e-2, 3.0e-3, 8.7e-4: rates 1.7, 1.7, 1.8.
  EXPECT_LT(errors.back(), 1e-3);
  for (size_t i = 1; i < errors.size(); i++) EXPECT_GT(observedOrder(errors[i - 1], errors[i]), 1.6);
}

TEST(ExtrinsicMeanCurvatureNormals, PairWithThePositionsToTheArea) {
  // Σ_v ⟨HN_v, p_v⟩ = ½ Pᵀ L P = the Dirichlet energy of the embedding = the area, exactly.
  for (const TestMesh& m : {icosphere(3, 1.7), torus(2., 0.7, 12, 8), heightField(6, 5, nullptr), mobiusStrip(12, 3)}) {
    MeshAndGeometry s = build(m, false);
    VertexPositionGeometry& g = *s.geometry;
    g.requireVertexDualMeanCurvatureNormals();
    g.requireFaceAreas();
    double pairing = 0., area = 0.;
    for (Vertex v : s.mesh->vertices()) pairing += dot(g.vertexDualMeanCurvatureNormals[v], g.inputVertexPositions[v]);
    for (Face f : s.mesh->faces()) area += g.faceAreas[f];
    EXPECT_NEAR(pairing, area, 1e-12 * area);
  }
}

TEST(ExtrinsicMeanCurvatureNormals, AreHalfTheCotanLaplacianOfPositionsAndSumToZero) {
  for (const TestMesh& m : {icosphere(2), torus(2., 0.7, 12, 8), cylinder(1., 2., 8, 3)}) {
    for (bool manifold : {false, true}) {
      MeshAndGeometry s = build(m, manifold);
      VertexPositionGeometry& g = *s.geometry;
      g.requireVertexDualMeanCurvatureNormals();
      g.requireCotanLaplacian();
      g.requireVertexIndices();
      Eigen::MatrixXd P(s.mesh->nVertices(), 3);
      for (Vertex v : s.mesh->vertices()) {
        Vector3 p = g.inputVertexPositions[v];
        P.row(g.vertexIndices[v]) << p.x, p.y, p.z;
      }
      Eigen::MatrixXd LP = 0.5 * (g.cotanLaplacian * P);
      Vector3 total = Vector3::zero();
      for (Vertex v : s.mesh->vertices()) {
        Vector3 hn = g.vertexDualMeanCurvatureNormals[v];
        size_t i = g.vertexIndices[v];
        EXPECT_NEAR((hn - Vector3{LP(i, 0), LP(i, 1), LP(i, 2)}).norm(), 0., 1e-12);
        total += hn;
      }
      // Area does not change under translation, so the area gradients sum to zero.
      EXPECT_NEAR(total.norm(), 0., 1e-12);
    }
  }
}

TEST(ExtrinsicMeanCurvatureNormals, ThrowOnPolygonsNamingTheQuantity) {
  MeshAndGeometry c = build(cubeQuads(), true);
  try {
    c.geometry->requireVertexDualMeanCurvatureNormals();
    FAIL() << "expected a throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("vertexDualMeanCurvatureNormals: faces must be triangular (face 0"),
              std::string::npos)
        << e.what();
  }
}
