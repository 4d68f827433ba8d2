#pragma once
// Benchmark inputs: where the mesh files are, and the one mesh currently loaded (meshes of
// millions of faces are loaded once and kept until a benchmark asks for another).

#include "bench_api.h"
#include "plain_mesh_files.h"

#include <memory>
#include <string>
#include <vector>

namespace bench {

struct BenchSettings {
  std::string generatedMeshDir = MESHQ_BENCH_GENERATED_MESH_DIR; // bench/generate_meshes.sh output
  std::string sharedMeshDir = MESHQ_BENCH_SHARED_MESH_DIR;       // ../shared/meshes
  std::vector<std::string> meshes{"spot_4"};
  int iterations = 1;        // per repetition; 0: as many as minTime needs
  double minTime = 0.05;     // seconds of timed work per repetition when iterations == 0
  int threads = 0;           // meshq only; 0: the library default
  bool bareBaselines = true; // meshq only: register the bare-array baselines
};
BenchSettings& settings();

// name.extension in the generated directory, else in the shared one; a name with a '/' is a path
// without extension.
std::string meshPath(const std::string& name, const std::string& extension);
bool meshFileExists(const std::string& name, const std::string& extension);

class BenchMesh {
public:
  explicit BenchMesh(const std::string& name);

  std::string name;
  PlainSoup soup; // parsed once with the bare OBJ reader, the same for both libraries; unused vertices dropped
  std::vector<std::vector<size_t>> polygons;

  // Built on first use; the manifold one throws if the mesh is not manifold.
  SurfaceMesh& mesh(bool manifold);
  const VertexData<Vector3>& positions(bool manifold);

private:
  struct Realization {
    std::unique_ptr<SurfaceMesh> mesh;
    VertexData<Vector3> positions;
  };
  Realization& realization(bool manifold);
  Realization manifoldMesh, generalMesh;
};

// The loaded mesh, loading it (and dropping the previous one) if needed.
BenchMesh& benchMesh(const std::string& name);

} // namespace bench
