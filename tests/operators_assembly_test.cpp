// Direct compressed assembly of the operators (src/operators/coupling_pattern.h): the same
// matrices as a plain triplet assembly written from the definitions (docs/QUANTITIES.md, Operators), the same sparsity
// pattern as Eigen's setFromTriplets (duplicates summed, zeros kept), and bitwise-identical
// results for any thread count.

#include "operators_test_helpers.h"

#include "../src/operators/coupling_pattern.h"

#include "geometrycentral/utilities/parallel.h"

#include <cstring>

using namespace geometrycentral;
using namespace geometrycentral::surface;
using namespace meshq_test;

namespace {

template <typename T>
Eigen::SparseMatrix<T> fromTriplets(size_t rows, size_t cols, const std::vector<Eigen::Triplet<T>>& triplets) {
  Eigen::SparseMatrix<T> m(rows, cols);
  m.setFromTriplets(triplets.begin(), triplets.end());
  return m;
}

Complex complexOf(Vector2 v) { return {v.x, v.y}; }

// ---- Triplet assemblies, one loop per definition (element handles, no shared code with src/).

RealSparse tripletCotanLaplacian(SurfaceMesh& mesh, IntrinsicGeometryInterface& g) {
  g.requireEdgeCotanWeights();
  std::vector<Eigen::Triplet<double>> t;
  for (Edge e : mesh.edges()) {
    size_t i = e.halfedge().tailVertex().getIndex(), j = e.halfedge().tipVertex().getIndex();
    double w = g.edgeCotanWeights[e];
    t.emplace_back(i, i, w);
    t.emplace_back(j, j, w);
    t.emplace_back(i, j, -w);
    t.emplace_back(j, i, -w);
  }
  return fromTriplets(mesh.nVertices(), mesh.nVertices(), t);
}

RealSparse tripletGalerkinMass(SurfaceMesh& mesh, IntrinsicGeometryInterface& g) {
  g.requireFaceAreas();
  std::vector<Eigen::Triplet<double>> t;
  for (Face f : mesh.faces()) {
    std::vector<size_t> v;
    for (Vertex w : f.adjacentVertices()) v.push_back(w.getIndex());
    for (size_t a = 0; a < 3; a++) {
      for (size_t b = 0; b < 3; b++) t.emplace_back(v[a], v[b], g.faceAreas[f] / (a == b ? 6. : 12.));
    }
  }
  return fromTriplets(mesh.nVertices(), mesh.nVertices(), t);
}

ComplexSparse tripletVertexConnection(SurfaceMesh& mesh, IntrinsicGeometryInterface& g) {
  g.requireEdgeCotanWeights();
  g.requireTransportVectorsAlongHalfedge();
  std::vector<Eigen::Triplet<Complex>> t;
  for (Edge e : mesh.edges()) {
    size_t i = e.halfedge().tailVertex().getIndex(), j = e.halfedge().tipVertex().getIndex();
    double w = g.edgeCotanWeights[e];
    Complex r = complexOf(g.transportVectorsAlongHalfedge[e.halfedge()]); // i's frame → j's frame
    t.emplace_back(i, i, w);
    t.emplace_back(j, j, w);
    t.emplace_back(j, i, -w * r);
    t.emplace_back(i, j, -w * std::conj(r));
  }
  return fromTriplets(mesh.nVertices(), mesh.nVertices(), t);
}

ComplexSparse tripletFaceConnection(SurfaceMesh& mesh, IntrinsicGeometryInterface& g) {
  g.requireTransportVectorsAcrossHalfedge();
  std::vector<Eigen::Triplet<Complex>> t;
  for (Face f : mesh.faces()) {
    size_t i = f.getIndex();
    double shared = 0;
    for (Halfedge h : f.adjacentHalfedges()) {
      Edge e = h.edge();
      if (e.isBoundary() || !e.isManifold()) continue;
      Halfedge other = h.twin();
      // −T[other] carries the neighbour's vectors into f; taken as the conjugate of T[h].
      t.emplace_back(i, other.face().getIndex(), -std::conj(complexOf(g.transportVectorsAcrossHalfedge[h])));
      shared += 1;
    }
    t.emplace_back(i, i, shared);
  }
  return fromTriplets(mesh.nFaces(), mesh.nFaces(), t);
}

RealSparse tripletCrouzeixRaviart(SurfaceMesh& mesh, IntrinsicGeometryInterface& g) {
  g.requireHalfedgeCotanWeights();
  std::vector<Eigen::Triplet<double>> t;
  for (Face f : mesh.faces()) {
    for (Halfedge h : f.adjacentHalfedges()) {
      size_t a = h.next().edge().getIndex(), b = h.next().next().edge().getIndex();
      double w = 2. * 2. * g.halfedgeCotanWeights[h];
      t.emplace_back(a, a, w);
      t.emplace_back(b, b, w);
      t.emplace_back(a, b, -w);
      t.emplace_back(b, a, -w);
    }
  }
  return fromTriplets(mesh.nEdges(), mesh.nEdges(), t);
}

ComplexSparse tripletCrouzeixRaviartConnection(SurfaceMesh& mesh, IntrinsicGeometryInterface& g) {
  g.requireHalfedgeCotanWeights();
  g.requireCornerAngles();
  std::vector<Eigen::Triplet<Complex>> t;
  for (Face f : mesh.faces()) {
    for (Halfedge h : f.adjacentHalfedges()) {
      Halfedge ha = h.next(), hb = ha.next();
      size_t a = ha.edge().getIndex(), b = hb.edge().getIndex();
      double w = 4. * g.halfedgeCotanWeights[h];
      // The corner between a and b is at hb's tail; ρ = −e^{−iθ}.
      double theta = g.cornerAngles[hb.corner()];
      Complex rho = -std::exp(Complex(0., -theta)) * (ha.orientation() == hb.orientation() ? 1. : -1.);
      t.emplace_back(a, a, w);
      t.emplace_back(b, b, w);
      t.emplace_back(a, b, -w * rho);
      t.emplace_back(b, a, -w * std::conj(rho));
    }
  }
  return fromTriplets(mesh.nEdges(), mesh.nEdges(), t);
}

RealSparse tripletD0(SurfaceMesh& mesh) {
  std::vector<Eigen::Triplet<double>> t;
  for (Edge e : mesh.edges()) {
    t.emplace_back(e.getIndex(), e.halfedge().tipVertex().getIndex(), 1.);
    t.emplace_back(e.getIndex(), e.halfedge().tailVertex().getIndex(), -1.);
  }
  return fromTriplets(mesh.nEdges(), mesh.nVertices(), t);
}

RealSparse tripletD1(SurfaceMesh& mesh) {
  std::vector<Eigen::Triplet<double>> t;
  for (Face f : mesh.faces()) {
    for (Halfedge h : f.adjacentHalfedges())
      t.emplace_back(f.getIndex(), h.edge().getIndex(), h.orientation() ? 1. : -1.);
  }
  return fromTriplets(mesh.nFaces(), mesh.nEdges(), t);
}

template <typename T>
::testing::AssertionResult agrees(const Eigen::SparseMatrix<T>& direct, const Eigen::SparseMatrix<T>& triplet,
                                  double tol) {
  ::testing::AssertionResult pattern = samePattern(direct, triplet);
  if (!pattern) return pattern;
  double gap = relativeDifference(direct, triplet);
  if (gap <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "relative difference " << gap;
}

template <typename T>
bool bitwiseEqual(const Eigen::SparseMatrix<T>& a, const Eigen::SparseMatrix<T>& b) {
  return samePattern(a, b) && std::memcmp(a.valuePtr(), b.valuePtr(), sizeof(T) * a.nonZeros()) == 0;
}

} // namespace

TEST(OperatorsAssembly, DirectAssemblyEqualsATripletAssemblyOfTheDefinitions) {
  for (const TestMesh& surface : {icosphere(2), cylinder(1., 2., 11, 4), twoComponents(),
                                  heightField(5, 4, [](double x, double y) { return x * y; })}) {
    forBothModes(surface, [](SurfaceMesh& mesh, VertexPositionGeometry& g) {
      g.requireCotanLaplacian();
      g.requireVertexGalerkinMassMatrix();
      g.requireVertexConnectionLaplacian();
      g.requireFaceConnectionLaplacian();
      g.requireCrouzeixRaviartLaplacian();
      g.requireCrouzeixRaviartConnectionLaplacian();
      g.requireDECOperators();
      EXPECT_TRUE(agrees(g.cotanLaplacian, tripletCotanLaplacian(mesh, g), 1e-15));
      EXPECT_TRUE(agrees(g.vertexGalerkinMassMatrix, tripletGalerkinMass(mesh, g), 1e-15));
      EXPECT_TRUE(agrees(g.vertexConnectionLaplacian, tripletVertexConnection(mesh, g), 1e-15));
      EXPECT_TRUE(agrees(g.faceConnectionLaplacian, tripletFaceConnection(mesh, g), 1e-15));
      EXPECT_TRUE(agrees(g.crouzeixRaviartLaplacian, tripletCrouzeixRaviart(mesh, g), 1e-15));
      // The direct one uses the law of cosines, the triplet one the corner angles.
      EXPECT_TRUE(agrees(g.crouzeixRaviartConnectionLaplacian, tripletCrouzeixRaviartConnection(mesh, g), 1e-12));
      EXPECT_TRUE(agrees(g.d0, tripletD0(mesh), 0.));
      EXPECT_TRUE(agrees(g.d1, tripletD1(mesh), 0.));
    });
  }
}

TEST(OperatorsAssembly, ResultsAreBitwiseIdenticalForAnyThreadCount) {
  auto [mesh, geometry] = makeManifold(torus(3., 1., 60, 30));
  auto assembleAll = [&](int threads) {
    setNumThreads(threads);
    geometry->refreshQuantities();
    geometry->requireCotanLaplacian();
    geometry->requireVertexGalerkinMassMatrix();
    geometry->requireVertexConnectionLaplacian();
    geometry->requireCrouzeixRaviartConnectionLaplacian();
    geometry->requireDECOperators();
    return std::make_tuple(geometry->cotanLaplacian, geometry->vertexGalerkinMassMatrix,
                           geometry->vertexConnectionLaplacian, geometry->crouzeixRaviartConnectionLaplacian,
                           geometry->d1);
  };
  auto serial = assembleAll(1);
  auto parallel = assembleAll(2);
  setNumThreads(0);
  EXPECT_TRUE(bitwiseEqual(std::get<0>(serial), std::get<0>(parallel)));
  EXPECT_TRUE(bitwiseEqual(std::get<1>(serial), std::get<1>(parallel)));
  EXPECT_TRUE(bitwiseEqual(std::get<2>(serial), std::get<2>(parallel)));
  EXPECT_TRUE(bitwiseEqual(std::get<3>(serial), std::get<3>(parallel)));
  EXPECT_TRUE(bitwiseEqual(std::get<4>(serial), std::get<4>(parallel)));
}

TEST(OperatorsAssembly, CoupledAssemblySumsDuplicatesLikeSetFromTriplets) {
  // Couplings that repeat (multi-edges), run both ways, sit on the diagonal (a == b) or are absent;
  // column 4 has no coupling at all and still stores its diagonal.
  const size_t n = 6;
  std::vector<size_t> ends = {0, 1, 1, 0, 2, 3, INVALID_IND, INVALID_IND, 3, 3, 5, 0, 0, 1};
  std::vector<double> diagonal = {1., 2., 3., 0., 5., 6., 7.}, off = {10., 20., 30., 0., 50., 60., 70.};
  RealSparse direct;
  assembleCoupledMatrix<double>(
      n, ends.size() / 2, [&](size_t k) { return std::make_pair(ends[2 * k], ends[2 * k + 1]); },
      [&](size_t k, int side) {
        return CouplingContribution<double>{diagonal[k], off[k] + side};
      },
      direct);
  std::vector<Eigen::Triplet<double>> t;
  for (size_t i = 0; i < n; i++) t.emplace_back(i, i, 0.);
  for (size_t k = 0; k < ends.size() / 2; k++) {
    if (ends[2 * k] == INVALID_IND) continue;
    size_t a = ends[2 * k], b = ends[2 * k + 1];
    t.emplace_back(a, a, diagonal[k]);
    t.emplace_back(b, b, diagonal[k]);
    t.emplace_back(b, a, off[k]);
    t.emplace_back(a, b, off[k] + 1);
  }
  RealSparse expected = fromTriplets(n, n, t);
  EXPECT_TRUE(agrees(direct, expected, 0.));
  EXPECT_EQ(direct.coeff(1, 0), 10. + 21. + 70.);
  EXPECT_EQ(direct.coeff(3, 3), 3. + 2 * 5. + 50. + 51.);
  EXPECT_EQ(direct.coeff(4, 4), 0.);
}
