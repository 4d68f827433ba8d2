// IntrinsicGeometryInterface: lengths, areas, angles, cotan weights, angle-defect curvature.

#include "geometrycentral/surface/intrinsic_geometry_interface.h"

#include <stdexcept>

namespace geometrycentral {
namespace surface {

IntrinsicGeometryInterface::IntrinsicGeometryInterface(SurfaceMesh& mesh_) : BaseGeometryInterface(mesh_) {
  shapeLengthScale = -1.;
  meshLengthScale = -1.;
}

void IntrinsicGeometryInterface::computeFaceAreas() { throw std::logic_error("computeFaceAreas: not implemented yet"); }
void IntrinsicGeometryInterface::computeVertexDualAreas() { throw std::logic_error("computeVertexDualAreas: not implemented yet"); }
void IntrinsicGeometryInterface::computeCornerAngles() { throw std::logic_error("computeCornerAngles: not implemented yet"); }
void IntrinsicGeometryInterface::computeVertexAngleSums() { throw std::logic_error("computeVertexAngleSums: not implemented yet"); }
void IntrinsicGeometryInterface::computeCornerScaledAngles() { throw std::logic_error("computeCornerScaledAngles: not implemented yet"); }
void IntrinsicGeometryInterface::computeHalfedgeCotanWeights() { throw std::logic_error("computeHalfedgeCotanWeights: not implemented yet"); }
void IntrinsicGeometryInterface::computeEdgeCotanWeights() { throw std::logic_error("computeEdgeCotanWeights: not implemented yet"); }
void IntrinsicGeometryInterface::computeShapeLengthScale() { throw std::logic_error("computeShapeLengthScale: not implemented yet"); }
void IntrinsicGeometryInterface::computeMeshLengthScale() { throw std::logic_error("computeMeshLengthScale: not implemented yet"); }
void IntrinsicGeometryInterface::computeVertexGaussianCurvatures() { throw std::logic_error("computeVertexGaussianCurvatures: not implemented yet"); }
void IntrinsicGeometryInterface::computeFaceGaussianCurvatures() { throw std::logic_error("computeFaceGaussianCurvatures: not implemented yet"); }

} // namespace surface
} // namespace geometrycentral
