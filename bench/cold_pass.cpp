// The first pass as a user meets it, in a process of its own (bench/cold_pass.py runs it):
//   meshq_cold_pass | gc_cold_pass <mesh.obj> [--threads=N]     (--threads: meshq only)
// loads the mesh with readManifoldSurfaceMesh, makes one fresh VertexPositionGeometry from the
// loaded positions, then requires each quantity of the seed document's core list once, in the
// document's order. Each require is timed as it comes, so a quantity's time includes the
// dependencies that no earlier quantity computed (a cold require, dependencies included). Prints
// one JSON object: wall-clock and process CPU times (user + sys, all threads) of the load, the
// geometry and every require, the minor page faults of each, the bytes each result occupies, and
// the peak resident size of the process (mesh + every result).

#include "bench_api.h"
#include "result_bytes.h"

#include <sys/resource.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace bench;

struct SeedQuantity {
  const char* name;
  std::function<void(VertexPositionGeometry&)> require;
  std::function<size_t(VertexPositionGeometry&)> bytes; // of the result(s) the require fills
};

// SEED(Name, members...): requireName(), whose result is the listed members.
#define SEED(Name, ...)                                                                                                \
  SeedQuantity {                                                                                                       \
    #Name, [](VertexPositionGeometry& g) { g.require##Name(); }, [](VertexPositionGeometry& g) {                      \
      return sumBytes(g, __VA_ARGS__);                                                                                 \
    }                                                                                                                  \
  }

template <typename... Members>
size_t sumBytes(VertexPositionGeometry&, const Members&... members) {
  return (size_t(0) + ... + resultBytes(members));
}

// The core list of the seed document (its sections in order: lengths, areas and angles;
// curvatures; tangent spaces and transport; operators; extrinsic angles; positions and normals),
// without the index arrays and vertex positions, which are no computation. The document's entry
// for vertex normals names requireFaceNormals (a slip: its member is vertexNormals), so both are
// required here, as a user of the quantities would.
const std::vector<SeedQuantity>& seedQuantities() {
  static const std::vector<SeedQuantity> list{
      SEED(EdgeLengths, g.edgeLengths),
      SEED(FaceAreas, g.faceAreas),
      SEED(VertexDualAreas, g.vertexDualAreas),
      SEED(CornerAngles, g.cornerAngles),
      SEED(VertexAngleSums, g.vertexAngleSums),
      SEED(CornerScaledAngles, g.cornerScaledAngles),
      SEED(HalfedgeCotanWeights, g.halfedgeCotanWeights),
      SEED(EdgeCotanWeights, g.edgeCotanWeights),
      SEED(VertexGaussianCurvatures, g.vertexGaussianCurvatures),
      SEED(VertexMeanCurvatures, g.vertexMeanCurvatures),
      SEED(VertexMinPrincipalCurvatures, g.vertexMinPrincipalCurvatures),
      SEED(VertexMaxPrincipalCurvatures, g.vertexMaxPrincipalCurvatures),
      SEED(FaceGaussianCurvatures, g.faceGaussianCurvatures),
      SEED(HalfedgeVectorsInFace, g.halfedgeVectorsInFace),
      SEED(TransportVectorsAcrossHalfedge, g.transportVectorsAcrossHalfedge),
      SEED(HalfedgeVectorsInVertex, g.halfedgeVectorsInVertex),
      SEED(TransportVectorsAlongHalfedge, g.transportVectorsAlongHalfedge),
      SEED(CotanLaplacian, g.cotanLaplacian),
      SEED(VertexLumpedMassMatrix, g.vertexLumpedMassMatrix),
      SEED(VertexGalerkinMassMatrix, g.vertexGalerkinMassMatrix),
      SEED(VertexConnectionLaplacian, g.vertexConnectionLaplacian),
      SEED(DECOperators, g.hodge0, g.hodge0Inverse, g.hodge1, g.hodge1Inverse, g.hodge2, g.hodge2Inverse, g.d0, g.d1),
      SEED(CrouzeixRaviartLaplacian, g.crouzeixRaviartLaplacian),
      SEED(CrouzeixRaviartMassMatrix, g.crouzeixRaviartMassMatrix),
      SEED(CrouzeixRaviartConnectionLaplacian, g.crouzeixRaviartConnectionLaplacian),
      SEED(EdgeDihedralAngles, g.edgeDihedralAngles),
      SEED(VertexPrincipalCurvatureDirections, g.vertexPrincipalCurvatureDirections),
      SEED(FaceNormals, g.faceNormals),
      SEED(VertexNormals, g.vertexNormals),
      SEED(VertexDualMeanCurvatureNormals, g.vertexDualMeanCurvatureNormals),
      SEED(FaceTangentBasis, g.faceTangentBasis),
      SEED(VertexTangentBasis, g.vertexTangentBasis),
  };
  return list;
}

#undef SEED

struct Usage {
  double wallMs, cpuMs;
  long minorFaults;
};

Usage now() {
  rusage r{};
  getrusage(RUSAGE_SELF, &r);
  auto ms = [](const timeval& t) { return t.tv_sec * 1e3 + t.tv_usec * 1e-3; };
  double wall = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count();
  return {wall, ms(r.ru_utime) + ms(r.ru_stime), r.ru_minflt};
}

// {"wall_ms": .., "cpu_ms": .., "minor_faults": ..} of the interval [from, to].
std::string interval(const Usage& from, const Usage& to) {
  std::ostringstream out;
  out << "\"wall_ms\": " << to.wallMs - from.wallMs << ", \"cpu_ms\": " << to.cpuMs - from.cpuMs
      << ", \"minor_faults\": " << to.minorFaults - from.minorFaults;
  return out.str();
}

double peakResidentMegabytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.; // kilobytes on Linux
}

} // namespace

int main(int argc, char** argv) try {
  std::string path;
  int threads = 0;
  for (int i = 1; i < argc; i++) {
    if (std::strncmp(argv[i], "--threads=", 10) == 0) {
      threads = std::atoi(argv[i] + 10);
    } else if (path.empty()) {
      path = argv[i];
    } else {
      path.clear();
      break;
    }
  }
  if (path.empty()) {
    std::cerr << "usage: " << argv[0] << " <mesh.obj> [--threads=N]\n";
    return 2;
  }
#ifdef MESHQ_BENCH_MESHQ
  if (threads > 0) geometrycentral::setNumThreads(threads);
#else
  if (threads > 1) std::cerr << "geometry-central is single-threaded: --threads ignored\n";
#endif

  const Usage start = now();
  std::unique_ptr<ManifoldSurfaceMesh> mesh;
  std::unique_ptr<VertexPositionGeometry> loaded;
  std::tie(mesh, loaded) = readManifoldSurfaceMesh(path);
  const Usage afterLoad = now();
  auto geometry = std::make_unique<VertexPositionGeometry>(*mesh, loaded->inputVertexPositions);
  loaded.reset();
  const Usage afterGeometry = now();

  std::ostringstream quantities;
  size_t totalBytes = 0;
  Usage before = afterGeometry;
  for (const SeedQuantity& q : seedQuantities()) {
    q.require(*geometry);
    const Usage after = now();
    const size_t bytes = q.bytes(*geometry);
    totalBytes += bytes;
    quantities << (&q == &seedQuantities().front() ? "" : ", ") << "{\"name\": \"" << q.name << "\", "
               << interval(before, after) << ", \"result_bytes\": " << bytes << "}";
    before = now();
  }
  const Usage end = before;

  std::cout.precision(10);
  std::cout << "{\"implementation\": \"" << implementationName() << "\", \"mesh\": \"" << path
            << "\", \"threads\": " << threads << ", \"faces\": " << mesh->nFaces()
            << ", \"vertices\": " << mesh->nVertices() << ",\n \"load\": {" << interval(start, afterLoad)
            << "},\n \"geometry\": {" << interval(afterLoad, afterGeometry) << "},\n \"pass\": {"
            << interval(afterGeometry, end) << ", \"result_bytes\": " << totalBytes
            << "},\n \"peak_rss_mb\": " << peakResidentMegabytes() << ",\n \"quantities\": [" << quantities.str()
            << "]}" << std::endl;
  return 0;
} catch (const std::exception& e) {
  std::cout << "{\"error\": \"" << e.what() << "\"}" << std::endl;
  return 1;
}
