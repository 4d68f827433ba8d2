// BaseGeometryInterface: the cache operations and the index quantities.

#include "geometrycentral/surface/base_geometry_interface.h"

#include "geometrycentral/surface/edge_length_geometry.h"
#include "geometrycentral/surface/vertex_position_geometry.h"

#include <stdexcept>
#include <typeinfo>

namespace geometrycentral {
namespace surface {

BaseGeometryInterface::BaseGeometryInterface(SurfaceMesh& mesh_) : mesh(mesh_) {}

BaseGeometryInterface::~BaseGeometryInterface() {}

void BaseGeometryInterface::refreshQuantities() {
  std::lock_guard<std::recursive_mutex> lock(cacheMutex);
  for (DependentQuantity* q : quantities) q->computed = false;
  for (DependentQuantity* q : quantities) {
    if (q->requireCount > 0) q->ensureHave();
  }
}

void BaseGeometryInterface::purgeQuantities() {
  std::lock_guard<std::recursive_mutex> lock(cacheMutex);
  for (DependentQuantity* q : quantities) q->clearIfNotRequired();
}

// The realizations are the only subclasses with an input to carry over; dispatch to theirs.
std::unique_ptr<BaseGeometryInterface> BaseGeometryInterface::reinterpretTo(SurfaceMesh& targetMesh) {
  if (auto* g = dynamic_cast<VertexPositionGeometry*>(this)) return g->reinterpretTo(targetMesh);
  if (auto* g = dynamic_cast<EdgeLengthGeometry*>(this)) return g->reinterpretTo(targetMesh);
  throw std::logic_error(std::string("BaseGeometryInterface::reinterpretTo: a ") + typeid(*this).name() +
                         " is neither a VertexPositionGeometry nor an EdgeLengthGeometry; use its own copy method");
}

void BaseGeometryInterface::computeVertexIndices() { vertexIndices = mesh.getVertexIndices(); }
void BaseGeometryInterface::computeInteriorVertexIndices() { interiorVertexIndices = mesh.getInteriorVertexIndices(); }
void BaseGeometryInterface::computeHalfedgeIndices() { halfedgeIndices = mesh.getHalfedgeIndices(); }
void BaseGeometryInterface::computeCornerIndices() { cornerIndices = mesh.getCornerIndices(); }
void BaseGeometryInterface::computeEdgeIndices() { edgeIndices = mesh.getEdgeIndices(); }
void BaseGeometryInterface::computeFaceIndices() { faceIndices = mesh.getFaceIndices(); }
void BaseGeometryInterface::computeBoundaryLoopIndices() { boundaryLoopIndices = mesh.getBoundaryLoopIndices(); }

} // namespace surface
} // namespace geometrycentral
