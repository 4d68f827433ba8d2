// The robust operators (intrinsic_mollification.h, simple_idt.h, tufted_laplacian.h): the
// properties the paper proves (Sharp & Crane, SGP 2020) on generated and real meshes — symmetric,
// L·1 = 0, non-positive off-diagonals, PSD, positive mass summing to the area — the Delaunay
// condition after flipping, the cover's topology, identities with the plain and intrinsic
// Delaunay cotan Laplacians, agreement of the flip kernel with a loop of SurfaceMesh::flip written
// here independently, eigenvalue convergence on sliver-filled and on badly connected spheres and
// tori (against the plain cotan Laplacian on the latter), degenerate input,
// errors, and thread-count independence.

#include "geometrycentral/surface/intrinsic_mollification.h"
#include "geometrycentral/numerical/linear_solvers.h"
#include "geometrycentral/surface/edge_length_geometry.h"
#include "geometrycentral/surface/meshio.h"
#include "geometrycentral/surface/simple_idt.h"
#include "geometrycentral/surface/tufted_laplacian.h"
#include "geometrycentral/utilities/parallel.h"

#include "test_support.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <deque>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using namespace geometrycentral;
using namespace geometrycentral::surface;
using namespace meshq_test;

namespace {

double totalArea(SurfaceMesh& mesh, VertexPositionGeometry& geom) {
  // Fan areas (the tufted Laplacian's triangulation of polygon faces).
  double area = 0.;
  for (Face f : mesh.faces()) {
    std::vector<Vector3> p;
    for (Vertex v : f.adjacentVertices()) p.push_back(geom.vertexPositions[v]);
    for (size_t i = 1; i + 1 < p.size(); i++) area += 0.5 * norm(cross(p[i] - p[0], p[i + 1] - p[0]));
  }
  return area;
}

// The area after mollification by `factor` (what Σ M_ii must be): triangle meshes through
// mollifyIntrinsic and EdgeLengthGeometry's face areas; polygon meshes by their fan areas.
double mollifiedArea(SurfaceMesh& mesh, VertexPositionGeometry& geom, double factor) {
  if (!mesh.isTriangular() || factor == 0.) return totalArea(mesh, geom);
  geom.requireEdgeLengths();
  EdgeData<double> lengths = geom.edgeLengths;
  mollifyIntrinsic(mesh, lengths, factor);
  EdgeLengthGeometry intrinsic(mesh, lengths);
  intrinsic.requireFaceAreas();
  double area = 0.;
  for (Face f : mesh.faces()) area += intrinsic.faceAreas[f];
  return area;
}

// The properties of the tufted Laplacian (issue 19, "Correctness").
void expectRobustOperator(SurfaceMesh& mesh, const SparseMatrix<double>& L, const SparseMatrix<double>& M, double area,
                          const std::string& label, bool checkEigenvalues = true) {
  const size_t n = mesh.nVertices();
  ASSERT_EQ(size_t(L.rows()), n) << label;
  ASSERT_EQ(size_t(M.rows()), n) << label;
  Eigen::MatrixXd dense = Eigen::MatrixXd(L);
  ASSERT_TRUE(dense.allFinite()) << label;
  const double scale = dense.cwiseAbs().maxCoeff();
  for (size_t i = 0; i < n; i++) {
    double rowSum = 0.;
    for (size_t j = 0; j < n; j++) {
      rowSum += dense(i, j);
      EXPECT_EQ(dense(i, j), dense(j, i)) << label << " L not symmetric at " << i << ", " << j;
      // ½ × (the Delaunay tolerance 1e-6) per cover edge between i and j.
      if (i != j) EXPECT_LE(dense(i, j), 1e-5 * std::max(1., scale)) << label << " L(" << i << ", " << j << ")";
    }
    EXPECT_NEAR(rowSum, 0., 1e-12 * std::max(1., scale) * 20) << label << " row " << i;
  }
  // M: diagonal, positive at every vertex with a face, summing to the area.
  VertexData<size_t> index = mesh.getVertexIndices();
  double massSum = 0.;
  for (Vertex v : mesh.vertices()) {
    const double m = M.coeff(index[v], index[v]);
    massSum += m;
    if (v.degree() > 0) EXPECT_GT(m, 0.) << label << " vertex " << index[v];
  }
  EXPECT_EQ(size_t(M.nonZeros()), n) << label;
  EXPECT_NEAR(massSum, area, 1e-12 * area + 1e-300) << label;
  if (checkEigenvalues && n <= 800) {
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(dense, Eigen::EigenvaluesOnly);
    EXPECT_GE(eig.eigenvalues().minCoeff(), -1e-10 * eig.eigenvalues().cwiseAbs().maxCoeff()) << label << " not PSD";
  }
}

std::vector<std::pair<std::string, TestMesh>> generatedMeshes() {
  TestMesh degenerate = planarGrid(4, 4);
  // A zero-area face: vertex 6 moved to the midpoint of the other two vertices of its first face.
  for (const auto& f : degenerate.polygons) {
    if (f[0] != 6 && f[1] != 6 && f[2] != 6) continue;
    std::vector<size_t> others;
    for (size_t v : f) {
      if (v != 6) others.push_back(v);
    }
    degenerate.positions[6] = 0.5 * (degenerate.positions[others[0]] + degenerate.positions[others[1]]);
    break;
  }
  TestMesh repeated = icosphere(1);
  repeated.positions[5] = repeated.positions[0] + Vector3{1e-14, 0., 0.}; // (almost) repeated positions
  repeated.positions[7] = repeated.positions[3];                          // exactly repeated
  TestMesh needles = cylinder(1., 50., 12, 2);                            // long thin triangles
  TestMesh soup = nonManifoldFan(12);                                     // 12 faces on one edge
  TestMesh fins = icosphere(1);
  for (size_t k = 0; k < 5; k++) { // fins on edges of the sphere, and a duplicated face
    const size_t a = fins.polygons[k][0], b = fins.polygons[k][1];
    fins.positions.push_back(2. * fins.positions[a] + Vector3{0., 0.1 * double(k), 0.});
    fins.polygons.push_back({b, a, fins.positions.size() - 1});
  }
  fins.polygons.push_back(fins.polygons[10]);
  return {{"tetrahedron", tetrahedron()},
          {"icosphere", icosphere(2)},
          {"torus", torus(1., 0.3, 12, 8)},
          {"cylinder", cylinder(1., 2., 10, 4)},
          {"grid", planarGrid(5, 4)},
          {"mobius", mobiusStrip(12, 3)},
          {"fan12", soup},
          {"bowtie", bowtie()},
          {"hourglass", hourglass()},
          {"flippedFaceTet", flippedFaceTet()},
          {"twoComponents", twoComponents()},
          {"cubeQuads", cubeQuads()},
          {"quadGrid", planarQuadGrid(3, 3)},
          {"zeroArea", degenerate},
          {"repeated", repeated},
          {"needles", needles},
          {"fins", fins},
          {"triangle", singleTriangle()}};
}

TEST(RobustTuftedLaplacian, PropertiesOnGeneratedMeshes) {
  for (auto& [name, test] : generatedMeshes()) {
    auto [mesh, geom] = makeGeneral(test);
    for (double factor : {1e-5, 1e-3}) {
      auto [L, M] = buildTuftedLaplacian(*mesh, *geom, factor);
      expectRobustOperator(*mesh, L, M, mollifiedArea(*mesh, *geom, factor),
                           name + " factor " + std::to_string(factor));
    }
    if (name != "zeroArea" && name != "repeated") { // without mollification degenerate faces may give inf
      auto [L, M] = buildTuftedLaplacian(*mesh, *geom);
      expectRobustOperator(*mesh, L, M, totalArea(*mesh, *geom), name + " unmollified");
    }
  }
}

TEST(RobustTuftedLaplacian, PropertiesOnSharedMeshes) {
  MESHQ_REQUIRE_SHARED_MESHES();
  for (const char* file : {"bob_small.ply", "cat_head.obj", "dodecahedron_poly.obj", "fan3.obj", "fox.ply",
                           "hourglass_ico.obj", "moebius.obj", "platonic_shelf.obj", "sphere_small.ply",
                           "stl_box_ascii.stl", "tet.obj", "triple_vierbein.obj", "lego.ply"}) {
    auto [mesh, geom] = readSurfaceMesh(sharedMeshPath(file));
    auto [L, M] = buildTuftedLaplacian(*mesh, *geom, 1e-5);
    expectRobustOperator(*mesh, L, M, mollifiedArea(*mesh, *geom, 1e-5), file, mesh->nVertices() <= 400);
  }
}

// Isolated vertices: meshq meshes have none (construction rejects an unreferenced vertex and the
// readers drop them), so a file with one gives the operator of its referenced vertices.
TEST(RobustTuftedLaplacian, FileWithIsolatedVertex) {
  std::istringstream obj("v 0 0 0\nv 1 0 0\nv 5 5 5\nv 0 1 0\nv 0 0 1\nf 1 2 4\nf 1 4 5\nf 1 5 2\nf 2 5 4\n");
  auto [mesh, geom] = readSurfaceMesh(obj, "obj");
  ASSERT_EQ(mesh->nVertices(), 4u);
  auto [L, M] = buildTuftedLaplacian(*mesh, *geom, 1e-5);
  expectRobustOperator(*mesh, L, M, mollifiedArea(*mesh, *geom, 1e-5), "tetrahedron with an isolated vertex");
}

// On a mesh whose triangles are all acute (intrinsically Delaunay) with no flips to make, the
// tufted Laplacian is the plain cotan Laplacian and lumped mass.
TEST(RobustTuftedLaplacian, EqualsCotanLaplacianOnDelaunayMesh) {
  for (TestMesh test : {icosphere(2), octahedron(), tetrahedron()}) {
    auto [mesh, geom] = makeGeneral(test);
    geom->requireCotanLaplacian();
    geom->requireVertexLumpedMassMatrix();
    auto [L, M] = buildTuftedLaplacian(*mesh, *geom);
    const double scale = Eigen::MatrixXd(geom->cotanLaplacian).cwiseAbs().maxCoeff();
    EXPECT_LE((Eigen::MatrixXd(L) - Eigen::MatrixXd(geom->cotanLaplacian)).cwiseAbs().maxCoeff(), 1e-13 * scale);
    EXPECT_LE((Eigen::MatrixXd(M) - Eigen::MatrixXd(geom->vertexLumpedMassMatrix)).cwiseAbs().maxCoeff(),
              1e-15 * Eigen::MatrixXd(M).maxCoeff());
  }
}

// Triangles with obtuse slivers: every face of an icosphere split at a point near one of its edges
// (barycentric 0.49, 0.49, 0.02), projected to the sphere of `radius`.
TestMesh sliverSphere(int subdivisions, double radius = 1.) {
  TestMesh base = icosphere(subdivisions, radius), out;
  out.positions = base.positions;
  for (const auto& f : base.polygons) {
    Vector3 p = 0.49 * base.positions[f[0]] + 0.49 * base.positions[f[1]] + 0.02 * base.positions[f[2]];
    out.positions.push_back(radius * unit(p));
    const size_t c = out.positions.size() - 1;
    out.polygons.push_back({f[0], f[1], c});
    out.polygons.push_back({f[1], f[2], c});
    out.polygons.push_back({f[2], f[0], c});
  }
  return out;
}

// Slivers on a torus the same way.
TestMesh sliverTorus(double R, double r, int nu, int nv) {
  TestMesh base = torus(R, r, nu, nv), out;
  out.positions = base.positions;
  for (const auto& f : base.polygons) {
    Vector3 p = 0.49 * base.positions[f[0]] + 0.49 * base.positions[f[1]] + 0.02 * base.positions[f[2]];
    // Project to the torus: nearest point on the tube around the core circle.
    Vector3 core = R * unit(Vector3{p.x, p.y, 0.});
    out.positions.push_back(core + r * unit(p - core));
    const size_t c = out.positions.size() - 1;
    out.polygons.push_back({f[0], f[1], c});
    out.polygons.push_back({f[1], f[2], c});
    out.polygons.push_back({f[2], f[0], c});
  }
  return out;
}

// The smallest `count` eigenvalues of L u = λ M u (M diagonal positive).
std::vector<double> smallestEigenvalues(const SparseMatrix<double>& L, const SparseMatrix<double>& M, size_t count) {
  Eigen::VectorXd s = Eigen::VectorXd(M.diagonal()).cwiseSqrt().cwiseInverse();
  Eigen::MatrixXd A = s.asDiagonal() * Eigen::MatrixXd(L) * s.asDiagonal();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(A, Eigen::EigenvaluesOnly);
  std::vector<double> values(eig.eigenvalues().data(), eig.eigenvalues().data() + count);
  return values;
}

double relativeError(const std::vector<double>& computed, const std::vector<double>& exact) {
  double error = 0.;
  for (size_t i = 1; i < exact.size(); i++) error = std::max(error, std::fabs(computed[i] - exact[i]) / exact[i]);
  return error;
}

// Heat diffusion from vertex `source` by one backward Euler step, (M + tL) u = M e_source: with
// non-negative weights (an M-matrix) every u_i ≥ 0 (the discrete maximum principle).
Eigen::VectorXd heatStep(const SparseMatrix<double>& L, const SparseMatrix<double>& M, size_t source, double t) {
  Eigen::MatrixXd A = Eigen::MatrixXd(M) + t * Eigen::MatrixXd(L);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(L.rows());
  b[source] = M.coeff(source, source);
  return A.ldlt().solve(b);
}

// The relative error of the first eigenvalues, the maximum principle, and non-negative weights on
// a sliver-filled surface: the tufted Laplacian's spectrum converges under refinement, while the
// plain cotan Laplacian of the same triangles has negative weights and a heat step with negative
// temperatures. (Both spectra are P1 finite-element spectra of the same polyhedral surface; on
// these meshes they are about equally accurate, within ±20% of each other's error, so the test
// does not ask the tufted one to be closer: its gain is positivity. The BadlyConnected* tests below
// compare accuracy on meshes whose sampling is good and only the connectivity is bad.)
void expectSliverSurfaceBehaviour(SurfaceMesh& mesh, VertexPositionGeometry& geom, const std::string& label) {
  geom.requireCotanLaplacian();
  geom.requireVertexLumpedMassMatrix();
  auto [L, M] = buildTuftedLaplacian(mesh, geom);
  size_t negativeWeights = 0;
  for (int k = 0; k < geom.cotanLaplacian.outerSize(); k++) {
    for (SparseMatrix<double>::InnerIterator it(geom.cotanLaplacian, k); it; ++it) {
      if (it.row() != it.col() && it.value() > 0.) negativeWeights++;
    }
  }
  EXPECT_GT(negativeWeights, 0u) << label << ": the slivers should give the plain cotan Laplacian negative weights";
  const double t = 1e-3;
  EXPECT_LT(heatStep(geom.cotanLaplacian, geom.vertexLumpedMassMatrix, 0, t).minCoeff(), 0.) << label;
  EXPECT_GE(heatStep(L, M, 0, t).minCoeff(), -1e-14) << label;
}

TEST(RobustTuftedLaplacian, SliverSphereEigenvaluesConverge) {
  // Unit sphere: λ = l(l + 1) with multiplicity 2l + 1; the first 16 (l ≤ 3).
  std::vector<double> exact;
  for (int l = 0; l <= 3; l++) {
    for (int k = 0; k < 2 * l + 1; k++) exact.push_back(l * (l + 1.));
  }
  double previous = INFINITY;
  for (int subdivisions : {1, 2, 3}) {
    auto [mesh, geom] = makeGeneral(sliverSphere(subdivisions));
    auto [L, M] = buildTuftedLaplacian(*mesh, *geom);
    const double error = relativeError(smallestEigenvalues(L, M, exact.size()), exact);
    EXPECT_LT(error, 0.6 * previous) << "subdivisions " << subdivisions;
    previous = error;
    if (subdivisions == 2) expectSliverSurfaceBehaviour(*mesh, *geom, "sphere");
  }
  EXPECT_LT(previous, 0.02);
}

TEST(RobustTuftedLaplacian, SliverTorusEigenvaluesConverge) {
  // No closed form on a torus of revolution: the plain cotan Laplacian of well-shaped regular grids
  // (30 × 12, 60 × 24) extrapolated with Richardson's h² rule stands for the exact values.
  const double R = 1., r = 0.4;
  const size_t count = 12;
  auto eigenOfGrid = [&](int nu, int nv) {
    auto [mesh, geom] = makeGeneral(torus(R, r, nu, nv));
    geom->requireCotanLaplacian();
    geom->requireVertexLumpedMassMatrix();
    return smallestEigenvalues(geom->cotanLaplacian, geom->vertexLumpedMassMatrix, count);
  };
  std::vector<double> coarse = eigenOfGrid(30, 12), medium = eigenOfGrid(60, 24), exact(count);
  for (size_t i = 0; i < count; i++) exact[i] = (4. * medium[i] - coarse[i]) / 3.;
  double previous = INFINITY;
  for (int n : {8, 16}) {
    auto [mesh, geom] = makeGeneral(sliverTorus(R, r, 2 * n, n));
    auto [L, M] = buildTuftedLaplacian(*mesh, *geom);
    const double error = relativeError(smallestEigenvalues(L, M, count), exact);
    EXPECT_LT(error, 0.6 * previous) << "n " << n;
    previous = error;
    if (n == 8) expectSliverSurfaceBehaviour(*mesh, *geom, "torus");
  }
  EXPECT_LT(previous, 0.05);
}

// ---- Eigenvalues on well-sampled surfaces with bad connectivity (issue 19, "Analytic").
//
// What the intrinsic Delaunay / tufted Laplacian repairs is the connectivity, not the sampling: on
// a fixed vertex set and a fixed (intrinsic) metric, the Delaunay triangulation minimises the
// Dirichlet energy of every piecewise-linear interpolant (Rippa, "Minimal roughness property of the
// Delaunay triangulation", CAGD 1990; Bobenko & Springborn 2007 for intrinsic metrics). The meshes
// below therefore keep every vertex exactly on the surface and a good sampling (an icosphere; a
// torus grid) and spoil only the connectivity: edges are visited in a seeded random order and each
// is flipped on the mesh (extrinsically: the new edge is the chord between the two opposite
// vertices) when its diamond is untouched by an earlier flip and the flipped edge's cotan weight
// ½(cot α + cot β) would be ≤ −0.25 (with equal opposite angles: each ≥ 104°; on the icosphere the
// flipped weight is about cot 120° ≈ −0.58). About one edge in seven is flipped, each a chord
// between two obtuse triangles with a negative cotan weight.
//
// The eigenvalues are compared in two ways (the first N eigenvalues, N = 16 on the sphere and 15 on
// the torus so that no cluster of equal eigenvalues is cut; error Σ_{i=1}^{N−1} |λ_i − λ_i^exact| /
// λ_i^exact):
//  - The tufted Laplacian's own pair (L, lumped M): converges to the exact eigenvalues, about 4×
//    closer at each halving of h (asserted: < 0.35× the previous level's error). It is NOT closer
//    than the plain cotan Laplacian with its lumped mass on these meshes, and the test does not
//    claim it: mass lumping moves P1 eigenvalues down (on the good icosphere all 15 are 0.5–1.4%
//    low), the bad connectivity's extra stiffness moves the cotan ones up, and the two errors
//    partly cancel (icosphere 3: cotan 0.120, tufted 0.142, the good mesh 0.128).
//  - The same stiffness matrices with the consistent (Galerkin) mass of their own triangulation
//    (the extrinsic one for cotan, the intrinsic Delaunay one from flipToDelaunay for tufted): P1
//    eigenvalues are then Rayleigh–Ritz upper bounds of the polyhedral surface's, and a lower
//    Dirichlet energy means a smaller error. Asserted margin: the tufted error is < 0.7× the cotan
//    error on every mesh (measured 0.61–0.64 on the icospheres, 0.44–0.54 on the tori), so the
//    intrinsic Delaunay connectivity gives back the accuracy the bad connectivity took away.
TestMesh badlyConnected(const TestMesh& good, unsigned seed) {
  auto [mesh, geom] = makeManifold(good);
  const auto& p = geom->vertexPositions;
  auto cot = [](Vector3 u, Vector3 v) { return dot(u, v) / norm(cross(u, v)); };
  std::vector<Edge> order;
  for (Edge e : mesh->edges()) order.push_back(e);
  std::mt19937 random(seed);
  for (size_t i = order.size(); i > 1; i--) std::swap(order[i - 1], order[random() % i]); // Fisher–Yates
  EdgeData<char> touched(*mesh, 0);
  for (Edge e : order) {
    const Halfedge h = e.halfedge(), t = h.twin();
    const Edge diamond[5] = {e, h.next().edge(), h.next().next().edge(), t.next().edge(), t.next().next().edge()};
    bool free = true;
    for (Edge d : diamond) free = free && !touched[d];
    if (!free) continue;
    const Vector3 a = p[h.vertex()], b = p[t.vertex()], c = p[h.next().next().vertex()],
                  d = p[t.next().next().vertex()];
    if (0.5 * (cot(c - a, d - a) + cot(c - b, d - b)) > -0.25) continue;
    if (!mesh->flip(e, false)) continue;
    for (Edge n : diamond) touched[n] = 1;
  }
  return TestMesh{mesh->getFaceVertexList(), good.positions};
}

// The consistent (Galerkin) P1 mass matrix of a triangle mesh with these lengths: M_ij = Σ A_f/12
// over the faces containing i and j, M_ii = Σ A_f/6 over the faces at i.
SparseMatrix<double> galerkinMassMatrix(SurfaceMesh& mesh, const EdgeData<double>& lengths) {
  EdgeLengthGeometry geometry(mesh, lengths);
  geometry.requireFaceAreas();
  VertexData<size_t> index = mesh.getVertexIndices();
  std::vector<Eigen::Triplet<double>> entries;
  for (Face f : mesh.faces()) {
    for (Vertex i : f.adjacentVertices()) {
      for (Vertex j : f.adjacentVertices()) {
        entries.emplace_back(index[i], index[j], geometry.faceAreas[f] / (i == j ? 6. : 12.));
      }
    }
  }
  SparseMatrix<double> M(mesh.nVertices(), mesh.nVertices());
  M.setFromTriplets(entries.begin(), entries.end());
  return M;
}

// The smallest `count` eigenvalues of L u = λ M u by the library's block inverse iteration on the
// positive definite L + M (shift 1), each the Rayleigh quotient of its M-orthonormal Ritz vector.
std::vector<double> smallestEigenvaluesSparse(const SparseMatrix<double>& L, const SparseMatrix<double>& M,
                                              size_t count) {
  SparseMatrix<double> shifted = L + M, mass = M;
  std::vector<Vector<double>> vectors = smallestKEigenvectorsPositiveDefinite(shifted, mass, count, 60);
  std::vector<double> values;
  for (const Vector<double>& v : vectors) values.push_back(v.dot(L * v) / v.dot(M * v));
  return values;
}

// Σ_{i=1}^{n-1} |λ_i − λ_i^exact| / λ_i^exact (λ_0 = 0 left out).
double summedRelativeError(const std::vector<double>& computed, const std::vector<double>& exact) {
  double error = 0.;
  for (size_t i = 1; i < exact.size(); i++) error += std::fabs(computed[i] - exact[i]) / exact[i];
  return error;
}

// The number of edges ij whose weight −L_ij is below −tolerance.
size_t countNegativeWeights(const SparseMatrix<double>& L, double tolerance = 0.) {
  size_t count = 0;
  for (int k = 0; k < L.outerSize(); k++) {
    for (SparseMatrix<double>::InnerIterator it(L, k); it; ++it) count += it.row() < it.col() && it.value() > tolerance;
  }
  return count;
}

struct SpectrumErrors {
  double cotanLumped, tuftedLumped, cotanGalerkin, tuftedGalerkin;
};

// The summed relative errors of the first exact.size() eigenvalues of the plain cotan Laplacian and
// of the tufted Laplacian (no mollification: these meshes have no degenerate triangle) of `test`,
// with lumped and with consistent masses (above). The cotan Laplacian must have at least
// minNegative negative weights, the tufted one none (beyond the Delaunay tolerance, as in
// expectRobustOperator).
SpectrumErrors spectrumErrors(const TestMesh& test, const std::vector<double>& exact, size_t minNegative,
                              const std::string& label) {
  auto [mesh, geom] = makeGeneral(test);
  geom->requireCotanLaplacian();
  geom->requireVertexLumpedMassMatrix();
  geom->requireEdgeLengths();
  auto [L, M] = buildTuftedLaplacian(*mesh, *geom, 0.);
  EXPECT_GE(countNegativeWeights(geom->cotanLaplacian), minNegative) << label;
  EXPECT_EQ(countNegativeWeights(L, 1e-5), 0u) << label;
  std::unique_ptr<SurfaceMesh> delaunay = mesh->copy();
  EdgeData<double> delaunayLengths = geom->edgeLengths.reinterpretTo(*delaunay);
  flipToDelaunay(*delaunay, delaunayLengths);
  const SparseMatrix<double>& cotan = geom->cotanLaplacian;
  const size_t n = exact.size();
  const SpectrumErrors errors{
      summedRelativeError(smallestEigenvaluesSparse(cotan, geom->vertexLumpedMassMatrix, n), exact),
      summedRelativeError(smallestEigenvaluesSparse(L, M, n), exact),
      summedRelativeError(smallestEigenvaluesSparse(cotan, galerkinMassMatrix(*mesh, geom->edgeLengths), n), exact),
      summedRelativeError(smallestEigenvaluesSparse(L, galerkinMassMatrix(*delaunay, delaunayLengths), n), exact)};
  std::cout << "[ info     ] " << label << " (" << mesh->nVertices() << " vertices): summed relative error of " << n - 1
            << " eigenvalues, lumped mass: cotan " << errors.cotanLumped << ", tufted " << errors.tuftedLumped
            << "; consistent mass: cotan " << errors.cotanGalerkin << ", tufted " << errors.tuftedGalerkin << "\n";
  return errors;
}

// The first `count` eigenvalues of the Laplace–Beltrami operator of the torus of revolution
// x = ((R + r cos v) cos u, (R + r cos v) sin u, r sin v), from its separation of variables: with
// ρ = R + r cos v, f = e^{imu} g(v) is an eigenfunction when −(ρ g′)′ + (m² r²/ρ) g = λ r² ρ g
// (periodic in v), each m ≠ 0 counted twice (cos mu, sin mu). The 1-D problems are solved by the
// conservative second-order difference scheme (ρ at half steps) on n and 2n points, and Richardson's
// rule (4λ_2n − λ_n)/3 removes the h² term (error O(h⁴): within 5e-9 relative of the same rule on
// 512 and 1024 points for the first 17 eigenvalues).
std::vector<double> torusEigenvalues(double R, double r, size_t count) {
  auto solve = [&](int n, int m, size_t modes) {
    const double h = 2 * PI / n;
    auto rho = [&](double v) { return R + r * std::cos(v); };
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
    Eigen::VectorXd s(n); // B^{-1/2}, B = diag(r² ρ_j)
    for (int j = 0; j < n; j++) {
      const double v = j * h, plus = rho(v + 0.5 * h) / (h * h), minus = rho(v - 0.5 * h) / (h * h);
      A(j, j) += plus + minus + m * m * r * r / rho(v);
      A(j, (j + 1) % n) -= plus;
      A(j, (j + n - 1) % n) -= minus;
      s[j] = 1. / (r * std::sqrt(rho(v)));
    }
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(s.asDiagonal() * A * s.asDiagonal(), Eigen::EigenvaluesOnly);
    return std::vector<double>(eig.eigenvalues().data(), eig.eigenvalues().data() + modes);
  };
  std::vector<double> values;
  for (int m = 0; m <= 12; m++) {
    std::vector<double> coarse = solve(128, m, 4), fine = solve(256, m, 4);
    for (size_t k = 0; k < 4; k++) {
      const double value = (4. * fine[k] - coarse[k]) / 3.;
      values.insert(values.end(), m == 0 ? 1 : 2, std::fabs(value) < 1e-9 ? 0. : value);
    }
  }
  std::sort(values.begin(), values.end());
  values.resize(count);
  return values;
}

// The assertions above on each refinement level of one surface (the tufted error converging from
// level to level); the bad connectivity must give at least one edge in twelve a negative cotan weight.
void expectBadConnectivityRepaired(const std::vector<TestMesh>& goodLevels, const std::vector<double>& exact,
                                   const std::string& label) {
  double previous = INFINITY;
  for (size_t level = 0; level < goodLevels.size(); level++) {
    const TestMesh bad = badlyConnected(goodLevels[level], 19);
    const size_t nEdges = bad.polygons.size() * 3 / 2;
    const std::string at = label + " level " + std::to_string(level);
    const SpectrumErrors errors = spectrumErrors(bad, exact, nEdges / 12, at);
    EXPECT_LT(errors.tuftedLumped, 0.35 * previous) << at << ": the tufted spectrum should converge";
    EXPECT_LT(errors.tuftedGalerkin, 0.7 * errors.cotanGalerkin) << at;
    previous = errors.tuftedLumped;
  }
}

TEST(RobustTuftedLaplacian, BadlyConnectedSphereEigenvalues) {
  // Unit sphere: λ = l(l + 1) with multiplicity 2l + 1; the first 16 (l ≤ 3).
  std::vector<double> exact;
  for (int l = 0; l <= 3; l++) exact.insert(exact.end(), 2 * l + 1, l * (l + 1.));
  expectBadConnectivityRepaired({icosphere(2), icosphere(3), icosphere(4)}, exact, "sphere");
}

TEST(RobustTuftedLaplacian, BadlyConnectedTorusEigenvalues) {
  const double R = 1., r = 0.4;
  expectBadConnectivityRepaired({torus(R, r, 20, 10), torus(R, r, 40, 20), torus(R, r, 80, 40)},
                                torusEigenvalues(R, r, 15), "torus");
}

// A closed, oriented manifold mesh's cover is two copies of it: the tufted Laplacian is the
// intrinsic Delaunay Laplacian (two different code paths: the cover kernel against mesh flips and
// EdgeLengthGeometry).
TEST(RobustTuftedLaplacian, EqualsIntrinsicDelaunayLaplacianOnClosedManifold) {
  for (TestMesh test : {sliverSphere(1), sliverTorus(1., 0.4, 12, 6)}) {
    auto [mesh, geom] = makeManifold(test);
    auto [L, M] = buildTuftedLaplacian(*mesh, *geom, 1e-5);
    auto [Ld, Md] = buildIntrinsicDelaunayLaplacian(*mesh, *geom, 1e-5);
    const double scale = Eigen::MatrixXd(L).cwiseAbs().maxCoeff();
    EXPECT_LE((Eigen::MatrixXd(L) - Eigen::MatrixXd(Ld)).cwiseAbs().maxCoeff(), 1e-10 * scale);
    EXPECT_LE((Eigen::MatrixXd(M) - Eigen::MatrixXd(Md)).cwiseAbs().maxCoeff(), 1e-12 * Eigen::MatrixXd(M).maxCoeff());
    // Non-negative weights: the intrinsic Delaunay Laplacian has no positive off-diagonal.
    for (int k = 0; k < Ld.outerSize(); k++) {
      for (SparseMatrix<double>::InnerIterator it(Ld, k); it; ++it) {
        if (it.row() != it.col()) EXPECT_LE(it.value(), 1e-6);
      }
    }
  }
}

// ---- flipToDelaunay

// ½(cot α + cot β) of an interior manifold triangle–triangle edge, from the lengths (law of cosines).
double edgeCotanWeight(Edge e, const EdgeData<double>& l) {
  double w = 0.;
  for (Halfedge h : {e.halfedge(), e.halfedge().sibling()}) {
    const double a = l[h.edge()], b = l[h.next().edge()], c = l[h.next().next().edge()];
    const double cosine = (b * b + c * c - a * a) / (2 * b * c);
    w += 0.5 * cosine / std::sqrt(std::max(0., 1 - cosine * cosine));
  }
  return w;
}

bool isFlippable(Edge e) {
  if (e.isBoundary() || !e.isManifold()) return false;
  Halfedge a = e.halfedge(), b = a.sibling();
  return a.next().next().next() == a && b.next().next().next() == b && a.next() != b && b.next() != a;
}

// An independent flip loop: the reference's queue over SurfaceMesh::flip, the new length from the
// angle sum at one endpoint (law of cosines), for consistently oriented meshes.
size_t referenceFlipLoop(SurfaceMesh& mesh, EdgeData<double>& l, double eps) {
  std::deque<Edge> queue;
  EdgeData<char> queued(mesh, 1);
  for (Edge e : mesh.edges()) queue.push_back(e);
  size_t flips = 0;
  auto angle = [](double opp, double b, double c) {
    return std::acos(std::max(-1., std::min(1., (b * b + c * c - opp * opp) / (2 * b * c))));
  };
  while (!queue.empty()) {
    Edge e = queue.front();
    queue.pop_front();
    queued[e] = 0;
    if (!isFlippable(e) || edgeCotanWeight(e, l) >= -eps) continue;
    Halfedge a1 = e.halfedge(), b1 = a1.sibling();
    // a1: a -> b in (a, b, c); b1: b -> a in (b, a, d). Angle at a: ∠(c a b) + ∠(b a d).
    const double ab = l[e], bc = l[a1.next().edge()], ca = l[a1.next().next().edge()];
    const double ad = l[b1.next().edge()], db = l[b1.next().next().edge()];
    const double theta = angle(bc, ab, ca) + angle(db, ab, ad);
    const double cd = std::sqrt(std::max(0., ca * ca + ad * ad - 2 * ca * ad * std::cos(theta)));
    if (!mesh.flip(e, false)) continue;
    l[e] = cd;
    flips++;
    Halfedge h = e.halfedge(), t = h.sibling();
    for (Edge n : {h.next().edge(), h.next().next().edge(), t.next().edge(), t.next().next().edge()}) {
      if (!queued[n]) {
        queued[n] = 1;
        queue.push_back(n);
      }
    }
  }
  return flips;
}

// A random jitter of every vertex in its tangent directions: many non-Delaunay edges.
TestMesh jittered(TestMesh m, double amount, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-amount, amount);
  for (Vector3& p : m.positions) p += Vector3{u(rng), u(rng), u(rng)};
  return m;
}

TEST(RobustFlipToDelaunay, MatchesLoopOfMeshFlipsAndIsDelaunay) {
  std::vector<std::pair<std::string, TestMesh>> cases = {
      {"sphere", jittered(icosphere(2), 0.08, 1)},   {"slivers", sliverSphere(1)},
      {"grid", jittered(planarGrid(8, 6), 0.05, 2)}, {"cylinder", jittered(cylinder(1., 1., 14, 5), 0.1, 3)},
      {"fan", jittered(nonManifoldFan(6), 0.05, 4)}, {"torus", sliverTorus(1., 0.4, 10, 6)}};
  for (auto& [name, test] : cases) {
    for (bool manifold : {false, true}) {
      if (manifold && name == "fan") continue;
      std::unique_ptr<SurfaceMesh> a, b;
      std::unique_ptr<VertexPositionGeometry> ga, gb;
      if (manifold) {
        std::tie(a, ga) = makeManifold(test);
        std::tie(b, gb) = makeManifold(test);
      } else {
        std::tie(a, ga) = makeGeneral(test);
        std::tie(b, gb) = makeGeneral(test);
      }
      ga->requireEdgeLengths();
      gb->requireEdgeLengths();
      EdgeData<double> la = ga->edgeLengths, lb = gb->edgeLengths;
      const size_t nKernel = flipToDelaunay(*a, la);
      const size_t nLoop = referenceFlipLoop(*b, lb, 1e-6);
      const std::string label = name + (manifold ? " manifold" : " general");
      if (name != "fan") EXPECT_GT(nKernel, 0u) << label; // the fan has no interior manifold edge
      EXPECT_EQ(nKernel, nLoop) << label;
      a->validateConnectivity();
      EXPECT_TRUE(a->isCompressed()) << label;
      EXPECT_EQ(a->getFaceVertexList(), b->getFaceVertexList()) << label;
      for (Edge e : a->edges()) {
        EXPECT_NEAR(la[e], lb[b->edge(e.getIndex())], 1e-12 * (1 + lb[b->edge(e.getIndex())])) << label;
        EXPECT_EQ(e.halfedge().getIndex(), b->edge(e.getIndex()).halfedge().getIndex()) << label;
        if (isFlippable(e)) EXPECT_GE(edgeCotanWeight(e, la), -1e-6 * 1.0001) << label << " e" << e.getIndex();
      }
      for (Vertex v : a->vertices()) EXPECT_EQ(v.halfedge().getIndex(), b->vertex(v.getIndex()).halfedge().getIndex());
    }
  }
}

TEST(RobustFlipToDelaunay, BoundaryAndNonManifoldEdgesStay) {
  auto [mesh, geom] = makeGeneral(jittered(nonManifoldFan(5), 0.2, 7));
  geom->requireEdgeLengths();
  EdgeData<double> l = geom->edgeLengths;
  flipToDelaunay(*mesh, l);
  // The spine 0–1 (five faces) and every boundary edge keep their vertices and lengths.
  for (Edge e : mesh->edges()) {
    if (!e.isManifold() || e.isBoundary()) {
      EXPECT_EQ(l[e], geom->edgeLengths[e]);
    }
  }
  EXPECT_EQ(mesh->getFaceVertexList(),
            std::vector<std::vector<size_t>>({{0, 1, 2}, {0, 1, 3}, {0, 1, 4}, {0, 1, 5}, {0, 1, 6}}));
}

TEST(RobustFlipToDelaunay, NonOrientableMeshUsesMeshFlips) {
  auto [mesh, geom] = makeGeneral(jittered(mobiusStrip(16, 3), 0.05, 5));
  geom->requireEdgeLengths();
  EdgeData<double> l = geom->edgeLengths;
  const size_t n = flipToDelaunay(*mesh, l);
  EXPECT_GT(n, 0u);
  mesh->validateConnectivity();
  for (Edge e : mesh->edges()) {
    if (!isFlippable(e)) continue;
    // The weight does not depend on the faces' orientations.
    EXPECT_GE(edgeCotanWeight(e, l), -1e-6 * 1.0001) << "e" << e.getIndex();
  }
  // Intrinsic flips keep the total area.
  double before = 0., after = 0.;
  for (Face f : mesh->faces()) {
    Halfedge h = f.halfedge();
    const double a = l[h.edge()], b = l[h.next().edge()], c = l[h.next().next().edge()];
    const double s = (a + b + c) / 2;
    after += std::sqrt(std::max(0., s * (s - a) * (s - b) * (s - c)));
  }
  auto [orig, origGeom] = makeGeneral(jittered(mobiusStrip(16, 3), 0.05, 5));
  origGeom->requireFaceAreas();
  for (Face f : orig->faces()) before += origGeom->faceAreas[f];
  EXPECT_NEAR(after, before, 1e-10 * before);
}

TEST(RobustFlipToDelaunay, HyperbolicFlipsToo) {
  auto [mesh, geom] = makeGeneral(jittered(icosphere(2), 0.08, 9));
  geom->requireEdgeLengths();
  EdgeData<double> l = geom->edgeLengths;
  EXPECT_GT(flipToDelaunay(*mesh, l, FlipType::Hyperbolic), 0u);
  mesh->validateConnectivity();
  // Penner's Delaunay condition holds everywhere afterwards.
  for (Edge e : mesh->edges()) {
    double score = 0.;
    for (Halfedge h : {e.halfedge(), e.halfedge().sibling()}) {
      const double a = l[h.edge()], b = l[h.next().edge()], c = l[h.next().next().edge()];
      score += -a / (b * c) + b / (c * a) + c / (a * b);
    }
    EXPECT_GE(score, -1e-6 * 1.0001);
  }
}

// ---- The cover on a SurfaceMesh

TEST(RobustTuftedCover, IsClosedOrientedEdgeManifold) {
  for (auto& [name, test] : generatedMeshes()) {
    auto [mesh, geom] = makeGeneral(test);
    geom->requireEdgeLengths();
    EdgeData<double> l = geom->edgeLengths;
    const size_t nFaces = mesh->nFaces(), nSides = mesh->nHalfedges();
    buildIntrinsicTuftedCover(*mesh, l, geom.get());
    mesh->validateConnectivity();
    EXPECT_EQ(mesh->nFaces(), 2 * nFaces) << name;
    EXPECT_EQ(mesh->nEdges(), nSides) << name; // one cover edge per pair of sheets
    EXPECT_TRUE(mesh->isEdgeManifold()) << name;
    EXPECT_TRUE(mesh->isOriented()) << name;
    EXPECT_FALSE(mesh->hasBoundary()) << name;
    for (Edge e : mesh->edges())
      EXPECT_EQ(l[e], norm(geom->vertexPositions[e.firstVertex()] - geom->vertexPositions[e.secondVertex()])) << name;
  }
  auto [manifold, manifoldGeom] = makeManifold(tetrahedron());
  manifoldGeom->requireEdgeLengths();
  EdgeData<double> l = manifoldGeom->edgeLengths;
  EXPECT_NE(errorOf([&] { buildIntrinsicTuftedCover(*manifold, l); }).find("general SurfaceMesh"), std::string::npos);
}

// ---- Mollification

TEST(RobustMollification, GivesTheTriangleInequalityMargin) {
  auto [mesh, geom] = makeGeneral(generatedMeshes()[13].second); // the zero-area grid
  geom->requireEdgeLengths();
  EdgeData<double> l = geom->edgeLengths;
  double mean = 0.;
  for (Edge e : mesh->edges()) mean += l[e];
  mean /= mesh->nEdges();
  mollifyIntrinsic(*mesh, l, 1e-3);
  double slack = INFINITY, shift = INFINITY;
  for (Halfedge h : mesh->interiorHalfedges()) {
    slack = std::min(slack, l[h.edge()] + l[h.next().edge()] - l[h.next().next().edge()]);
  }
  for (Edge e : mesh->edges()) shift = std::min(shift, l[e] - geom->edgeLengths[e]);
  EXPECT_NEAR(slack, 1e-3 * mean, 1e-12); // the degenerate face has exactly the margin
  EXPECT_GT(shift, 0.);
  // Already satisfied: nothing changes.
  EdgeData<double> again = l;
  mollifyIntrinsicAbsolute(*mesh, again, 1e-4 * mean);
  for (Edge e : mesh->edges()) EXPECT_EQ(again[e], l[e]);
}

// ---- Errors

TEST(RobustErrors, NamesTheBadInput) {
  auto [mesh, geom] = makeGeneral(icosphere(1));
  geom->requireEdgeLengths();
  EdgeData<double> l = geom->edgeLengths;
  l[mesh->edge(7)] = std::nan("");
  EXPECT_NE(errorOf([&] { flipToDelaunay(*mesh, l); }).find("edge e7 has length nan"), std::string::npos);
  EXPECT_NE(errorOf([&] { mollifyIntrinsic(*mesh, l); }).find("edge e7"), std::string::npos);
  l[mesh->edge(7)] = -1.;
  EXPECT_NE(errorOf([&] { flipToDelaunay(*mesh, l); }).find("edge e7"), std::string::npos);
  EXPECT_NE(errorOf([&] { buildTuftedLaplacian(*mesh, *geom, -1.); }).find("relativeMollificationFactor"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { buildTuftedLaplacian(*mesh, *geom, INFINITY); }).find("relativeMollificationFactor"),
            std::string::npos);
  auto [other, otherGeom] = makeGeneral(icosphere(1));
  EdgeData<double> foreign(*other, 1.);
  EXPECT_NE(errorOf([&] { flipToDelaunay(*mesh, foreign); }).find("not an EdgeData of this mesh"), std::string::npos);
  geom->inputVertexPositions[mesh->vertex(3)].y = INFINITY;
  geom->refreshQuantities();
  EXPECT_NE(errorOf([&] { buildTuftedLaplacian(*mesh, *geom); }).find("vertex v3 has a non-finite position"),
            std::string::npos);
}

// ---- Edited meshes and threads

// Bitwise equal sparse matrices: the same pattern and the same bits.
bool sameBits(const SparseMatrix<double>& a, const SparseMatrix<double>& b) {
  if (a.rows() != b.rows() || a.nonZeros() != b.nonZeros()) return false;
  for (Eigen::Index k = 0; k <= a.outerSize(); k++) {
    if (a.outerIndexPtr()[k] != b.outerIndexPtr()[k]) return false;
  }
  for (Eigen::Index k = 0; k < a.nonZeros(); k++) {
    if (a.innerIndexPtr()[k] != b.innerIndexPtr()[k]) return false;
    if (std::memcmp(a.valuePtr() + k, b.valuePtr() + k, sizeof(double)) != 0) return false;
  }
  return true;
}

TEST(RobustTuftedLaplacian, SameBitsForAnyThreadCount) {
  // 15,360 triangles: the cover's 46,080 edges run the parallel loops (20,000 iterations and up).
  auto [mesh, geom] = makeGeneral(sliverSphere(4));
  const int threads = getNumThreads();
  setNumThreads(1);
  auto [L1, M1] = buildTuftedLaplacian(*mesh, *geom, 1e-5);
  setNumThreads(2);
  auto [L2, M2] = buildTuftedLaplacian(*mesh, *geom, 1e-5);
  setNumThreads(3);
  auto [L3, M3] = buildTuftedLaplacian(*mesh, *geom, 1e-5);
  setNumThreads(threads);
  EXPECT_TRUE(sameBits(L1, L2));
  EXPECT_TRUE(sameBits(L1, L3));
  EXPECT_TRUE(sameBits(M1, M2));
  EXPECT_TRUE(sameBits(M1, M3));
}

// An edited (uncompressed) mesh is read through a compressed copy: the result is that of the
// compressed mesh, bit for bit.
TEST(RobustTuftedLaplacian, EditedMeshEqualsItsCompressedForm) {
  auto [mesh, geom] = makeGeneral(sliverSphere(1));
  mesh->duplicateFace(mesh->face(0));
  ASSERT_FALSE(mesh->isCompressed());
  auto [L, M] = buildTuftedLaplacian(*mesh, *geom, 1e-5);
  expectRobustOperator(*mesh, L, M, mollifiedArea(*mesh, *geom, 1e-5), "duplicated face");
  mesh->compress();
  geom->refreshQuantities();
  auto [Lc, Mc] = buildTuftedLaplacian(*mesh, *geom, 1e-5);
  EXPECT_TRUE(sameBits(L, Lc));
  EXPECT_TRUE(sameBits(M, Mc));
}

} // namespace
