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

namespace {
// Frees the compressed copy of an edited mesh (computeOnCompactCopy), its geometry first.
void dropCompactCopy(std::unique_ptr<BaseGeometryInterface>& geometry, std::unique_ptr<CompactMeshMaps>& maps,
                     std::unique_ptr<SurfaceMesh>& compactMesh) {
  geometry.reset();
  maps.reset();
  compactMesh.reset();
}
} // namespace

BaseGeometryInterface::~BaseGeometryInterface() {}

// Marks everything stale, then recomputes the required quantities in declaration order. One that
// throws stays not computed (its buffer and count as they were, see DependentQuantity) and the
// others are still recomputed; the first exception is rethrown once all have been tried.
void BaseGeometryInterface::refreshQuantities() {
  std::lock_guard<std::recursive_mutex> lock(cacheMutex);
  dropCompactCopy(compactGeometry, compactMaps, compactMesh); // the input or the mesh may have changed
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
  dropCompactCopy(compactGeometry, compactMaps, compactMesh);
  for (DependentQuantity* q : quantities) q->clearIfNotRequired();
}



namespace {

// A compressed copy of `mesh` and, per element kind, the raw index in `mesh` of each of its
// elements (compress() is stable, so its permutations are these maps).
std::unique_ptr<SurfaceMesh> compressedCopy(SurfaceMesh& mesh, CompactMeshMaps& maps) {
  std::unique_ptr<SurfaceMesh> copy = mesh.copy();
  maps.mesh = &mesh;
  auto record = [](std::vector<size_t>& into) { return [&into](const std::vector<size_t>& newToOld) { into = newToOld; }; };
  copy->vertexPermuteCallbackList.push_back(record(maps.vertex));
  copy->halfedgePermuteCallbackList.push_back(record(maps.halfedge));
  copy->edgePermuteCallbackList.push_back(record(maps.edge));
  copy->facePermuteCallbackList.push_back(record(maps.face));
  copy->boundaryLoopPermuteCallbackList.push_back(record(maps.boundaryLoop));
  copy->compress();
  for (auto* list : {&copy->vertexPermuteCallbackList, &copy->halfedgePermuteCallbackList,
                     &copy->edgePermuteCallbackList, &copy->facePermuteCallbackList,
                     &copy->boundaryLoopPermuteCallbackList}) {
    list->clear();
  }
  return copy;
}

} // namespace

bool BaseGeometryInterface::computeOnCompactCopy(DependentQuantity& node) {
  if (mesh.isCompressed() || !node.clearable) return false;
  std::lock_guard<std::recursive_mutex> lock(cacheMutex);
  if (!compactGeometry || compactMeshTick != mesh.modificationTick()) {
    dropCompactCopy(compactGeometry, compactMaps, compactMesh);
    compactMaps.reset(new CompactMeshMaps());
    compactMesh = compressedCopy(mesh, *compactMaps);
    compactGeometry = makeCompactGeometry(*compactMesh, *compactMaps);
    compactMeshTick = mesh.modificationTick();
  }
  size_t slot = 0;
  while (slot < quantities.size() && quantities[slot] != &node) slot++;
  if (slot == quantities.size() || compactGeometry->quantities.size() != quantities.size()) {
    throw std::logic_error("BaseGeometryInterface: a quantity of an edited mesh has no counterpart on the compressed copy");
  }
  DependentQuantity& compactNode = *compactGeometry->quantities[slot];
  compactNode.ensureHave();
  node.adoptFrom(compactNode, *compactMaps);
  return true;
}

std::unique_ptr<BaseGeometryInterface> BaseGeometryInterface::makeCompactGeometry(SurfaceMesh& targetMesh,
                                                                                  const CompactMeshMaps& maps) {
  if (typeid(*this) == typeid(VertexPositionGeometry)) {
    const VertexData<Vector3>& positions = static_cast<VertexPositionGeometry&>(*this).inputVertexPositions;
    VertexData<Vector3> gathered(targetMesh);
    for (size_t i = 0; i < maps.vertex.size(); i++) gathered[i] = positions[maps.vertex[i]];
    return std::unique_ptr<BaseGeometryInterface>(new VertexPositionGeometry(targetMesh, gathered));
  }
  if (typeid(*this) == typeid(EdgeLengthGeometry)) {
    const EdgeData<double>& lengths = static_cast<EdgeLengthGeometry&>(*this).inputEdgeLengths;
    EdgeData<double> gathered(targetMesh);
    for (size_t i = 0; i < maps.edge.size(); i++) gathered[i] = lengths[maps.edge[i]];
    return std::unique_ptr<BaseGeometryInterface>(new EdgeLengthGeometry(targetMesh, gathered));
  }
  throw std::logic_error(std::string("a ") + typeid(*this).name() +
                         " cannot compute quantities on a mesh with dead elements: call mesh.compress() first");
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
