// EdgeLengthGeometry immediate (single-element) methods.

#include "geometrycentral/surface/edge_length_geometry.h"

#include <stdexcept>

namespace geometrycentral {
namespace surface {

double EdgeLengthGeometry::faceArea(Face) const { throw std::logic_error("faceArea: not implemented yet"); }
double EdgeLengthGeometry::vertexDualArea(Vertex) const { throw std::logic_error("vertexDualArea: not implemented yet"); }
double EdgeLengthGeometry::cornerAngle(Corner) const { throw std::logic_error("cornerAngle: not implemented yet"); }
double EdgeLengthGeometry::halfedgeCotanWeight(Halfedge) const { throw std::logic_error("halfedgeCotanWeight: not implemented yet"); }
double EdgeLengthGeometry::edgeCotanWeight(Edge) const { throw std::logic_error("edgeCotanWeight: not implemented yet"); }
double EdgeLengthGeometry::vertexGaussianCurvature(Vertex) const { throw std::logic_error("vertexGaussianCurvature: not implemented yet"); }
double EdgeLengthGeometry::faceCircumradius(Face) const { throw std::logic_error("faceCircumradius: not implemented yet"); }

} // namespace surface
} // namespace geometrycentral
