#pragma once
// The robust-operator benchmarks (tufted_laplacian.h, simple_idt.h), through the reference's API so
// they build against meshq and geometry-central alike:
//   robust/tufted-laplacian        buildTuftedLaplacian(mesh, geometry, 1e-5) on the general mesh
//   robust/tufted-laplacian-soup   the same on a non-manifold soup made from the mesh (untimed): a fin
//                                  (a new triangle on the edge, its apex off the surface) on every
//                                  8th edge and a duplicate of every 8th face
//   robust/flip-to-delaunay        flipToDelaunay of the manifold mesh's edge lengths, on a copy of
//                                  the mesh and its lengths (copied untimed)
// Counters: the flips; for the Laplacians the matrix nonzeros.
// The bare baseline bare-robust/flip-to-delaunay (bare/bare_delaunay.cpp) is the same flip loop
// on plain implicit-twin arrays.

#include <string>

namespace bench {

void registerRobustBenchmarks(const std::string& meshName);

} // namespace bench
