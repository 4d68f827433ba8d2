#include "bare/bare_benchmarks.h"

#include "bare/bare_cases.h"
#include "bare/bare_construction.h"
#include "bare/bare_triplet_assembly.h"
#include "bench_meshes.h"
#include "bench_support.h"
#include "quantity_cases.h"

#include <map>
#include <memory>

namespace bench {
namespace {

// The loaded mesh's bare copy.
const BareMesh& bareMesh(const std::string& meshName) {
  static std::string cachedName;
  static std::unique_ptr<BareMesh> cached;
  if (!cached || cachedName != meshName) {
    BenchMesh& mesh = benchMesh(meshName);
    cached = std::make_unique<BareMesh>(makeBareMesh(mesh.mesh(true), mesh.positions(true)));
    cachedName = meshName;
  }
  return *cached;
}

PlainSoup bareParse(const std::string& path, const std::string& extension) {
  return extension == ".obj" ? parseObjPlain(path) : readBinaryPlyPlain(path);
}

// Times compute(mesh, inputs) on the case's bare inputs; toBare turns its result into a bare
// result, checked once per case and mesh (not per repetition) against meshq's quantity.
template <typename ComputeF, typename ToBareF>
void benchBare(benchmark::State& state, const std::string& family, const std::string& meshName,
               const std::string& caseName, ComputeF compute, ToBareF toBare) {
  const BareMesh& mesh = bareMesh(meshName);
  state.counters["faces"] = mesh.nFaces;
  BareInputs inputs;
  computeBareDependencies(mesh, caseName, inputs);
  decltype(compute(mesh, inputs)) result;
  for (auto _ : state) {
    timeIteration(state, [&] { result = compute(mesh, inputs); });
  }
  static std::map<std::string, std::string> checked; // family/case/mesh -> "" or meshq's error
  static std::map<std::string, double> difference;
  const std::string key = family + "/" + caseName + "/" + meshName;
  if (!checked.count(key)) {
    try {
      BenchMesh& benchmarkMesh = benchMesh(meshName);
      VertexPositionGeometry geometry(benchmarkMesh.mesh(true), benchmarkMesh.positions(true));
      quantityCase(caseName).require(geometry);
      difference[key] = relativeDifferenceToMeshq(caseName, geometry, mesh, toBare(result));
      checked[key] = "";
    } catch (const std::exception& e) {
      checked[key] = std::string("meshq: ") + e.what();
    }
  }
  if (checked[key].empty()) {
    state.counters["relDiffToMeshq"] = difference[key];
  } else {
    state.SetLabel(checked[key]);
  }
}

void benchBareQuantity(benchmark::State& state, const std::string& meshName, const std::string& caseName) {
  benchBare(state, "bare-quantity", meshName, caseName, bareKernel(caseName),
            [](const BareValue& value) { return value; });
}

} // namespace

void registerBareBenchmarks(const std::string& meshName) {
  const std::string suffix = "/" + meshName;
  addBenchmark("bare-construct/manifold" + suffix, [=](benchmark::State& state) {
    const PlainSoup& soup = benchMesh(meshName).soup;
    state.counters["faces"] = static_cast<double>(soup.nFaces());
    for (auto _ : state) {
      BareMesh built;
      timeIteration(state, [&] { built = bareConstructManifold(soup); });
    }
  });
  for (std::string extension : {".obj", ".ply"}) {
    if (!meshFileExists(meshName, extension)) continue;
    std::string format = extension.substr(1), path = meshPath(meshName, extension);
    addBenchmark("bare-parse/" + format + suffix, [=](benchmark::State& state) {
      for (auto _ : state) {
        PlainSoup soup;
        timeIteration(state, [&] { soup = bareParse(path, extension); });
        state.counters["faces"] = static_cast<double>(soup.nFaces());
      }
    });
    addBenchmark("bare-read/" + format + "-manifold" + suffix, [=](benchmark::State& state) {
      for (auto _ : state) {
        BareMesh built;
        timeIteration(state, [&] { built = bareConstructManifold(bareParse(path, extension)); });
        state.counters["faces"] = built.nFaces;
      }
    });
    if (format == "ply") {
      addBenchmark("bare-parse/ply-bytes" + suffix, [=](benchmark::State& state) {
        for (auto _ : state) {
          std::string bytes;
          timeIteration(state, [&] { bytes = readWholeFile(path); });
          state.counters["MB"] = bytes.size() / 1e6;
        }
      });
    }
  }
  for (const QuantityCase& quantity : quantityCases()) {
    if (!bareKernel(quantity.name)) continue;
    std::string caseName = quantity.name;
    addBenchmark("bare-quantity/" + caseName + suffix,
        [=](benchmark::State& state) { benchBareQuantity(state, meshName, caseName); });
  }
  // Direct assembly against the generic triplet route, on the same inputs (registered last, so that
  // the triplet lists, freed, do not change the heap the other bare cases start from).
  auto addTriplets = [&](const std::string& caseName, auto assemble) {
    addBenchmark("bare-triplets/" + caseName + suffix, [=](benchmark::State& state) {
      benchBare(state, "bare-triplets", meshName, caseName, assemble,
                [](const auto& matrix) { return toBareValue(matrix); });
    });
  };
  addTriplets("cotanLaplacian", cotanLaplacianThroughTriplets);
  addTriplets("vertexConnectionLaplacian", vertexConnectionLaplacianThroughTriplets);
}

} // namespace bench
