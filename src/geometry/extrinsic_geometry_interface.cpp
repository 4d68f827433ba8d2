// ExtrinsicGeometryInterface: mean and principal curvatures, principal directions.

#include "geometrycentral/surface/extrinsic_geometry_interface.h"

#include <stdexcept>

namespace geometrycentral {
namespace surface {

ExtrinsicGeometryInterface::ExtrinsicGeometryInterface(SurfaceMesh& mesh_) : IntrinsicGeometryInterface(mesh_) {}

void ExtrinsicGeometryInterface::computeVertexMeanCurvatures() { throw std::logic_error("computeVertexMeanCurvatures: not implemented yet"); }
void ExtrinsicGeometryInterface::computeVertexMinPrincipalCurvatures() { throw std::logic_error("computeVertexMinPrincipalCurvatures: not implemented yet"); }
void ExtrinsicGeometryInterface::computeVertexMaxPrincipalCurvatures() { throw std::logic_error("computeVertexMaxPrincipalCurvatures: not implemented yet"); }
void ExtrinsicGeometryInterface::computeVertexPrincipalCurvatureDirections() { throw std::logic_error("computeVertexPrincipalCurvatureDirections: not implemented yet"); }
void ExtrinsicGeometryInterface::computeFacePrincipalCurvatureDirections() { throw std::logic_error("computeFacePrincipalCurvatureDirections: not implemented yet"); }

} // namespace surface
} // namespace geometrycentral
