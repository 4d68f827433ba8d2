#include "quantity_cases.h"

#include <sstream>
#include <stdexcept>

namespace bench {
namespace {

std::vector<std::string> words(const char* list) {
  std::istringstream in(list);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

} // namespace

// CASE(name, Name, "direct dependencies"): the case `name`, timed as requireName().
#define CASE(name, Name, dependencies)                                                                                 \
  QuantityCase {                                                                                                       \
    #name, words(dependencies), [](VertexPositionGeometry& g) { g.require##Name(); }                                  \
  }

const std::vector<QuantityCase>& quantityCases() {
  static const std::vector<QuantityCase> cases{
      // Base: indices
      CASE(vertexIndices, VertexIndices, ""),
      CASE(interiorVertexIndices, InteriorVertexIndices, ""),
      CASE(halfedgeIndices, HalfedgeIndices, ""),
      CASE(cornerIndices, CornerIndices, ""),
      CASE(edgeIndices, EdgeIndices, ""),
      CASE(faceIndices, FaceIndices, ""),
      CASE(boundaryLoopIndices, BoundaryLoopIndices, ""),
      // Intrinsic: lengths, areas, angles (the embedded overrides compute from positions)
      CASE(edgeLengths, EdgeLengths, ""),
      CASE(faceAreas, FaceAreas, ""),
      CASE(vertexDualAreas, VertexDualAreas, "faceAreas"),
      CASE(cornerAngles, CornerAngles, ""),
      CASE(vertexAngleSums, VertexAngleSums, "cornerAngles"),
      CASE(cornerScaledAngles, CornerScaledAngles, "cornerAngles vertexAngleSums"),
      CASE(halfedgeCotanWeights, HalfedgeCotanWeights, ""),
      CASE(edgeCotanWeights, EdgeCotanWeights, ""),
      CASE(shapeLengthScale, ShapeLengthScale, "faceAreas"),
      CASE(meshLengthScale, MeshLengthScale, "edgeLengths"),
      // Intrinsic: curvature
      CASE(vertexGaussianCurvatures, VertexGaussianCurvatures, "vertexAngleSums"),
      CASE(faceGaussianCurvatures, FaceGaussianCurvatures, "cornerScaledAngles"),
      // Intrinsic: tangent spaces and transport
      CASE(halfedgeVectorsInFace, HalfedgeVectorsInFace, "edgeLengths faceAreas"),
      CASE(transportVectorsAcrossHalfedge, TransportVectorsAcrossHalfedge, "halfedgeVectorsInFace"),
      CASE(halfedgeVectorsInVertex, HalfedgeVectorsInVertex, "edgeLengths cornerScaledAngles"),
      CASE(transportVectorsAlongHalfedge, TransportVectorsAlongHalfedge, "halfedgeVectorsInVertex"),
      // Intrinsic: operators
      CASE(cotanLaplacian, CotanLaplacian, "vertexIndices edgeCotanWeights"),
      CASE(vertexLumpedMassMatrix, VertexLumpedMassMatrix, "vertexIndices vertexDualAreas"),
      CASE(vertexGalerkinMassMatrix, VertexGalerkinMassMatrix, "vertexIndices faceAreas"),
      CASE(vertexConnectionLaplacian, VertexConnectionLaplacian, "vertexIndices edgeCotanWeights transportVectorsAlongHalfedge"),
      CASE(faceGalerkinMassMatrix, FaceGalerkinMassMatrix, "faceIndices faceAreas"),
      CASE(faceConnectionLaplacian, FaceConnectionLaplacian, "faceIndices transportVectorsAcrossHalfedge"),
      CASE(crouzeixRaviartLaplacian, CrouzeixRaviartLaplacian, "edgeIndices halfedgeCotanWeights"),
      CASE(crouzeixRaviartMassMatrix, CrouzeixRaviartMassMatrix, "edgeIndices faceAreas"),
      CASE(crouzeixRaviartConnectionLaplacian, CrouzeixRaviartConnectionLaplacian, "edgeIndices halfedgeCotanWeights faceAreas edgeLengths"),
      CASE(DECOperators, DECOperators, "vertexIndices edgeIndices faceIndices vertexDualAreas edgeCotanWeights faceAreas"),
      // Extrinsic
      CASE(edgeDihedralAngles, EdgeDihedralAngles, "faceNormals"),
      CASE(vertexMeanCurvatures, VertexMeanCurvatures, "edgeLengths edgeDihedralAngles"),
      CASE(vertexMinPrincipalCurvatures, VertexMinPrincipalCurvatures, "vertexGaussianCurvatures vertexMeanCurvatures vertexDualAreas"),
      CASE(vertexMaxPrincipalCurvatures, VertexMaxPrincipalCurvatures, "vertexGaussianCurvatures vertexMeanCurvatures vertexDualAreas"),
      CASE(vertexPrincipalCurvatureDirections, VertexPrincipalCurvatureDirections, "edgeLengths edgeDihedralAngles halfedgeVectorsInVertex"),
      CASE(facePrincipalCurvatureDirections, FacePrincipalCurvatureDirections, "edgeLengths edgeDihedralAngles halfedgeVectorsInFace"),
      // Embedded
      CASE(vertexPositions, VertexPositions, ""),
      CASE(faceNormals, FaceNormals, ""),
      CASE(vertexNormals, VertexNormals, "faceNormals cornerAngles"),
      CASE(faceTangentBasis, FaceTangentBasis, "faceNormals halfedgeVectorsInFace"),
      CASE(vertexTangentBasis, VertexTangentBasis, "vertexNormals halfedgeVectorsInVertex"),
      CASE(vertexDualMeanCurvatureNormals, VertexDualMeanCurvatureNormals, "edgeCotanWeights"),
      // Embedded: polygon-mesh operators
      CASE(simplePolygonLaplacian, SimplePolygonLaplacian, "vertexIndices faceAreas faceNormals"),
      CASE(simplePolygonVertexGalerkinMassMatrix, SimplePolygonVertexGalerkinMassMatrix, "vertexIndices faceAreas faceNormals"),
      CASE(simplePolygonVertexLumpedMassMatrix, SimplePolygonVertexLumpedMassMatrix, "vertexIndices faceAreas faceNormals"),
      CASE(polygonLaplacian, PolygonLaplacian, "vertexIndices faceAreas faceNormals"),
      CASE(polygonGradientMatrix, PolygonGradientMatrix, "vertexIndices faceIndices faceAreas faceNormals"),
      CASE(polygonDivergenceMatrix, PolygonDivergenceMatrix, "vertexIndices faceIndices faceAreas faceNormals"),
      CASE(polygonVertexLumpedMassMatrix, PolygonVertexLumpedMassMatrix, "vertexIndices faceAreas"),
      CASE(polygonVertexConnectionLaplacian, PolygonVertexConnectionLaplacian, "vertexIndices faceAreas faceNormals faceTangentBasis vertexTangentBasis"),
      CASE(polygonDECOperators, PolygonDECOperators, "vertexIndices halfedgeIndices faceIndices faceAreas faceNormals"),
  };
  return cases;
}

#undef CASE

const QuantityCase& quantityCase(const std::string& name) {
  for (const QuantityCase& c : quantityCases()) {
    if (c.name == name) return c;
  }
  throw std::logic_error("no benchmark case named " + name);
}

void requireEverything(VertexPositionGeometry& geometry) {
  for (const QuantityCase& c : quantityCases()) c.require(geometry);
}

} // namespace bench
