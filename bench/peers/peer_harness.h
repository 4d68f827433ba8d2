#pragma once
// The frame every peer benchmark program shares (bench/peers/<peer>_bench.cpp): the mesh, loaded
// once with the suite's bare OBJ reader (the soup meshq_bench builds its meshes from), case
// registration under meshq_bench's case names, and the check values each case records.
//
// A case times the peer's calls as a user makes them, from positions: the peer's mesh is prepared
// outside the timed region; everything the quantity needs is computed, and the result allocated,
// inside it (meshq_peer_bench times meshq the same way). After the timed call the case records
// check values of its result as counters named "check_<what>" (the aggregates below, independent
// of element order); bench/peers/check_peers.py compares them with meshq_peer_bench's, with the
// factor the peer's convention implies.
//
// Options: --mesh=PATH.obj (the case suffix is the file's stem, e.g. spot_4), --iterations=N
// (default 1), then Google Benchmark's --benchmark_*.

#include "plain_mesh_files.h"
#include "time_iteration.h"

#include <benchmark/benchmark.h>

#include <array>
#include <functional>
#include <string>
#include <type_traits>
#include <vector>

namespace peers {

struct PeerMesh {
  std::string path;
  std::string name;      // the file's stem: the case suffix
  bench::PlainSoup soup; // unreferenced vertices dropped, as meshq_bench does
};

// The mesh named by --mesh.
const PeerMesh& peerMesh();

// Registers body(state) as "<name>/<mesh>" (manual time, milliseconds, the --iterations count);
// an exception skips the case with its message.
void addCase(const std::string& name, std::function<void(benchmark::State&)> body);

// One case's iterations: prepare() untimed (e.g. drop a property the previous iteration left, so
// each call is cold), compute() timed, then record(state, result) of the last result untimed
// (record(state) when compute returns nothing; the peer's result then lives in its mesh).
template <typename Prepare, typename Compute, typename Record>
void measure(benchmark::State& state, Prepare prepare, Compute compute, Record record) {
  using Result = decltype(compute());
  for (auto _ : state) {
    prepare();
    if constexpr (std::is_void_v<Result>) {
      bench::timeIteration(state, compute);
      record(state);
    } else {
      Result result;
      bench::timeIteration(state, [&] { result = compute(); });
      record(state, result);
    }
  }
}

template <typename Compute, typename Record>
void measure(benchmark::State& state, Compute compute, Record record) {
  measure(
      state, [] {}, compute, record);
}

// Records the check value `what` of this case's result.
inline void check(benchmark::State& state, const std::string& what, double value) {
  state.counters["check_" + what] = value;
}

// The order-independent aggregates the checks use, accumulated element by element.
struct Sums {
  double sum = 0, sumSquares = 0;
  void add(double x) {
    sum += x;
    sumSquares += x * x;
  }
  void record(benchmark::State& state) const {
    check(state, "sum", sum);
    check(state, "sum_sq", sumSquares);
  }
};

// The Sums checks of a result stored as one value per element.
inline void checkValues(benchmark::State& state, const std::vector<double>& values) {
  Sums sums;
  for (double x : values) sums.add(x);
  sums.record(state);
}

// A sparse matrix's checks: the squared Frobenius norm and the trace (Eigen's SparseMatrix of
// whichever Eigen version the peer uses).
template <typename Sparse>
void checkSparse(benchmark::State& state, const Sparse& matrix) {
  double frobenius2 = 0, trace = 0;
  for (int k = 0; k < matrix.outerSize(); k++) {
    for (typename Sparse::InnerIterator it(matrix, k); it; ++it) {
      frobenius2 += it.value() * it.value();
      if (it.row() == it.col()) trace += it.value();
    }
  }
  check(state, "frobenius2", frobenius2);
  check(state, "trace", trace);
}

// The position of vertex v and the centroid of face f of the soup (for the normals' checks:
// sum over vertices of n_v . p_v, sum over faces of n_f . centroid_f).
std::array<double, 3> soupPosition(size_t v);
std::array<double, 3> soupCentroid(size_t f);

inline double dot(const std::array<double, 3>& a, double x, double y, double z) {
  return a[0] * x + a[1] * y + a[2] * z;
}

// Parses the options, registers the cases (registerCases() after the mesh is loaded), runs them.
// `implementation` goes into the JSON context.
int peerMain(int argc, char** argv, const char* implementation, void (*registerCases)());

} // namespace peers
