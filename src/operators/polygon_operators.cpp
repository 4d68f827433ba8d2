// Polygon-mesh operators (Bunge et al. 2020; de Goes et al. 2020): the cache bookkeeping. The math is
// in polygon_virtual_refinement, polygon_degoes and polygon_dec. Every operator is assembled face by
// face, so it runs on any face degree and on non-manifold meshes; rows and columns are raw indices,
// which equal the dense index quantities because meshes are compressed.

#include "geometrycentral/surface/embedded_geometry_interface.h"

#include "mesh/mesh_view.h"
#include "operators/diagonal_matrices.h"
#include "operators/polygon_corners.h"
#include "operators/polygon_dec.h"
#include "operators/polygon_degoes.h"
#include "operators/polygon_virtual_refinement.h"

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
  virtualRefinementAreaWeightsQ.ensureHave();
  assembleVirtualRefinementLaplacian(*polygonCorners, vertexPositions.raw().data(),
                                     virtualRefinementAreaWeights.raw().data(), simplePolygonLaplacian);
}

void EmbeddedGeometryInterface::computeSimplePolygonVertexGalerkinMassMatrix() {
  polygonCornersQ.ensureHave();
  virtualRefinementAreaWeightsQ.ensureHave();
  assembleVirtualRefinementGalerkinMass(*polygonCorners, vertexPositions.raw().data(),
                                        virtualRefinementAreaWeights.raw().data(), simplePolygonVertexGalerkinMassMatrix);
}

void EmbeddedGeometryInterface::computeSimplePolygonVertexLumpedMassMatrix() {
  polygonCornersQ.ensureHave();
  virtualRefinementAreaWeightsQ.ensureHave();
  assembleVirtualRefinementLumpedMass(*polygonCorners, vertexPositions.raw().data(),
                                      virtualRefinementAreaWeights.raw().data(), simplePolygonVertexLumpedMassMatrix);
}

// ---- de Goes et al.

void EmbeddedGeometryInterface::computePolygonLaplacian() {
  polygonCornersQ.ensureHave();
  vertexPositionsQ.ensureHave();
  faceNormalsQ.ensureHave();
  faceAreasQ.ensureHave();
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
  polygonCornersQ.ensureHave();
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
