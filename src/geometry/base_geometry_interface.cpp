// BaseGeometryInterface: the cache operations and the index quantities.

#include "geometrycentral/surface/base_geometry_interface.h"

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

void BaseGeometryInterface::computeVertexIndices() { vertexIndices = mesh.getVertexIndices(); }
void BaseGeometryInterface::computeInteriorVertexIndices() { interiorVertexIndices = mesh.getInteriorVertexIndices(); }
void BaseGeometryInterface::computeHalfedgeIndices() { halfedgeIndices = mesh.getHalfedgeIndices(); }
void BaseGeometryInterface::computeCornerIndices() { cornerIndices = mesh.getCornerIndices(); }
void BaseGeometryInterface::computeEdgeIndices() { edgeIndices = mesh.getEdgeIndices(); }
void BaseGeometryInterface::computeFaceIndices() { faceIndices = mesh.getFaceIndices(); }
void BaseGeometryInterface::computeBoundaryLoopIndices() { boundaryLoopIndices = mesh.getBoundaryLoopIndices(); }

} // namespace surface
} // namespace geometrycentral
