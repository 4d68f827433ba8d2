#include "peer_harness.h"

#include <cstdlib>
#include <cstring>
#include <exception>
#include <iostream>
#include <memory>
#include <stdexcept>

namespace peers {
namespace {

std::unique_ptr<PeerMesh> loadedMesh;
int iterations = 1;

std::string stem(const std::string& path) {
  size_t slash = path.find_last_of('/');
  std::string file = slash == std::string::npos ? path : path.substr(slash + 1);
  size_t dot = file.find_last_of('.');
  return dot == std::string::npos ? file : file.substr(0, dot);
}

} // namespace

const PeerMesh& peerMesh() { return *loadedMesh; }

void addCase(const std::string& name, std::function<void(benchmark::State&)> body) {
  std::string full = name + "/" + loadedMesh->name;
  benchmark::internal::Benchmark* b = benchmark::RegisterBenchmark(full.c_str(), [body](benchmark::State& state) {
    try {
      body(state);
    } catch (const std::exception& e) {
      state.SkipWithError(e.what());
    }
  });
  b->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(iterations);
}

std::array<double, 3> soupPosition(size_t v) {
  const double* p = &loadedMesh->soup.xyz[3 * v];
  return {p[0], p[1], p[2]};
}

std::array<double, 3> soupCentroid(size_t f) {
  const bench::PlainSoup& soup = loadedMesh->soup;
  std::array<double, 3> c{0, 0, 0};
  int n = soup.faceStart[f + 1] - soup.faceStart[f];
  for (int k = soup.faceStart[f]; k < soup.faceStart[f + 1]; k++) {
    for (int i = 0; i < 3; i++) c[i] += soup.xyz[3 * static_cast<size_t>(soup.faceVertex[k]) + i];
  }
  for (double& x : c) x /= n;
  return c;
}

int peerMain(int argc, char** argv, const char* implementation, void (*registerCases)()) {
  std::string path;
  int kept = 1;
  for (int i = 1; i < argc; i++) {
    if (std::strncmp(argv[i], "--mesh=", 7) == 0) {
      path = argv[i] + 7;
    } else if (std::strncmp(argv[i], "--iterations=", 13) == 0) {
      iterations = std::atoi(argv[i] + 13);
    } else {
      argv[kept++] = argv[i];
    }
  }
  argc = kept;
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  if (path.empty() || iterations < 1) {
    std::cerr << argv[0] << ": give --mesh=PATH.obj (and --iterations=N, N >= 1)\n";
    return 1;
  }
  try {
    loadedMesh = std::make_unique<PeerMesh>(PeerMesh{path, stem(path), bench::parseObjPlain(path)});
    bench::dropUnreferencedVertices(loadedMesh->soup);
  } catch (const std::exception& e) {
    std::cerr << argv[0] << ": " << e.what() << "\n";
    return 1;
  }
  benchmark::AddCustomContext("implementation", implementation);
  benchmark::AddCustomContext("threads", "1");
  registerCases();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

} // namespace peers
