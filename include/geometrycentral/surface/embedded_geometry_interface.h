#pragma once
// EmbeddedGeometryInterface: quantities of a surface with vertex positions in R³ — normals,
// tangent bases, mean-curvature normals and the polygon-mesh operators — plus overrides that
// compute lengths, areas, angles, cotan weights and dihedral angles directly from positions
// (these work on polygons where the intrinsic versions need triangles).

#include "geometrycentral/surface/extrinsic_geometry_interface.h"
#include "geometrycentral/surface/polygon_mesh_helpers.h"
#include "geometrycentral/utilities/vector3.h"

#include <array>
#include <memory>

namespace geometrycentral {
namespace surface {

struct PolygonCorners; // src/operators/polygon_corners.h

class EmbeddedGeometryInterface : public ExtrinsicGeometryInterface {
protected:
  EmbeddedGeometryInterface(SurfaceMesh& mesh);

public:
  virtual ~EmbeddedGeometryInterface() {}

  using TangentBasis = std::array<Vector3, 2>;

  void requirePolygonDECOperators() { polygonDECOperatorsQ.require(); }
  void unrequirePolygonDECOperators() { polygonDECOperatorsQ.unrequire(); }

  // ---- Positions, normals, tangent bases, mean-curvature normals and the polygon-mesh operators (any
  // face degree, general meshes too): one row each in meshq/quantity_list.h (MESHQ_EMBEDDED_QUANTITIES),
  // which gives every quantity's member name, type, definition and sources. polygonVertexConnectionLaplacian
  // works on manifold polygon meshes, where the reference throws: it needs no face frame
  // (docs/CONVENTIONS.md). The polygon DEC operators are computed together by requirePolygonDECOperators();
  // their 1-forms live on halfedges (H = nHalfedges, exterior rows empty).
  MESHQ_EMBEDDED_QUANTITIES(MESHQ_DECLARE_LISTED_QUANTITY)

protected:
  // Overrides computed from positions.
  void computeEdgeLengths() override;
  void computeEdgeDihedralAngles() override;
  void computeFaceAreas() override;
  void computeCornerAngles() override;
  void computeHalfedgeCotanWeights() override;
  void computeEdgeCotanWeights() override;

  virtual void computePolygonDECOperators();
  DependentQuantityGroup<RealSparse> polygonDECOperatorsQ{
      {MESHQ_EMBEDDED_QUANTITIES(MESHQ_ADDRESS_IF_PolygonDECOperators)},
      [this]() {
        if (!computeOnCompactCopy(polygonDECOperatorsQ)) computePolygonDECOperators();
      },
      quantities, cacheMutex};

  // de Goes et al.'s stabilisation weight λ.
  const double polygonLambda = 1.0;

  // ---- Helpers of the polygon operators, cached like quantities (purged when unrequired).
  // The corner table every polygon operator is assembled through (connectivity only; internal type).
  std::shared_ptr<const PolygonCorners> polygonCorners;
  DependentQuantityD<std::shared_ptr<const PolygonCorners>> polygonCornersQ{
      &polygonCorners, [this]() { computePolygonCorners(); }, quantities, cacheMutex};
  virtual void computePolygonCorners();
  // Bunge et al.'s virtual vertex of each face as affine weights of its corners: the weight of
  // h.vertex() in h.face() is stored at h (interior halfedges; see simplePolygonVirtualVertex).
  HalfedgeData<double> virtualRefinementAreaWeights;
  DependentQuantityD<HalfedgeData<double>> virtualRefinementAreaWeightsQ{
      &virtualRefinementAreaWeights, [this]() { computeVirtualRefinementAreaWeights(); }, quantities, cacheMutex};
  virtual void computeVirtualRefinementAreaWeights();
  // unit(Σ_{f ∋ v} A_f n_f): area-weighted, unlike vertexNormals; the connection Laplacian rotates
  // these onto each face normal.
  VertexData<Vector3> polygonVertexNormals;
  DependentQuantityD<VertexData<Vector3>> polygonVertexNormalsQ{
      &polygonVertexNormals, [this]() { computePolygonVertexNormals(); }, quantities, cacheMutex};
  virtual void computePolygonVertexNormals();
};

} // namespace surface
} // namespace geometrycentral
