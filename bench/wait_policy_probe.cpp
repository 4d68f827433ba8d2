// meshq_bench_wait: the cost of meshq's parallel loops under the OpenMP runtime's wait policy, for
// docs/BENCHMARKS.md ("OpenMP on a busy machine"). Run it with OMP_WAIT_POLICY / OMP_NUM_THREADS
// set as wanted, on an idle machine and with busy loops on every core.
//
//   meshq_bench_wait [repetitions (default 21)] [mesh file]
//
// For the mesh (default: a 160,000-face torus generated here) and for a 20-face icosahedron, prints
// the median wall-clock time of: ManifoldSurfaceMesh construction from the polygons, and a cold
// cornerAngles (a fresh geometry each time; only the require is timed).

#include "geometrycentral/surface/manifold_surface_mesh.h"
#include "geometrycentral/surface/simple_polygon_mesh.h"
#include "geometrycentral/surface/vertex_position_geometry.h"
#include "geometrycentral/utilities/parallel.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

using namespace geometrycentral;
using namespace geometrycentral::surface;

namespace {

// Torus of n × m quads, each split into two triangles.
SimplePolygonMesh torus(size_t n, size_t m) {
  SimplePolygonMesh soup;
  for (size_t i = 0; i < n; i++) {
    for (size_t j = 0; j < m; j++) {
      double u = 2. * M_PI * double(i) / double(n), v = 2. * M_PI * double(j) / double(m);
      soup.vertexCoordinates.push_back(
          Vector3{(3. + std::cos(v)) * std::cos(u), (3. + std::cos(v)) * std::sin(u), std::sin(v)});
    }
  }
  for (size_t i = 0; i < n; i++) {
    for (size_t j = 0; j < m; j++) {
      size_t a = i * m + j, b = ((i + 1) % n) * m + j, c = ((i + 1) % n) * m + (j + 1) % m, d = i * m + (j + 1) % m;
      soup.polygons.push_back({a, b, c});
      soup.polygons.push_back({a, c, d});
    }
  }
  return soup;
}

// The regular icosahedron.
SimplePolygonMesh icosahedron() {
  const double t = (1. + std::sqrt(5.)) / 2.;
  SimplePolygonMesh soup;
  soup.vertexCoordinates = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                            {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  soup.polygons = {{0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                   {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                   {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  return soup;
}

template <typename Work>
double medianMs(int repetitions, Work work) {
  std::vector<double> ms;
  for (int r = 0; r < repetitions; r++) ms.push_back(work());
  std::sort(ms.begin(), ms.end());
  return ms[ms.size() / 2];
}

void probe(const char* name, const SimplePolygonMesh& soup, int repetitions) {
  using Clock = std::chrono::steady_clock;
  auto elapsedMs = [](Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
  };
  double construction = medianMs(repetitions, [&] {
    Clock::time_point start = Clock::now();
    ManifoldSurfaceMesh mesh(soup.polygons);
    return elapsedMs(start, Clock::now());
  });
  ManifoldSurfaceMesh mesh(soup.polygons);
  VertexData<Vector3> positions(mesh);
  for (Vertex v : mesh.vertices()) positions[v] = soup.vertexCoordinates[v.getIndex()];
  double angles = medianMs(repetitions, [&] {
    VertexPositionGeometry geometry(mesh, positions);
    Clock::time_point start = Clock::now();
    geometry.requireCornerAngles();
    return elapsedMs(start, Clock::now());
  });
  std::printf("%-12s %8zu faces   construction %10.4f ms   cornerAngles %10.4f ms\n", name, soup.nFaces(), construction,
              angles);
}

} // namespace

int main(int argc, char** argv) {
  int repetitions = argc > 1 ? std::max(1, std::atoi(argv[1])) : 21;
  const char* policy = std::getenv("OMP_WAIT_POLICY");
  std::printf("threads %d, OMP_WAIT_POLICY %s, median of %d\n", getNumThreads(), policy ? policy : "(unset)",
              repetitions);
  SimplePolygonMesh large = argc > 2 ? SimplePolygonMesh(argv[2]) : torus(400, 200);
  probe(argc > 2 ? argv[2] : "torus", large, repetitions);
  probe("icosahedron", icosahedron(), repetitions * 20);
  return 0;
}
