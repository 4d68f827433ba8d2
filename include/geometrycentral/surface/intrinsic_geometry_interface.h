#pragma once
// IntrinsicGeometryInterface: everything computable from edge lengths alone — lengths, areas,
// angles, cotan weights, angle-defect curvature, tangent spaces, transport and the intrinsic
// sparse operators. Conventions (each stated where it is computed, see docs/CONVENTIONS.md):
// curvatures are integrated, K = 0 at boundary vertices, boundary corner angles are scaled to
// sum to π, cotan weights are ½cot, Laplacians are positive semidefinite. Quantities marked
// "triangles" throw std::runtime_error naming the quantity and the first non-triangular face.

#include "geometrycentral/numerical/linear_algebra_types.h"
#include "geometrycentral/surface/base_geometry_interface.h"
#include "geometrycentral/utilities/vector2.h"

#include <complex>

namespace geometrycentral {
namespace surface {

class IntrinsicGeometryInterface : public BaseGeometryInterface {
protected:
  IntrinsicGeometryInterface(SurfaceMesh& mesh);

public:
  virtual ~IntrinsicGeometryInterface() {}

  // Groups the eight DEC operators below under one require.
  void requireDECOperators() { DECOperatorsQ.require(); }
  void unrequireDECOperators() { DECOperatorsQ.unrequire(); }

  // ---- Lengths, areas, angles
  // ℓ_e: |p_tip − p_tail| of e.halfedge() (embedded), or the input lengths.
  GC_DECLARE_ABSTRACT_QUANTITY(EdgeData<double>, edgeLengths, EdgeLengths)
  // A_f: Heron's formula on triangles (the embedded override takes polygons: ½|Σ p_i × p_{i+1}|).
  GC_DECLARE_QUANTITY(FaceData<double>, faceAreas, FaceAreas)
  // A*_v = Σ_{f ∋ v} A_f / 3 (one third per face, polygons included).
  GC_DECLARE_QUANTITY(VertexData<double>, vertexDualAreas, VertexDualAreas)
  // θ_c ∈ [0, π] by the law of cosines, argument clamped (triangles; embedded: any polygon).
  GC_DECLARE_QUANTITY(CornerData<double>, cornerAngles, CornerAngles)
  // Θ_v = Σ θ_c over v's corners.
  GC_DECLARE_QUANTITY(VertexData<double>, vertexAngleSums, VertexAngleSums)
  // θ̃_c = θ_c · 2π/Θ_v at interior vertices, θ_c · π/Θ_v at boundary vertices.
  GC_DECLARE_QUANTITY(CornerData<double>, cornerScaledAngles, CornerScaledAngles)
  // w_h = ½ cot of the angle opposite h; 0 on exterior halfedges (triangles).
  GC_DECLARE_QUANTITY(HalfedgeData<double>, halfedgeCotanWeights, HalfedgeCotanWeights)
  // w_e = Σ w_h over the edge's interior halfedges (triangles).
  GC_DECLARE_QUANTITY(EdgeData<double>, edgeCotanWeights, EdgeCotanWeights)
  // √(Σ A_f), and the mean edge length; −1 until computed.
  GC_DECLARE_QUANTITY(double, shapeLengthScale, ShapeLengthScale)
  GC_DECLARE_QUANTITY(double, meshLengthScale, MeshLengthScale)

  // ---- Curvature (integrated)
  // K_v = 2π − Θ_v at interior vertices, 0 at boundary vertices.
  GC_DECLARE_QUANTITY(VertexData<double>, vertexGaussianCurvatures, VertexGaussianCurvatures)
  // K_f = −π + Σ of the face's scaled angles (triangles).
  GC_DECLARE_QUANTITY(FaceData<double>, faceGaussianCurvatures, FaceGaussianCurvatures)

  // ---- Tangent spaces and transport (Vector2 read as complex numbers)
  // Each halfedge as a vector in its face's frame: x-axis along f.halfedge(), y 90° CCW (triangles).
  GC_DECLARE_QUANTITY(HalfedgeData<Vector2>, halfedgeVectorsInFace, HalfedgeVectorsInFace)
  // Rotation taking vectors from h.face()'s frame to h.twin().face()'s; NaN on boundary edges.
  GC_DECLARE_QUANTITY(HalfedgeData<Vector2>, transportVectorsAcrossHalfedge, TransportVectorsAcrossHalfedge)
  // Each outgoing halfedge in its tail vertex's frame: polar angle in scaled angles from
  // v.halfedge(), counter-clockwise; length ℓ_e.
  GC_DECLARE_QUANTITY(HalfedgeData<Vector2>, halfedgeVectorsInVertex, HalfedgeVectorsInVertex)
  // Rotation taking vectors from h.vertex()'s frame to h.twin().vertex()'s.
  GC_DECLARE_QUANTITY(HalfedgeData<Vector2>, transportVectorsAlongHalfedge, TransportVectorsAlongHalfedge)

  // ---- Operators (rows and columns by the dense index quantities)
  using RealSparse = Eigen::SparseMatrix<double>;
  using ComplexSparse = Eigen::SparseMatrix<std::complex<double>>;
  // V×V, L_ii = Σ w_e, L_ij = −w_e: positive semidefinite (triangles).
  GC_DECLARE_QUANTITY(RealSparse, cotanLaplacian, CotanLaplacian)
  // diag(A*_v).
  GC_DECLARE_QUANTITY(RealSparse, vertexLumpedMassMatrix, VertexLumpedMassMatrix)
  // P1 mass: A/6 on the diagonal, A/12 off it, per triangle.
  GC_DECLARE_QUANTITY(RealSparse, vertexGalerkinMassMatrix, VertexGalerkinMassMatrix)
  // (Lx)_i = Σ_j w_ij (x_i − r_{j→i} x_j), Hermitian.
  GC_DECLARE_QUANTITY(ComplexSparse, vertexConnectionLaplacian, VertexConnectionLaplacian)
  // F×F diag(A_f).
  GC_DECLARE_QUANTITY(RealSparse, faceGalerkinMassMatrix, FaceGalerkinMassMatrix)
  // F×F, unit weights across interior sides, Hermitian.
  GC_DECLARE_QUANTITY(ComplexSparse, faceConnectionLaplacian, FaceConnectionLaplacian)
  // E×E nonconforming (Crouzeix–Raviart) stiffness and mass, and the connection version
  // (complex; edge frames along e.halfedge()).
  GC_DECLARE_QUANTITY(RealSparse, crouzeixRaviartLaplacian, CrouzeixRaviartLaplacian)
  GC_DECLARE_QUANTITY(RealSparse, crouzeixRaviartMassMatrix, CrouzeixRaviartMassMatrix)
  GC_DECLARE_QUANTITY(ComplexSparse, crouzeixRaviartConnectionLaplacian, CrouzeixRaviartConnectionLaplacian)

  // ---- DEC operators (computed together by requireDECOperators()).
  // hodge0 = diag(A*), hodge1 = diag(w_e), hodge2 = diag(1/A_f), their inverses; d0 (E×V): +1 at
  // the tip, −1 at the tail of e.halfedge(); d1 (F×E): ±1 by whether the side runs along e.halfedge().
  RealSparse hodge0, hodge0Inverse, hodge1, hodge1Inverse, hodge2, hodge2Inverse, d0, d1;

protected:
  virtual void computeDECOperators();
  DependentQuantity DECOperatorsQ{[this]() { computeDECOperators(); },
                                  [this]() {
                                    for (RealSparse* m : {&hodge0, &hodge0Inverse, &hodge1, &hodge1Inverse, &hodge2,
                                                          &hodge2Inverse, &d0, &d1})
                                      *m = RealSparse();
                                  },
                                  quantities, cacheMutex};
};

} // namespace surface
} // namespace geometrycentral
