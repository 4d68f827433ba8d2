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

  // The positions p_v.
  GC_DECLARE_ABSTRACT_QUANTITY(VertexData<Vector3>, vertexPositions, VertexPositions)
  // unit(Σ over corners of (p_{i+1} − p_i) × (p_{i+2} − p_i)); a triangle uses its first corner.
  GC_DECLARE_QUANTITY(FaceData<Vector3>, faceNormals, FaceNormals)
  // unit(Σ over v's corners of θ_c n_f): angle-weighted.
  GC_DECLARE_QUANTITY(VertexData<Vector3>, vertexNormals, VertexNormals)
  // (X, Y) with X along f.halfedge() projected into the face, Y = n × X.
  GC_DECLARE_QUANTITY(FaceData<TangentBasis>, faceTangentBasis, FaceTangentBasis)
  // (X, Y) with X ≈ v.halfedge() projected onto the tangent plane, Y = N × X.
  GC_DECLARE_QUANTITY(VertexData<TangentBasis>, vertexTangentBasis, VertexTangentBasis)
  // ½ L P: ≈ H A* n, outward on convex shapes (triangles).
  GC_DECLARE_QUANTITY(VertexData<Vector3>, vertexDualMeanCurvatureNormals, VertexDualMeanCurvatureNormals)

  // ---- Polygon-mesh operators (any face degree, general meshes too; V×V unless noted).
  // Bunge, Herholz, Kazhdan, Botsch: "Polygon Laplacian Made Simple", CGF 2020. Each face is refined
  // into a triangle fan around a virtual vertex (simplePolygonVirtualVertex); P1 matrices on the fan
  // are restricted to the corners. On triangle meshes: cotanLaplacian and the two vertex masses.
  GC_DECLARE_QUANTITY(RealSparse, simplePolygonLaplacian, SimplePolygonLaplacian)
  GC_DECLARE_QUANTITY(RealSparse, simplePolygonVertexGalerkinMassMatrix, SimplePolygonVertexGalerkinMassMatrix)
  // The Galerkin mass's local row sums, on the diagonal.
  GC_DECLARE_QUANTITY(RealSparse, simplePolygonVertexLumpedMassMatrix, SimplePolygonVertexLumpedMassMatrix)
  // de Goes, Butts, Desbrun: "Discrete Differential Operators on Polygonal Meshes", TOG 2020.
  // PSD, = polygonD0ᵀ polygonHodge1 polygonD0; cotanLaplacian on triangle meshes.
  GC_DECLARE_QUANTITY(RealSparse, polygonLaplacian, PolygonLaplacian)
  // 3F×V, rows 3f..3f+2 per face. The reference's sign: it gives −∇u of a linear function u.
  GC_DECLARE_QUANTITY(RealSparse, polygonGradientMatrix, PolygonGradientMatrix)
  // V×3F, polygonGradientMatrixᵀ weighted by the face areas; divergence · gradient is PSD.
  GC_DECLARE_QUANTITY(RealSparse, polygonDivergenceMatrix, PolygonDivergenceMatrix)
  // diag(Σ_{f ∋ v} A_f / deg f).
  GC_DECLARE_QUANTITY(RealSparse, polygonVertexLumpedMassMatrix, PolygonVertexLumpedMassMatrix)
  // Complex Hermitian (PSD on planar meshes, not in general), in the vertexTangentBasis frames (the reference throws on
  // non-triangular manifold meshes; meshq needs no face frame, see docs/CONVENTIONS.md).
  GC_DECLARE_QUANTITY(ComplexSparse, polygonVertexConnectionLaplacian, PolygonVertexConnectionLaplacian)
  // Computed together by requirePolygonDECOperators(). 1-forms live on halfedges (H = nHalfedges,
  // exterior rows empty): d0 (H×V) −1 at the tail, +1 at the tip; d1 (F×H) +1 on every side; hodge0 =
  // polygonVertexLumpedMassMatrix; hodge1 (H×H) the per-face inner products; hodge2 = diag(1/A_f).
  RealSparse polygonD0, polygonD1, polygonHodge0, polygonHodge0Inverse, polygonHodge1, polygonHodge2,
      polygonHodge2Inverse;

protected:
  // Overrides computed from positions.
  void computeEdgeLengths() override;
  void computeEdgeDihedralAngles() override;
  void computeFaceAreas() override;
  void computeCornerAngles() override;
  void computeHalfedgeCotanWeights() override;
  void computeEdgeCotanWeights() override;

  virtual void computePolygonDECOperators();
  DependentQuantity polygonDECOperatorsQ{[this]() { computePolygonDECOperators(); },
                                         [this]() {
                                           for (RealSparse* m : {&polygonD0, &polygonD1, &polygonHodge0,
                                                                 &polygonHodge0Inverse, &polygonHodge1, &polygonHodge2,
                                                                 &polygonHodge2Inverse})
                                             *m = RealSparse();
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
