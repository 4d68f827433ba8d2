// SuiteSparse behind numerical/linear_solvers.h (compiled when MESHQ_HAVE_SUITESPARSE is defined):
//   Cholesky: CHOLMOD, LLᴴ, AMD ordering only, and its automatic supernodal/simplicial choice
//             (supernodal for all but tiny or very sparse factors); the matrix's upper triangle is
//             read in place, without a copy. CHOLMOD's default would also try METIS when AMD's fill
//             is high, as it is on mesh Laplacians: METIS's factor is ~30 % smaller there, but the
//             ordering costs about as much as the whole AMD factorisation, more than a factor + solve
//             or a hundred further solves win back (docs/BENCHMARKS.md, Sparse solvers).
//   LU:       UMFPACK with its default strategy and iterative refinement (it keeps a copy of A).
//   QR:       SPQR with its default ordering and rank tolerance; a wide A is factored as A^H.
// Threads: Debian's CHOLMOD runs small OpenMP loops inside the supernodal factorisation with a
// fixed team of 4 (its CHOLMOD_OMP_NUM_THREADS), whatever omp_set_num_threads says. When the
// library runs on one thread (setNumThreads(1), OMP_NUM_THREADS=1) those loops run on the calling
// thread alone: max-active-levels is a per-thread ICV, so other threads are not affected. The loops
// write disjoint entries, so the factor is the same either way.
// Memory: SuiteSparse allocates through the function pointers of SuiteSparse_config. While they are
// still the C library's malloc, calloc and realloc, the first Cholesky factorisation replaces them with the
// same functions followed by huge-page advice for large blocks (utilities/memory_advice.h): the
// supernodal factor of a mesh Laplacian is hundreds of MB of fresh memory, and faulting it in
// 4 KiB pages is about a third of the factorisation's time. A program that installed its own
// functions keeps them.
// Each factorisation owns its cholmod_common, so distinct solvers never share state. SuiteSparse 5
// has no single-precision kernels: float systems are converted to double and the solutions back.
// Reference: T. A. Davis, "Direct Methods for Sparse Linear Systems" (SIAM 2006), and the user
// guides of CHOLMOD, UMFPACK and SPQR.

#ifdef MESHQ_HAVE_SUITESPARSE

#include "numerical/solver_backend.h"

#include "geometrycentral/utilities/memory_advice.h"

#include <SuiteSparseQR.hpp>
#include <cholmod.h>
#include <umfpack.h>

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdlib>
#include <mutex>
#include <sstream>
#include <type_traits>
#include <vector>

namespace geometrycentral {
namespace solvers {
namespace {

// The scalar SuiteSparse computes in for T: double for float and double, std::complex<double>.
template <typename T>
using Wide = typename std::conditional<std::is_same<T, float>::value, double, T>::type;

template <typename S>
constexpr bool isComplex() {
  return std::is_same<S, std::complex<double>>::value;
}

// A (of scalar S) as it must be handed to SuiteSparse: the matrix itself, or a double copy for float.
template <typename T>
struct WideMatrix {
  const SparseMatrix<Wide<T>>* ptr;
  SparseMatrix<Wide<T>> copy;
  explicit WideMatrix(const SparseMatrix<T>& A) {
    if constexpr (std::is_same<T, Wide<T>>::value) {
      ptr = &A;
    } else {
      copy = A.template cast<Wide<T>>();
      copy.makeCompressed();
      ptr = &copy;
    }
  }
};

// A cholmod_sparse header over a compressed Eigen matrix's arrays (int indices; no copy).
template <typename S>
cholmod_sparse cholmodView(const SparseMatrix<S>& A, int stype) {
  cholmod_sparse s{};
  s.nrow = A.rows();
  s.ncol = A.cols();
  s.nzmax = A.nonZeros();
  s.p = const_cast<int*>(A.outerIndexPtr());
  s.i = const_cast<int*>(A.innerIndexPtr());
  s.x = const_cast<S*>(A.valuePtr());
  s.stype = stype;
  s.itype = CHOLMOD_INT;
  s.xtype = isComplex<S>() ? CHOLMOD_COMPLEX : CHOLMOD_REAL;
  s.dtype = CHOLMOD_DOUBLE;
  s.sorted = 0; // Eigen keeps columns sorted in practice, but CHOLMOD does not need it
  s.packed = 1;
  return s;
}

// A cholmod_dense header over nRows × nCols column-major values (no copy).
template <typename S>
cholmod_dense cholmodDenseView(const S* x, Eigen::Index nRows, Eigen::Index nCols) {
  cholmod_dense d{};
  d.nrow = nRows;
  d.ncol = nCols;
  d.nzmax = nRows * nCols;
  d.d = nRows;
  d.x = const_cast<S*>(x);
  d.xtype = isComplex<S>() ? CHOLMOD_COMPLEX : CHOLMOD_REAL;
  d.dtype = CHOLMOD_DOUBLE;
  return d;
}

// Right-hand sides in S: the caller's buffer, or a widened copy for float.
template <typename T>
const Wide<T>* widen(const T* b, Eigen::Index count, std::vector<Wide<T>>& buffer) {
  if constexpr (std::is_same<T, Wide<T>>::value) {
    return b;
  } else {
    buffer.assign(b, b + count);
    return buffer.data();
  }
}

// Copies count solution values (in S) to x (in T).
template <typename T>
void narrow(const Wide<T>* from, Eigen::Index count, T* x) {
  for (Eigen::Index i = 0; i < count; i++) x[i] = static_cast<T>(from[i]);
}

std::string cholmodStatusText(int status) {
  switch (status) {
  case CHOLMOD_OUT_OF_MEMORY: return "out of memory";
  case CHOLMOD_TOO_LARGE: return "problem too large for 32-bit indices";
  case CHOLMOD_INVALID: return "invalid input";
  case CHOLMOD_NOT_POSDEF: return "matrix is not positive definite";
  default: return "status " + std::to_string(status);
  }
}

// Within its scope, OpenMP regions started by the calling thread run on that thread alone if the
// library's thread count is one (see the note at the top).
class SingleThreadScope {
public:
  SingleThreadScope() : levels(omp_get_max_active_levels()) {
    if (omp_get_max_threads() == 1) omp_set_max_active_levels(0);
  }
  ~SingleThreadScope() { omp_set_max_active_levels(levels); }
  SingleThreadScope(const SingleThreadScope&) = delete;
  SingleThreadScope& operator=(const SingleThreadScope&) = delete;

private:
  int levels;
};

// SuiteSparse's allocation functions with huge-page advice (see the note at the top).
void* advised(void* block, size_t bytes) {
  adviseHugePages(block, bytes);
  return block;
}
void* advisedMalloc(size_t bytes) { return advised(std::malloc(bytes), bytes); }
void* advisedCalloc(size_t count, size_t size) { return advised(std::calloc(count, size), count * size); }
void* advisedRealloc(void* block, size_t bytes) { return advised(std::realloc(block, bytes), bytes); }

void adviseSuiteSparseAllocations() {
  static std::once_flag once;
  std::call_once(once, [] {
    SuiteSparse_config_struct& config = SuiteSparse_config;
    if (config.malloc_func == &std::malloc && config.calloc_func == &std::calloc &&
        config.realloc_func == &std::realloc) {
      config.malloc_func = advisedMalloc;
      config.calloc_func = advisedCalloc;
      config.realloc_func = advisedRealloc;
    }
  });
}

// ---- CHOLMOD

template <typename T>
class CholmodCholesky final : public Factorization<T> {
public:
  CholmodCholesky(const SparseMatrix<T>& A, const std::string& who) : n(A.rows()) {
    adviseSuiteSparseAllocations();
    cholmod_start(&common);
    common.print = 0;    // errors are reported by exception, not printed
    common.final_ll = 1; // LLᴴ also when simplicial: a pivot ≤ 0 then fails (an LDLᴴ would accept it)
    common.nmethods = 1; // AMD alone (see the note at the top)
    common.method[0].ordering = CHOLMOD_AMD;
    // Supernodal amalgamation: CHOLMOD merges a child supernode into its parent when the merged one
    // has at most nrelax[0] columns, or at most nrelax[1] / nrelax[2] columns and a fraction of
    // explicit zeros below zrelax[0] / zrelax[1]. One and a half times CHOLMOD's defaults (4, 16,
    // 48) make fewer, larger BLAS blocks of the many tiny supernodes of a mesh Laplacian's AMD
    // factor: the factorisation is about 7 % faster, and a solve with the factor, which stores more
    // zeros, about 5 % slower (docs/BENCHMARKS.md, Sparse solvers).
    common.nrelax[0] = 6;
    common.nrelax[1] = 24;
    common.nrelax[2] = 64;
    SingleThreadScope threads;
    WideMatrix<T> wide(A);
    cholmod_sparse view = cholmodView(*wide.ptr, 1);
    factor = cholmod_analyze(&view, &common);
    if (factor == nullptr) fail(who, "analysis failed: " + cholmodStatusText(common.status), A);
    cholmod_factorize(&view, factor, &common);
    if (common.status == CHOLMOD_NOT_POSDEF) {
      fail(who, "matrix is not positive definite (Cholesky pivot ≤ 0 at column " + std::to_string(factor->minor) + ")",
           A);
    }
    if (common.status < CHOLMOD_OK) fail(who, "factorisation failed: " + cholmodStatusText(common.status), A);
    if (!factor->is_ll || factor->minor < factor->n) {
      fail(who, "matrix is not positive definite (Cholesky pivot ≤ 0 at column " + std::to_string(factor->minor) + ")",
           A);
    }
    // cholmod_rcond: (min diag L / max diag L)², the pivot ratio of A.
    double rcond = cholmod_rcond(factor, &common);
    if (n > 0 && !(rcond >= kSingularPivotRatio)) {
      fail(who, "matrix is singular to working precision (Cholesky pivot ratio below 1e-14)", A);
    }
  }
  ~CholmodCholesky() override { release(); }

  void solve(T* x, const T* b, Eigen::Index nRhs) override {
    cholmod_dense B = cholmodDenseView(widen(b, n * nRhs, buffer), n, nRhs);
    SingleThreadScope threads;
    if (!cholmod_solve2(CHOLMOD_A, factor, &B, nullptr, &X, nullptr, &Y, &E, &common)) {
      throwSolverError("PositiveDefiniteSolver", "CHOLMOD solve failed: " + cholmodStatusText(common.status), n, n);
    }
    narrow<T>(static_cast<const Wide<T>*>(X->x), n * nRhs, x);
  }

private:
  void release() {
    if (factor != nullptr) cholmod_free_factor(&factor, &common);
    if (X != nullptr) cholmod_free_dense(&X, &common);
    if (Y != nullptr) cholmod_free_dense(&Y, &common);
    if (E != nullptr) cholmod_free_dense(&E, &common);
    cholmod_finish(&common);
  }
  // A constructor that throws runs no destructor: free first.
  [[noreturn]] void fail(const std::string& who, const std::string& what, const SparseMatrix<T>& A) {
    release();
    throwSolverError(who, what, A.rows(), A.cols());
  }

  Eigen::Index n;
  cholmod_common common;
  cholmod_factor* factor = nullptr;
  cholmod_dense *X = nullptr, *Y = nullptr, *E = nullptr; // solve2's reused solution and workspace
  std::vector<Wide<T>> buffer;
};

// ---- UMFPACK (32-bit index variants: di for real, zi for complex with interleaved values)

template <typename T>
class UmfpackLU final : public Factorization<T> {
  using S = Wide<T>;

public:
  UmfpackLU(const SparseMatrix<T>& A, const std::string& who) : n(A.rows()) {
    matrix = A.template cast<S>();
    matrix.makeCompressed();
    if constexpr (isComplex<S>()) {
      umfpack_zi_defaults(control);
    } else {
      umfpack_di_defaults(control);
    }
    double info[UMFPACK_INFO];
    int status = symbolic(info);
    if (status == UMFPACK_OK) status = numeric(info);
    if (status == UMFPACK_WARNING_singular_matrix) {
      release();
      throwSolverError(who, "matrix is singular (LU found a zero pivot)", A.rows(), A.cols());
    }
    if (status != UMFPACK_OK) {
      release();
      throwSolverError(who, "UMFPACK factorisation failed, status " + std::to_string(status), A.rows(), A.cols());
    }
    // UMFPACK's rcond: min |U_jj| / max |U_jj|.
    if (n > 0 && !(info[UMFPACK_RCOND] >= kSingularPivotRatio)) {
      release();
      throwSolverError(who, "matrix is singular to working precision (LU pivot ratio below 1e-14)", A.rows(),
                       A.cols());
    }
  }
  ~UmfpackLU() override { release(); }

  void solve(T* x, const T* b, Eigen::Index nRhs) override {
    const S* bw = widen(b, n * nRhs, buffer);
    solution.resize(n);
    double info[UMFPACK_INFO];
    for (Eigen::Index c = 0; c < nRhs; c++) {
      int status = solveOne(solution.data(), bw + c * n, info);
      if (status != UMFPACK_OK) {
        throwSolverError("SquareSolver", "UMFPACK solve failed, status " + std::to_string(status), n, n);
      }
      narrow<T>(solution.data(), n, x + c * n);
    }
  }

private:
  double* values() { return reinterpret_cast<double*>(matrix.valuePtr()); }
  int symbolic(double* info) {
    if constexpr (isComplex<S>()) {
      return umfpack_zi_symbolic(n, n, matrix.outerIndexPtr(), matrix.innerIndexPtr(), values(), nullptr,
                                 &symbolicFactor, control, info);
    } else {
      return umfpack_di_symbolic(n, n, matrix.outerIndexPtr(), matrix.innerIndexPtr(), values(), &symbolicFactor,
                                 control, info);
    }
  }
  int numeric(double* info) {
    if constexpr (isComplex<S>()) {
      return umfpack_zi_numeric(matrix.outerIndexPtr(), matrix.innerIndexPtr(), values(), nullptr, symbolicFactor,
                                &numericFactor, control, info);
    } else {
      return umfpack_di_numeric(matrix.outerIndexPtr(), matrix.innerIndexPtr(), values(), symbolicFactor,
                                &numericFactor, control, info);
    }
  }
  int solveOne(S* x, const S* b, double* info) {
    double* xd = reinterpret_cast<double*>(x);
    const double* bd = reinterpret_cast<const double*>(b);
    if constexpr (isComplex<S>()) {
      return umfpack_zi_solve(UMFPACK_A, matrix.outerIndexPtr(), matrix.innerIndexPtr(), values(), nullptr, xd,
                              nullptr, bd, nullptr, numericFactor, control, info);
    } else {
      return umfpack_di_solve(UMFPACK_A, matrix.outerIndexPtr(), matrix.innerIndexPtr(), values(), xd, bd,
                              numericFactor, control, info);
    }
  }
  void release() {
    if constexpr (isComplex<S>()) {
      if (symbolicFactor != nullptr) umfpack_zi_free_symbolic(&symbolicFactor);
      if (numericFactor != nullptr) umfpack_zi_free_numeric(&numericFactor);
    } else {
      if (symbolicFactor != nullptr) umfpack_di_free_symbolic(&symbolicFactor);
      if (numericFactor != nullptr) umfpack_di_free_numeric(&numericFactor);
    }
    symbolicFactor = numericFactor = nullptr;
  }

  int n;
  SparseMatrix<S> matrix; // UMFPACK's iterative refinement reads A at every solve
  double control[UMFPACK_CONTROL];
  void* symbolicFactor = nullptr;
  void* numericFactor = nullptr;
  std::vector<S> buffer, solution;
};

// ---- SPQR (64-bit indices only: the matrix is copied into a cholmod_l sparse matrix)

template <typename T>
class SpqrQR final : public QRFactorization<T> {
  using S = Wide<T>;

public:
  SpqrQR(const SparseMatrix<T>& A, const std::string& who) : m(A.rows()), n(A.cols()), wide(A.rows() < A.cols()) {
    cholmod_l_start(&common);
    common.print = 0;
    // Factor A itself (tall or square) or A^H (wide).
    SparseMatrix<S> F = wide ? SparseMatrix<S>(A.template cast<S>().adjoint()) : SparseMatrix<S>(A.template cast<S>());
    F.makeCompressed();
    cholmod_sparse* C = cholmod_l_allocate_sparse(F.rows(), F.cols(), F.nonZeros(), 1, 1, 0,
                                                  isComplex<S>() ? CHOLMOD_COMPLEX : CHOLMOD_REAL, &common);
    if (C == nullptr) fail(who, "out of memory");
    std::copy(F.outerIndexPtr(), F.outerIndexPtr() + F.cols() + 1, static_cast<SuiteSparse_long*>(C->p));
    std::copy(F.innerIndexPtr(), F.innerIndexPtr() + F.nonZeros(), static_cast<SuiteSparse_long*>(C->i));
    std::copy(F.valuePtr(), F.valuePtr() + F.nonZeros(), static_cast<S*>(C->x));
    qr = SuiteSparseQR_factorize<S>(SPQR_ORDERING_DEFAULT, SPQR_DEFAULT_TOL, C, &common);
    cholmod_l_free_sparse(&C, &common);
    if (qr == nullptr) fail(who, "QR factorisation failed: " + cholmodStatusText(common.status));
  }
  ~SpqrQR() override {
    if (qr != nullptr) SuiteSparseQR_free<S>(&qr, &common);
    cholmod_l_finish(&common);
  }

  // Tall: x = E R⁻¹ (Qᴴ b)₁..n, the basic least-squares solution. Wide (A^H E = Q R): z = R^{-H} Eᵀ b,
  // x = Q [z; 0], the minimum-norm solution.
  void solve(T* x, const T* b, Eigen::Index nRhs) override {
    cholmod_dense B = cholmodDenseView(widen(b, m * nRhs, buffer), m, nRhs);
    cholmod_dense* y = wide ? SuiteSparseQR_solve<S>(SPQR_RTX_EQUALS_ETB, qr, &B, &common)
                            : SuiteSparseQR_qmult<S>(SPQR_QTX, qr, &B, &common);
    cholmod_dense* out = nullptr;
    if (y != nullptr) {
      out = wide ? SuiteSparseQR_qmult<S>(SPQR_QX, qr, y, &common)
                 : SuiteSparseQR_solve<S>(SPQR_RETX_EQUALS_B, qr, y, &common);
      cholmod_l_free_dense(&y, &common);
    }
    if (out == nullptr) {
      throwSolverError("Solver", "SPQR solve failed: " + cholmodStatusText(common.status), m, n);
    }
    for (Eigen::Index c = 0; c < nRhs; c++) {
      narrow<T>(static_cast<const S*>(out->x) + c * out->d, n, x + c * n);
    }
    cholmod_l_free_dense(&out, &common);
  }
  size_t rank() const override { return static_cast<size_t>(qr->rank); }

private:
  [[noreturn]] void fail(const std::string& who, const std::string& what) {
    cholmod_l_finish(&common);
    throwSolverError(who, what, m, n);
  }

  Eigen::Index m, n;
  bool wide;
  cholmod_common common;
  SuiteSparseQR_factorization<S>* qr = nullptr;
  std::vector<S> buffer;
};

} // namespace

template <typename T>
std::unique_ptr<Factorization<T>> cholmodCholesky(const SparseMatrix<T>& A, const std::string& who) {
  return std::make_unique<CholmodCholesky<T>>(A, who);
}
template <typename T>
std::unique_ptr<Factorization<T>> umfpackLU(const SparseMatrix<T>& A, const std::string& who) {
  return std::make_unique<UmfpackLU<T>>(A, who);
}
template <typename T>
std::unique_ptr<QRFactorization<T>> spqrQR(const SparseMatrix<T>& A, const std::string& who) {
  return std::make_unique<SpqrQR<T>>(A, who);
}

#define MESHQ_INSTANTIATE_SUITESPARSE_BACKEND(T)                                                                       \
  template std::unique_ptr<Factorization<T>> cholmodCholesky(const SparseMatrix<T>&, const std::string&);              \
  template std::unique_ptr<Factorization<T>> umfpackLU(const SparseMatrix<T>&, const std::string&);                    \
  template std::unique_ptr<QRFactorization<T>> spqrQR(const SparseMatrix<T>&, const std::string&);
MESHQ_INSTANTIATE_SUITESPARSE_BACKEND(float)
MESHQ_INSTANTIATE_SUITESPARSE_BACKEND(double)
MESHQ_INSTANTIATE_SUITESPARSE_BACKEND(std::complex<double>)
#undef MESHQ_INSTANTIATE_SUITESPARSE_BACKEND

} // namespace solvers
} // namespace geometrycentral

#endif // MESHQ_HAVE_SUITESPARSE
