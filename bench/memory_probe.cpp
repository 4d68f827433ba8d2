// Peak memory of one step, in a process of its own (run once per measurement, see
// run_benchmarks.py):
//   memory_probe <step> <mesh.obj>
//   steps: construct-general, construct-manifold   the mesh from its polygon list
//          everything-general, everything-manifold the mesh, a geometry and every quantity
//          read-general, read-manifold             readSurfaceMesh / readManifoldSurfaceMesh
// The input (parsed by the bare reader, identical for both libraries) is held throughout, so
// "added" = peak − the resident size with only the input loaded is what the library allocates.
// Prints one JSON object. Peak = getrusage's ru_maxrss; for the everything steps, results_mb is
// the size of all the quantities' buffers themselves.

#include "bench_api.h"
#include "plain_mesh_files.h"
#include "quantity_cases.h"
#include "quantity_members.h"
#include "result_bytes.h"

#include <sys/resource.h>

#include <fstream>
#include <iostream>
#include <memory>
#include <string>

namespace {

using namespace bench;

double peakResidentMegabytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.; // kilobytes on Linux
}

double currentResidentMegabytes() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);) {
    if (line.compare(0, 6, "VmRSS:") == 0) return std::stod(line.substr(6)) / 1024.;
  }
  return 0.;
}

size_t allResultBytes(VertexPositionGeometry& g) {
  size_t total = 0;
#define ADD_RESULT_BYTES(member) total += resultBytes(g.member);
  MESHQ_BENCH_MEMBERS(ADD_RESULT_BYTES)
#undef ADD_RESULT_BYTES
  return total;
}

} // namespace

int main(int argc, char** argv) try {
  using namespace bench;
  if (argc != 3) {
    std::cerr << "usage: " << argv[0] << " <step> <mesh.obj>\n";
    return 2;
  }
  const std::string step = argv[1], path = argv[2];
  const bool manifold = step.find("manifold") != std::string::npos;
  const std::string kind = step.substr(0, step.find('-'));

  std::vector<std::vector<size_t>> polygons;
  std::vector<Vector3> positions;
  if (kind != "read") {
    PlainSoup soup = parseObjPlain(path);
    polygons.resize(soup.nFaces());
    for (size_t f = 0; f < soup.nFaces(); f++) {
      polygons[f].assign(soup.faceVertex.begin() + soup.faceStart[f], soup.faceVertex.begin() + soup.faceStart[f + 1]);
    }
    for (size_t v = 0; v < soup.nVertices(); v++) positions.push_back({soup.xyz[3 * v], soup.xyz[3 * v + 1], soup.xyz[3 * v + 2]});
  }
  const double inputOnly = currentResidentMegabytes();

  std::unique_ptr<SurfaceMesh> mesh;
  std::unique_ptr<VertexPositionGeometry> geometry;
  if (kind == "read") {
    if (manifold) {
      std::tie(mesh, geometry) = readManifoldSurfaceMesh(path);
    } else {
      std::tie(mesh, geometry) = readSurfaceMesh(path);
    }
  } else if (manifold) {
    mesh = std::make_unique<ManifoldSurfaceMesh>(polygons);
  } else {
    mesh = std::make_unique<SurfaceMesh>(polygons);
  }
  if (kind == "everything") {
    VertexData<Vector3> p(*mesh);
    for (Vertex v : mesh->vertices()) p[v] = positions[v.getIndex()];
    geometry = std::make_unique<VertexPositionGeometry>(*mesh, p);
    requireEverything(*geometry);
  } else if (kind != "construct" && kind != "read") {
    std::cerr << "unknown step " << step << "\n";
    return 2;
  }
  const double results = kind == "everything" ? allResultBytes(*geometry) / (1024. * 1024.) : 0.;
  const double peak = peakResidentMegabytes(), resident = currentResidentMegabytes();
  std::cout << "{\"implementation\": \"" << implementationName() << "\", \"step\": \"" << step << "\", \"mesh\": \""
            << path << "\", \"faces\": " << mesh->nFaces() << ", \"input_mb\": " << inputOnly
            << ", \"peak_mb\": " << peak << ", \"resident_mb\": " << resident << ", \"results_mb\": " << results << ", \"added_peak_mb\": " << peak - inputOnly
            << "}" << std::endl;
  return 0;
} catch (const std::exception& e) {
  std::cout << "{\"error\": \"" << e.what() << "\"}" << std::endl;
  return 1;
}
