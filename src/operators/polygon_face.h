#pragma once
// One polygon face as small dense arrays, the input of every per-face polygon kernel.
//
// Corner i is the tail of the i-th side walking next() from f.halfedge(); side i runs from corner i
// to corner i+1 (mod d). Positions are stored relative to corner 0: every polygon operator is
// translation invariant, and relative coordinates keep it accurate far from the origin.

#include "geometry/mesh_view.h"
#include "geometrycentral/utilities/vector3.h"

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace geometrycentral {
namespace surface {

struct PolygonFace {
  std::vector<size_t> halfedges; // side i
  std::vector<size_t> vertices;  // corner i
  Eigen::MatrixXd X;             // d×3, row i = p_i − p_0

  size_t degree() const { return vertices.size(); }
};

// Fills `face` (reusing its storage) with face f of the mesh.
inline void gatherPolygonFace(const MeshView& m, const Vector3* positions, size_t f, PolygonFace& face) {
  face.halfedges.clear();
  face.vertices.clear();
  size_t h = m.fHalfedge[f];
  do {
    face.halfedges.push_back(h);
    face.vertices.push_back(m.heVertex[h]);
    h = m.heNext[h];
  } while (h != m.fHalfedge[f]);

  const Vector3 origin = positions[face.vertices[0]];
  face.X.resize(face.vertices.size(), 3);
  for (size_t i = 0; i < face.vertices.size(); i++) {
    Vector3 p = positions[face.vertices[i]] - origin;
    face.X.row(i) << p.x, p.y, p.z;
  }
}

inline size_t faceDegree(const MeshView& m, size_t f) {
  size_t degree = 0, h = m.fHalfedge[f];
  do {
    degree++;
    h = m.heNext[h];
  } while (h != m.fHalfedge[f]);
  return degree;
}

inline Eigen::Vector3d toEigen(const Vector3& v) { return Eigen::Vector3d(v.x, v.y, v.z); }

// d×d averaging (row i: ½ at i and i+1) and difference (row i: −1 at i, +1 at i+1) matrices.
Eigen::MatrixXd polygonAveragingMatrix(size_t degree);
Eigen::MatrixXd polygonDerivativeMatrix(size_t degree);

} // namespace surface
} // namespace geometrycentral
