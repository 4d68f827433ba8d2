// BaseGeometryInterface: the cache operations and the index quantities.

#include "geometrycentral/surface/base_geometry_interface.h"

#include "geometrycentral/surface/edge_length_geometry.h"
#include "geometrycentral/surface/vertex_position_geometry.h"

#include <exception>
#include <stdexcept>
#include <typeinfo>

namespace geometrycentral {
namespace surface {

BaseGeometryInterface::BaseGeometryInterface(SurfaceMesh& mesh_) : mesh(mesh_) {}

BaseGeometryInterface::~BaseGeometryInterface() {}

// Marks everything stale, then recomputes the required quantities in declaration order. One that
// throws stays not computed (its buffer and count as they were, see DependentQuantity) and the
// others are still recomputed; the first exception is rethrown once all have been tried.
void BaseGeometryInterface::refreshQuantities() {
  std::lock_guard<std::recursive_mutex> lock(cacheMutex);
  for (DependentQuantity* q : quantities) q->computed = false;
  std::exception_ptr firstError;
  for (DependentQuantity* q : quantities) {
    if (q->requireCount <= 0) continue;
    try {
      q->ensureHave();
    } catch (...) {
      if (!firstError) firstError = std::current_exception();
    }
  }
  if (firstError) std::rethrow_exception(firstError);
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
