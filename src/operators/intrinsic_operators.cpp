// Intrinsic sparse operators: cotan Laplacian, mass matrices, connection Laplacians, Crouzeix-Raviart, DEC.

#include "geometrycentral/surface/intrinsic_geometry_interface.h"

#include <stdexcept>

namespace geometrycentral {
namespace surface {

void IntrinsicGeometryInterface::computeCotanLaplacian() { throw std::logic_error("computeCotanLaplacian: not implemented yet"); }
void IntrinsicGeometryInterface::computeVertexLumpedMassMatrix() { throw std::logic_error("computeVertexLumpedMassMatrix: not implemented yet"); }
void IntrinsicGeometryInterface::computeVertexGalerkinMassMatrix() { throw std::logic_error("computeVertexGalerkinMassMatrix: not implemented yet"); }
void IntrinsicGeometryInterface::computeVertexConnectionLaplacian() { throw std::logic_error("computeVertexConnectionLaplacian: not implemented yet"); }
void IntrinsicGeometryInterface::computeFaceGalerkinMassMatrix() { throw std::logic_error("computeFaceGalerkinMassMatrix: not implemented yet"); }
void IntrinsicGeometryInterface::computeFaceConnectionLaplacian() { throw std::logic_error("computeFaceConnectionLaplacian: not implemented yet"); }
void IntrinsicGeometryInterface::computeCrouzeixRaviartLaplacian() { throw std::logic_error("computeCrouzeixRaviartLaplacian: not implemented yet"); }
void IntrinsicGeometryInterface::computeCrouzeixRaviartMassMatrix() { throw std::logic_error("computeCrouzeixRaviartMassMatrix: not implemented yet"); }
void IntrinsicGeometryInterface::computeCrouzeixRaviartConnectionLaplacian() { throw std::logic_error("computeCrouzeixRaviartConnectionLaplacian: not implemented yet"); }
void IntrinsicGeometryInterface::computeDECOperators() { throw std::logic_error("computeDECOperators: not implemented yet"); }

} // namespace surface
} // namespace geometrycentral
