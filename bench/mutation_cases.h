#pragma once
// The mutation benchmarks of one manifold triangle mesh, through the reference's mesh API, so they
// build against meshq and against geometry-central alike. Each runs on a fresh copy of the mesh
// (copied untimed) with the same seeded sequence of edges for both libraries:
//   mutation/flip          flip() of 1M random edges (the successful ones counted)
//   mutation/split         splitEdgeTriangular() of 1M random original edges
//   mutation/collapse      collapseEdgeTriangular() of 200K random original edges (live ones)
// (on meshes of fewer than 1M edges: one edit per edge, a fifth of that for collapses)
//   mutation/compress      compress() after the splits (the splits untimed)
//   mutation/triangulate   triangulate() of every face of the mesh's quad version (each triangle
//                          cut into three quads through its centroid and edge midpoints)
//   mutation/refresh       refreshQuantities() after moving every vertex, with the seed's core
//                          quantities required
// Counters: the edits that succeeded, and for split the buffer-to-count ratio of the halfedge
// arrays (capacity / count: the memory an edited mesh holds against a fresh one).

#include <cstddef>
#include <string>
#include <vector>

namespace bench {

void registerMutationBenchmarks(const std::string& meshName);

// n edge indices drawn uniformly from [0, nEdges) with a seeded generator: the same sequence for
// both libraries and for the bare baselines (bare/bare_mutation.cpp).
std::vector<size_t> randomEdges(size_t nEdges, size_t n, unsigned seed);

} // namespace bench
