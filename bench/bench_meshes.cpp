#include "bench_meshes.h"

#include <fstream>

namespace bench {

BenchSettings& settings() {
  static BenchSettings instance;
  return instance;
}

std::string meshPath(const std::string& name, const std::string& extension) {
  if (name.find('/') != std::string::npos) return name + extension;
  std::string generated = settings().generatedMeshDir + "/" + name + extension;
  if (std::ifstream(generated).good()) return generated;
  return settings().sharedMeshDir + "/" + name + extension;
}

bool meshFileExists(const std::string& name, const std::string& extension) {
  return std::ifstream(meshPath(name, extension)).good();
}

BenchMesh::BenchMesh(const std::string& name_) : name(name_), soup(parseObjPlain(meshPath(name_, ".obj"))) {
  dropUnreferencedVertices(soup);
  polygons.resize(soup.nFaces());
  for (size_t f = 0; f < soup.nFaces(); f++) {
    polygons[f].assign(soup.faceVertex.begin() + soup.faceStart[f], soup.faceVertex.begin() + soup.faceStart[f + 1]);
  }
}

BenchMesh::Realization& BenchMesh::realization(bool manifold) {
  Realization& r = manifold ? manifoldMesh : generalMesh;
  if (!r.mesh) {
    if (manifold) {
      r.mesh = std::make_unique<ManifoldSurfaceMesh>(polygons);
    } else {
      r.mesh = std::make_unique<SurfaceMesh>(polygons);
    }
    r.positions = VertexData<Vector3>(*r.mesh);
    for (Vertex v : r.mesh->vertices()) {
      const double* p = &soup.xyz[3 * v.getIndex()];
      r.positions[v] = Vector3{p[0], p[1], p[2]};
    }
  }
  return r;
}

SurfaceMesh& BenchMesh::mesh(bool manifold) { return *realization(manifold).mesh; }

const VertexData<Vector3>& BenchMesh::positions(bool manifold) { return realization(manifold).positions; }

BenchMesh& benchMesh(const std::string& name) {
  static std::unique_ptr<BenchMesh> loaded;
  if (!loaded || loaded->name != name) {
    loaded.reset();
    loaded = std::make_unique<BenchMesh>(name);
  }
  return *loaded;
}

} // namespace bench
