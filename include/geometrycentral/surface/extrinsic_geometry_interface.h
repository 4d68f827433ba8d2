#pragma once
// ExtrinsicGeometryInterface: quantities that need the dihedral angles of an embedding but not
// the positions themselves — mean and principal curvatures and principal directions.

#include "geometrycentral/surface/intrinsic_geometry_interface.h"

namespace geometrycentral {
namespace surface {

class ExtrinsicGeometryInterface : public IntrinsicGeometryInterface {
protected:
  ExtrinsicGeometryInterface(SurfaceMesh& mesh);

public:
  virtual ~ExtrinsicGeometryInterface() {}

  // ---- Dihedral angles, mean and principal curvatures, principal directions: one row each in
  // meshq/quantity_list.h (MESHQ_EXTRINSIC_QUANTITIES).
  MESHQ_EXTRINSIC_QUANTITIES(MESHQ_DECLARE_LISTED_QUANTITY)
};

} // namespace surface
} // namespace geometrycentral
