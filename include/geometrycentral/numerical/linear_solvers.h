#pragma once
// Sparse direct solvers and eigenproblem routines, for T = float, double and std::complex<double>.
//
// Backends: SuiteSparse (CHOLMOD supernodal Cholesky for PositiveDefiniteSolver, UMFPACK LU for
// SquareSolver, SPQR QR for Solver) when the library was configured with it (MESHQ_USE_SUITESPARSE,
// see docs/DESIGN.md), Eigen's SimplicialLLT, SparseLU and SparseQR otherwise. Both give the same
// solutions to solver tolerance. `linearSolverBackendName()` says which one this build uses. float
// systems are solved in double precision by SuiteSparse (it has no single-precision kernels) and in
// float by Eigen.
//
// Every solver factors its matrix once, in the constructor, and keeps the factorisation: each
// solve() is then only the triangular solves. Distinct solver objects share nothing (each holds its
// own CHOLMOD/SPQR workspace), so two threads may each use their own solver; one object must not be
// used by two threads at once.
//
// Errors (never a silent garbage solution):
//   std::logic_error     wrong sizes (non-square where square is required, a right-hand side of the
//                        wrong length), non-finite entries, a non-Hermitian matrix given to
//                        PositiveDefiniteSolver;
//   std::runtime_error   a matrix that is not positive definite (PositiveDefiniteSolver), or that is
//                        singular to working precision (PositiveDefiniteSolver, SquareSolver): the
//                        ratio of the smallest to the largest pivot magnitude of the factorisation
//                        is below 1e-14 (for Cholesky, of the diagonal of L, squared);
//                        an eigenproblem iteration that does not converge.
// The message names the solver (or function) and the matrix size; CHOLMOD's also names the column
// of a failed pivot.
//
// Solver (QR) accepts rank-deficient matrices: it returns a basic least-squares solution and
// reports the numerical rank.

#include "geometrycentral/numerical/linear_algebra_types.h"

#include <Eigen/Sparse>

#include <complex>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace geometrycentral {

// "SuiteSparse" or "Eigen": the backend the solvers of this build use.
std::string linearSolverBackendName();

// ---- Eigenproblems E x = λ M x (E, M Hermitian; M positive definite, the mass matrix).
// Every returned vector is normalised in the M inner product: x^H M x = 1. The start vectors are
// pseudo-random with a fixed seed, so results are reproducible run to run.

// The eigenvector of the smallest eigenvalue of E x = λ M x, E positive definite: nIterations steps
// of inverse iteration x ← E⁻¹ M x, renormalised each step.
template <typename T>
Vector<T> smallestEigenvectorPositiveDefinite(SparseMatrix<T>& energyMatrix, SparseMatrix<T>& massMatrix,
                                              size_t nIterations = 50);

// The eigenvectors of the kEigenvalues smallest eigenvalues, in increasing order of eigenvalue, E
// positive definite: nIterations steps of block inverse iteration X ← E⁻¹ M X (all k vectors solved
// together), each step followed by M-orthonormalisation and a Rayleigh–Ritz projection (the k×k
// eigenproblem of E restricted to span X). The vectors are M-orthonormal. A cluster of equal
// eigenvalues converges as a subspace; its vectors are then some M-orthonormal basis of it.
template <typename T>
std::vector<Vector<T>> smallestKEigenvectorsPositiveDefinite(SparseMatrix<T>& energyMatrix, SparseMatrix<T>& massMatrix,
                                                             size_t kEigenvalues, size_t nIterations = 50);

// The same, iterated until every vector's eigenvectorResidual() is at most tol; std::runtime_error
// after 10,000 steps without convergence (a tol below what the precision of T can reach).
template <typename T>
std::vector<Vector<T>> smallestKEigenvectorsPositiveDefiniteTol(SparseMatrix<T>& energyMatrix,
                                                                SparseMatrix<T>& massMatrix, size_t kEigenvalues,
                                                                double tol = 1e-8);

// As smallestEigenvectorPositiveDefinite for a square, invertible E that need not be Hermitian
// (factored by SquareSolver): the eigenvector of the eigenvalue of smallest magnitude.
template <typename T>
Vector<T> smallestEigenvectorSquare(SparseMatrix<T>& energyMatrix, SparseMatrix<T>& massMatrix,
                                    size_t nIterations = 50);

// The eigenvector of the largest eigenvalue: nIterations steps of x ← M⁻¹ E x (M positive
// definite), renormalised each step.
template <typename T>
Vector<T> largestEigenvector(SparseMatrix<T>& energyMatrix, SparseMatrix<T>& massMatrix, size_t nIterations = 50);

// ‖E v − λ M v‖_M with λ = v^H E v: the residual of an M-normalised candidate eigenvector v
// (‖y‖_M = sqrt(|y^H M y|)).
template <typename T>
double eigenvectorResidual(const SparseMatrix<T>& energyMatrix, const SparseMatrix<T>& massMatrix, const Vector<T>& v);

// ---- One-shot solves (the factorisation is not kept).
template <typename T>
Vector<T> solve(SparseMatrix<T>& matrix, const Vector<T>& rhs); // Solver: least squares / minimum norm
template <typename T>
Vector<T> solveSquare(SparseMatrix<T>& matrix, const Vector<T>& rhs); // SquareSolver
template <typename T>
Vector<T> solvePositiveDefinite(SparseMatrix<T>& matrix, const Vector<T>& rhs); // PositiveDefiniteSolver

// ‖A x − b‖₂, the Euclidean norm of the residual (not relative).
template <typename T>
double residual(const SparseMatrix<T>& matrix, const Vector<T>& lhs, const Vector<T>& rhs);

// ---- Solver classes. The constructors take the matrix by non-const reference, as the reference
// does, and may compress it (makeCompressed); its values are not changed.

template <typename T>
class LinearSolver {
public:
  explicit LinearSolver(const SparseMatrix<T>& mat) : nRows(mat.rows()), nCols(mat.cols()) {}
  virtual ~LinearSolver() {}

  // x for the right-hand side rhs (length nRows); x has length nCols.
  virtual Vector<T> solve(const Vector<T>& rhs) = 0;
  virtual void solve(Vector<T>& x, const Vector<T>& rhs) = 0;

protected:
  size_t nRows, nCols;
};

template <typename T>
struct SolverInternals; // backend state, defined in src/numerical

// Any shape, by sparse QR. rows ≥ cols (square or skinny): the least-squares solution,
// argmin ‖A x − b‖₂. rows < cols (wide): the minimum-norm solution of A x = b, from the QR
// factorisation of A^H. Rank-deficient A: a basic solution (SPQR's, or Eigen SparseQR's with its
// default pivot threshold); rank() gives the numerical rank.
template <typename T>
class Solver final : public LinearSolver<T> {
public:
  explicit Solver(SparseMatrix<T>& mat);
  ~Solver();

  void solve(Vector<T>& x, const Vector<T>& rhs) override;
  Vector<T> solve(const Vector<T>& rhs) override;

  size_t rank();

protected:
  bool underdetermined;
  std::unique_ptr<SolverInternals<T>> internals;
};

// Hermitian positive definite A, by sparse Cholesky (CHOLMOD supernodal LLᴴ, or Eigen's
// SimplicialLLT). Throws as listed at the top of this file.
template <typename T>
class PositiveDefiniteSolver final : public LinearSolver<T> {
public:
  explicit PositiveDefiniteSolver(SparseMatrix<T>& mat);
  ~PositiveDefiniteSolver();

  void solve(Vector<T>& x, const Vector<T>& rhs) override;
  Vector<T> solve(const Vector<T>& rhs) override;

  // Solves for several right-hand sides at once (the columns of rhs), in one pass over the factor.
  void solve(DenseMatrix<T>& x, const DenseMatrix<T>& rhs);

protected:
  std::unique_ptr<SolverInternals<T>> internals;
};

// Square invertible A, by sparse LU (UMFPACK, or Eigen's SparseLU).
template <typename T>
class SquareSolver final : public LinearSolver<T> {
public:
  explicit SquareSolver(SparseMatrix<T>& mat);
  ~SquareSolver();

  void solve(Vector<T>& x, const Vector<T>& rhs) override;
  Vector<T> solve(const Vector<T>& rhs) override;

protected:
  std::unique_ptr<SolverInternals<T>> internals;
};

} // namespace geometrycentral
