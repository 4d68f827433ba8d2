#include "robust_cases.h"

#include "bench_meshes.h"
#include "bench_support.h"

#include "geometrycentral/surface/simple_idt.h"
#include "geometrycentral/surface/tufted_laplacian.h"

#include <memory>
#include <tuple>
#include <vector>

namespace bench {
namespace {

// The soup: the mesh's polygons, a fin on every 8th edge (first seen side (a, b) of a face gets the
// triangle (b, a, apex), apex = the side's midpoint moved by its length along the face normal), and
// a duplicate of every 8th face.
struct Soup {
  std::unique_ptr<SurfaceMesh> mesh;
  std::unique_ptr<VertexPositionGeometry> geometry;
};

Soup makeSoup(const std::string& meshName) {
  BenchMesh& source = benchMesh(meshName);
  SurfaceMesh& mesh = source.mesh(false);
  const VertexData<Vector3>& positions = source.positions(false);
  std::vector<Vector3> points;
  for (Vertex v : mesh.vertices()) points.push_back(positions[v]);
  std::vector<std::vector<size_t>> polygons = source.polygons;
  const size_t nFaces = polygons.size();
  for (Edge e : mesh.edges()) {
    if (e.getIndex() % 8 != 0) continue;
    Halfedge h = e.halfedge();
    const size_t a = h.tailVertex().getIndex(), b = h.tipVertex().getIndex();
    const Vector3 pa = points[a], pb = points[b], pc = points[h.next().tipVertex().getIndex()];
    const Vector3 normal = unit(cross(pb - pa, pc - pa));
    points.push_back(0.5 * (pa + pb) + norm(pb - pa) * normal);
    polygons.push_back({b, a, points.size() - 1});
  }
  for (size_t f = 0; f < nFaces; f += 8) polygons.push_back(polygons[f]);
  Soup soup;
  soup.mesh.reset(new SurfaceMesh(polygons));
  VertexData<Vector3> soupPositions(*soup.mesh);
  for (size_t i = 0; i < points.size(); i++) soupPositions[soup.mesh->vertex(i)] = points[i];
  soup.geometry.reset(new VertexPositionGeometry(*soup.mesh, soupPositions));
  return soup;
}

void timeTufted(benchmark::State& state, SurfaceMesh& mesh, VertexPositionGeometry& geometry) {
  geometry.requireVertexPositions();
  for (auto _ : state) {
    SparseMatrix<double> L, M;
    timeIteration(state, [&] { std::tie(L, M) = buildTuftedLaplacian(mesh, geometry, 1e-5); });
    state.counters["nnz"] = double(L.nonZeros());
  }
}

} // namespace

void registerRobustBenchmarks(const std::string& meshName) {
  const std::string suffix = "/" + meshName;
  addBenchmark("robust/tufted-laplacian" + suffix, [=](benchmark::State& state) {
    BenchMesh& source = benchMesh(meshName);
    VertexPositionGeometry geometry(source.mesh(false), source.positions(false));
    timeTufted(state, source.mesh(false), geometry);
  });
  addBenchmark("robust/tufted-laplacian-soup" + suffix, [=](benchmark::State& state) {
    Soup soup = makeSoup(meshName);
    timeTufted(state, *soup.mesh, *soup.geometry);
  });
  addBenchmark("robust/flip-to-delaunay" + suffix, [=](benchmark::State& state) {
    BenchMesh& source = benchMesh(meshName);
    SurfaceMesh& mesh = source.mesh(true);
    VertexPositionGeometry geometry(mesh, source.positions(true));
    geometry.requireEdgeLengths();
    for (auto _ : state) {
      std::unique_ptr<SurfaceMesh> copy = mesh.copy();
      EdgeData<double> lengths = geometry.edgeLengths.reinterpretTo(*copy);
      size_t flips = 0;
      timeIteration(state, [&] { flips = flipToDelaunay(*copy, lengths); });
      state.counters["flips"] = double(flips);
    }
  });
}

} // namespace bench
