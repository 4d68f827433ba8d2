// Intrinsic quantities against closed-form values: regular solids and a right triangle exactly,
// planar meshes against their embedding, and pointwise Gaussian curvature K_v / A*_v on smooth
// surfaces, with the error's observed convergence rate under refinement.

#include "intrinsic_test_helpers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

using namespace geometrycentral;
using namespace geometrycentral::surface;
using namespace meshq_test;

namespace {

// The error of K_v / A*_v against an exact curvature, over the vertices `include` accepts:
// the maximum and the area-weighted mean, and the mesh size (mean edge length).
struct CurvatureError {
  double max = 0., mean = 0., meshSize = 0.;
};

CurvatureError pointwiseCurvatureError(const TestMesh& m, const std::function<double(const Vector3&)>& exactK,
                                       const std::function<bool(Vertex)>& include) {
  IntrinsicSurface<ManifoldSurfaceMesh> s = intrinsicManifold(m);
  EdgeLengthGeometry& g = *s.geometry;
  g.requireVertexGaussianCurvatures();
  g.requireVertexDualAreas();
  g.requireMeshLengthScale();
  CurvatureError error;
  double area = 0.;
  for (Vertex v : s.mesh->vertices()) {
    if (!include(v)) continue;
    double e = std::fabs(g.vertexGaussianCurvatures[v] / g.vertexDualAreas[v] - exactK(m.positions[v.getIndex()]));
    error.max = std::max(error.max, e);
    error.mean += e * g.vertexDualAreas[v];
    area += g.vertexDualAreas[v];
  }
  error.mean /= area;
  error.meshSize = g.meshLengthScale;
  return error;
}

// log(e_coarse / e_fine) / log(h_coarse / h_fine).
double observedRate(double coarseError, double fineError, double coarseSize, double fineSize) {
  return std::log(coarseError / fineError) / std::log(coarseSize / fineSize);
}

bool anyVertex(Vertex) { return true; }
bool interiorVertex(Vertex v) { return !v.isBoundary(); }

double saddle(double x, double y) { return x * x - y * y; }

// The direction angle of p_tip − p_tail in the xy-plane.
double planarDirection(const TestMesh& m, Halfedge h) {
  Vector3 d = m.positions[h.tipVertex().getIndex()] - m.positions[h.tailVertex().getIndex()];
  return std::atan2(d.y, d.x);
}

} // namespace

// The regular tetrahedron of test_support (edge 2√2): θ = π/3, Θ = π, K_v = π, A = 2√3 = A*,
// w_h = ½cot(π/3) = 1/(2√3), θ̃ = 2π/3, K_f = π, circumradius 2√2/√3.
TEST(IntrinsicAnalytic, RegularTetrahedron) {
  IntrinsicSurface<ManifoldSurfaceMesh> s = intrinsicManifold(tetrahedron());
  EdgeLengthGeometry& g = *s.geometry;
  g.requireFaceAreas();
  g.requireVertexDualAreas();
  g.requireCornerAngles();
  g.requireCornerScaledAngles();
  g.requireHalfedgeCotanWeights();
  g.requireEdgeCotanWeights();
  g.requireVertexGaussianCurvatures();
  g.requireFaceGaussianCurvatures();
  for (Face f : s.mesh->faces()) {
    EXPECT_NEAR(g.faceAreas[f], 2. * std::sqrt(3.), 1e-14);
    EXPECT_NEAR(g.faceGaussianCurvatures[f], PI, 1e-14);
    EXPECT_NEAR(g.faceCircumradius(f), 2. * std::sqrt(2.) / std::sqrt(3.), 1e-14);
  }
  for (Vertex v : s.mesh->vertices()) {
    EXPECT_NEAR(g.vertexDualAreas[v], 2. * std::sqrt(3.), 1e-14);
    EXPECT_NEAR(g.vertexGaussianCurvatures[v], PI, 1e-14);
  }
  for (Corner c : s.mesh->corners()) {
    EXPECT_NEAR(g.cornerAngles[c], PI / 3., 1e-15);
    EXPECT_NEAR(g.cornerScaledAngles[c], 2. * PI / 3., 1e-14);
  }
  for (Halfedge h : s.mesh->halfedges()) EXPECT_NEAR(g.halfedgeCotanWeights[h], 0.5 / std::sqrt(3.), 1e-15);
  for (Edge e : s.mesh->edges()) EXPECT_NEAR(g.edgeCotanWeights[e], 1. / std::sqrt(3.), 1e-15);
}

// The octahedron: Θ = 4π/3, K_v = 2π/3; θ̃ = π/2, K_f = π/2.
TEST(IntrinsicAnalytic, RegularOctahedron) {
  IntrinsicSurface<SurfaceMesh> s = intrinsicGeneral(octahedron());
  EdgeLengthGeometry& g = *s.geometry;
  g.requireVertexGaussianCurvatures();
  g.requireFaceGaussianCurvatures();
  for (Vertex v : s.mesh->vertices()) EXPECT_NEAR(g.vertexGaussianCurvatures[v], 2. * PI / 3., 1e-14);
  for (Face f : s.mesh->faces()) EXPECT_NEAR(g.faceGaussianCurvatures[f], PI / 2., 1e-14);
}

// The right triangle (0,0), (1,0), (0,1): angles π/2, π/4, π/4, area ½; the cotan weight of the
// hypotenuse is ½cot(π/2) = 0, of each leg ½cot(π/4) = ½. Every vertex has one corner, so every
// scaled angle is π, K_f = 2π and K_v = 0. The face frame: A = (0,0), B = (1,0), C = (0,1).
TEST(IntrinsicAnalytic, RightTriangle) {
  IntrinsicSurface<ManifoldSurfaceMesh> s = intrinsicManifold(singleTriangle());
  EdgeLengthGeometry& g = *s.geometry;
  g.requireFaceAreas();
  g.requireCornerAngles();
  g.requireCornerScaledAngles();
  g.requireHalfedgeCotanWeights();
  g.requireVertexGaussianCurvatures();
  g.requireFaceGaussianCurvatures();
  g.requireHalfedgeVectorsInFace();
  g.requireHalfedgeVectorsInVertex();
  Face f = s.mesh->face(0);
  Halfedge ab = f.halfedge(), bc = ab.next(), ca = bc.next();
  EXPECT_NEAR(g.faceAreas[f], 0.5, 1e-16);
  EXPECT_NEAR(g.cornerAngles[ab.corner()], PI / 2., 1e-15);
  EXPECT_NEAR(g.cornerAngles[bc.corner()], PI / 4., 1e-15);
  EXPECT_NEAR(g.cornerAngles[ca.corner()], PI / 4., 1e-15);
  EXPECT_NEAR(g.halfedgeCotanWeights[bc], 0., 1e-15); // ℓ² of the hypotenuse is 2 + 4e-16
  EXPECT_NEAR(g.halfedgeCotanWeights[ab], 0.5, 1e-15);
  EXPECT_NEAR(g.halfedgeCotanWeights[ca], 0.5, 1e-15);
  for (Halfedge h : s.mesh->exteriorHalfedges()) EXPECT_EQ(g.halfedgeCotanWeights[h], 0.);
  for (Corner c : s.mesh->corners()) EXPECT_NEAR(g.cornerScaledAngles[c], PI, 1e-15);
  for (Vertex v : s.mesh->vertices()) EXPECT_EQ(g.vertexGaussianCurvatures[v], 0.);
  EXPECT_NEAR(g.faceGaussianCurvatures[f], 2. * PI, 1e-14);
  EXPECT_LT(distance(g.halfedgeVectorsInFace[ab], Vector2{1., 0.}), 1e-15);
  EXPECT_LT(distance(g.halfedgeVectorsInFace[bc], Vector2{-1., 1.}), 1e-15);
  EXPECT_LT(distance(g.halfedgeVectorsInFace[ca], Vector2{0., -1.}), 1e-15);
  // One corner per vertex: the interior halfedge at angle 0, the exterior one at θ̃ = π.
  for (Vertex v : s.mesh->vertices()) {
    for (Halfedge h : v.outgoingHalfedges()) {
      double length = g.edgeLengths[h.edge()];
      Vector2 expected = h.isInterior() ? Vector2{length, 0.} : Vector2{-length, 0.};
      EXPECT_LT(distance(g.halfedgeVectorsInVertex[h], expected), 1e-15);
    }
  }
}

// On a planar mesh (normal +z) the frames are the plane's directions, turned so that the frame's
// first halfedge has angle 0: transport across is e^{i(α_f − α_g)} (α = direction of the face's
// first halfedge), the vertex frame of an interior vertex measures world angles from
// v.halfedge(), and transport along an edge between interior vertices is e^{i(β_i − β_j)}.
TEST(IntrinsicAnalytic, PlanarFramesAreWorldDirections) {
  for (const TestMesh& m : {planarGrid(6, 4), annulus(0.5, 1.5, 16, 3)}) {
    for (bool manifold : {false, true}) {
      SCOPED_TRACE(manifold ? "manifold" : "general");
      std::unique_ptr<SurfaceMesh> mesh(manifold ? new ManifoldSurfaceMesh(m.polygons) : new SurfaceMesh(m.polygons));
      EdgeLengthGeometry g(*mesh, edgeLengthsOf(*mesh, m.positions));
      g.requireTransportVectorsAcrossHalfedge();
      g.requireHalfedgeVectorsInVertex();
      g.requireTransportVectorsAlongHalfedge();
      auto faceDirection = [&](Face f) { return planarDirection(m, f.halfedge()); };
      auto vertexDirection = [&](Vertex v) { return planarDirection(m, v.halfedge()); };
      for (Halfedge h : mesh->interiorHalfedges()) {
        if (h.edge().isBoundary()) continue;
        Vector2 expected = Vector2::fromAngle(faceDirection(h.face()) - faceDirection(h.twin().face()));
        EXPECT_LT(distance(g.transportVectorsAcrossHalfedge[h], expected), 1e-13);
      }
      for (Vertex v : mesh->vertices()) {
        if (v.isBoundary()) continue;
        for (Halfedge h : v.outgoingHalfedges()) {
          double expected = wrapAngle(planarDirection(m, h) - vertexDirection(v));
          EXPECT_NEAR(wrapAngle(rotationAngle(g.halfedgeVectorsInVertex[h]) - expected), 0., 1e-13);
        }
      }
      for (Edge e : mesh->edges()) {
        Halfedge h = e.halfedge();
        Vertex i = h.tailVertex(), j = h.tipVertex();
        if (i.isBoundary() || j.isBoundary()) continue;
        Vector2 expected = Vector2::fromAngle(vertexDirection(i) - vertexDirection(j));
        EXPECT_LT(distance(g.transportVectorsAlongHalfedge[h], expected), 1e-13);
      }
    }
  }
}

// A flat grid: K_v = 0 everywhere. Boundary vertices on a straight side have Θ = π, so θ̃ = θ;
// at the four corners Θ = π/2 and θ̃ = 2θ. Hence K_f = 0 except on faces touching a corner, where
// it is that corner's angle θ (and Σ K_f = 2π).
TEST(IntrinsicAnalytic, FlatGridCurvatures) {
  TestMesh m = planarGrid(5, 3);
  IntrinsicSurface<SurfaceMesh> s = intrinsicGeneral(m);
  EdgeLengthGeometry& g = *s.geometry;
  g.requireVertexGaussianCurvatures();
  g.requireFaceGaussianCurvatures();
  g.requireCornerAngles();
  g.requireVertexAngleSums();
  for (Vertex v : s.mesh->vertices()) EXPECT_NEAR(g.vertexGaussianCurvatures[v], 0., 1e-14);
  for (Face f : s.mesh->faces()) {
    double expected = 0.;
    for (Corner c : f.adjacentCorners()) {
      if (std::fabs(g.vertexAngleSums[c.vertex()] - PI / 2.) < 1e-12) expected += g.cornerAngles[c];
    }
    EXPECT_NEAR(g.faceGaussianCurvatures[f], expected, 1e-13);
  }
}

// A cylinder built from planar rectangles is intrinsically flat: K_v = 0 (interior), and its
// boundary vertices have Θ = π, so every K_f = 0 too.
TEST(IntrinsicAnalytic, CylinderIsIntrinsicallyFlat) {
  IntrinsicSurface<ManifoldSurfaceMesh> s = intrinsicManifold(cylinder(1.3, 2., 20, 6));
  EdgeLengthGeometry& g = *s.geometry;
  g.requireVertexGaussianCurvatures();
  g.requireFaceGaussianCurvatures();
  for (Vertex v : s.mesh->vertices()) EXPECT_NEAR(g.vertexGaussianCurvatures[v], 0., 1e-13);
  for (Face f : s.mesh->faces()) EXPECT_NEAR(g.faceGaussianCurvatures[f], 0., 1e-13);
}

// Sphere of radius r: K = 1/r². On a UV sphere (away from the two pole fans) the maximum error
// of K_v / A*_v falls as O(h²).
TEST(IntrinsicAnalytic, UVSphereCurvatureConverges) {
  const double r = 1.5;
  auto exact = [&](const Vector3&) { return 1. / (r * r); };
  std::vector<CurvatureError> errors;
  for (int n : {8, 16, 32, 64}) {
    TestMesh m = uvSphere(n, 2 * n, r);
    size_t south = m.positions.size() - 1;
    errors.push_back(
        pointwiseCurvatureError(m, exact, [&](Vertex v) { return v.getIndex() != 0 && v.getIndex() != south; }));
  }
  EXPECT_LT(errors.back().max, 2e-3 / (r * r));
  for (size_t k = 1; k < errors.size(); k++) {
    // observed rates 1.87, 1.95, 1.98
    EXPECT_GT(observedRate(errors[k - 1].max, errors[k].max, errors[k - 1].meshSize, errors[k].meshSize), 1.8);
  }
}

// Icosphere: the area-weighted mean error falls as O(h²), but the maximum does not: at the twelve
// valence-5 vertices the barycentric dual area is not the right normaliser, and K_v / A*_v stays
// about 15% off (a known limit of barycentric angle-defect curvature, kept as the reference has it).
TEST(IntrinsicAnalytic, IcosphereCurvatureConvergesInMean) {
  const double r = 2.;
  auto exact = [&](const Vector3&) { return 1. / (r * r); };
  std::vector<CurvatureError> errors;
  for (int k : {1, 2, 3, 4}) errors.push_back(pointwiseCurvatureError(icosphere(k, r), exact, anyVertex));
  for (size_t k = 1; k < errors.size(); k++) {
    // observed rates 2.09, 2.02, 1.85
    EXPECT_GT(observedRate(errors[k - 1].mean, errors[k].mean, errors[k - 1].meshSize, errors[k].meshSize), 1.7);
  }
  EXPECT_NEAR(errors.back().max * r * r, 0.146, 0.01);
}

// Torus with R = 3, r = 1 at tube angle v: K = cos v / (r(R + r cos v)), negative on the inside.
// Maximum error O(h²).
TEST(IntrinsicAnalytic, TorusCurvatureConverges) {
  const double R = 3., r = 1.;
  auto exact = [&](const Vector3& p) {
    double cosV = (std::sqrt(p.x * p.x + p.y * p.y) - R) / r;
    return cosV / (r * (R + r * cosV));
  };
  std::vector<CurvatureError> errors;
  for (int n : {16, 32, 64}) errors.push_back(pointwiseCurvatureError(torus(R, r, 2 * n, n), exact, anyVertex));
  EXPECT_LT(errors.back().max, 1e-3);
  for (size_t k = 1; k < errors.size(); k++) {
    // observed rates 1.96, 1.99
    EXPECT_GT(observedRate(errors[k - 1].max, errors[k].max, errors[k - 1].meshSize, errors[k].meshSize), 1.8);
  }
}

// Saddle z = x² − y²: K = −4 / (1 + 4x² + 4y²)², negative; maximum error over interior vertices
// O(h²).
TEST(IntrinsicAnalytic, SaddleCurvatureConverges) {
  auto exact = [](const Vector3& p) {
    double d = 1. + 4. * p.x * p.x + 4. * p.y * p.y;
    return -4. / (d * d);
  };
  std::vector<CurvatureError> errors;
  for (int n : {8, 16, 32, 64})
    errors.push_back(pointwiseCurvatureError(heightField(n, n, saddle), exact, interiorVertex));
  for (size_t k = 1; k < errors.size(); k++) {
    // observed rates 1.99, 2.00, 2.00
    EXPECT_GT(observedRate(errors[k - 1].max, errors[k].max, errors[k - 1].meshSize, errors[k].meshSize), 1.8);
  }
  IntrinsicSurface<SurfaceMesh> s = intrinsicGeneral(heightField(16, 16, saddle));
  s.geometry->requireVertexGaussianCurvatures();
  for (Vertex v : s.mesh->vertices()) {
    if (!v.isBoundary()) EXPECT_LT(s.geometry->vertexGaussianCurvatures[v], 0.);
  }
}

// Ellipsoid (1, 2, ½): K = 1 / (a²b²c² (x²/a⁴ + y²/b⁴ + z²/c⁴)²); icosphere-based, so the mean
// error converges (O(h²)) while valence-5 vertices keep the maximum from doing so.
TEST(IntrinsicAnalytic, EllipsoidCurvatureConvergesInMean) {
  const double a = 1., b = 2., c = 0.5;
  auto exact = [&](const Vector3& p) {
    double q = p.x * p.x / (a * a * a * a) + p.y * p.y / (b * b * b * b) + p.z * p.z / (c * c * c * c);
    return 1. / (a * a * b * b * c * c * q * q);
  };
  std::vector<CurvatureError> errors;
  for (int k : {2, 3, 4}) errors.push_back(pointwiseCurvatureError(ellipsoid(k, a, b, c), exact, anyVertex));
  for (size_t k = 1; k < errors.size(); k++) {
    // observed rates 1.93, 1.79
    EXPECT_GT(observedRate(errors[k - 1].mean, errors[k].mean, errors[k - 1].meshSize, errors[k].meshSize), 1.6);
  }
}
