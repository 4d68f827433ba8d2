#pragma once
// The corner table of a polygon mesh, the connectivity every polygon operator is assembled from,
// and the per-face loop that hands each face to a kernel as a small Eigen matrix.
//
// Corner c of face f is the tail of the (c − first(f))-th side walking next() from
// f.halfedge(), so a face's corners are contiguous, in face order. vertexCorners lists the corners
// at each vertex in increasing order, hence in face order: a column gathered from it sums its
// contributions in the same order as a triplet list written face by face.

#include "mesh/mesh_view.h"
#include "geometrycentral/utilities/vector3.h"
#include "utilities/fresh_buffer.h"
#include "utilities/parallel_for.h"

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <type_traits>

namespace geometrycentral {
namespace surface {

struct PolygonCorners {
  size_t nVertices = 0, nHalfedges = 0, nFaces = 0, nCorners = 0;
  // On triangle meshes face f owns corners 3f, 3f + 1, 3f + 2, and the two face arrays stay empty.
  bool allTriangles = false;
  FreshBuffer<uint32_t> faceStart;      // F + 1: face f owns corners faceStart[f] .. faceStart[f + 1]
  FreshBuffer<uint32_t> cornerFace;     // the face of corner c
  FreshBuffer<uint32_t> cornerVertex;   // the vertex of corner c
  FreshBuffer<uint32_t> cornerHalfedge; // the halfedge leaving corner c along its face
  FreshBuffer<uint32_t> vertexStart;    // V + 1: vertex v has vertexCorners[vertexStart[v] .. vertexStart[v + 1])
  FreshBuffer<uint32_t> vertexCorners;  // increasing within each vertex

  // Throws if the mesh has 2³² corners or more (Eigen's 32-bit indices could not hold its operators).
  explicit PolygonCorners(const MeshView& m);

  size_t first(size_t f) const { return allTriangles ? 3 * f : faceStart[f]; }
  size_t degree(size_t f) const { return allTriangles ? 3 : faceStart[f + 1] - faceStart[f]; }
  size_t face(size_t c) const { return allTriangles ? c / 3 : cornerFace[c]; }
  // The position of corner c within its face (0 for the corner at f.halfedge()).
  size_t slot(size_t c) const { return c - first(face(c)); }
  // Face f's corner vertices and halfedges, in order.
  const uint32_t* vertices(size_t f) const { return cornerVertex.get() + first(f); }
  const uint32_t* halfedges(size_t f) const { return cornerHalfedge.get() + first(f); }
};

// The fixed-size shapes the per-face kernels are compiled for (D = Eigen::Dynamic for the rest).
template <int D>
using CornerMatrix = Eigen::Matrix<double, D, 3>; // row i: corner i's position relative to corner 0
template <int D>
using CornerVector = Eigen::Matrix<double, D, 1>;
template <int D>
using SquareMatrix = Eigen::Matrix<double, D, D>;

// The compile-time row count of a kernel's corner matrix (Eigen::Dynamic for general polygons).
template <typename Matrix>
constexpr int rowsOf = std::decay_t<Matrix>::RowsAtCompileTime;

inline Eigen::Vector3d toEigen(const Vector3& v) { return Eigen::Vector3d(v.x, v.y, v.z); }

// Calls kernel(f, X) for every face, in parallel: X is a CornerMatrix<3> for triangles,
// CornerMatrix<4> for quads and CornerMatrix<Eigen::Dynamic> otherwise. Positions relative to
// corner 0 keep every (translation-invariant) polygon operator accurate far from the origin.
template <typename Kernel>
void forEachPolygonFace(const PolygonCorners& corners, const Vector3* positions, Kernel kernel) {
  auto relative = [&](size_t f, auto& X) {
    const uint32_t* vertex = corners.vertices(f);
    const Vector3 origin = positions[vertex[0]];
    for (Eigen::Index i = 0; i < X.rows(); i++) {
      const Vector3 p = positions[vertex[i]] - origin;
      X(i, 0) = p.x;
      X(i, 1) = p.y;
      X(i, 2) = p.z;
    }
  };
  MESHQ_PARALLEL_FOR(corners.nFaces)
  for (size_t f = 0; f < corners.nFaces; f++) {
    const size_t d = corners.degree(f);
    if (d == 3) {
      CornerMatrix<3> X;
      relative(f, X);
      kernel(f, X);
    } else if (d == 4) {
      CornerMatrix<4> X;
      relative(f, X);
      kernel(f, X);
    } else {
      CornerMatrix<Eigen::Dynamic> X(d, 3);
      relative(f, X);
      kernel(f, X);
    }
  }
}

} // namespace surface
} // namespace geometrycentral
