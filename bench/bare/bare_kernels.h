#pragma once
// The bare kernels, one per meshq quantity (same name). Each reads the BareMesh and the bare
// results of its dependencies, and returns its own result laid out like the meshq buffer.

#include "bare/bare_mesh.h"

#include <map>
#include <string>

namespace bench {

using BareInputs = std::map<std::string, BareValue>;
using BareKernel = BareValue (*)(const BareMesh&, const BareInputs&);

// The dense values of a dependency.
inline const double* input(const BareInputs& inputs, const char* name) { return inputs.at(name).dense.data(); }

// Indices (bare_indices.cpp)
BareValue bareVertexIndices(const BareMesh&, const BareInputs&);
BareValue bareInteriorVertexIndices(const BareMesh&, const BareInputs&);
BareValue bareHalfedgeIndices(const BareMesh&, const BareInputs&);
BareValue bareCornerIndices(const BareMesh&, const BareInputs&);
BareValue bareEdgeIndices(const BareMesh&, const BareInputs&);
BareValue bareFaceIndices(const BareMesh&, const BareInputs&);
BareValue bareBoundaryLoopIndices(const BareMesh&, const BareInputs&);

// Lengths, areas, angles (bare_lengths_areas_angles.cpp)
BareValue bareEdgeLengths(const BareMesh&, const BareInputs&);
BareValue bareFaceAreas(const BareMesh&, const BareInputs&);
BareValue bareVertexDualAreas(const BareMesh&, const BareInputs&);
BareValue bareCornerAngles(const BareMesh&, const BareInputs&);
BareValue bareVertexAngleSums(const BareMesh&, const BareInputs&);
BareValue bareCornerScaledAngles(const BareMesh&, const BareInputs&);
BareValue bareHalfedgeCotanWeights(const BareMesh&, const BareInputs&);
BareValue bareEdgeCotanWeights(const BareMesh&, const BareInputs&);
BareValue bareShapeLengthScale(const BareMesh&, const BareInputs&);
BareValue bareMeshLengthScale(const BareMesh&, const BareInputs&);

// Curvature (bare_curvatures.cpp)
BareValue bareVertexGaussianCurvatures(const BareMesh&, const BareInputs&);
BareValue bareFaceGaussianCurvatures(const BareMesh&, const BareInputs&);
BareValue bareEdgeDihedralAngles(const BareMesh&, const BareInputs&);
BareValue bareVertexMeanCurvatures(const BareMesh&, const BareInputs&);
BareValue bareVertexMinPrincipalCurvatures(const BareMesh&, const BareInputs&);
BareValue bareVertexMaxPrincipalCurvatures(const BareMesh&, const BareInputs&);
BareValue bareVertexPrincipalCurvatureDirections(const BareMesh&, const BareInputs&);
BareValue bareFacePrincipalCurvatureDirections(const BareMesh&, const BareInputs&);

// Tangent spaces and transport (bare_tangent_spaces.cpp)
BareValue bareHalfedgeVectorsInFace(const BareMesh&, const BareInputs&);
BareValue bareTransportVectorsAcrossHalfedge(const BareMesh&, const BareInputs&);
BareValue bareHalfedgeVectorsInVertex(const BareMesh&, const BareInputs&);
BareValue bareTransportVectorsAlongHalfedge(const BareMesh&, const BareInputs&);

// Normals, tangent bases, mean-curvature normals (bare_normals_bases.cpp)
BareValue bareFaceNormals(const BareMesh&, const BareInputs&);
BareValue bareVertexNormals(const BareMesh&, const BareInputs&);
BareValue bareFaceTangentBasis(const BareMesh&, const BareInputs&);
BareValue bareVertexTangentBasis(const BareMesh&, const BareInputs&);
BareValue bareVertexDualMeanCurvatureNormals(const BareMesh&, const BareInputs&);

// Sparse operators, assembled straight into compressed columns (bare_operators.cpp)
BareValue bareCotanLaplacian(const BareMesh&, const BareInputs&);
BareValue bareVertexLumpedMassMatrix(const BareMesh&, const BareInputs&);
BareValue bareVertexGalerkinMassMatrix(const BareMesh&, const BareInputs&);
BareValue bareVertexConnectionLaplacian(const BareMesh&, const BareInputs&);
BareValue bareFaceGalerkinMassMatrix(const BareMesh&, const BareInputs&);
BareValue bareFaceConnectionLaplacian(const BareMesh&, const BareInputs&);
BareValue bareCrouzeixRaviartLaplacian(const BareMesh&, const BareInputs&);
BareValue bareCrouzeixRaviartMassMatrix(const BareMesh&, const BareInputs&);
BareValue bareCrouzeixRaviartConnectionLaplacian(const BareMesh&, const BareInputs&);
BareValue bareDECOperators(const BareMesh&, const BareInputs&);

// Polygon-mesh operators on triangle meshes (bare_polygon_operators.cpp); the polygon connection
// Laplacian has no bare version.
BareValue bareSimplePolygonLaplacian(const BareMesh&, const BareInputs&);
BareValue bareSimplePolygonVertexGalerkinMassMatrix(const BareMesh&, const BareInputs&);
BareValue bareSimplePolygonVertexLumpedMassMatrix(const BareMesh&, const BareInputs&);
BareValue barePolygonLaplacian(const BareMesh&, const BareInputs&);
BareValue barePolygonGradientMatrix(const BareMesh&, const BareInputs&);
BareValue barePolygonDivergenceMatrix(const BareMesh&, const BareInputs&);
BareValue barePolygonVertexLumpedMassMatrix(const BareMesh&, const BareInputs&);
BareValue barePolygonDECOperators(const BareMesh&, const BareInputs&);

} // namespace bench
