// EmbeddedGeometryInterface: quantities from positions (overrides, normals, tangent bases, mean-curvature normals).

#include "geometrycentral/surface/embedded_geometry_interface.h"

#include <stdexcept>

namespace geometrycentral {
namespace surface {

EmbeddedGeometryInterface::EmbeddedGeometryInterface(SurfaceMesh& mesh_) : ExtrinsicGeometryInterface(mesh_) {}

void EmbeddedGeometryInterface::computeEdgeLengths() { throw std::logic_error("computeEdgeLengths: not implemented yet"); }
void EmbeddedGeometryInterface::computeEdgeDihedralAngles() { throw std::logic_error("computeEdgeDihedralAngles: not implemented yet"); }
void EmbeddedGeometryInterface::computeFaceAreas() { throw std::logic_error("computeFaceAreas: not implemented yet"); }
void EmbeddedGeometryInterface::computeCornerAngles() { throw std::logic_error("computeCornerAngles: not implemented yet"); }
void EmbeddedGeometryInterface::computeHalfedgeCotanWeights() { throw std::logic_error("computeHalfedgeCotanWeights: not implemented yet"); }
void EmbeddedGeometryInterface::computeEdgeCotanWeights() { throw std::logic_error("computeEdgeCotanWeights: not implemented yet"); }
void EmbeddedGeometryInterface::computeFaceNormals() { throw std::logic_error("computeFaceNormals: not implemented yet"); }
void EmbeddedGeometryInterface::computeVertexNormals() { throw std::logic_error("computeVertexNormals: not implemented yet"); }
void EmbeddedGeometryInterface::computeFaceTangentBasis() { throw std::logic_error("computeFaceTangentBasis: not implemented yet"); }
void EmbeddedGeometryInterface::computeVertexTangentBasis() { throw std::logic_error("computeVertexTangentBasis: not implemented yet"); }
void EmbeddedGeometryInterface::computeVertexDualMeanCurvatureNormals() { throw std::logic_error("computeVertexDualMeanCurvatureNormals: not implemented yet"); }

} // namespace surface
} // namespace geometrycentral
