#include "mutation_cases.h"

#include "bench_meshes.h"
#include "bench_support.h"
#include "quantity_cases.h"

#include <algorithm>
#include <memory>
#include <random>
#include <stdexcept>

namespace bench {
namespace {

std::unique_ptr<ManifoldSurfaceMesh> freshCopy(const std::string& meshName) {
  auto* mesh = dynamic_cast<ManifoldSurfaceMesh*>(&benchMesh(meshName).mesh(true));
  if (mesh == nullptr) throw std::runtime_error("not a manifold mesh");
  return mesh->copy();
}

// The counts on spot × 4 (2.25M edges); at most one edit per edge on smaller meshes, a
// fifth of that for collapses.
size_t editCount(const ManifoldSurfaceMesh& mesh, size_t count, size_t edgesPerEdit) {
  return std::min(count, mesh.nEdges() / edgesPerEdit);
}

size_t splitAll(ManifoldSurfaceMesh& mesh, const std::vector<size_t>& edges) {
  size_t n = 0;
  for (size_t e : edges) n += mesh.splitEdgeTriangular(mesh.edge(e)) != Halfedge() ? 1 : 0;
  return n;
}

// Each triangle (a, b, c) becomes three quads around its centroid: (a, ab, m, ca), ... with one
// midpoint vertex per edge (numbered after the vertices) and one centroid per face.
std::vector<std::vector<size_t>> quadPolygons(ManifoldSurfaceMesh& mesh) {
  const size_t nV = mesh.nVertices(), nE = mesh.nEdges();
  std::vector<std::vector<size_t>> quads;
  quads.reserve(3 * mesh.nFaces());
  for (Face f : mesh.faces()) {
    const size_t centroid = nV + nE + f.getIndex();
    Halfedge h = f.halfedge();
    for (int k = 0; k < 3; k++) {
      const size_t a = h.vertex().getIndex(), next = nV + h.edge().getIndex();
      const size_t prev = nV + h.next().next().edge().getIndex();
      quads.push_back({a, next, centroid, prev});
      h = h.next();
    }
  }
  return quads;
}

} // namespace

std::vector<size_t> randomEdges(size_t nEdges, size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<size_t> pick(0, nEdges - 1);
  std::vector<size_t> out(n);
  for (size_t& e : out) e = pick(rng);
  return out;
}

void registerMutationBenchmarks(const std::string& meshName) {
  const std::string suffix = "/" + meshName;
  addBenchmark("mutation/flip" + suffix, [=](benchmark::State& state) {
    for (auto _ : state) {
      std::unique_ptr<ManifoldSurfaceMesh> mesh = freshCopy(meshName);
      const std::vector<size_t> edges = randomEdges(mesh->nEdges(), editCount(*mesh, 1000000, 1), 1);
      size_t flipped = 0;
      timeIteration(state, [&] {
        for (size_t e : edges) flipped += mesh->flip(mesh->edge(e)) ? 1 : 0;
      });
      state.counters["edits"] = double(edges.size());
      state.counters["succeeded"] = double(flipped);
    }
  });
  addBenchmark("mutation/split" + suffix, [=](benchmark::State& state) {
    for (auto _ : state) {
      std::unique_ptr<ManifoldSurfaceMesh> mesh = freshCopy(meshName);
      const std::vector<size_t> edges = randomEdges(mesh->nEdges(), editCount(*mesh, 1000000, 1), 2);
      size_t split = 0;
      timeIteration(state, [&] { split = splitAll(*mesh, edges); });
      state.counters["edits"] = double(edges.size());
      state.counters["succeeded"] = double(split);
      state.counters["capacityPerCount"] = double(mesh->nHalfedgesCapacity()) / double(mesh->nHalfedges());
    }
  });
  addBenchmark("mutation/collapse" + suffix, [=](benchmark::State& state) {
    for (auto _ : state) {
      std::unique_ptr<ManifoldSurfaceMesh> mesh = freshCopy(meshName);
      const std::vector<size_t> edges = randomEdges(mesh->nEdges(), editCount(*mesh, 200000, 5), 3);
      size_t collapsed = 0;
      timeIteration(state, [&] {
        for (size_t e : edges) {
          Edge edge = mesh->edge(e);
          if (!edge.isDead()) collapsed += mesh->collapseEdgeTriangular(edge) != Vertex() ? 1 : 0;
        }
      });
      state.counters["edits"] = double(edges.size());
      state.counters["succeeded"] = double(collapsed);
    }
  });
  addBenchmark("mutation/compress" + suffix, [=](benchmark::State& state) {
    for (auto _ : state) {
      std::unique_ptr<ManifoldSurfaceMesh> mesh = freshCopy(meshName);
      splitAll(*mesh, randomEdges(mesh->nEdges(), editCount(*mesh, 1000000, 1), 2));
      const std::vector<size_t> edges = randomEdges(mesh->nEdges(), editCount(*mesh, 200000, 5), 3);
      for (size_t e : edges) {
        Edge edge = mesh->edge(e);
        if (!edge.isDead()) mesh->collapseEdgeTriangular(edge);
      }
      timeIteration(state, [&] { mesh->compress(); });
      state.counters["faces"] = double(mesh->nFaces());
    }
  });
  addBenchmark("mutation/triangulate" + suffix, [=](benchmark::State& state) {
    std::vector<std::vector<size_t>> quads = quadPolygons(*freshCopy(meshName));
    for (auto _ : state) {
      ManifoldSurfaceMesh mesh(quads);
      size_t nTriangles = 0;
      timeIteration(state, [&] {
        for (Face f : mesh.faces()) {
          if (!f.isTriangle()) nTriangles += mesh.triangulate(f).size();
        }
      });
      state.counters["quads"] = double(quads.size());
      state.counters["triangles"] = double(nTriangles);
    }
  });
  addBenchmark("mutation/refresh" + suffix, [=](benchmark::State& state) {
    BenchMesh& input = benchMesh(meshName);
    for (auto _ : state) {
      std::unique_ptr<ManifoldSurfaceMesh> mesh = freshCopy(meshName);
      VertexPositionGeometry geometry(*mesh, input.positions(true).reinterpretTo(*mesh));
      requireEverything(geometry);
      for (Vertex v : mesh->vertices()) geometry.inputVertexPositions[v] *= 1.01;
      timeIteration(state, [&] { geometry.refreshQuantities(); });
    }
  });
}

} // namespace bench
