#pragma once
// Every data member the quantity cases fill, as an X-macro list: MESHQ_BENCH_MEMBERS(X) expands
// X(member) once per member, in declaration order (the DEC groups as their individual matrices).

#define MESHQ_BENCH_MEMBERS(X)                                                                                         \
  X(vertexIndices) X(interiorVertexIndices) X(halfedgeIndices) X(cornerIndices) X(edgeIndices) X(faceIndices)         \
  X(boundaryLoopIndices) X(edgeLengths) X(faceAreas) X(vertexDualAreas) X(cornerAngles) X(vertexAngleSums)            \
  X(cornerScaledAngles) X(halfedgeCotanWeights) X(edgeCotanWeights) X(shapeLengthScale) X(meshLengthScale)            \
  X(vertexGaussianCurvatures) X(faceGaussianCurvatures) X(halfedgeVectorsInFace) X(transportVectorsAcrossHalfedge)    \
  X(halfedgeVectorsInVertex) X(transportVectorsAlongHalfedge) X(cotanLaplacian) X(vertexLumpedMassMatrix)             \
  X(vertexGalerkinMassMatrix) X(vertexConnectionLaplacian) X(faceGalerkinMassMatrix) X(faceConnectionLaplacian)       \
  X(crouzeixRaviartLaplacian) X(crouzeixRaviartMassMatrix) X(crouzeixRaviartConnectionLaplacian) X(hodge0)            \
  X(hodge0Inverse) X(hodge1) X(hodge1Inverse) X(hodge2) X(hodge2Inverse) X(d0) X(d1) X(edgeDihedralAngles)            \
  X(vertexMeanCurvatures) X(vertexMinPrincipalCurvatures) X(vertexMaxPrincipalCurvatures)                             \
  X(vertexPrincipalCurvatureDirections) X(facePrincipalCurvatureDirections) X(vertexPositions) X(faceNormals)          \
  X(vertexNormals) X(faceTangentBasis) X(vertexTangentBasis) X(vertexDualMeanCurvatureNormals)                        \
  X(simplePolygonLaplacian) X(simplePolygonVertexGalerkinMassMatrix) X(simplePolygonVertexLumpedMassMatrix)           \
  X(polygonLaplacian) X(polygonGradientMatrix) X(polygonDivergenceMatrix) X(polygonVertexLumpedMassMatrix)            \
  X(polygonVertexConnectionLaplacian) X(polygonD0) X(polygonD1) X(polygonHodge0) X(polygonHodge0Inverse)              \
  X(polygonHodge1) X(polygonHodge2) X(polygonHodge2Inverse)
