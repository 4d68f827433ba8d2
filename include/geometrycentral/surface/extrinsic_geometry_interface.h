#pragma once
// ExtrinsicGeometryInterface: quantities that need the dihedral angles of an embedding but not
// the positions themselves — mean and principal curvatures and principal directions.

#include "geometrycentral/surface/intrinsic_geometry_interface.h"

namespace geometrycentral {
namespace surface {

class ExtrinsicGeometryInterface : public IntrinsicGeometryInterface {
protected:
  ExtrinsicGeometryInterface(SurfaceMesh& mesh);

public:
  virtual ~ExtrinsicGeometryInterface() {}

  // β_e = atan2(t·(N1×N2), N1·N2) between the faces of e.halfedge() and its sibling, positive on
  // convex edges; 0 on boundary and non-manifold edges.
  GC_DECLARE_ABSTRACT_QUANTITY(EdgeData<double>, edgeDihedralAngles, EdgeDihedralAngles)
  // Integrated H_v = ¼ Σ_{edges at v} β_e ℓ_e; positive on convex shapes.
  GC_DECLARE_QUANTITY(VertexData<double>, vertexMeanCurvatures, VertexMeanCurvatures)
  // Pointwise κ_min/max = H ∓ √max(0, H² − K) with H = H_v/A*_v, K = K_v/A*_v.
  GC_DECLARE_QUANTITY(VertexData<double>, vertexMinPrincipalCurvatures, VertexMinPrincipalCurvatures)
  GC_DECLARE_QUANTITY(VertexData<double>, vertexMaxPrincipalCurvatures, VertexMaxPrincipalCurvatures)
  // 2-symmetric direction field D_v = −¼ Σ ℓ_e β_e e^{2iφ_h} in the vertex frame; arg(D)/2 follows
  // the maximum-curvature direction on convex regions.
  GC_DECLARE_QUANTITY(VertexData<Vector2>, vertexPrincipalCurvatureDirections, VertexPrincipalCurvatureDirections)
  // Same in each face's frame (triangles).
  GC_DECLARE_QUANTITY(FaceData<Vector2>, facePrincipalCurvatureDirections, FacePrincipalCurvatureDirections)
};

} // namespace surface
} // namespace geometrycentral
