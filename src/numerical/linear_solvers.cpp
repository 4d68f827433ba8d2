// The solver classes of numerical/linear_solvers.h: argument checks, then the backend's
// factorisation (numerical/solver_backend.h).

#include "geometrycentral/numerical/linear_solvers.h"

#include "geometrycentral/numerical/linear_algebra_utilities.h"
#include "numerical/solver_backend.h"

#include <atomic>
#include <sstream>
#include <stdexcept>

namespace geometrycentral {

template <typename T>
struct SolverInternals {
  std::unique_ptr<solvers::Factorization<T>> factor;
  solvers::QRFactorization<T>* qr = nullptr; // factor, when it is a QR factorisation
};

namespace solvers {
namespace {

std::atomic<int> backendOverride{-1}; // -1: none, else a Backend

std::string sizeText(Eigen::Index rows, Eigen::Index cols) {
  return std::to_string(rows) + "×" + std::to_string(cols);
}

// Runs a sanity check (checkFinite, checkHermitian), prefixing its message with the solver's name.
template <typename F>
void checkWith(const std::string& who, F check) {
  try {
    check();
  } catch (const std::logic_error& e) {
    throw std::logic_error(who + ": " + e.what());
  }
}

template <typename T>
void checkMatrix(const std::string& who, SparseMatrix<T>& A, bool square) {
  if (A.rows() == 0 || A.cols() == 0) {
    throw std::logic_error(who + ": matrix is empty (" + sizeText(A.rows(), A.cols()) + ")");
  }
  if (square && A.rows() != A.cols()) {
    throw std::logic_error(who + ": matrix must be square, got " + sizeText(A.rows(), A.cols()));
  }
  checkWith(who, [&] { checkFinite(A); });
  A.makeCompressed();
}

template <typename T, typename M>
void checkRhs(const std::string& who, const M& rhs, size_t nRows) {
  if (static_cast<size_t>(rhs.rows()) != nRows) {
    throw std::logic_error(who + ": right-hand side has length " + std::to_string(rhs.rows()) + ", expected " +
                           std::to_string(nRows));
  }
  checkWith(who, [&] { checkFinite(rhs); });
}

} // namespace

bool suiteSparseAvailable() {
#ifdef MESHQ_HAVE_SUITESPARSE
  return true;
#else
  return false;
#endif
}

Backend currentBackend() {
  int o = backendOverride.load();
  if (o >= 0) return static_cast<Backend>(o);
  return suiteSparseAvailable() ? Backend::SuiteSparse : Backend::Eigen;
}

const char* backendName(Backend b) { return b == Backend::SuiteSparse ? "SuiteSparse" : "Eigen"; }

ScopedSolverBackend::ScopedSolverBackend(Backend b) {
  if (b == Backend::SuiteSparse && !suiteSparseAvailable()) {
    throw std::logic_error("ScopedSolverBackend: this build has no SuiteSparse (MESHQ_USE_SUITESPARSE)");
  }
  previous = backendOverride.exchange(static_cast<int>(b));
}
ScopedSolverBackend::~ScopedSolverBackend() { backendOverride.store(previous); }

void throwSolverError(const std::string& who, const std::string& what, Eigen::Index rows, Eigen::Index cols) {
  throw std::runtime_error(who + ": " + what + " (" + sizeText(rows, cols) + " matrix)");
}

template <typename T>
std::unique_ptr<Factorization<T>> factorCholesky(const SparseMatrix<T>& A, Backend b, const std::string& who) {
#ifdef MESHQ_HAVE_SUITESPARSE
  if (b == Backend::SuiteSparse) return cholmodCholesky(A, who);
#endif
  (void)b;
  return eigenCholesky(A, who);
}
template <typename T>
std::unique_ptr<Factorization<T>> factorLU(const SparseMatrix<T>& A, Backend b, const std::string& who) {
#ifdef MESHQ_HAVE_SUITESPARSE
  if (b == Backend::SuiteSparse) return umfpackLU(A, who);
#endif
  (void)b;
  return eigenLU(A, who);
}
template <typename T>
std::unique_ptr<QRFactorization<T>> factorQR(const SparseMatrix<T>& A, Backend b, const std::string& who) {
#ifdef MESHQ_HAVE_SUITESPARSE
  if (b == Backend::SuiteSparse) return spqrQR(A, who);
#endif
  (void)b;
  return eigenQR(A, who);
}

} // namespace solvers

std::string linearSolverBackendName() { return solvers::backendName(solvers::currentBackend()); }

// ---- Solver (QR)

template <typename T>
Solver<T>::Solver(SparseMatrix<T>& mat) : LinearSolver<T>(mat), internals(new SolverInternals<T>()) {
  underdetermined = this->nRows < this->nCols;
  solvers::checkMatrix("Solver", mat, false);
  std::unique_ptr<solvers::QRFactorization<T>> qr = solvers::factorQR(mat, solvers::currentBackend(), "Solver");
  internals->qr = qr.get();
  internals->factor = std::move(qr);
}
template <typename T>
Solver<T>::~Solver() = default;

template <typename T>
Vector<T> Solver<T>::solve(const Vector<T>& rhs) {
  Vector<T> x;
  solve(x, rhs);
  return x;
}
template <typename T>
void Solver<T>::solve(Vector<T>& x, const Vector<T>& rhs) {
  solvers::checkRhs<T>("Solver", rhs, this->nRows);
  x.resize(this->nCols);
  internals->factor->solve(x.data(), rhs.data(), 1);
}
template <typename T>
size_t Solver<T>::rank() {
  return internals->qr->rank();
}

// ---- PositiveDefiniteSolver (Cholesky)

template <typename T>
PositiveDefiniteSolver<T>::PositiveDefiniteSolver(SparseMatrix<T>& mat)
    : LinearSolver<T>(mat), internals(new SolverInternals<T>()) {
  const std::string who = "PositiveDefiniteSolver";
  solvers::checkMatrix(who, mat, true);
  solvers::checkWith(who, [&] { checkHermitian(mat); });
  internals->factor = solvers::factorCholesky(mat, solvers::currentBackend(), who);
}
template <typename T>
PositiveDefiniteSolver<T>::~PositiveDefiniteSolver() = default;

template <typename T>
Vector<T> PositiveDefiniteSolver<T>::solve(const Vector<T>& rhs) {
  Vector<T> x;
  solve(x, rhs);
  return x;
}
template <typename T>
void PositiveDefiniteSolver<T>::solve(Vector<T>& x, const Vector<T>& rhs) {
  solvers::checkRhs<T>("PositiveDefiniteSolver", rhs, this->nRows);
  x.resize(this->nCols);
  internals->factor->solve(x.data(), rhs.data(), 1);
}
template <typename T>
void PositiveDefiniteSolver<T>::solve(DenseMatrix<T>& x, const DenseMatrix<T>& rhs) {
  solvers::checkRhs<T>("PositiveDefiniteSolver", rhs, this->nRows);
  x.resize(this->nCols, rhs.cols());
  if (rhs.cols() > 0) internals->factor->solve(x.data(), rhs.data(), rhs.cols());
}

// ---- SquareSolver (LU)

template <typename T>
SquareSolver<T>::SquareSolver(SparseMatrix<T>& mat) : LinearSolver<T>(mat), internals(new SolverInternals<T>()) {
  solvers::checkMatrix("SquareSolver", mat, true);
  internals->factor = solvers::factorLU(mat, solvers::currentBackend(), "SquareSolver");
}
template <typename T>
SquareSolver<T>::~SquareSolver() = default;

template <typename T>
Vector<T> SquareSolver<T>::solve(const Vector<T>& rhs) {
  Vector<T> x;
  solve(x, rhs);
  return x;
}
template <typename T>
void SquareSolver<T>::solve(Vector<T>& x, const Vector<T>& rhs) {
  solvers::checkRhs<T>("SquareSolver", rhs, this->nRows);
  x.resize(this->nCols);
  internals->factor->solve(x.data(), rhs.data(), 1);
}

// ---- One-shot solves and the residual

template <typename T>
Vector<T> solve(SparseMatrix<T>& matrix, const Vector<T>& rhs) {
  return Solver<T>(matrix).solve(rhs);
}
template <typename T>
Vector<T> solveSquare(SparseMatrix<T>& matrix, const Vector<T>& rhs) {
  return SquareSolver<T>(matrix).solve(rhs);
}
template <typename T>
Vector<T> solvePositiveDefinite(SparseMatrix<T>& matrix, const Vector<T>& rhs) {
  return PositiveDefiniteSolver<T>(matrix).solve(rhs);
}

template <typename T>
double residual(const SparseMatrix<T>& matrix, const Vector<T>& lhs, const Vector<T>& rhs) {
  if (matrix.cols() != lhs.rows() || matrix.rows() != rhs.rows()) {
    throw std::logic_error("residual: sizes do not match: " + solvers::sizeText(matrix.rows(), matrix.cols()) +
                           " matrix, x of length " + std::to_string(lhs.rows()) + ", b of length " +
                           std::to_string(rhs.rows()));
  }
  return static_cast<double>((matrix * lhs - rhs).norm());
}

#define MESHQ_INSTANTIATE_SOLVERS(T)                                                                                   \
  template class LinearSolver<T>;                                                                                      \
  template class Solver<T>;                                                                                            \
  template class PositiveDefiniteSolver<T>;                                                                            \
  template class SquareSolver<T>;                                                                                      \
  template Vector<T> solve(SparseMatrix<T>&, const Vector<T>&);                                                        \
  template Vector<T> solveSquare(SparseMatrix<T>&, const Vector<T>&);                                                  \
  template Vector<T> solvePositiveDefinite(SparseMatrix<T>&, const Vector<T>&);                                        \
  template double residual(const SparseMatrix<T>&, const Vector<T>&, const Vector<T>&);                                \
  namespace solvers {                                                                                                  \
  template std::unique_ptr<Factorization<T>> factorCholesky(const SparseMatrix<T>&, Backend, const std::string&);      \
  template std::unique_ptr<Factorization<T>> factorLU(const SparseMatrix<T>&, Backend, const std::string&);            \
  template std::unique_ptr<QRFactorization<T>> factorQR(const SparseMatrix<T>&, Backend, const std::string&);          \
  }
MESHQ_INSTANTIATE_SOLVERS(float)
MESHQ_INSTANTIATE_SOLVERS(double)
MESHQ_INSTANTIATE_SOLVERS(std::complex<double>)
#undef MESHQ_INSTANTIATE_SOLVERS

} // namespace geometrycentral
