#pragma once
// EdgeLengthGeometry: an intrinsic surface given only by edge lengths. Every intrinsic quantity
// is computed from the lengths alone. inputEdgeLengths is the same buffer as edgeLengths.

#include "geometrycentral/surface/intrinsic_geometry_interface.h"

#include <memory>

namespace geometrycentral {
namespace surface {

class EdgeLengthGeometry : public IntrinsicGeometryInterface {
public:
  EdgeLengthGeometry(SurfaceMesh& mesh); // all lengths 0
  EdgeLengthGeometry(SurfaceMesh& mesh, const EdgeData<double>& edgeLengths);
  virtual ~EdgeLengthGeometry() {}

  EdgeData<double>& inputEdgeLengths;

  std::unique_ptr<EdgeLengthGeometry> copy();
  std::unique_ptr<EdgeLengthGeometry> reinterpretTo(SurfaceMesh& targetMesh);

  // ---- Immediate computations from the lengths.
  double faceArea(Face f) const; // Heron
  double vertexDualArea(Vertex v) const;
  double cornerAngle(Corner c) const;
  double halfedgeCotanWeight(Halfedge he) const;
  double edgeCotanWeight(Edge e) const;
  double vertexGaussianCurvature(Vertex v) const;
  double faceCircumradius(Face f) const; // abc / (4A)

protected:
  void computeEdgeLengths() override;

private:
  void markInputComputed();
};

} // namespace surface
} // namespace geometrycentral
