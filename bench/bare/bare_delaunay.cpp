// bare-robust/flip-to-delaunay: the intrinsic Delaunay flip loop of robust/flip-to-delaunay on
// plain implicit-twin arrays (twin = h ^ 1, edge = h / 2) copied from the loaded manifold mesh
// (untimed), the simplest form of the algorithm: every edge queued once in order, then the four
// edges of each flipped diamond; an edge flips when ½(cot α + cot β) < −1e-6 (cotangents from
// Heron's area), the new length from the diamond laid out in the plane. Closed triangle meshes.

#include "bare/bare_benchmarks.h"

#include "bench_meshes.h"
#include "bench_support.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <stdexcept>
#include <vector>

namespace bench {
namespace {

double heronArea(double a, double b, double c) {
  const double s = 0.5 * (a + b + c);
  return std::sqrt(std::max(0., s * (s - a) * (s - b) * (s - c)));
}

size_t bareFlipToDelaunay(std::vector<size_t>& next, std::vector<size_t>& vertex, std::vector<double>& length) {
  const size_t nEdges = length.size();
  std::deque<size_t> queue;
  std::vector<char> queued(nEdges, 1);
  for (size_t e = 0; e < nEdges; e++) queue.push_back(e);
  size_t flips = 0;
  while (!queue.empty()) {
    const size_t e = queue.front();
    queue.pop_front();
    queued[e] = 0;
    const size_t a1 = 2 * e, a2 = next[a1], a3 = next[a2], b1 = a1 ^ 1, b2 = next[b1], b3 = next[b2];
    if (a2 == b1 || b2 == a1) continue;
    const double ab = length[e], bc = length[a2 / 2], ca = length[a3 / 2], ad = length[b2 / 2], db = length[b3 / 2];
    const double areaA = heronArea(ab, bc, ca), areaB = heronArea(ab, ad, db);
    const double w = (bc * bc + ca * ca - ab * ab) / (8 * areaA) + (ad * ad + db * db - ab * ab) / (8 * areaB);
    if (!(w < -1e-6)) continue;
    const double dx = (ca * ca - bc * bc - ad * ad + db * db) / (2 * ab), dy = 2 * (areaA + areaB) / ab;
    const double cd = std::sqrt(dx * dx + dy * dy);
    if (!std::isfinite(cd)) continue;
    const size_t c = vertex[a3], d = vertex[b3];
    next[a1] = b3, next[b3] = a2, next[a2] = a1;
    next[b1] = a3, next[a3] = b2, next[b2] = b1;
    vertex[a1] = c, vertex[b1] = d;
    length[e] = cd;
    flips++;
    for (size_t n : {b3 / 2, a2 / 2, a3 / 2, b2 / 2}) {
      if (!queued[n]) {
        queued[n] = 1;
        queue.push_back(n);
      }
    }
  }
  return flips;
}

} // namespace

void registerBareRobustBenchmarks(const std::string& meshName) {
  addBenchmark("bare-robust/flip-to-delaunay/" + meshName, [=](benchmark::State& state) {
    SurfaceMesh& mesh = benchMesh(meshName).mesh(true);
    if (mesh.hasBoundary()) throw std::runtime_error("bare-robust/flip-to-delaunay handles closed meshes only");
    const VertexData<Vector3>& positions = benchMesh(meshName).positions(true);
    std::vector<double> lengths(mesh.nEdges());
    for (Edge e : mesh.edges()) lengths[e.getIndex()] = norm(positions[e.secondVertex()] - positions[e.firstVertex()]);
    for (auto _ : state) {
      std::vector<size_t> next = mesh.rawHalfedgeNext(), vertex = mesh.rawHalfedgeVertex();
      std::vector<double> l = lengths;
      size_t flips = 0;
      timeIteration(state, [&] { flips = bareFlipToDelaunay(next, vertex, l); });
      state.counters["flips"] = double(flips);
    }
  });
}

} // namespace bench
