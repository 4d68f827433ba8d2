// VertexPositionGeometry immediate (single-element) methods.

#include "geometrycentral/surface/vertex_position_geometry.h"

#include <stdexcept>

namespace geometrycentral {
namespace surface {

double VertexPositionGeometry::edgeLength(Edge) const { throw std::logic_error("edgeLength: not implemented yet"); }
double VertexPositionGeometry::faceArea(Face) const { throw std::logic_error("faceArea: not implemented yet"); }
double VertexPositionGeometry::vertexDualArea(Vertex) const { throw std::logic_error("vertexDualArea: not implemented yet"); }
double VertexPositionGeometry::cornerAngle(Corner) const { throw std::logic_error("cornerAngle: not implemented yet"); }
double VertexPositionGeometry::halfedgeCotanWeight(Halfedge) const { throw std::logic_error("halfedgeCotanWeight: not implemented yet"); }
double VertexPositionGeometry::edgeCotanWeight(Edge) const { throw std::logic_error("edgeCotanWeight: not implemented yet"); }
Vector3 VertexPositionGeometry::faceNormal(Face) const { throw std::logic_error("faceNormal: not implemented yet"); }
Vector3 VertexPositionGeometry::halfedgeVector(Halfedge) const { throw std::logic_error("halfedgeVector: not implemented yet"); }
double VertexPositionGeometry::edgeDihedralAngle(Edge) const { throw std::logic_error("edgeDihedralAngle: not implemented yet"); }
double VertexPositionGeometry::vertexMeanCurvature(Vertex) const { throw std::logic_error("vertexMeanCurvature: not implemented yet"); }
double VertexPositionGeometry::vertexGaussianCurvature(Vertex) const { throw std::logic_error("vertexGaussianCurvature: not implemented yet"); }
double VertexPositionGeometry::vertexMinPrincipalCurvature(Vertex) const { throw std::logic_error("vertexMinPrincipalCurvature: not implemented yet"); }
double VertexPositionGeometry::vertexMaxPrincipalCurvature(Vertex) const { throw std::logic_error("vertexMaxPrincipalCurvature: not implemented yet"); }
Vector3 VertexPositionGeometry::vertexDualMeanCurvatureNormal(Vertex) const { throw std::logic_error("vertexDualMeanCurvatureNormal: not implemented yet"); }

} // namespace surface
} // namespace geometrycentral
