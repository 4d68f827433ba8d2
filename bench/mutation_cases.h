#pragma once
// The mutation benchmarks of one manifold triangle mesh, through the reference's mesh API, so they
// build against meshq and against geometry-central alike. Each runs on a fresh copy of the mesh
// (copied untimed) with the same seeded sequence of edges for both libraries:
//   mutation/flip          flip() of N random edges (N = the number of edges; returns counted)
//   mutation/split         splitEdgeTriangular() of N random original edges
//   mutation/collapse      collapseEdgeTriangular() of N/8 random original edges (live ones)
//   mutation/compress      compress() after the splits (the splits untimed)
//   mutation/triangulate   triangulate() of every face of the mesh's quad version (each triangle
//                          cut into three quads through its centroid and edge midpoints)
//   mutation/refresh       refreshQuantities() after moving every vertex, with the seed's core
//                          quantities required
// Counters: the edits that succeeded, and for split the buffer-to-count ratio of the halfedge
// arrays (capacity / count: the memory an edited mesh holds against a fresh one).

#include <string>

namespace bench {

void registerMutationBenchmarks(const std::string& meshName);

} // namespace bench
