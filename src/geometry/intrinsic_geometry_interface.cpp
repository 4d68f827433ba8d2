// IntrinsicGeometryInterface: lengths, areas, angles, cotan weights, length scales and
// angle-defect curvature. Each compute function ensures its inputs, allocates its output and
// runs a kernel from geometry/kernels/ (the formulas and conventions are stated there).

#include "geometrycentral/surface/intrinsic_geometry_interface.h"

#include "geometry/exterior_slots.h"
#include "geometry/kernels/angle_defect_curvatures.h"
#include "geometry/kernels/intrinsic_lengths_areas_angles.h"
#include "geometry/kernels/vertex_angle_area_sums.h"
#include "geometry/quantity_checks.h"
#include "mesh/mesh_view.h"
#include "mesh/vertex_boundary_flags.h"
#include "utilities/block_sum.h"

#include <cmath>

namespace geometrycentral {
namespace surface {

IntrinsicGeometryInterface::IntrinsicGeometryInterface(SurfaceMesh& mesh_) : BaseGeometryInterface(mesh_) {
  shapeLengthScale = -1.;
  meshLengthScale = -1.;
}

void IntrinsicGeometryInterface::computeFaceAreas() {
  MeshView view(mesh);
  requireTriangular(view, "faceAreas");
  edgeLengthsQ.ensureHave();
  faceAreas = FaceData<double>(mesh, FaceData<double>::Uninitialized{});
  faceAreasFromLengths(view, edgeLengths.raw().data(), faceAreas.raw().data());
}

void IntrinsicGeometryInterface::computeVertexDualAreas() {
  faceAreasQ.ensureHave();
  vertexDualAreas = VertexData<double>(mesh, VertexData<double>::Uninitialized{});
  vertexDualAreasFromFaceAreas(MeshView(mesh), faceAreas.raw().data(), vertexDualAreas.raw().data());
}

void IntrinsicGeometryInterface::computeCornerAngles() {
  MeshView view(mesh);
  requireTriangular(view, "cornerAngles");
  edgeLengthsQ.ensureHave();
  cornerAngles = CornerData<double>(mesh, CornerData<double>::Uninitialized{});
  cornerAnglesFromLengths(view, edgeLengths.raw().data(), cornerAngles.raw().data());
  zeroExteriorSlots(view, cornerAngles.raw().data()); // as in a zero-filled CornerData
}

void IntrinsicGeometryInterface::computeVertexAngleSums() {
  cornerAnglesQ.ensureHave();
  vertexAngleSums = VertexData<double>(mesh, VertexData<double>::Uninitialized{});
  vertexAngleSumsFromCornerAngles(MeshView(mesh), cornerAngles.raw().data(), vertexAngleSums.raw().data());
}

void IntrinsicGeometryInterface::computeCornerScaledAngles() {
  cornerAnglesQ.ensureHave();
  vertexAngleSumsQ.ensureHave();
  MeshView view(mesh);
  cornerScaledAngles = CornerData<double>(mesh, CornerData<double>::Uninitialized{});
  cornerScaledAnglesFromAngleSums(view, cornerAngles.raw().data(), vertexAngleSums.raw().data(),
                                  vertexBoundaryFlags(view).data(), cornerScaledAngles.raw().data());
  zeroExteriorSlots(view, cornerScaledAngles.raw().data()); // as in a zero-filled CornerData
}

void IntrinsicGeometryInterface::computeHalfedgeCotanWeights() {
  MeshView view(mesh);
  requireTriangular(view, "halfedgeCotanWeights");
  edgeLengthsQ.ensureHave();
  faceAreasQ.ensureHave();
  halfedgeCotanWeights = HalfedgeData<double>(mesh, HalfedgeData<double>::Uninitialized{});
  halfedgeCotanWeightsFromLengths(view, edgeLengths.raw().data(), faceAreas.raw().data(),
                                  halfedgeCotanWeights.raw().data());
}

void IntrinsicGeometryInterface::computeEdgeCotanWeights() {
  MeshView view(mesh);
  requireTriangular(view, "edgeCotanWeights");
  edgeLengthsQ.ensureHave();
  faceAreasQ.ensureHave();
  edgeCotanWeights = EdgeData<double>(mesh, EdgeData<double>::Uninitialized{});
  edgeCotanWeightsFromLengths(view, edgeLengths.raw().data(), faceAreas.raw().data(), edgeCotanWeights.raw().data());
}

// √(Σ A_f), summed in fixed blocks (utilities/block_sum.h).
void IntrinsicGeometryInterface::computeShapeLengthScale() {
  faceAreasQ.ensureHave();
  shapeLengthScale = std::sqrt(sumInBlocks(faceAreas.raw().data(), mesh.nFaces()));
}

// Σ ℓ_e / E, summed in fixed blocks (NaN on a mesh without edges).
void IntrinsicGeometryInterface::computeMeshLengthScale() {
  edgeLengthsQ.ensureHave();
  meshLengthScale = sumInBlocks(edgeLengths.raw().data(), mesh.nEdges()) / mesh.nEdges();
}

void IntrinsicGeometryInterface::computeVertexGaussianCurvatures() {
  vertexAngleSumsQ.ensureHave();
  MeshView view(mesh);
  vertexGaussianCurvatures = VertexData<double>(mesh, VertexData<double>::Uninitialized{});
  vertexAngleDefects(view, vertexAngleSums.raw().data(), vertexBoundaryFlags(view).data(),
                     vertexGaussianCurvatures.raw().data());
}

void IntrinsicGeometryInterface::computeFaceGaussianCurvatures() {
  MeshView view(mesh);
  requireTriangular(view, "faceGaussianCurvatures");
  cornerScaledAnglesQ.ensureHave();
  faceGaussianCurvatures = FaceData<double>(mesh, FaceData<double>::Uninitialized{});
  faceAngleDefects(view, cornerScaledAngles.raw().data(), faceGaussianCurvatures.raw().data());
}

} // namespace surface
} // namespace geometrycentral
