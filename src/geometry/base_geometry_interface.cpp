// BaseGeometryInterface: the cache operations and the index quantities.

#include "geometrycentral/surface/base_geometry_interface.h"

#include <exception>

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

void BaseGeometryInterface::computeVertexIndices() { vertexIndices = mesh.getVertexIndices(); }
void BaseGeometryInterface::computeInteriorVertexIndices() { interiorVertexIndices = mesh.getInteriorVertexIndices(); }
void BaseGeometryInterface::computeHalfedgeIndices() { halfedgeIndices = mesh.getHalfedgeIndices(); }
void BaseGeometryInterface::computeCornerIndices() { cornerIndices = mesh.getCornerIndices(); }
void BaseGeometryInterface::computeEdgeIndices() { edgeIndices = mesh.getEdgeIndices(); }
void BaseGeometryInterface::computeFaceIndices() { faceIndices = mesh.getFaceIndices(); }
void BaseGeometryInterface::computeBoundaryLoopIndices() { boundaryLoopIndices = mesh.getBoundaryLoopIndices(); }

} // namespace surface
} // namespace geometrycentral
