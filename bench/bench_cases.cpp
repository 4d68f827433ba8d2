#include "bench_cases.h"

#include "bench_meshes.h"
#include "bench_support.h"
#include "quantity_cases.h"

#include <memory>

namespace bench {

namespace {

const char* modeName(bool manifold) { return manifold ? "manifold" : "general"; }

void setFaceCount(benchmark::State& state, BenchMesh& mesh) {
  state.counters["faces"] = static_cast<double>(mesh.soup.nFaces());
}

void benchConstruct(benchmark::State& state, const std::string& meshName, bool manifold) {
  BenchMesh& mesh = benchMesh(meshName);
  setFaceCount(state, mesh);
  for (auto _ : state) {
    std::unique_ptr<SurfaceMesh> built;
    timeIteration(state, [&] {
      if (manifold) {
        built = std::make_unique<ManifoldSurfaceMesh>(mesh.polygons);
      } else {
        built = std::make_unique<SurfaceMesh>(mesh.polygons);
      }
    });
  }
}

void benchParse(benchmark::State& state, const std::string& meshName, const std::string& extension) {
  std::string path = meshPath(meshName, extension);
  for (auto _ : state) {
    std::unique_ptr<SimplePolygonMesh> soup;
    timeIteration(state, [&] { soup = std::make_unique<SimplePolygonMesh>(path); });
    state.counters["faces"] = static_cast<double>(soup->nFaces());
  }
}

void benchRead(benchmark::State& state, const std::string& meshName, const std::string& extension, bool manifold) {
  std::string path = meshPath(meshName, extension);
  for (auto _ : state) {
    std::unique_ptr<SurfaceMesh> mesh;
    std::unique_ptr<VertexPositionGeometry> geometry;
    timeIteration(state, [&] {
      if (manifold) {
        std::tie(mesh, geometry) = readManifoldSurfaceMesh(path);
      } else {
        std::tie(mesh, geometry) = readSurfaceMesh(path);
      }
    });
    state.counters["faces"] = static_cast<double>(mesh->nFaces());
  }
}

void benchQuantity(benchmark::State& state, const std::string& meshName, const QuantityCase& quantity, bool manifold) {
  BenchMesh& mesh = benchMesh(meshName);
  setFaceCount(state, mesh);
  for (auto _ : state) {
    VertexPositionGeometry geometry(mesh.mesh(manifold), mesh.positions(manifold));
    for (const std::string& dependency : quantity.dependencies) quantityCase(dependency).require(geometry);
    timeIteration(state, [&] { quantity.require(geometry); });
  }
}

void benchEverything(benchmark::State& state, const std::string& meshName, bool manifold) {
  BenchMesh& mesh = benchMesh(meshName);
  setFaceCount(state, mesh);
  for (auto _ : state) {
    VertexPositionGeometry geometry(mesh.mesh(manifold), mesh.positions(manifold));
    timeIteration(state, [&] { requireEverything(geometry); });
  }
}

} // namespace

void registerMeshBenchmarks(const std::string& meshName) {
  const std::string suffix = "/" + meshName;
  for (bool manifold : {false, true}) {
    addBenchmark("construct/" + std::string(modeName(manifold)) + suffix,
        [=](benchmark::State& s) { benchConstruct(s, meshName, manifold); });
  }
  for (std::string format : {"obj", "ply"}) {
    if (!meshFileExists(meshName, "." + format)) continue;
    addBenchmark("parse/" + format + suffix, [=](benchmark::State& s) { benchParse(s, meshName, "." + format); });
    for (bool manifold : {false, true}) {
      addBenchmark("read/" + format + "-" + modeName(manifold) + suffix,
          [=](benchmark::State& s) { benchRead(s, meshName, "." + format, manifold); });
    }
  }
  for (bool manifold : {true, false}) {
    std::string family = manifold ? "quantity/" : "quantity-general/";
    for (const QuantityCase& quantity : quantityCases()) {
      addBenchmark(family + quantity.name + suffix,
          [=, &quantity](benchmark::State& s) { benchQuantity(s, meshName, quantity, manifold); });
    }
    addBenchmark("everything/" + std::string(modeName(manifold)) + suffix,
        [=](benchmark::State& s) { benchEverything(s, meshName, manifold); });
  }
}

} // namespace bench
