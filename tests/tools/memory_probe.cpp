// The memory that requiring every quantity adds to a loaded mesh, in C++: the counterpart of the
// Python side of python/tests/test_memory.py, which runs both and compares them.
//   meshq_memory_probe MESH
// reads MESH with readSurfaceMesh (general mode), notes the resident size, requires every quantity
// of meshq/quantity_list.h that applies to the mesh (the triangle-only ones only on triangle
// meshes), and prints one JSON line: {"after_read_mb": …, "peak_mb": …, "added_peak_mb": …}, where
// peak_mb is getrusage's ru_maxrss and added_peak_mb = peak_mb − after_read_mb.

#include "geometrycentral/surface/meshio.h"
#include "meshq/quantity_list.h"

#include <sys/resource.h>

#include <cstdio>
#include <exception>
#include <fstream>
#include <string>

namespace {

double residentMegabytes() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);) {
    if (line.compare(0, 6, "VmRSS:") == 0) return std::stod(line.substr(6)) / 1024.;
  }
  return 0.;
}

double peakResidentMegabytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.; // kilobytes on Linux
}

} // namespace

int main(int argc, char** argv) try {
  using namespace geometrycentral::surface;
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s MESH\n", argv[0]);
    return 2;
  }
  auto [mesh, geometry] = readSurfaceMesh(argv[1]);
  const double afterRead = residentMegabytes();
  const bool triangles = mesh->isTriangular();
  constexpr bool kTrianglesOnly_Any = false, kTrianglesOnly_Triangles = true;
#define MESHQ_PROBE_REQUIRE_Cached(Name) geometry->require##Name();
#define MESHQ_PROBE_REQUIRE_Abstract(Name) geometry->require##Name();
#define MESHQ_PROBE_REQUIRE_DECOperators(Name) geometry->requireDECOperators();
#define MESHQ_PROBE_REQUIRE_PolygonDECOperators(Name) geometry->requirePolygonDECOperators();
#define MESHQ_PROBE_REQUIRE(Kind, Type, name, Name, Group, Domain, definition)                                         \
  if (triangles || !kTrianglesOnly_##Domain) {                                                                         \
    MESHQ_PROBE_REQUIRE_##Kind(Name)                                                                                   \
  }
  MESHQ_QUANTITIES(MESHQ_PROBE_REQUIRE)
#undef MESHQ_PROBE_REQUIRE
  const double peak = peakResidentMegabytes();
  std::printf("{\"after_read_mb\": %.3f, \"peak_mb\": %.3f, \"added_peak_mb\": %.3f}\n", afterRead, peak,
              peak - afterRead);
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "meshq_memory_probe: %s\n", e.what());
  return 1;
}
