#pragma once
// The factorisations behind numerical/linear_solvers.h, one abstract interface per kind, with a
// SuiteSparse and an Eigen implementation each. Which one a solver gets is decided when it is
// constructed: the build's default (SuiteSparse when compiled in), unless a ScopedSolverBackend is
// alive, which lets one test binary run both backends on the same systems.

#include "geometrycentral/numerical/linear_algebra_types.h"

#include <memory>
#include <string>

namespace geometrycentral {
namespace solvers {

enum class Backend { SuiteSparse, Eigen };

bool suiteSparseAvailable(); // compiled with MESHQ_HAVE_SUITESPARSE
Backend currentBackend();    // the override if one is set, else SuiteSparse when available, else Eigen
const char* backendName(Backend b);

// Sets the backend for solvers constructed while it lives (process-wide; meant for tests and
// benchmarks, not for concurrent use). std::logic_error when asking for SuiteSparse in a build
// without it.
class ScopedSolverBackend {
public:
  explicit ScopedSolverBackend(Backend b);
  ~ScopedSolverBackend();
  ScopedSolverBackend(const ScopedSolverBackend&) = delete;
  ScopedSolverBackend& operator=(const ScopedSolverBackend&) = delete;

private:
  int previous;
};

// Pivots whose magnitude ratio (smallest / largest; for Cholesky the ratio of diagonal entries of L,
// squared, i.e. of the pivots of A) is below this make a matrix singular to working precision.
constexpr double kSingularPivotRatio = 1e-14;

// A factorisation of an n×n (or, for QR, m×n) matrix. solve() takes nRhs column-major right-hand
// sides of length rhsLength() in b and writes as many solutions of length solutionLength() to x.
template <typename T>
class Factorization {
public:
  virtual ~Factorization() = default;
  virtual void solve(T* x, const T* b, Eigen::Index nRhs) = 0;
};

template <typename T>
class QRFactorization : public Factorization<T> {
public:
  virtual size_t rank() const = 0;
};

// Each factory checks the factorisation and throws std::runtime_error (not positive definite,
// singular) with a message beginning with `who`. The matrix must be compressed; the checks of size,
// finiteness and symmetry are the caller's.
template <typename T>
std::unique_ptr<Factorization<T>> factorCholesky(const SparseMatrix<T>& A, Backend b, const std::string& who);
template <typename T>
std::unique_ptr<Factorization<T>> factorLU(const SparseMatrix<T>& A, Backend b, const std::string& who);
template <typename T>
std::unique_ptr<QRFactorization<T>> factorQR(const SparseMatrix<T>& A, Backend b, const std::string& who);

// The per-backend implementations of the factories above.
template <typename T>
std::unique_ptr<Factorization<T>> eigenCholesky(const SparseMatrix<T>& A, const std::string& who);
template <typename T>
std::unique_ptr<Factorization<T>> eigenLU(const SparseMatrix<T>& A, const std::string& who);
template <typename T>
std::unique_ptr<QRFactorization<T>> eigenQR(const SparseMatrix<T>& A, const std::string& who);
#ifdef MESHQ_HAVE_SUITESPARSE
template <typename T>
std::unique_ptr<Factorization<T>> cholmodCholesky(const SparseMatrix<T>& A, const std::string& who);
template <typename T>
std::unique_ptr<Factorization<T>> umfpackLU(const SparseMatrix<T>& A, const std::string& who);
template <typename T>
std::unique_ptr<QRFactorization<T>> spqrQR(const SparseMatrix<T>& A, const std::string& who);
#endif

// "<who>: <what> (<rows>×<cols> matrix)" as a runtime_error.
[[noreturn]] void throwSolverError(const std::string& who, const std::string& what, Eigen::Index rows,
                                   Eigen::Index cols);

} // namespace solvers
} // namespace geometrycentral
