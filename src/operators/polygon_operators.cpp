// Polygon-mesh operators (Bunge et al. 2020; de Goes et al. 2020): the cache bookkeeping. The math is
// in polygon_virtual_refinement, polygon_degoes and polygon_dec. Every operator is assembled face by
// face, so it runs on any face degree and on non-manifold meshes; rows and columns are raw indices,
// which equal the dense index quantities because meshes are compressed.
//
// On a triangle mesh several of them are the linear (P1) finite-element operators, and take those
// kernels (tests/polygon_*_test.cpp check each identity against the polygon kernel):
//  - Bunge et al.'s virtual vertex of a triangle is its centroid, so the prolonged fan functions are
//    the linear functions on the triangle and Pᵀ F P is the P1 matrix: the Galerkin mass (A/6 on the
//    diagonal, A/12 off it) and its row sums (A/3: the dual areas). Their Laplacian is not P1: the
//    reference drops fan triangles of doubled area ≤ 1e-7, which the cotan Laplacian would keep.
//  - de Goes et al.'s stabilisation sees only exact 1-forms, which every triangle reproduces, so their
//    Laplacian is A Gᵀ G, the cotan Laplacian — given positive finite areas (a zero area is a 0/0 in
//    one formula and ±∞ in the other, so such meshes keep the polygon kernel and its NaN placement).

#include "geometrycentral/surface/embedded_geometry_interface.h"

#include "mesh/mesh_view.h"
#include "operators/diagonal_matrices.h"
#include "operators/polygon_corners.h"
#include "operators/polygon_dec.h"
#include "operators/polygon_degoes.h"
#include "operators/polygon_virtual_refinement.h"
#include "operators/vertex_operators.h"

#include <algorithm>
#include <cmath>

namespace geometrycentral {
namespace surface {

void EmbeddedGeometryInterface::computePolygonCorners() {
  polygonCorners = std::make_shared<const PolygonCorners>(MeshView(mesh));
}

// ---- Bunge et al. (virtual refinement).

void EmbeddedGeometryInterface::computeVirtualRefinementAreaWeights() {
  vertexPositionsQ.ensureHave();
  virtualRefinementAreaWeights = HalfedgeData<double>(mesh, 0.);
  computeVirtualVertexWeights(MeshView(mesh), vertexPositions.raw().data(), virtualRefinementAreaWeights.raw().data());
}

void EmbeddedGeometryInterface::computeSimplePolygonLaplacian() {
  polygonCornersQ.ensureHave();
  vertexPositionsQ.ensureHave();
  // A triangle's weights (1/3) are built into the kernel, so a triangle mesh needs no weight array.
  const double* weights = nullptr;
  if (!polygonCorners->allTriangles) {
    virtualRefinementAreaWeightsQ.ensureHave();
    weights = virtualRefinementAreaWeights.raw().data();
  }
  assembleVirtualRefinementLaplacian(*polygonCorners, vertexPositions.raw().data(), weights, simplePolygonLaplacian);
}

void EmbeddedGeometryInterface::computeSimplePolygonVertexGalerkinMassMatrix() {
  const MeshView view(mesh);
  if (view.allTriangles) {
    faceAreasQ.ensureHave();
    assembleVertexGalerkinMassMatrix(view, faceAreas.raw().data(), simplePolygonVertexGalerkinMassMatrix);
    return;
  }
  polygonCornersQ.ensureHave();
  virtualRefinementAreaWeightsQ.ensureHave();
  assembleVirtualRefinementGalerkinMass(*polygonCorners, vertexPositions.raw().data(),
                                        virtualRefinementAreaWeights.raw().data(), simplePolygonVertexGalerkinMassMatrix);
}

void EmbeddedGeometryInterface::computeSimplePolygonVertexLumpedMassMatrix() {
  if (MeshView(mesh).allTriangles) {
    vertexDualAreasQ.ensureHave();
    diagonalMatrix(vertexDualAreas.raw().data(), vertexDualAreas.size(), simplePolygonVertexLumpedMassMatrix);
    return;
  }
  polygonCornersQ.ensureHave();
  virtualRefinementAreaWeightsQ.ensureHave();
  assembleVirtualRefinementLumpedMass(*polygonCorners, vertexPositions.raw().data(),
                                      virtualRefinementAreaWeights.raw().data(), simplePolygonVertexLumpedMassMatrix);
}

// ---- de Goes et al.

void EmbeddedGeometryInterface::computePolygonLaplacian() {
  faceAreasQ.ensureHave();
  const MeshView view(mesh);
  const double* areas = faceAreas.raw().data();
  const bool positiveAreas =
      std::all_of(areas, areas + view.nFaces, [](double area) { return std::isfinite(area) && area > 0.; });
  if (view.allTriangles && positiveAreas) {
    edgeCotanWeightsQ.ensureHave();
    assembleCotanLaplacian(view, edgeCotanWeights.raw().data(), polygonLaplacian);
    return;
  }
  polygonCornersQ.ensureHave();
  vertexPositionsQ.ensureHave();
  faceNormalsQ.ensureHave();
  assemblePolygonLaplacian(*polygonCorners, vertexPositions.raw().data(), faceNormals.raw().data(),
                           faceAreas.raw().data(), polygonLambda, polygonLaplacian);
}

void EmbeddedGeometryInterface::computePolygonGradientMatrix() {
  polygonCornersQ.ensureHave();
  vertexPositionsQ.ensureHave();
  faceNormalsQ.ensureHave();
  faceAreasQ.ensureHave();
  assemblePolygonGradient(*polygonCorners, vertexPositions.raw().data(), faceNormals.raw().data(),
                          faceAreas.raw().data(), polygonGradientMatrix);
}

void EmbeddedGeometryInterface::computePolygonDivergenceMatrix() {
  polygonCornersQ.ensureHave();
  vertexPositionsQ.ensureHave();
  faceNormalsQ.ensureHave();
  faceAreasQ.ensureHave();
  assemblePolygonDivergence(*polygonCorners, vertexPositions.raw().data(), faceNormals.raw().data(),
                            faceAreas.raw().data(), polygonDivergenceMatrix);
}

void EmbeddedGeometryInterface::computePolygonVertexLumpedMassMatrix() {
  faceAreasQ.ensureHave();
  const std::vector<double> vertexAreas = polygonLumpedVertexAreas(MeshView(mesh), faceAreas.raw().data());
  diagonalMatrix(vertexAreas.data(), vertexAreas.size(), polygonVertexLumpedMassMatrix);
}

void EmbeddedGeometryInterface::computePolygonVertexNormals() {
  faceNormalsQ.ensureHave();
  faceAreasQ.ensureHave();
  polygonVertexNormals = VertexData<Vector3>(mesh);
  computeAreaWeightedVertexNormals(MeshView(mesh), faceNormals.raw().data(), faceAreas.raw().data(),
                                   polygonVertexNormals.raw().data());
}

// Works on every face degree and on general meshes (the reference throws on non-triangular
// manifold meshes, for want of a polygon face frame, which the result does not depend on).
void EmbeddedGeometryInterface::computePolygonVertexConnectionLaplacian() {
  polygonCornersQ.ensureHave();
  vertexPositionsQ.ensureHave();
  faceNormalsQ.ensureHave();
  faceAreasQ.ensureHave();
  polygonVertexNormalsQ.ensureHave();
  vertexTangentBasisQ.ensureHave();
  assemblePolygonConnectionLaplacian(*polygonCorners, vertexPositions.raw().data(), faceNormals.raw().data(),
                                     faceAreas.raw().data(), polygonLambda, polygonVertexNormals.raw().data(),
                                     vertexTangentBasis.raw().data(), polygonVertexConnectionLaplacian);
}

void EmbeddedGeometryInterface::computePolygonDECOperators() {
  polygonCornersQ.ensureHave();
  vertexPositionsQ.ensureHave();
  faceNormalsQ.ensureHave();
  faceAreasQ.ensureHave();
  const MeshView m(mesh);
  const PolygonCorners& corners = *polygonCorners;

  assemblePolygonD0(corners, polygonD0);
  assemblePolygonD1(m, polygonD1);

  const std::vector<double> vertexAreas = polygonLumpedVertexAreas(m, faceAreas.raw().data());
  diagonalMatrix(vertexAreas.data(), m.nVertices, polygonHodge0);
  reciprocalDiagonalMatrix(vertexAreas.data(), m.nVertices, polygonHodge0Inverse);

  assemblePolygonInnerProduct(corners, vertexPositions.raw().data(), faceNormals.raw().data(), faceAreas.raw().data(),
                              polygonLambda, polygonHodge1);

  reciprocalDiagonalMatrix(faceAreas.raw().data(), m.nFaces, polygonHodge2);
  diagonalMatrix(faceAreas.raw().data(), m.nFaces, polygonHodge2Inverse);
}

} // namespace surface
} // namespace geometrycentral
