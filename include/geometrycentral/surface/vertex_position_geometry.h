#pragma once
// VertexPositionGeometry: a surface given by vertex positions in R³ — the usual realization.
// inputVertexPositions is the same buffer as vertexPositions: edit it, then call
// refreshQuantities(). The immediate methods compute one value straight from the positions,
// bypassing the caches (they see edits without a refresh).

#include "geometrycentral/surface/embedded_geometry_interface.h"

#include <Eigen/Core>

#include <memory>

namespace geometrycentral {
namespace surface {

class VertexPositionGeometry : public EmbeddedGeometryInterface {
public:
  // Positions at the origin.
  VertexPositionGeometry(SurfaceMesh& mesh);
  VertexPositionGeometry(SurfaceMesh& mesh, const VertexData<Vector3>& positions);
  // V×3 matrix; row i is the i-th vertex in iteration order.
  template <typename T>
  VertexPositionGeometry(SurfaceMesh& mesh, const Eigen::MatrixBase<T>& vertexPositions);
  virtual ~VertexPositionGeometry() {}

  VertexData<Vector3>& inputVertexPositions;

  // A new geometry on the same mesh with the same input (no caches copied).
  std::unique_ptr<VertexPositionGeometry> copy();
  // A new geometry on another mesh with the same index layout, holding the same input.
  std::unique_ptr<VertexPositionGeometry> reinterpretTo(SurfaceMesh& targetMesh);

  // ---- Immediate computations (formulas as for the cached quantities).
  double edgeLength(Edge e) const;
  double faceArea(Face f) const; // triangles
  double vertexDualArea(Vertex v) const;
  double cornerAngle(Corner c) const; // triangles
  double halfedgeCotanWeight(Halfedge he) const; // 0 on exterior halfedges
  double edgeCotanWeight(Edge e) const;
  Vector3 faceNormal(Face f) const;
  Vector3 halfedgeVector(Halfedge he) const; // p_tip − p_tail
  double edgeDihedralAngle(Edge e) const;
  double vertexMeanCurvature(Vertex v) const;
  double vertexGaussianCurvature(Vertex v) const; // 0 at boundary vertices; triangles
  double vertexMinPrincipalCurvature(Vertex v) const;
  double vertexMaxPrincipalCurvature(Vertex v) const;
  Vector3 vertexDualMeanCurvatureNormal(Vertex v) const;

protected:
  void computeVertexPositions() override;

private:
  void markInputComputed();
};

template <typename T>
VertexPositionGeometry::VertexPositionGeometry(SurfaceMesh& mesh_, const Eigen::MatrixBase<T>& positions)
    : VertexPositionGeometry(mesh_) {
  GC_SAFETY_ASSERT(static_cast<size_t>(positions.rows()) == mesh.nVertices() && positions.cols() == 3,
                   "vertex position matrix must be V x 3");
  size_t i = 0;
  for (Vertex v : mesh.vertices()) {
    vertexPositions[v] = Vector3{static_cast<double>(positions(i, 0)), static_cast<double>(positions(i, 1)),
                                 static_cast<double>(positions(i, 2))};
    i++;
  }
}

} // namespace surface
} // namespace geometrycentral
