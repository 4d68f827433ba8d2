// Mutations that apply to general meshes (and, for flip, to manifold ones too).
// Placeholder while the implementation is written: the virtual members need definitions.

#include "geometrycentral/surface/surface_mesh.h"

#include <stdexcept>

namespace geometrycentral {
namespace surface {

void SurfaceMesh::separateNonmanifoldEdges() { throw std::logic_error("separateNonmanifoldEdges: not yet available"); }
VertexData<Vertex> SurfaceMesh::separateNonmanifoldVertices() {
  throw std::logic_error("separateNonmanifoldVertices: not yet available");
}
void SurfaceMesh::greedilyOrientFaces() { throw std::logic_error("greedilyOrientFaces: not yet available"); }

} // namespace surface
} // namespace geometrycentral
