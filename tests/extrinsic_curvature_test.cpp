// Mean and principal curvatures and principal curvature directions on surfaces with known
// curvature: spheres, cylinders, planes, a saddle, a torus, the cube and the tetrahedron.

#include "extrinsic_test_helpers.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace geometrycentral;
using namespace geometrycentral::surface;
using namespace meshq_test;

namespace {

double saddleHeight(double x, double y) { return x * x - y * y; }

} // namespace

// ---- Mean curvature

TEST(ExtrinsicMeanCurvature, SphereGivesOneOverRadiusAndConverges) {
  const double r = 2.;
  // Pointwise H_v / A*_v at the regular (valence-6) vertices of a UV sphere, n × 2n.
  std::vector<double> errors;
  for (int n : {8, 16, 32, 64}) {
    MeshAndGeometry s = build(uvSphere(n, 2 * n, r), true);
    VertexPositionGeometry& g = *s.geometry;
    g.requireVertexMeanCurvatures();
    g.requireVertexDualAreas();
    double err = 0.;
    for (Vertex v : s.mesh->vertices()) {
      if (v.degree() != 6) continue;
      err = std::max(err, std::fabs(g.vertexMeanCurvatures[v] / g.vertexDualAreas[v] * r - 1.));
    }
    errors.push_back(err);
  }
  // Observed relative errors 3.5e-2, 1.3e-2, 3.5e-3, 9.0e-4: rates 1.5, 1.9, 2.0 (second order).
  EXPECT_LT(errors.back(), 1e-3);
  for (size_t i = 1; i < errors.size(); i++) EXPECT_GT(observedOrder(errors[i - 1], errors[i]), 1.4);

  // Icospheres: the mean Σ H_v / Σ A*_v converges at second order (observed 5.1e-2 … 2.0e-4,
  // rate 2.0). Pointwise, the 12 valence-5 vertices stay ≈ 15% off at every level: barycentric dual
  // cells do not match the Steiner cells of the edges there (a property of the estimator).
  std::vector<double> meanErrors;
  for (int level = 1; level <= 4; level++) {
    MeshAndGeometry s = build(icosphere(level, r), true);
    VertexPositionGeometry& g = *s.geometry;
    g.requireVertexMeanCurvatures();
    g.requireVertexDualAreas();
    double totalH = 0., totalA = 0.;
    for (Vertex v : s.mesh->vertices()) {
      totalH += g.vertexMeanCurvatures[v];
      totalA += g.vertexDualAreas[v];
      EXPECT_NEAR(g.vertexMeanCurvatures[v] / g.vertexDualAreas[v] * r, 1., 0.16);
    }
    meanErrors.push_back(std::fabs(totalH / totalA * r - 1.));
  }
  for (size_t i = 1; i < meanErrors.size(); i++) EXPECT_GT(observedOrder(meanErrors[i - 1], meanErrors[i]), 1.95);
}

TEST(ExtrinsicMeanCurvature, IntegratedValueIsPositiveOnConvexShapesAndScaleInvariant) {
  for (const TestMesh& m : {tetrahedron(), octahedron(), icosahedron(), cubeQuads(), icosphere(2)}) {
    MeshAndGeometry a = build(m, true);
    MeshAndGeometry b = build(transformed(m, 3., Vector3{1e5, -2e5, 3e5}), true);
    a.geometry->requireVertexMeanCurvatures();
    b.geometry->requireVertexMeanCurvatures();
    for (Vertex v : a.mesh->vertices()) {
      double h = a.geometry->vertexMeanCurvatures[v];
      EXPECT_GT(h, 0.);
      // Integrated H has units of length: scaling by 3 scales it by 3; rigid motions keep it.
      EXPECT_NEAR(b.geometry->vertexMeanCurvatures[v.getIndex()], 3. * h, 1e-9 * h);
    }
  }
}

TEST(ExtrinsicMeanCurvature, CubeCornersCarryThreeQuarterTurns) {
  // Each cube vertex has three edges of length 1 with dihedral π/2: H_v = ¼ · 3 · π/2 = 3π/8.
  for (bool manifold : {false, true}) {
    MeshAndGeometry c = build(cubeQuads(), manifold);
    c.geometry->requireVertexMeanCurvatures();
    for (Vertex v : c.mesh->vertices()) EXPECT_NEAR(c.geometry->vertexMeanCurvatures[v], 3. * PI / 8., 1e-14);
  }
}

TEST(ExtrinsicMeanCurvature, SignFlipsWithOrientation) {
  for (const TestMesh& m : {icosphere(2), torus(3., 1., 24, 12), heightField(6, 6, saddleHeight), cubeQuads()}) {
    MeshAndGeometry a = build(m, true);
    MeshAndGeometry b = build(reversedOrientation(m), true);
    a.geometry->requireVertexMeanCurvatures();
    b.geometry->requireVertexMeanCurvatures();
    a.geometry->requireEdgeDihedralAngles();
    b.geometry->requireEdgeDihedralAngles();
    for (Vertex v : a.mesh->vertices()) {
      EXPECT_NEAR(b.geometry->vertexMeanCurvatures[v.getIndex()], -a.geometry->vertexMeanCurvatures[v], 1e-14);
    }
    double sumA = 0., sumB = 0.;
    for (Edge e : a.mesh->edges()) sumA += a.geometry->edgeDihedralAngles[e];
    for (Edge e : b.mesh->edges()) sumB += b.geometry->edgeDihedralAngles[e];
    EXPECT_NEAR(sumB, -sumA, 1e-12 * std::fabs(sumA) + 1e-14);
  }
}

TEST(ExtrinsicMeanCurvature, PlaneIsFlat) {
  for (const TestMesh& m : {planarGrid(5, 4), planarQuadGrid(3, 3), annulus(0.5, 1., 16, 3)}) {
    for (bool manifold : {false, true}) {
      MeshAndGeometry p = build(m, manifold);
      p.geometry->requireVertexMeanCurvatures();
      p.geometry->requireEdgeDihedralAngles();
      for (Edge e : p.mesh->edges()) EXPECT_EQ(p.geometry->edgeDihedralAngles[e], 0.);
      for (Vertex v : p.mesh->vertices()) EXPECT_EQ(p.geometry->vertexMeanCurvatures[v], 0.);
    }
  }
}

// ---- Principal curvatures

TEST(ExtrinsicPrincipalCurvatures, SphereIsUmbilic) {
  const double r = 0.5;
  std::vector<double> errors;
  for (int n : {8, 16, 32, 64}) {
    MeshAndGeometry s = build(uvSphere(n, 2 * n, r), true);
    VertexPositionGeometry& g = *s.geometry;
    g.requireVertexMinPrincipalCurvatures();
    g.requireVertexMaxPrincipalCurvatures();
    double err = 0.;
    for (Vertex v : s.mesh->vertices()) {
      EXPECT_LE(g.vertexMinPrincipalCurvatures[v], g.vertexMaxPrincipalCurvatures[v]);
      if (v.degree() != 6) continue;
      err = std::max({err, std::fabs(g.vertexMinPrincipalCurvatures[v] * r - 1.),
                      std::fabs(g.vertexMaxPrincipalCurvatures[v] * r - 1.)});
    }
    errors.push_back(err);
  }
  // κ = H ∓ √(H² − K) mixes two estimators, and the square root turns their O(h²) disagreement
  // into an O(h) spread. Observed relative errors 0.20, 0.12, 0.059, 0.029: rates 0.7, 1.0, 1.0.
  EXPECT_LT(errors.back(), 0.03);
  for (size_t i = 1; i < errors.size(); i++) EXPECT_GT(observedOrder(errors[i - 1], errors[i]), 0.7);
}

TEST(ExtrinsicPrincipalCurvatures, CylinderIsExactForThePrism) {
  // The generated cylinder is a prism of nθ planar rectangles split by diagonals, so K = 0 at
  // interior vertices and only the vertical edges bend, by 2π/nθ each. With chord s = 2r sin(π/nθ):
  // H_v = ¼ · 2 · (2π/nθ) · dz, A*_v = s · dz, so κ_max = 2H = π / (nθ r sin(π/nθ)) → 1/r, κ_min = 0.
  const double r = 1.5;
  for (int nTheta : {8, 16, 32, 64}) {
    MeshAndGeometry c = build(cylinder(r, 2., nTheta, 4), true);
    VertexPositionGeometry& g = *c.geometry;
    g.requireVertexMinPrincipalCurvatures();
    g.requireVertexMaxPrincipalCurvatures();
    const double expectedMax = PI / (nTheta * r * std::sin(PI / nTheta));
    for (Vertex v : c.mesh->vertices()) {
      if (v.isBoundary()) {
        // K = 0 at boundary vertices, so one principal curvature is exactly H − |H| = 0.
        EXPECT_EQ(g.vertexMinPrincipalCurvatures[v], 0.);
        continue;
      }
      EXPECT_NEAR(g.vertexMaxPrincipalCurvatures[v], expectedMax, 1e-9);
      EXPECT_NEAR(g.vertexMinPrincipalCurvatures[v], 0., 1e-9);
    }
    if (nTheta == 64) EXPECT_NEAR(expectedMax, 1. / r, 1e-3 / r); // π/(n sin(π/n)) = 1 + O(n⁻²)
  }
}

TEST(ExtrinsicPrincipalCurvatures, PlaneIsZero) {
  MeshAndGeometry p = build(planarGrid(6, 6), true);
  p.geometry->requireVertexMinPrincipalCurvatures();
  p.geometry->requireVertexMaxPrincipalCurvatures();
  // K_v = 2π − Θ_v is 0 only up to rounding (~1e-15), and √(H² − K) turns that into
  // √(1e-15 / A*) ≈ 2e-7 here: the formula's conditioning, not an error of the kernels.
  for (Vertex v : p.mesh->vertices()) {
    EXPECT_NEAR(p.geometry->vertexMinPrincipalCurvatures[v], 0., 1e-6);
    EXPECT_NEAR(p.geometry->vertexMaxPrincipalCurvatures[v], 0., 1e-6);
  }
}

TEST(ExtrinsicPrincipalCurvatures, SaddleCentreIsHyperbolicWithZeroMeanCurvature) {
  // z = x² − y² at the origin: H = (f_xx + f_yy)/2 = 0, K = f_xx f_yy − f_xy² = −4, κ = ∓2.
  std::vector<double> errors;
  for (int n : {8, 16, 32, 64}) {
    MeshAndGeometry s = build(heightField(n, n, saddleHeight), true);
    VertexPositionGeometry& g = *s.geometry;
    g.requireVertexGaussianCurvatures();
    g.requireVertexMeanCurvatures();
    g.requireVertexDualAreas();
    g.requireVertexMinPrincipalCurvatures();
    g.requireVertexMaxPrincipalCurvatures();
    Vertex centre = s.mesh->vertex((n / 2) * (n + 1) + n / 2);
    ASSERT_NEAR(g.inputVertexPositions[centre].norm(), 0., 1e-15);
    double A = g.vertexDualAreas[centre];
    EXPECT_LT(g.vertexGaussianCurvatures[centre], 0.);
    EXPECT_NEAR(g.vertexMeanCurvatures[centre] / A, 0., 1e-12);
    errors.push_back(std::fabs(g.vertexGaussianCurvatures[centre] / A + 4.));
    EXPECT_NEAR(g.vertexMinPrincipalCurvatures[centre], -2., 0.1);
    EXPECT_NEAR(g.vertexMaxPrincipalCurvatures[centre], 2., 0.1);
  }
  // Observed K errors at the centre 0.12, 0.031, 0.0078, 0.0020: second order (rate 2.0).
  for (size_t i = 1; i < errors.size(); i++) EXPECT_GT(observedOrder(errors[i - 1], errors[i]), 1.8);
}

TEST(ExtrinsicPrincipalCurvatures, TorusMatchesTheAnalyticValues) {
  // Torus R = 3, r = 1 at tube angle v: κ_max = 1/r (the meridian), κ_min = cos v / (R + r cos v),
  // H = (R + 2r cos v) / (2r (R + r cos v)) ∈ [0.25, 0.625], K = κ_min κ_max ∈ [−0.5, 0.25].
  const double R = 3., r = 1.;
  std::vector<double> errors;
  for (int n : {16, 32, 64}) {
    MeshAndGeometry t = build(torus(R, r, 3 * n, n), true);
    VertexPositionGeometry& g = *t.geometry;
    g.requireVertexMeanCurvatures();
    g.requireVertexDualAreas();
    g.requireVertexMinPrincipalCurvatures();
    g.requireVertexMaxPrincipalCurvatures();
    g.requireVertexGaussianCurvatures();
    double err = 0.;
    for (Vertex v : t.mesh->vertices()) {
      // The analytic ranges, with room for the discretisation error at this resolution.
      double A = g.vertexDualAreas[v];
      EXPECT_GT(g.vertexMeanCurvatures[v] / A, 0.25 - 0.01);
      EXPECT_LT(g.vertexMeanCurvatures[v] / A, 0.625 + 0.01);
      EXPECT_GT(g.vertexGaussianCurvatures[v] / A, -0.5 - 0.02);
      EXPECT_LT(g.vertexGaussianCurvatures[v] / A, 0.25 + 0.02);
      Vector3 p = g.inputVertexPositions[v];
      double cosV = (std::hypot(p.x, p.y) - R) / r;
      double H = (R + 2. * r * cosV) / (2. * r * (R + r * cosV));
      double kMin = cosV / (R + r * cosV);
      err = std::max({err, std::fabs(g.vertexMeanCurvatures[v] / g.vertexDualAreas[v] - H),
                      std::fabs(g.vertexMinPrincipalCurvatures[v] - kMin),
                      std::fabs(g.vertexMaxPrincipalCurvatures[v] - 1. / r)});
    }
    errors.push_back(err);
  }
  // Observed max errors 1.2e-2, 3.0e-3, 7.4e-4 (κ_max the largest): second order (rate 2.0).
  EXPECT_LT(errors.back(), 1e-3);
  for (size_t i = 1; i < errors.size(); i++) EXPECT_GT(observedOrder(errors[i - 1], errors[i]), 1.9);
}

TEST(ExtrinsicPrincipalCurvatures, BoundaryVerticesHaveOneZeroCurvature) {
  MeshAndGeometry s = build(heightField(8, 8, saddleHeight), true);
  VertexPositionGeometry& g = *s.geometry;
  g.requireVertexMinPrincipalCurvatures();
  g.requireVertexMaxPrincipalCurvatures();
  for (Vertex v : s.mesh->vertices()) {
    if (!v.isBoundary()) continue;
    double kMin = g.vertexMinPrincipalCurvatures[v], kMax = g.vertexMaxPrincipalCurvatures[v];
    EXPECT_TRUE(kMin == 0. || kMax == 0.) << kMin << " " << kMax;
  }
}

// ---- Principal curvature directions

TEST(ExtrinsicPrincipalDirections, CylinderMaxDirectionIsCircumferential) {
  // On the prism only the vertical edges bend; they leave v in opposite directions, so
  // D = −¼ Σ ℓβ e^{2iφ} has arg D = 2φ_up + π: half of it is perpendicular to the axis in the
  // intrinsic frame (exactly: the prism is developable, so K = 0 and the frame is isometric).
  // |D| = ½ (κ_max − κ_min) A*.
  for (bool manifold : {false, true}) {
    MeshAndGeometry c = build(cylinder(1.5, 2., 16, 4), manifold);
    VertexPositionGeometry& g = *c.geometry;
    g.requireVertexPrincipalCurvatureDirections();
    g.requireHalfedgeVectorsInVertex();
    g.requireVertexTangentBasis();
    g.requireVertexMaxPrincipalCurvatures();
    g.requireVertexMinPrincipalCurvatures();
    g.requireVertexDualAreas();
    for (Vertex v : c.mesh->vertices()) {
      if (v.isBoundary()) continue;
      Vector2 d = g.vertexPrincipalCurvatureDirections[v];
      double halfAngle = d.arg() / 2.;
      for (Halfedge h : v.outgoingHalfedges()) {
        Vector3 edge = g.halfedgeVector(h);
        if (std::fabs(edge.x) + std::fabs(edge.y) > 1e-12) continue; // vertical edges only
        double relative = g.halfedgeVectorsInVertex[h].arg() - halfAngle;
        EXPECT_NEAR(std::fabs(std::sin(relative)), 1., 1e-12);
      }
      EXPECT_NEAR(d.norm(), 0.5 * (g.vertexMaxPrincipalCurvatures[v] - g.vertexMinPrincipalCurvatures[v]) *
                                g.vertexDualAreas[v],
                  1e-12);
      // In world coordinates the direction is horizontal (tangent to the circles) up to the frame's
      // projection error (observed |z| ≤ 4e-3 at this resolution).
      const auto& b = g.vertexTangentBasis[v];
      Vector3 world = std::cos(halfAngle) * b[0] + std::sin(halfAngle) * b[1];
      EXPECT_LT(std::fabs(world.z), 1e-2);
    }
  }
}

TEST(ExtrinsicPrincipalDirections, VanishOnUmbilicAndFlatSurfaces) {
  // A sphere is umbilic: |D| / A* → 0 (observed max 5.5e-3, 1.5e-3, 4.0e-4 at the regular vertices
  // of UV spheres n = 16, 32, 64: rates 1.8, 1.96); a plane has no bending at all.
  std::vector<double> errors;
  for (int n : {16, 32, 64}) {
    MeshAndGeometry s = build(uvSphere(n, 2 * n, 1.), true);
    VertexPositionGeometry& g = *s.geometry;
    g.requireVertexPrincipalCurvatureDirections();
    g.requireVertexDualAreas();
    double err = 0.;
    for (Vertex v : s.mesh->vertices()) {
      if (v.degree() == 6) err = std::max(err, g.vertexPrincipalCurvatureDirections[v].norm() / g.vertexDualAreas[v]);
    }
    errors.push_back(err);
  }
  for (size_t i = 1; i < errors.size(); i++) EXPECT_GT(observedOrder(errors[i - 1], errors[i]), 1.75);
  for (bool manifold : {false, true}) {
    MeshAndGeometry p = build(planarGrid(4, 4), manifold);
    p.geometry->requireVertexPrincipalCurvatureDirections();
    p.geometry->requireFacePrincipalCurvatureDirections();
    for (Vertex v : p.mesh->vertices()) EXPECT_EQ(p.geometry->vertexPrincipalCurvatureDirections[v], Vector2::zero());
    for (Face f : p.mesh->faces()) EXPECT_EQ(p.geometry->facePrincipalCurvatureDirections[f], Vector2::zero());
  }
}

TEST(ExtrinsicPrincipalDirections, TorusMaxDirectionFollowsTheMeridian) {
  // κ_max = 1/r along the meridian (the tube's circle) everywhere on the torus (observed: the
  // world direction is within 1e-3 of perpendicular to the parallels at 96 × 32).
  MeshAndGeometry t = build(torus(3., 1., 96, 32), true);
  VertexPositionGeometry& g = *t.geometry;
  g.requireVertexPrincipalCurvatureDirections();
  g.requireVertexTangentBasis();
  for (Vertex v : t.mesh->vertices()) {
    Vector3 p = g.inputVertexPositions[v];
    Vector3 around = unit(Vector3{-p.y, p.x, 0.}); // the parallel (the κ_min direction)
    double halfAngle = g.vertexPrincipalCurvatureDirections[v].arg() / 2.;
    const auto& b = g.vertexTangentBasis[v];
    Vector3 world = std::cos(halfAngle) * b[0] + std::sin(halfAngle) * b[1];
    EXPECT_LT(std::fabs(dot(world, around)), 5e-3);
  }
}

TEST(ExtrinsicPrincipalDirections, FaceDirectionsUseTheFaceFrames) {
  // D_f = −¼ Σ_{h ∈ f} β_e F_h² / ℓ_e; on the prism only the triangles' vertical sides bend.
  for (bool manifold : {false, true}) {
    MeshAndGeometry c = build(cylinder(1., 1., 12, 3), manifold);
    VertexPositionGeometry& g = *c.geometry;
    g.requireFacePrincipalCurvatureDirections();
    g.requireHalfedgeVectorsInFace();
    g.requireEdgeDihedralAngles();
    g.requireEdgeLengths();
    for (Face f : c.mesh->faces()) {
      Vector2 expected = Vector2::zero();
      for (Halfedge h : f.adjacentHalfedges()) {
        Vector2 z = g.halfedgeVectorsInFace[h];
        expected += -0.25 * g.edgeDihedralAngles[h.edge()] / g.edgeLengths[h.edge()] * (z * z);
      }
      EXPECT_NEAR((g.facePrincipalCurvatureDirections[f] - expected).norm(), 0., 1e-15);
    }
  }
  MeshAndGeometry cube = build(cubeQuads(), true);
  try {
    cube.geometry->requireFacePrincipalCurvatureDirections();
    FAIL() << "expected a throw";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "facePrincipalCurvatureDirections: faces must be triangular (face 0 has degree 4)");
  }
}

TEST(ExtrinsicPrincipalDirections, GeneralMeshesAgreeWithManifoldMeshes) {
  // docs/CONVENTIONS.md: computed on general meshes too. Expressed as a world direction through each mesh's
  // own vertex frame, the field is the same on both kinds of mesh.
  for (const TestMesh& m : {torus(3., 1., 24, 12), cylinder(1., 2., 10, 3), heightField(6, 6, saddleHeight)}) {
    MeshAndGeometry gm = build(m, false), mm = build(m, true);
    for (MeshAndGeometry* s : {&gm, &mm}) {
      s->geometry->requireVertexPrincipalCurvatureDirections();
      s->geometry->requireVertexTangentBasis();
    }
    auto world = [](VertexPositionGeometry& g, Vertex v) {
      // The 2-symmetric field as a 3D tensor-like vector: |D| · (direction doubled back).
      Vector2 d = g.vertexPrincipalCurvatureDirections[v];
      double a = d.arg() / 2.;
      const auto& b = g.vertexTangentBasis[v];
      Vector3 dir = std::cos(a) * b[0] + std::sin(a) * b[1];
      return std::make_pair(d.norm(), dir);
    };
    for (Vertex v : gm.mesh->vertices()) {
      auto a = world(*gm.geometry, v);
      auto b = world(*mm.geometry, mm.mesh->vertex(v.getIndex()));
      EXPECT_NEAR(a.first, b.first, 1e-13);
      if (a.first > 1e-12) EXPECT_NEAR(std::fabs(dot(a.second, b.second)), 1., 1e-12); // a line field: ± alike
    }
  }
}
