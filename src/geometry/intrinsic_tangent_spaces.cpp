// IntrinsicGeometryInterface: face and vertex tangent spaces, transport across and along halfedges.

#include "geometrycentral/surface/intrinsic_geometry_interface.h"

#include <stdexcept>

namespace geometrycentral {
namespace surface {

void IntrinsicGeometryInterface::computeHalfedgeVectorsInFace() { throw std::logic_error("computeHalfedgeVectorsInFace: not implemented yet"); }
void IntrinsicGeometryInterface::computeTransportVectorsAcrossHalfedge() { throw std::logic_error("computeTransportVectorsAcrossHalfedge: not implemented yet"); }
void IntrinsicGeometryInterface::computeHalfedgeVectorsInVertex() { throw std::logic_error("computeHalfedgeVectorsInVertex: not implemented yet"); }
void IntrinsicGeometryInterface::computeTransportVectorsAlongHalfedge() { throw std::logic_error("computeTransportVectorsAlongHalfedge: not implemented yet"); }

} // namespace surface
} // namespace geometrycentral
