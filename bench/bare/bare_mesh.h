#pragma once
// The bare-array baselines: the same arithmetic as each meshq kernel, written as plain loops over
// std::vector<double> / std::vector<int> with no handles, no MeshData and no cache. They are the
// practical limit a kernel is measured against (single-threaded, as the targets ask).
//
// BareMesh is the connectivity of a triangle ManifoldSurfaceMesh copied into int arrays in meshq's
// numbering (docs/CONVENTIONS.md, Meshes), so every bare result is laid out like the meshq quantity it mirrors:
// twin(h) = h ^ 1, edge(h) = h / 2, e.halfedge() = 2e, corner index = halfedge index.

#include "bench_api.h"

#include <complex>
#include <vector>

namespace bench {

struct BareMesh {
  int nVertices = 0, nHalfedges = 0, nEdges = 0, nFaces = 0, nBoundaryLoops = 0;
  std::vector<double> position;     // 3 per vertex
  std::vector<int> next, vertex;    // per halfedge (exterior ones too)
  std::vector<int> face;            // per halfedge; -1 on exterior halfedges
  std::vector<int> faceHalfedge;    // 3 per face: f.halfedge(), its next, the one after
  std::vector<int> faceVertex;      // 3 per face: the tails of those halfedges
  std::vector<int> vertexHalfedge;  // v.halfedge()
  std::vector<char> vertexOnBoundary;

  static int twin(int h) { return h ^ 1; }
  static int edge(int h) { return h >> 1; }
  int tip(int h) const { return vertex[h ^ 1]; }
  bool isInterior(int h) const { return face[h] >= 0; }
};

// Copies the connectivity through the public element API (throws unless manifold and triangular).
BareMesh makeBareMesh(SurfaceMesh& mesh, const VertexData<Vector3>& positions);

// A sparse matrix in Eigen's default layout: compressed columns, rows sorted within a column.
template <typename T>
struct BareCsc {
  int rows = 0, cols = 0;
  std::vector<int> outer; // cols + 1
  std::vector<int> inner;
  std::vector<T> values;
};

// A bare result: dense values laid out like the meshq container's buffer (k doubles per element),
// or matrices.
struct BareValue {
  std::vector<double> dense;
  bool cornerLayout = false; // dense is indexed by halfedge, exterior slots unused
  // {}: results that have no matrices leave these out of their braced initialisers.
  std::vector<BareCsc<double>> real{};
  std::vector<BareCsc<std::complex<double>>> complex{};
};

} // namespace bench
