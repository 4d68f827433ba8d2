// Intrinsic sparse operators: cotan Laplacian, mass matrices, connection Laplacians, Crouzeix-Raviart, DEC.
//
// Bookkeeping only: each compute function checks its preconditions, ensures its dependencies
// and calls a kernel from this directory. Rows and columns are the dense element indices, which
// equal the raw indices because meshes are compressed, so the kernels index by raw index.

#include "geometrycentral/surface/intrinsic_geometry_interface.h"

#include "mesh/mesh_view.h"
#include "geometry/quantity_checks.h"
#include "operators/crouzeix_raviart_operators.h"
#include "operators/dec_operators.h"
#include "operators/diagonal_matrices.h"
#include "operators/face_operators.h"
#include "operators/vertex_operators.h"

namespace geometrycentral {
namespace surface {

namespace {
// The mesh view for a triangle-only operator; throws naming the operator on a polygon face.
MeshView triangleOperatorView(const SurfaceMesh& mesh, const char* quantity) {
  MeshView view(mesh);
  requireTriangular(view, quantity);
  return view;
}
} // namespace

void IntrinsicGeometryInterface::computeCotanLaplacian() {
  MeshView view = triangleOperatorView(mesh, "cotanLaplacian");
  edgeCotanWeightsQ.ensureHave();
  assembleCotanLaplacian(view, edgeCotanWeights.raw().data(), cotanLaplacian);
}

void IntrinsicGeometryInterface::computeVertexLumpedMassMatrix() {
  MeshView view(mesh);
  vertexDualAreasQ.ensureHave();
  diagonalMatrix(vertexDualAreas.raw().data(), view.nVertices, vertexLumpedMassMatrix);
}

void IntrinsicGeometryInterface::computeVertexGalerkinMassMatrix() {
  MeshView view = triangleOperatorView(mesh, "vertexGalerkinMassMatrix");
  faceAreasQ.ensureHave();
  assembleVertexGalerkinMassMatrix(view, faceAreas.raw().data(), vertexGalerkinMassMatrix);
}

void IntrinsicGeometryInterface::computeVertexConnectionLaplacian() {
  MeshView view = triangleOperatorView(mesh, "vertexConnectionLaplacian");
  edgeCotanWeightsQ.ensureHave();
  transportVectorsAlongHalfedgeQ.ensureHave();
  assembleVertexConnectionLaplacian(view, edgeCotanWeights.raw().data(), transportVectorsAlongHalfedge.raw().data(),
                                    vertexConnectionLaplacian);
}

void IntrinsicGeometryInterface::computeFaceGalerkinMassMatrix() {
  MeshView view(mesh);
  faceAreasQ.ensureHave();
  diagonalMatrix(faceAreas.raw().data(), view.nFaces, faceGalerkinMassMatrix);
}

void IntrinsicGeometryInterface::computeFaceConnectionLaplacian() {
  MeshView view = triangleOperatorView(mesh, "faceConnectionLaplacian");
  transportVectorsAcrossHalfedgeQ.ensureHave();
  assembleFaceConnectionLaplacian(view, transportVectorsAcrossHalfedge.raw().data(), faceConnectionLaplacian);
}

void IntrinsicGeometryInterface::computeCrouzeixRaviartLaplacian() {
  MeshView view = triangleOperatorView(mesh, "crouzeixRaviartLaplacian");
  halfedgeCotanWeightsQ.ensureHave();
  assembleCrouzeixRaviartLaplacian(view, halfedgeCotanWeights.raw().data(), crouzeixRaviartLaplacian);
}

void IntrinsicGeometryInterface::computeCrouzeixRaviartMassMatrix() {
  MeshView view(mesh);
  faceAreasQ.ensureHave();
  assembleCrouzeixRaviartMassMatrix(view, faceAreas.raw().data(), crouzeixRaviartMassMatrix);
}

void IntrinsicGeometryInterface::computeCrouzeixRaviartConnectionLaplacian() {
  MeshView view = triangleOperatorView(mesh, "crouzeixRaviartConnectionLaplacian");
  halfedgeCotanWeightsQ.ensureHave();
  edgeLengthsQ.ensureHave();
  faceAreasQ.ensureHave();
  assembleCrouzeixRaviartConnectionLaplacian(view, halfedgeCotanWeights.raw().data(), edgeLengths.raw().data(),
                                             faceAreas.raw().data(), crouzeixRaviartConnectionLaplacian);
}

// ⋆0 = diag(A*_v), ⋆1 = diag(w_e), ⋆2 = diag(1/A_f), each inverse the reciprocal diagonal
// (inf where w_e = 0; ⋆2⁻¹ = 1/(1/A_f)); d0, d1 as in dec_operators.h.
void IntrinsicGeometryInterface::computeDECOperators() {
  MeshView view = triangleOperatorView(mesh, "DECOperators");
  vertexDualAreasQ.ensureHave();
  edgeCotanWeightsQ.ensureHave();
  faceAreasQ.ensureHave();
  diagonalMatrix(vertexDualAreas.raw().data(), view.nVertices, hodge0);
  reciprocalDiagonalMatrix(vertexDualAreas.raw().data(), view.nVertices, hodge0Inverse);
  diagonalMatrix(edgeCotanWeights.raw().data(), view.nEdges, hodge1);
  reciprocalDiagonalMatrix(edgeCotanWeights.raw().data(), view.nEdges, hodge1Inverse);
  reciprocalDiagonalMatrix(faceAreas.raw().data(), view.nFaces, hodge2);
  reciprocalDiagonalMatrix(hodge2.valuePtr(), view.nFaces, hodge2Inverse);
  assembleD0(view, d0);
  assembleD1(view, d1);
}

} // namespace surface
} // namespace geometrycentral
