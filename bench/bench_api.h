#pragma once
// The API the benchmarks use: only geometry-central's public headers, so this directory compiles
// unchanged against meshq or against a geometry-central installation. Code that exists only in
// meshq (thread control, bare-array baselines) is compiled when MESHQ_BENCH_MESHQ is defined,
// which bench/CMakeLists.txt does for the meshq build only.

#include "geometrycentral/surface/manifold_surface_mesh.h"
#include "geometrycentral/surface/meshio.h"
#include "geometrycentral/surface/simple_polygon_mesh.h"
#include "geometrycentral/surface/surface_mesh.h"
#include "geometrycentral/surface/vertex_position_geometry.h"

#ifdef MESHQ_BENCH_MESHQ
#include "geometrycentral/utilities/parallel.h"
#endif

namespace bench {

using namespace geometrycentral;
using namespace geometrycentral::surface;

// The library under test, as reported in the benchmark context.
#ifdef MESHQ_BENCH_MESHQ
inline const char* implementationName() { return "meshq"; }
#else
inline const char* implementationName() { return "geometry-central"; }
#endif

} // namespace bench
