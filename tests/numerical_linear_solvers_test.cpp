// numerical/linear_solvers.h: every solver on both backends (SuiteSparse when the build has it, and
// Eigen, selected in-process by solvers::ScopedSolverBackend), checked by backward error, against
// dense factorisations of the same small systems, against closed forms on the sphere, and against
// each other. Bad matrices must throw.
//
// Backward error of a solve: ‖A x − b‖ / (‖A‖₁ ‖x‖ + ‖b‖); a backward-stable direct solver gives a
// small multiple of the unit roundoff (1.1e-16), and 1e-14 leaves room for the growth factor.

#include "geometrycentral/numerical/linear_solvers.h"

#include "geometrycentral/numerical/linear_algebra_utilities.h"
#include "geometrycentral/surface/meshio.h"
#include "geometrycentral/utilities/parallel.h"
#include "numerical/solver_backend.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <complex>
#include <cstring>
#include <functional>
#include <random>
#include <thread>

using namespace geometrycentral;
using namespace geometrycentral::surface;
using solvers::Backend;

namespace meshq_test {
namespace {

using cd = std::complex<double>;

std::vector<Backend> backends() {
  std::vector<Backend> b{Backend::Eigen};
  if (solvers::suiteSparseAvailable()) b.insert(b.begin(), Backend::SuiteSparse);
  return b;
}

// Runs f(backend) once per backend, under that backend, and returns the results.
template <typename F>
auto onEachBackend(F f) {
  std::vector<decltype(f(Backend::Eigen))> results;
  for (Backend b : backends()) {
    SCOPED_TRACE(solvers::backendName(b));
    solvers::ScopedSolverBackend scope(b);
    results.push_back(f(b));
  }
  return results;
}

template <typename T>
double norm1(const SparseMatrix<T>& A) { // max column sum
  double best = 0;
  for (Eigen::Index j = 0; j < A.outerSize(); j++) {
    double s = 0;
    for (typename SparseMatrix<T>::InnerIterator it(A, j); it; ++it) s += std::abs(it.value());
    best = std::max(best, s);
  }
  return best;
}

template <typename T>
double backwardError(const SparseMatrix<T>& A, const Vector<T>& x, const Vector<T>& b) {
  return residual(A, x, b) / (norm1(A) * static_cast<double>(x.norm()) + static_cast<double>(b.norm()));
}

template <typename T>
Vector<T> randomVector(Eigen::Index n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  Vector<T> v(n);
  for (Eigen::Index i = 0; i < n; i++) {
    if constexpr (std::is_same<T, cd>::value) {
      double re = u(rng);
      v[i] = cd(re, u(rng));
    } else {
      v[i] = static_cast<T>(u(rng));
    }
  }
  return v;
}

template <typename T>
double relativeDifference(const Vector<T>& a, const Vector<T>& b) {
  return static_cast<double>((a - b).norm() / b.norm());
}

struct Operators {
  SparseMatrix<double> L, M;
  SparseMatrix<cd> connectionL;
  Vector<double> positionsZ;
};

Operators operatorsOf(VertexPositionGeometry& g) {
  g.requireCotanLaplacian();
  g.requireVertexLumpedMassMatrix();
  g.requireVertexConnectionLaplacian();
  g.requireVertexPositions();
  Operators o{g.cotanLaplacian, g.vertexLumpedMassMatrix, g.vertexConnectionLaplacian, {}};
  o.positionsZ.resize(g.mesh.nVertices());
  for (size_t i = 0; i < g.mesh.nVertices(); i++) o.positionsZ[i] = g.vertexPositions[i].z;
  return o;
}

Operators icosphereOperators(int subdivisions) {
  auto [mesh, g] = makeManifold(icosphere(subdivisions));
  return operatorsOf(*g);
}

// A with row and column `pinned` removed (Dirichlet condition at one vertex).
SparseMatrix<double> withoutRowAndColumn(const SparseMatrix<double>& A, Eigen::Index pinned) {
  std::vector<Eigen::Triplet<double>> t;
  for (Eigen::Index j = 0; j < A.outerSize(); j++) {
    for (SparseMatrix<double>::InnerIterator it(A, j); it; ++it) {
      if (it.row() == pinned || it.col() == pinned) continue;
      t.emplace_back(it.row() - (it.row() > pinned), it.col() - (it.col() > pinned), it.value());
    }
  }
  SparseMatrix<double> out(A.rows() - 1, A.cols() - 1);
  out.setFromTriplets(t.begin(), t.end());
  return out;
}

template <typename T>
SparseMatrix<T> shifted(const SparseMatrix<T>& L, const SparseMatrix<double>& M, double eps) {
  SparseMatrix<T> A = L + (eps * M).template cast<T>();
  A.makeCompressed();
  return A;
}

// ---- Positive definite solves

// On the unit sphere Δz = −2z, so (L + εM) u = M z has u ≈ z / (2 + ε); the solve is checked by its
// backward error and the discretisation by the O(h²) convergence of u to that closed form.
TEST(LinearSolvers, PositiveDefinitePoissonOnTheSphereConverges) {
  std::vector<double> errors;
  for (int s : {2, 3, 4}) {
    Operators o = icosphereOperators(s);
    SparseMatrix<double> A = shifted(o.L, o.M, 1e-8);
    Vector<double> b = o.M * o.positionsZ;
    std::vector<Vector<double>> x = onEachBackend([&](Backend) {
      PositiveDefiniteSolver<double> solver(A);
      Vector<double> u = solver.solve(b);
      EXPECT_LT(backwardError(A, u, b), 1e-14);
      return u;
    });
    // A's condition number is about 1e9 (its smallest eigenvalue 1e-8 belongs to the constants), and
    // rounding leaves errors of κ·u along the constants, where the backends may differ; orthogonal to
    // them A is well conditioned and the backends agree to rounding.
    auto withoutMean = [&](const Vector<double>& u) -> Vector<double> {
      return u - Vector<double>::Constant(u.size(), (o.M * u).sum() / o.M.sum());
    };
    for (size_t i = 1; i < x.size(); i++) {
      EXPECT_LT(relativeDifference(x[i], x[0]), 1e-5);
      EXPECT_LT(relativeDifference<double>(withoutMean(x[i]), withoutMean(x[0])), 1e-10);
    }
    errors.push_back(relativeDifference<double>(x[0], o.positionsZ / (2 + 1e-8)));
  }
  EXPECT_LT(errors[0], 0.05);
  EXPECT_LT(errors[1], 0.35 * errors[0]);
  EXPECT_LT(errors[2], 0.35 * errors[1]);
}

// The Laplacian with one vertex pinned (Dirichlet): SPD, on a real mesh; the factorisation is kept
// and reused for several right-hand sides.
TEST(LinearSolvers, PositiveDefinitePinnedLaplacianOnRealMeshes) {
  MESHQ_REQUIRE_SHARED_MESHES();
  for (std::string name : {"spot.obj", "cow.obj"}) {
    SCOPED_TRACE(name);
    std::unique_ptr<SurfaceMesh> mesh;
    std::unique_ptr<VertexPositionGeometry> g;
    std::tie(mesh, g) = readSurfaceMesh(sharedMeshPath(name));
    Operators o = operatorsOf(*g);
    SparseMatrix<double> A = withoutRowAndColumn(o.L, 0);
    std::vector<Vector<double>> rhs{randomVector<double>(A.rows(), 1), randomVector<double>(A.rows(), 2)};
    std::vector<std::vector<Vector<double>>> x = onEachBackend([&](Backend) {
      PositiveDefiniteSolver<double> solver(A);
      std::vector<Vector<double>> out(rhs.size());
      for (size_t i = 0; i < rhs.size(); i++) {
        solver.solve(out[i], rhs[i]);
        EXPECT_LT(backwardError(A, out[i], rhs[i]), 1e-14);
      }
      DenseMatrix<double> B(A.rows(), 2), X;
      B << rhs[0], rhs[1];
      solver.solve(X, B); // both at once: the same solutions
      EXPECT_LT(relativeDifference<double>(X.col(0), out[0]), 1e-12);
      EXPECT_LT(relativeDifference<double>(X.col(1), out[1]), 1e-12);
      return out;
    });
    for (size_t k = 1; k < x.size(); k++) {
      for (size_t i = 0; i < rhs.size(); i++) EXPECT_LT(relativeDifference(x[k][i], x[0][i]), 1e-9);
    }
  }
}

// The connection Laplacian (complex Hermitian) plus εM: positive definite on the sphere, whose
// Euler characteristic leaves no parallel field.
TEST(LinearSolvers, ComplexConnectionLaplacianSolves) {
  Operators o = icosphereOperators(3);
  SparseMatrix<cd> A = shifted(o.connectionL, o.M, 1e-6);
  Vector<cd> b = randomVector<cd>(A.rows(), 3);
  std::vector<std::vector<Vector<cd>>> x = onEachBackend([&](Backend) {
    Vector<cd> pd = solvePositiveDefinite(A, b);
    Vector<cd> lu = solveSquare(A, b);
    Vector<cd> qr = solve(A, b);
    EXPECT_LT(backwardError(A, pd, b), 1e-14);
    EXPECT_LT(backwardError(A, lu, b), 1e-14);
    EXPECT_LT(backwardError(A, qr, b), 1e-13);
    return std::vector<Vector<cd>>{pd, lu, qr};
  });
  for (auto& r : x) {
    for (auto& v : r) EXPECT_LT(relativeDifference(v, x[0][0]), 1e-9);
  }
}

// float: Eigen factors in float, SuiteSparse in double; both must be accurate to float precision.
TEST(LinearSolvers, SinglePrecisionSolves) {
  Operators o = icosphereOperators(3);
  SparseMatrix<float> A = shifted(o.L, o.M, 1.).cast<float>(); // well conditioned (κ ≈ 1e3)
  Vector<float> b = randomVector<float>(A.rows(), 4);
  SparseMatrix<double> Ad = A.cast<double>();
  Vector<double> exact = solvePositiveDefinite<double>(Ad, b.cast<double>());
  onEachBackend([&](Backend) {
    std::vector<Vector<float>> x{solvePositiveDefinite(A, b), solveSquare(A, b), solve(A, b)};
    for (const Vector<float>& xi : x) {
      EXPECT_LT(backwardError(A, xi, b), 1e-5);
      EXPECT_LT(relativeDifference<double>(xi.cast<double>(), exact), 1e-3);
    }
    return 0;
  });
}

// ---- Square (LU) solves of a non-symmetric system: L + M plus a skew-symmetric convection term.
TEST(LinearSolvers, SquareSolverOnNonSymmetricSystem) {
  Operators o = icosphereOperators(3);
  SparseMatrix<double> skew = o.L;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (Eigen::Index j = 0; j < skew.outerSize(); j++) {
    for (SparseMatrix<double>::InnerIterator it(skew, j); it; ++it) it.valueRef() = it.row() < it.col() ? u(rng) : 0.;
  }
  SparseMatrix<double> S = skew - SparseMatrix<double>(skew.transpose());
  SparseMatrix<double> A = o.L + o.M + S;
  A.makeCompressed();
  Vector<double> b = randomVector<double>(A.rows(), 6);
  Vector<double> dense = DenseMatrix<double>(A).partialPivLu().solve(b);
  onEachBackend([&](Backend) {
    SquareSolver<double> solver(A);
    Vector<double> x = solver.solve(b);
    EXPECT_LT(backwardError(A, x, b), 1e-14);
    EXPECT_LT(relativeDifference(x, dense), 1e-10);
    return 0;
  });
}

// ---- Least squares (Solver): skinny, wide and rank-deficient, against dense formulas.

SparseMatrix<double> randomSparse(Eigen::Index rows, Eigen::Index cols, double density, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Eigen::Triplet<double>> t;
  for (Eigen::Index i = 0; i < rows; i++) {
    for (Eigen::Index j = 0; j < cols; j++) {
      if (std::abs(u(rng)) < density || i == j) t.emplace_back(i, j, u(rng) + (i == j ? 2. : 0.));
    }
  }
  SparseMatrix<double> A(rows, cols);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

TEST(LinearSolvers, LeastSquaresSkinnyMatchesNormalEquations) {
  SparseMatrix<double> A = randomSparse(120, 40, 0.08, 7);
  Vector<double> b = randomVector<double>(120, 8);
  DenseMatrix<double> D(A);
  Vector<double> dense = (D.transpose() * D).ldlt().solve(D.transpose() * b); // full column rank
  onEachBackend([&](Backend) {
    Solver<double> solver(A);
    EXPECT_EQ(solver.rank(), 40u);
    Vector<double> x = solver.solve(b);
    EXPECT_LT(relativeDifference(x, dense), 1e-10);
    // Optimality: the residual is orthogonal to the columns.
    EXPECT_LT((D.transpose() * (D * x - b)).norm(), 1e-12 * D.norm() * b.norm());
    return 0;
  });
}

TEST(LinearSolvers, LeastSquaresWideGivesMinimumNorm) {
  SparseMatrix<double> A = randomSparse(30, 90, 0.08, 9);
  Vector<double> b = randomVector<double>(30, 10);
  DenseMatrix<double> D(A);
  Vector<double> dense = D.transpose() * (D * D.transpose()).ldlt().solve(b); // x = Aᵀ(AAᵀ)⁻¹b
  onEachBackend([&](Backend) {
    Solver<double> solver(A);
    EXPECT_EQ(solver.rank(), 30u);
    Vector<double> x = solver.solve(b);
    EXPECT_LT(backwardError(A, x, b), 1e-14);
    EXPECT_LT(relativeDifference(x, dense), 1e-10);
    return 0;
  });
  // Complex wide: the minimum-norm solution Aᴴ(AAᴴ)⁻¹b.
  SparseMatrix<cd> C = (A.cast<cd>() + cd(0, 1) * randomSparse(30, 90, 0.05, 11).cast<cd>()).pruned();
  Vector<cd> bc = randomVector<cd>(30, 12);
  DenseMatrix<cd> DC(C);
  Vector<cd> denseC = DC.adjoint() * (DC * DC.adjoint()).ldlt().solve(bc);
  onEachBackend([&](Backend) {
    Vector<cd> x = solve(C, bc);
    EXPECT_LT(relativeDifference(x, denseC), 1e-10);
    return 0;
  });
}

TEST(LinearSolvers, LeastSquaresRankDeficientReportsRank) {
  // Column 5 duplicates column 3: rank 39 of 40; the solution is still a least-squares minimiser.
  SparseMatrix<double> A0 = randomSparse(100, 40, 0.1, 13);
  DenseMatrix<double> D(A0);
  D.col(5) = D.col(3);
  SparseMatrix<double> A = D.sparseView();
  Vector<double> b = randomVector<double>(100, 14);
  Vector<double> best = D.completeOrthogonalDecomposition().solve(b);
  onEachBackend([&](Backend) {
    Solver<double> solver(A);
    EXPECT_EQ(solver.rank(), 39u);
    Vector<double> x = solver.solve(b);
    EXPECT_NEAR((D * x - b).norm(), (D * best - b).norm(), 1e-10 * b.norm());
    return 0;
  });
}

// ---- Eigenproblems

// The smallest 16 eigenvalues of −Δ on the unit sphere are l(l+1), multiplicity 2l+1, l = 0..3.
// Returns max relative error over l ≥ 1 (and checks λ₀ ≈ 0, M-orthonormality, the residuals).
double sphereEigenvalueError(int subdivisions, Backend) {
  Operators o = icosphereOperators(subdivisions);
  SparseMatrix<double> A = shifted(o.L, o.M, 1e-8);
  std::vector<Vector<double>> v = smallestKEigenvectorsPositiveDefinite(A, o.M, 16);
  EXPECT_EQ(v.size(), 16u);
  double error = 0;
  size_t k = 0;
  for (int l = 0; l <= 3; l++) {
    for (int copy = 0; copy < 2 * l + 1; copy++, k++) {
      double lambda = v[k].dot(o.L * v[k]);
      if (l == 0) {
        EXPECT_NEAR(lambda, 0., 1e-9);
      } else {
        error = std::max(error, std::abs(lambda / (l * (l + 1)) - 1.));
      }
      EXPECT_LT(eigenvectorResidual(A, o.M, v[k]), 1e-6);
      for (size_t j = 0; j <= k; j++) EXPECT_NEAR(v[j].dot(o.M * v[k]), j == k ? 1. : 0., 1e-10);
    }
  }
  return error;
}

TEST(LinearSolvers, SphereSpectrumConvergesUnderRefinement) {
  onEachBackend([&](Backend b) {
    double e2 = sphereEigenvalueError(2, b), e3 = sphereEigenvalueError(3, b), e4 = sphereEigenvalueError(4, b);
    EXPECT_LT(e2, 0.06);
    EXPECT_LT(e3, 0.3 * e2); // second order: ratio ≈ 1/4
    EXPECT_LT(e4, 0.3 * e3);
    return 0;
  });
}

// The dense generalised eigenvalues of (E, M) on a small mesh, ascending.
Vector<double> denseEigenvalues(const SparseMatrix<double>& E, const SparseMatrix<double>& M) {
  Eigen::GeneralizedSelfAdjointEigenSolver<DenseMatrix<double>> es{DenseMatrix<double>(E), DenseMatrix<double>(M)};
  return es.eigenvalues();
}

TEST(LinearSolvers, EigenvectorsMatchDenseSolverOnSmallMesh) {
  Operators o = icosphereOperators(1); // 42 vertices
  SparseMatrix<double> E = shifted(o.L, o.M, 1.);
  Vector<double> lambda = denseEigenvalues(E, o.M);
  onEachBackend([&](Backend) {
    Vector<double> s = smallestEigenvectorPositiveDefinite(E, o.M);
    EXPECT_NEAR(s.dot(o.M * s), 1., 1e-12);
    EXPECT_NEAR(s.dot(E * s), lambda[0], 1e-10);
    Vector<double> q = smallestEigenvectorSquare(E, o.M);
    EXPECT_NEAR(q.dot(o.M * q), 1., 1e-12);
    EXPECT_NEAR(q.dot(E * q), lambda[0], 1e-10);
    Vector<double> big = largestEigenvector(E, o.M, 400);
    EXPECT_NEAR(big.dot(o.M * big), 1., 1e-12);
    EXPECT_NEAR(big.dot(E * big) / lambda[lambda.size() - 1], 1., 1e-6);
    std::vector<Vector<double>> tol = smallestKEigenvectorsPositiveDefiniteTol(E, o.M, 10, 1e-9);
    for (size_t k = 0; k < tol.size(); k++) {
      EXPECT_LE(eigenvectorResidual(E, o.M, tol[k]), 1e-9);
      EXPECT_NEAR(tol[k].dot(E * tol[k]), lambda[k], 1e-7 * lambda[k]);
    }
    return 0;
  });
}

TEST(LinearSolvers, ComplexEigenvectorsOfConnectionLaplacian) {
  Operators o = icosphereOperators(2);
  SparseMatrix<cd> E = shifted(o.connectionL, o.M, 1e-8);
  SparseMatrix<cd> M = o.M.cast<cd>();
  std::vector<std::vector<Vector<cd>>> v =
      onEachBackend([&](Backend) { return smallestKEigenvectorsPositiveDefinite(E, M, 4); });
  for (auto& vs : v) {
    for (size_t k = 0; k < vs.size(); k++) {
      EXPECT_NEAR(std::abs(vs[k].dot(M * vs[k])), 1., 1e-12);
      EXPECT_LT(eigenvectorResidual(E, M, vs[k]), 1e-6);
      // The two backends give the same Ritz values.
      EXPECT_NEAR(std::real(vs[k].dot(E * vs[k])), std::real(v[0][k].dot(E * v[0][k])), 1e-8);
    }
  }
}

// ---- Bad input

template <typename F>
void expectThrowWith(F f, const std::string& needle) {
  std::string message = errorOf(f);
  EXPECT_NE(message.find(needle), std::string::npos) << "message: '" << message << "', expected '" << needle << "'";
}

TEST(LinearSolvers, BadMatricesThrow) {
  Operators o = icosphereOperators(2);
  SparseMatrix<double> singularL = o.L; // the constant vector spans its kernel
  SparseMatrix<double> indefinite = shifted(o.L, o.M, -3.); // eigenvalues −3, −1 (×3), 3, …
  SparseMatrix<double> nonSquare = randomSparse(5, 4, 0.5, 15);
  SparseMatrix<double> nonSymmetric = o.L + o.M;
  nonSymmetric.coeffRef(0, 1) += 0.5;
  SparseMatrix<double> nonFinite = o.L + o.M;
  nonFinite.coeffRef(3, 3) = std::nan("");
  SparseMatrix<double> good = shifted(o.L, o.M, 1.);
  SparseMatrix<double> exactlySingular(3, 3); // [[1,1,0],[1,1,0],[0,0,1]]
  std::vector<Eigen::Triplet<double>> t{{0, 0, 1}, {0, 1, 1}, {1, 0, 1}, {1, 1, 1}, {2, 2, 1}};
  exactlySingular.setFromTriplets(t.begin(), t.end());
  SparseMatrix<double> empty(0, 0);
  Vector<double> b = Vector<double>::Ones(o.L.rows()), shortB = Vector<double>::Ones(3);

  onEachBackend([&](Backend) {
    expectThrowWith([&] { PositiveDefiniteSolver<double> s(indefinite); }, "not positive definite");
    expectThrowWith([&] { PositiveDefiniteSolver<double> s(singularL); }, "PositiveDefiniteSolver");
    EXPECT_THROW(PositiveDefiniteSolver<double> s(singularL), std::runtime_error);
    expectThrowWith([&] { PositiveDefiniteSolver<double> s(nonSquare); }, "must be square");
    expectThrowWith([&] { PositiveDefiniteSolver<double> s(nonSymmetric); }, "non-Hermitian");
    expectThrowWith([&] { PositiveDefiniteSolver<double> s(nonFinite); }, "non-finite");
    expectThrowWith([&] { PositiveDefiniteSolver<double> s(empty); }, "empty");
    expectThrowWith([&] { SquareSolver<double> s(singularL); }, "singular");
    expectThrowWith([&] { SquareSolver<double> s(exactlySingular); }, "singular");
    expectThrowWith([&] { SquareSolver<double> s(nonSquare); }, "must be square");
    expectThrowWith([&] { SquareSolver<double> s(nonFinite); }, "non-finite");
    expectThrowWith([&] { Solver<double> s(nonFinite); }, "non-finite");
    expectThrowWith([&] { PositiveDefiniteSolver<double>(good).solve(shortB); }, "right-hand side has length 3");
    expectThrowWith([&] { SquareSolver<double>(good).solve(shortB); }, "right-hand side has length 3");
    expectThrowWith([&] { Solver<double>(good).solve(shortB); }, "right-hand side has length 3");
    Vector<double> nanB = b;
    nanB[7] = INFINITY;
    expectThrowWith([&] { PositiveDefiniteSolver<double>(good).solve(nanB); }, "non-finite");
    expectThrowWith([&] { residual(good, shortB, b); }, "sizes do not match");
    // Eigenproblems: sizes, k, an energy matrix that is not positive definite, an unreachable tol.
    SparseMatrix<double> M = o.M;
    expectThrowWith([&] { smallestKEigenvectorsPositiveDefinite(good, M, 0); }, "kEigenvalues = 0");
    expectThrowWith([&] { smallestKEigenvectorsPositiveDefinite(good, M, 1000); }, "kEigenvalues = 1000");
    expectThrowWith([&] { smallestKEigenvectorsPositiveDefinite(good, nonSquare, 2); }, "same size");
    expectThrowWith([&] { smallestEigenvectorPositiveDefinite(indefinite, M); }, "not positive definite");
    SparseMatrix<double> nonSymmetricM = nonSymmetric;
    expectThrowWith([&] { smallestKEigenvectorsPositiveDefinite(good, nonSymmetricM, 2); },
                    "mass matrix: checkHermitian");
    expectThrowWith([&] { smallestEigenvectorSquare(singularL, M); }, "singular");
    expectThrowWith([&] { largestEigenvector(good, indefinite); }, "not positive definite");
    expectThrowWith([&] { eigenvectorResidual(good, M, shortB); }, "vector has length 3");
    return 0;
  });
  SparseMatrix<double> tiny = identityMatrix<double>(4);
  SparseMatrix<double> tinyM = identityMatrix<double>(4);
  tiny.coeffRef(1, 1) = 2;
  expectThrowWith([&] { smallestKEigenvectorsPositiveDefiniteTol(tiny, tinyM, 2, 0.); }, "no convergence");
}

// ---- Threads: two solvers on two threads give the same results as on one.
TEST(LinearSolvers, TwoSolversInTwoThreads) {
  Operators o = icosphereOperators(4);
  SparseMatrix<double> A = shifted(o.L, o.M, 1e-3);
  SparseMatrix<cd> C = shifted(o.connectionL, o.M, 1e-3);
  Vector<double> b = randomVector<double>(A.rows(), 16);
  Vector<cd> bc = randomVector<cd>(C.rows(), 17);
  onEachBackend([&](Backend) {
    Vector<double> serialA = solvePositiveDefinite(A, b);
    Vector<cd> serialC = solveSquare(C, bc);
    Vector<double> xA;
    Vector<cd> xC;
    std::thread t1([&] {
      for (int i = 0; i < 5; i++) xA = solvePositiveDefinite(A, b);
    });
    std::thread t2([&] {
      for (int i = 0; i < 5; i++) xC = solveSquare(C, bc);
    });
    t1.join();
    t2.join();
    EXPECT_LT(relativeDifference(xA, serialA), 1e-14);
    EXPECT_LT(relativeDifference(xC, serialC), 1e-14);
    EXPECT_LT(backwardError(A, xA, b), 1e-14);
    EXPECT_LT(backwardError(C, xC, bc), 1e-14);
    return 0;
  });
}

// ---- Thread counts: the library's thread count (which also decides whether CHOLMOD's internal
// OpenMP loops run on the calling thread alone) changes no bit of a solution or an eigenvector.
TEST(LinearSolvers, ResultsAreBitwiseIdenticalForAnyThreadCount) {
  Operators o = icosphereOperators(5); // 10,242 vertices: supernodes large enough for CHOLMOD's loops
  SparseMatrix<double> A = shifted(o.L, o.M, 1e-8);
  Vector<double> b = randomVector<double>(A.rows(), 18);
  onEachBackend([&](Backend) {
    const int before = getNumThreads();
    std::vector<Vector<double>> solutions, eigenvectors;
    for (int threads : {1, 2, 3}) {
      setNumThreads(threads);
      solutions.push_back(solvePositiveDefinite(A, b));
      for (Vector<double>& v : smallestKEigenvectorsPositiveDefinite(A, o.M, 6, 20)) eigenvectors.push_back(v);
    }
    setNumThreads(before);
    for (size_t i = 1; i < solutions.size(); i++) {
      EXPECT_EQ(0, std::memcmp(solutions[0].data(), solutions[i].data(), sizeof(double) * solutions[0].size()));
    }
    for (size_t i = 6; i < eigenvectors.size(); i++) {
      const Vector<double>& first = eigenvectors[i % 6];
      EXPECT_EQ(0, std::memcmp(first.data(), eigenvectors[i].data(), sizeof(double) * first.size())) << "vector " << i;
    }
    EXPECT_LT(backwardError(A, solutions[0], b), 1e-14);
    return 0;
  });
}

TEST(LinearSolvers, BackendNameNamesTheBuildsBackend) {
  EXPECT_EQ(linearSolverBackendName(), solvers::suiteSparseAvailable() ? "SuiteSparse" : "Eigen");
  solvers::ScopedSolverBackend scope(Backend::Eigen);
  EXPECT_EQ(linearSolverBackendName(), "Eigen");
}

} // namespace
} // namespace meshq_test
