#pragma once
// The bare-array baselines as benchmarks (meshq build only), named like the case they mirror
// with the family prefixed by "bare-":
//   bare-construct/manifold        halfedge arrays from the polygon list (bare_construction.h)
//   bare-parse/{obj,ply}           plain_mesh_files.h readers; bare-parse/ply-bytes: the file read
//                                  alone (memory speed)
//   bare-read/{obj,ply}-manifold   bare parse + bare construction
//   bare-quantity/<name>           the bare kernel, single-threaded; the counter relDiffToMeshq
//                                  is its result's relative difference to meshq's quantity
//   bare-mutation/{flip,split}     the index updates on plain arrays (bare_mutation.cpp)
//   bare-robust/flip-to-delaunay   the intrinsic Delaunay flip loop on plain arrays (bare_delaunay.cpp)

#include <string>

namespace bench {

void registerBareBenchmarks(const std::string& meshName);
void registerBareMutationBenchmarks(const std::string& meshName);
void registerBareRobustBenchmarks(const std::string& meshName);

} // namespace bench
