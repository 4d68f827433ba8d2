#pragma once
// BaseGeometryInterface: the root of the geometry hierarchy. It owns the managed-cache machinery
// (see utilities/dependent_quantity.h) and the index quantities, dense 0-based numberings of the
// mesh elements that sparse operators use for their rows and columns.
//
// Cache semantics: requireQ() counts a user and computes Q if needed; a requireQ() that throws
// leaves Q's count and buffer as they were. unrequireQ() below zero throws std::logic_error.
// refreshQuantities() marks every quantity stale and recomputes the required ones (call it after
// editing positions or lengths); if some throw, it still recomputes all the others, then rethrows
// the first error in declaration order. purgeQuantities() frees every computed quantity nobody
// requires.

#include "geometrycentral/surface/surface_mesh.h"
#include "geometrycentral/utilities/dependent_quantity.h"
#include "meshq/quantity_list.h"

#include <memory>
#include <mutex>
#include <vector>

namespace geometrycentral {

// Per element kind, the edited mesh's raw index of each element of its compressed copy (the
// copy's raw index i is element i in iteration order).
struct CompactMeshMaps {
  surface::SurfaceMesh* mesh = nullptr; // the edited mesh
  std::vector<size_t> vertex, halfedge, edge, face, boundaryLoop;

  template <typename E>
  const std::vector<size_t>& of() const;
};
template <>
inline const std::vector<size_t>& CompactMeshMaps::of<surface::Vertex>() const { return vertex; }
template <>
inline const std::vector<size_t>& CompactMeshMaps::of<surface::Halfedge>() const { return halfedge; }
template <>
inline const std::vector<size_t>& CompactMeshMaps::of<surface::Corner>() const { return halfedge; }
template <>
inline const std::vector<size_t>& CompactMeshMaps::of<surface::Edge>() const { return edge; }
template <>
inline const std::vector<size_t>& CompactMeshMaps::of<surface::Face>() const { return face; }
template <>
inline const std::vector<size_t>& CompactMeshMaps::of<surface::BoundaryLoop>() const { return boundaryLoop; }

template <typename E, typename T>
void adoptBuffer(MeshData<E, T>& mine, const MeshData<E, T>& compact, const CompactMeshMaps& maps) {
  if (compact.getMesh() == nullptr) {
    mine = MeshData<E, T>();
    return;
  }
  MeshData<E, T> out(*maps.mesh, compact.getDefault());
  const std::vector<size_t>& rawIndex = maps.of<E>();
  for (size_t i = 0; i < rawIndex.size() && i < compact.size(); i++) out[rawIndex[i]] = compact[i];
  mine = std::move(out);
}

namespace surface {

class BaseGeometryInterface {
protected:
  BaseGeometryInterface(SurfaceMesh& mesh);

public:
  virtual ~BaseGeometryInterface();
  BaseGeometryInterface(const BaseGeometryInterface&) = delete;
  BaseGeometryInterface& operator=(const BaseGeometryInterface&) = delete;
  BaseGeometryInterface(BaseGeometryInterface&&) = delete;
  BaseGeometryInterface& operator=(BaseGeometryInterface&&) = delete;

  SurfaceMesh& mesh;

  // Recomputes every required quantity from the current input; unrequired ones become stale.
  virtual void refreshQuantities();
  // Frees every computed quantity that is not required.
  virtual void purgeQuantities();

  // A new geometry of the same realization on targetMesh, holding the same input (positions or
  // edge lengths; no cached quantities): VertexPositionGeometry::reinterpretTo or
  // EdgeLengthGeometry::reinterpretTo, whichever this object is (the realizations' own methods,
  // which hide this one, return their own type). targetMesh must have the same index layout
  // (e.g. mesh.copy()); throws std::invalid_argument if its element counts differ, and
  // std::logic_error for any other subclass. (Declared but never defined in the reference.)
  std::unique_ptr<BaseGeometryInterface> reinterpretTo(SurfaceMesh& targetMesh);

protected:
  // Every quantity node, in declaration order (base, intrinsic, extrinsic, embedded).
  std::vector<DependentQuantity*> quantities;
  std::recursive_mutex cacheMutex;

  // ---- Quantities of an edited mesh. The kernels sweep dense arrays, so while the mesh has dead
  // elements (!mesh.isCompressed()) every quantity is computed by a geometry of the same
  // realization on a compressed copy of the mesh (same input, gathered) and carried back: the
  // values are those of a fresh geometry on the compressed mesh, bit for bit, at the edited
  // mesh's raw indices, and matrices are indexed by the dense index quantities as always. The
  // copy is made on first need and dropped by refreshQuantities() and purgeQuantities() and when
  // the mesh changes. Returns false (compute in place) on a compressed mesh or for the input.
  bool computeOnCompactCopy(DependentQuantity& node);
  // The same realization on `compactMesh`, its input gathered through `maps`. Throws
  // std::logic_error for a class that is not exactly VertexPositionGeometry or EdgeLengthGeometry
  // (its own quantities could not follow): compress() the mesh first.
  virtual std::unique_ptr<BaseGeometryInterface> makeCompactGeometry(SurfaceMesh& compactMesh,
                                                                     const CompactMeshMaps& maps);
  std::unique_ptr<SurfaceMesh> compactMesh;
  std::unique_ptr<CompactMeshMaps> compactMaps;
  std::unique_ptr<BaseGeometryInterface> compactGeometry; // destroyed before compactMesh
  uint64_t compactMeshTick = 0;

  // ---- The index quantities: one row each in meshq/quantity_list.h (MESHQ_BASE_QUANTITIES), which
  // gives every quantity's member name, type and definition.
  MESHQ_BASE_QUANTITIES(MESHQ_DECLARE_LISTED_QUANTITY)
};

} // namespace surface
} // namespace geometrycentral
