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

  // ---- The index quantities: one row each in meshq/quantity_list.h (MESHQ_BASE_QUANTITIES), which
  // gives every quantity's member name, type and definition.
  MESHQ_BASE_QUANTITIES(MESHQ_DECLARE_LISTED_QUANTITY)
};

} // namespace surface
} // namespace geometrycentral
