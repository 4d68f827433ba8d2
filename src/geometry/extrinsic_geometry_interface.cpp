// ExtrinsicGeometryInterface: mean and principal curvatures, principal directions. Each compute
// function gathers its inputs and calls a kernel (src/geometry/kernels/) that states the formula.

#include "geometrycentral/surface/extrinsic_geometry_interface.h"

#include "geometry/kernels/mean_and_principal_curvatures.h"
#include "geometry/kernels/principal_curvature_directions.h"
#include "geometry/quantity_checks.h"

namespace geometrycentral {
namespace surface {

ExtrinsicGeometryInterface::ExtrinsicGeometryInterface(SurfaceMesh& mesh_) : IntrinsicGeometryInterface(mesh_) {}

void ExtrinsicGeometryInterface::computeVertexMeanCurvatures() {
  edgeLengthsQ.ensureHave();
  edgeDihedralAnglesQ.ensureHave();
  vertexMeanCurvatures = VertexData<double>(mesh, VertexData<double>::Uninitialized{});
  meanCurvaturesFromDihedralAngles(MeshView(mesh), edgeLengths.raw().data(), edgeDihedralAngles.raw().data(),
                                   vertexMeanCurvatures.raw().data());
}

void ExtrinsicGeometryInterface::computeVertexMinPrincipalCurvatures() {
  vertexMeanCurvaturesQ.ensureHave();
  vertexGaussianCurvaturesQ.ensureHave();
  vertexDualAreasQ.ensureHave();
  vertexMinPrincipalCurvatures = VertexData<double>(mesh, VertexData<double>::Uninitialized{});
  principalCurvaturesFromMeanAndGaussian(mesh.nVerticesCapacity(), PrincipalCurvature::Min,
                                         vertexMeanCurvatures.raw().data(), vertexGaussianCurvatures.raw().data(),
                                         vertexDualAreas.raw().data(), vertexMinPrincipalCurvatures.raw().data());
}

void ExtrinsicGeometryInterface::computeVertexMaxPrincipalCurvatures() {
  vertexMeanCurvaturesQ.ensureHave();
  vertexGaussianCurvaturesQ.ensureHave();
  vertexDualAreasQ.ensureHave();
  vertexMaxPrincipalCurvatures = VertexData<double>(mesh, VertexData<double>::Uninitialized{});
  principalCurvaturesFromMeanAndGaussian(mesh.nVerticesCapacity(), PrincipalCurvature::Max,
                                         vertexMeanCurvatures.raw().data(), vertexGaussianCurvatures.raw().data(),
                                         vertexDualAreas.raw().data(), vertexMaxPrincipalCurvatures.raw().data());
}

// On a general mesh the vertex frames exist where the vertex is manifold and oriented; elsewhere
// halfedgeVectorsInVertex is NaN and so is the direction.
void ExtrinsicGeometryInterface::computeVertexPrincipalCurvatureDirections() {
  edgeLengthsQ.ensureHave();
  edgeDihedralAnglesQ.ensureHave();
  halfedgeVectorsInVertexQ.ensureHave();
  vertexPrincipalCurvatureDirections = VertexData<Vector2>(mesh, VertexData<Vector2>::Uninitialized{});
  vertexPrincipalDirectionsFromDihedralAngles(MeshView(mesh), edgeLengths.raw().data(), edgeDihedralAngles.raw().data(),
                                              halfedgeVectorsInVertex.raw().data(),
                                              vertexPrincipalCurvatureDirections.raw().data());
}

void ExtrinsicGeometryInterface::computeFacePrincipalCurvatureDirections() {
  MeshView view(mesh);
  requireTriangular(view, "facePrincipalCurvatureDirections");
  edgeLengthsQ.ensureHave();
  edgeDihedralAnglesQ.ensureHave();
  halfedgeVectorsInFaceQ.ensureHave();
  facePrincipalCurvatureDirections = FaceData<Vector2>(mesh, FaceData<Vector2>::Uninitialized{});
  facePrincipalDirectionsFromDihedralAngles(view, edgeLengths.raw().data(), edgeDihedralAngles.raw().data(),
                                            halfedgeVectorsInFace.raw().data(),
                                            facePrincipalCurvatureDirections.raw().data());
}

} // namespace surface
} // namespace geometrycentral
