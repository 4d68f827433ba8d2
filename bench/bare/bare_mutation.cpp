// bare-mutation/{flip,split}: the index updates of an edge flip and of a triangle edge split on
// plain implicit-twin arrays (twin = h ^ 1, edge = h / 2), for the same edge sequences as
// mutation/flip and mutation/split (bench/mutation_cases.h). The arrays are copied from the loaded
// manifold mesh (untimed); the split's arrays are reserved for the final size (untimed), so the
// loop is the index arithmetic and memory traffic alone. Only interior edges of triangles are
// edited (the benchmark meshes are closed triangle meshes).

#include "bare/bare_benchmarks.h"

#include "bench_meshes.h"
#include "bench_support.h"
#include "mutation_cases.h"

#include <algorithm>
#include <stdexcept>
#include <vector>

namespace bench {
namespace {

struct BareManifold {
  std::vector<size_t> next, vertex, face; // per halfedge
  std::vector<size_t> vHalfedge, fHalfedge;

  explicit BareManifold(SurfaceMesh& mesh, size_t extraEdges = 0) {
    next = mesh.rawHalfedgeNext();
    vertex = mesh.rawHalfedgeVertex();
    face = mesh.rawHalfedgeFace();
    vHalfedge = mesh.rawVertexHalfedge();
    fHalfedge = mesh.rawFaceHalfedge();
    next.reserve(next.size() + 6 * extraEdges);
    vertex.reserve(vertex.size() + 6 * extraEdges);
    face.reserve(face.size() + 6 * extraEdges);
    vHalfedge.reserve(vHalfedge.size() + extraEdges);
    fHalfedge.reserve(fHalfedge.size() + 2 * extraEdges);
  }

  // The flip of mutation/flip: the edge (a, b) between triangles (a, b, c) and (b, a, d) becomes
  // (c, d); refused when c and d are already adjacent (no duplicate edge).
  bool flip(size_t e) {
    const size_t a1 = 2 * e, a2 = next[a1], a3 = next[a2];
    const size_t b1 = a1 ^ 1, b2 = next[b1], b3 = next[b2];
    if (next[a3] != a1 || next[b3] != b1 || a2 == b1 || b2 == a1) return false;
    const size_t va = vertex[a1], vb = vertex[b1], vc = vertex[a3], vd = vertex[b3];
    for (size_t h = vHalfedge[vc];;) { // vc's neighbours: around vc via twin().next()
      if (vertex[h ^ 1] == vd) return false;
      h = next[h ^ 1];
      if (h == vHalfedge[vc]) break;
    }
    const size_t fa = face[a1], fb = face[b1];
    if (vHalfedge[va] == a1) vHalfedge[va] = b2;
    if (vHalfedge[vb] == b1) vHalfedge[vb] = a2;
    fHalfedge[fa] = a1;
    fHalfedge[fb] = b1;
    next[a1] = b3, next[b3] = a2, next[a2] = a1;
    next[b1] = a3, next[a3] = b2, next[b2] = b1;
    vertex[a1] = vc, vertex[b1] = vd;
    face[a3] = fb, face[b3] = fa;
    return true;
  }

  // Splits the interior edge (a, b) between triangles (a, b, c) and (b, a, d) at a new vertex m:
  // the edge becomes (a, m), a new edge (m, b), and new edges (m, c), (m, d) cut each triangle in
  // two. Returns the halfedge leaving m towards b.
  size_t split(size_t e) {
    const size_t a1 = 2 * e, a2 = next[a1], a3 = next[a2];
    const size_t b1 = a1 ^ 1, b2 = next[b1], b3 = next[b2];
    const size_t vb = vertex[b1], vc = vertex[a3], vd = vertex[b3];
    const size_t fa = face[a1], fb = face[b1];
    const size_t m = vHalfedge.size(), fc = fHalfedge.size(), fd = fc + 1;
    const size_t h = next.size(); // three new edges: (m, b) = h, h+1; (m, c) = h+2, h+3; (m, d) = h+4, h+5
    next.resize(h + 6), vertex.resize(h + 6), face.resize(h + 6);
    vHalfedge.push_back(h);
    fHalfedge.push_back(h);
    fHalfedge.push_back(h + 5);
    if (vHalfedge[vb] == b1) vHalfedge[vb] = a2;
    // Triangle (a, m, c) keeps a1, fa; triangle (m, b, c) is fc.
    vertex[h] = m, vertex[h + 1] = vb, vertex[h + 2] = m, vertex[h + 3] = vc;
    next[a1] = h + 2, next[h + 2] = a3, next[a3] = a1;
    next[h] = a2, next[a2] = h + 3, next[h + 3] = h;
    face[h] = face[a2] = face[h + 3] = fc;
    face[h + 2] = fa;
    fHalfedge[fa] = a1;
    // Triangle (b, a, d) → (m, a, d) keeps b1, fb; triangle (b, m, d) is fd.
    vertex[b1] = m, vertex[h + 4] = m, vertex[h + 5] = vd;
    next[b1] = b2, next[b2] = h + 5, next[h + 5] = b1;
    next[h + 1] = h + 4, next[h + 4] = b3, next[b3] = h + 1;
    face[h + 1] = face[h + 4] = face[b3] = fd;
    face[h + 5] = fb;
    fHalfedge[fb] = b1;
    return h;
  }
};

} // namespace

void registerBareMutationBenchmarks(const std::string& meshName) {
  const std::string suffix = "/" + meshName;
  addBenchmark("bare-mutation/flip" + suffix, [=](benchmark::State& state) {
    SurfaceMesh& mesh = benchMesh(meshName).mesh(true);
    const std::vector<size_t> edges = randomEdges(mesh.nEdges(), std::min<size_t>(1000000, mesh.nEdges()), 1);
    for (auto _ : state) {
      BareManifold bare(mesh);
      size_t flipped = 0;
      timeIteration(state, [&] {
        for (size_t e : edges) flipped += bare.flip(e) ? 1 : 0;
      });
      state.counters["succeeded"] = double(flipped);
    }
  });
  addBenchmark("bare-mutation/split" + suffix, [=](benchmark::State& state) {
    SurfaceMesh& mesh = benchMesh(meshName).mesh(true);
    if (mesh.hasBoundary()) throw std::runtime_error("bare-mutation/split handles closed meshes only");
    const std::vector<size_t> edges = randomEdges(mesh.nEdges(), std::min<size_t>(1000000, mesh.nEdges()), 2);
    for (auto _ : state) {
      BareManifold bare(mesh, edges.size());
      timeIteration(state, [&] {
        for (size_t e : edges) bare.split(e);
      });
      state.counters["faces"] = double(bare.fHalfedge.size());
    }
  });
}

} // namespace bench
