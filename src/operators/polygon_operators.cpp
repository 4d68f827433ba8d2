// Polygon-mesh operators (Bunge et al. 2020; de Goes et al. 2020).

#include "geometrycentral/surface/embedded_geometry_interface.h"

#include <stdexcept>

namespace geometrycentral {
namespace surface {

void EmbeddedGeometryInterface::computeSimplePolygonLaplacian() { throw std::logic_error("computeSimplePolygonLaplacian: not implemented yet"); }
void EmbeddedGeometryInterface::computeSimplePolygonVertexGalerkinMassMatrix() { throw std::logic_error("computeSimplePolygonVertexGalerkinMassMatrix: not implemented yet"); }
void EmbeddedGeometryInterface::computeSimplePolygonVertexLumpedMassMatrix() { throw std::logic_error("computeSimplePolygonVertexLumpedMassMatrix: not implemented yet"); }
void EmbeddedGeometryInterface::computePolygonLaplacian() { throw std::logic_error("computePolygonLaplacian: not implemented yet"); }
void EmbeddedGeometryInterface::computePolygonGradientMatrix() { throw std::logic_error("computePolygonGradientMatrix: not implemented yet"); }
void EmbeddedGeometryInterface::computePolygonDivergenceMatrix() { throw std::logic_error("computePolygonDivergenceMatrix: not implemented yet"); }
void EmbeddedGeometryInterface::computePolygonVertexLumpedMassMatrix() { throw std::logic_error("computePolygonVertexLumpedMassMatrix: not implemented yet"); }
void EmbeddedGeometryInterface::computePolygonVertexConnectionLaplacian() { throw std::logic_error("computePolygonVertexConnectionLaplacian: not implemented yet"); }
void EmbeddedGeometryInterface::computePolygonDECOperators() { throw std::logic_error("computePolygonDECOperators: not implemented yet"); }

} // namespace surface
} // namespace geometrycentral
