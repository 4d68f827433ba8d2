// EdgeLengthGeometry: construction, copies, and the input quantity.

#include "geometrycentral/surface/edge_length_geometry.h"

#include <stdexcept>
#include <string>

namespace geometrycentral {
namespace surface {

EdgeLengthGeometry::EdgeLengthGeometry(SurfaceMesh& mesh_)
    : IntrinsicGeometryInterface(mesh_), inputEdgeLengths(edgeLengths) {
  edgeLengths = EdgeData<double>(mesh, 0.);
  markInputComputed();
}

EdgeLengthGeometry::EdgeLengthGeometry(SurfaceMesh& mesh_, const EdgeData<double>& lengths)
    : IntrinsicGeometryInterface(mesh_), inputEdgeLengths(edgeLengths) {
  edgeLengths = lengths;
  markInputComputed();
}

// The input is always present: required once, never cleared.
void EdgeLengthGeometry::markInputComputed() {
  edgeLengthsQ.clearable = false;
  edgeLengthsQ.requireCount = 1;
  edgeLengthsQ.computed = true;
}

void EdgeLengthGeometry::computeEdgeLengths() {} // the input itself

std::unique_ptr<EdgeLengthGeometry> EdgeLengthGeometry::copy() { return reinterpretTo(mesh); }

std::unique_ptr<EdgeLengthGeometry> EdgeLengthGeometry::reinterpretTo(SurfaceMesh& targetMesh) {
  if (targetMesh.nEdges() != mesh.nEdges())
    throw std::invalid_argument("EdgeLengthGeometry::reinterpretTo: the target mesh has " +
                                std::to_string(targetMesh.nEdges()) + " edges, this geometry's mesh " +
                                std::to_string(mesh.nEdges()));
  return std::unique_ptr<EdgeLengthGeometry>(new EdgeLengthGeometry(targetMesh, inputEdgeLengths.reinterpretTo(targetMesh)));
}

} // namespace surface
} // namespace geometrycentral
