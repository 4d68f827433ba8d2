#pragma once
// Zero on the exterior halfedges (manifold boundary loops) of an array indexed by raw halfedge or
// corner index: the value a zero-filled HalfedgeData / CornerData holds there, for kernels that
// write the interior halfedges only into an uninitialised array. A general mesh has no exterior
// halfedges (nothing is written); other unwritten slots (a capacity beyond the live elements) stay
// undefined, as in every MeshData::Uninitialized result.

#include "mesh/mesh_view.h"

namespace geometrycentral {
namespace surface {

inline void zeroExteriorSlots(const MeshView& m, double* halfedgeValues) {
  forEachExteriorHalfedge(m, [&](size_t h) { halfedgeValues[h] = 0.; });
}

} // namespace surface
} // namespace geometrycentral
