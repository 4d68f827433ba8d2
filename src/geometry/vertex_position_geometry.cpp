// VertexPositionGeometry: construction, copies, and the input quantity.

#include "geometrycentral/surface/vertex_position_geometry.h"

#include <stdexcept>
#include <string>

namespace geometrycentral {
namespace surface {

VertexPositionGeometry::VertexPositionGeometry(SurfaceMesh& mesh_)
    : EmbeddedGeometryInterface(mesh_), inputVertexPositions(vertexPositions) {
  vertexPositions = VertexData<Vector3>(mesh, Vector3::zero());
  markInputComputed();
}

VertexPositionGeometry::VertexPositionGeometry(SurfaceMesh& mesh_, const VertexData<Vector3>& positions)
    : EmbeddedGeometryInterface(mesh_), inputVertexPositions(vertexPositions) {
  vertexPositions = positions;
  markInputComputed();
}

// The input is always present: required once, never cleared.
void VertexPositionGeometry::markInputComputed() {
  vertexPositionsQ.clearable = false;
  vertexPositionsQ.requireCount = 1;
  vertexPositionsQ.computed = true;
}

void VertexPositionGeometry::computeVertexPositions() {} // the input itself

std::unique_ptr<VertexPositionGeometry> VertexPositionGeometry::copy() { return reinterpretTo(mesh); }

std::unique_ptr<VertexPositionGeometry> VertexPositionGeometry::reinterpretTo(SurfaceMesh& targetMesh) {
  if (targetMesh.nVertices() != mesh.nVertices())
    throw std::invalid_argument("VertexPositionGeometry::reinterpretTo: the target mesh has " +
                                std::to_string(targetMesh.nVertices()) + " vertices, this geometry's mesh " +
                                std::to_string(mesh.nVertices()));
  return std::unique_ptr<VertexPositionGeometry>(
      new VertexPositionGeometry(targetMesh, inputVertexPositions.reinterpretTo(targetMesh)));
}

} // namespace surface
} // namespace geometrycentral
