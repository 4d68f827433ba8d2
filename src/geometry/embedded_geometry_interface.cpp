// EmbeddedGeometryInterface: quantities from positions — the overrides of lengths, areas, angles,
// cotan weights and dihedral angles, then normals, tangent bases and mean-curvature normals. Each
// compute function gathers its inputs and calls a kernel (src/geometry/kernels/) that states the
// formula.

#include "geometrycentral/surface/embedded_geometry_interface.h"

#include "geometry/exterior_slots.h"
#include "geometry/kernels/dihedral_angles.h"
#include "geometry/kernels/embedded_cotan_weights.h"
#include "geometry/kernels/embedded_lengths_areas_angles.h"
#include "geometry/kernels/mean_curvature_normals.h"
#include "geometry/kernels/normals.h"
#include "geometry/kernels/tangent_bases.h"
#include "geometry/quantity_checks.h"

namespace geometrycentral {
namespace surface {

EmbeddedGeometryInterface::EmbeddedGeometryInterface(SurfaceMesh& mesh_) : ExtrinsicGeometryInterface(mesh_) {}

// ---- Overrides computed from positions.

void EmbeddedGeometryInterface::computeEdgeLengths() {
  vertexPositionsQ.ensureHave();
  edgeLengths = EdgeData<double>(mesh, EdgeData<double>::Uninitialized{});
  edgeLengthsFromPositions(MeshView(mesh), vertexPositions.raw().data(), edgeLengths.raw().data());
}

void EmbeddedGeometryInterface::computeEdgeDihedralAngles() {
  vertexPositionsQ.ensureHave();
  faceNormalsQ.ensureHave();
  edgeDihedralAngles = EdgeData<double>(mesh, EdgeData<double>::Uninitialized{});
  dihedralAnglesFromFaceNormals(MeshView(mesh), vertexPositions.raw().data(), faceNormals.raw().data(),
                                edgeDihedralAngles.raw().data());
}

void EmbeddedGeometryInterface::computeFaceAreas() {
  vertexPositionsQ.ensureHave();
  faceAreas = FaceData<double>(mesh, FaceData<double>::Uninitialized{});
  faceAreasFromPositions(MeshView(mesh), vertexPositions.raw().data(), faceAreas.raw().data());
}

// The kernel writes the interior corners; the exterior slots (manifold boundary) get 0 here, the
// value they have in a zero-filled CornerData, without a pass over the whole fresh array first.
void EmbeddedGeometryInterface::computeCornerAngles() {
  MeshView view(mesh);
  vertexPositionsQ.ensureHave();
  cornerAngles = CornerData<double>(mesh, CornerData<double>::Uninitialized{});
  cornerAnglesFromPositions(view, vertexPositions.raw().data(), cornerAngles.raw().data());
  zeroExteriorSlots(view, cornerAngles.raw().data());
}

void EmbeddedGeometryInterface::computeHalfedgeCotanWeights() {
  MeshView view(mesh);
  requireTriangular(view, "halfedgeCotanWeights");
  vertexPositionsQ.ensureHave();
  halfedgeCotanWeights = HalfedgeData<double>(mesh, HalfedgeData<double>::Uninitialized{});
  halfedgeCotanWeightsFromPositions(view, vertexPositions.raw().data(), halfedgeCotanWeights.raw().data());
  zeroExteriorSlots(view, halfedgeCotanWeights.raw().data()); // exterior halfedges: 0
}

void EmbeddedGeometryInterface::computeEdgeCotanWeights() {
  MeshView view(mesh);
  requireTriangular(view, "edgeCotanWeights");
  vertexPositionsQ.ensureHave();
  edgeCotanWeights = EdgeData<double>(mesh, EdgeData<double>::Uninitialized{});
  // On a manifold mesh whose halfedge weights are already computed (required earlier), their
  // pairwise sums: the same bits as from the positions, without the kernel's scratch array of
  // halfedge weights (8 bytes per halfedge of fresh memory) or a second pass over the faces.
  if (view.implicitTwin && halfedgeCotanWeightsQ.computed) {
    edgeCotanWeightsFromHalfedgeWeights(view, halfedgeCotanWeights.raw().data(), edgeCotanWeights.raw().data());
    return;
  }
  edgeCotanWeightsFromPositions(view, vertexPositions.raw().data(), edgeCotanWeights.raw().data());
}

// ---- Normals, tangent bases, mean-curvature normals.

void EmbeddedGeometryInterface::computeFaceNormals() {
  vertexPositionsQ.ensureHave();
  faceNormals = FaceData<Vector3>(mesh, FaceData<Vector3>::Uninitialized{});
  faceNormalsFromPositions(MeshView(mesh), vertexPositions.raw().data(), faceNormals.raw().data());
}

void EmbeddedGeometryInterface::computeVertexNormals() {
  faceNormalsQ.ensureHave();
  cornerAnglesQ.ensureHave();
  vertexNormals = VertexData<Vector3>(mesh, VertexData<Vector3>::Uninitialized{});
  vertexNormalsFromFaceNormals(MeshView(mesh), faceNormals.raw().data(), cornerAngles.raw().data(),
                               vertexNormals.raw().data());
}

// The face frame of halfedgeVectorsInFace (x-axis along f.halfedge()) on every mesh. The reference
// uses arbitrary frames on general meshes and throws on polygons; see docs/CONVENTIONS.md.
void EmbeddedGeometryInterface::computeFaceTangentBasis() {
  vertexPositionsQ.ensureHave();
  faceNormalsQ.ensureHave();
  faceTangentBasis = FaceData<TangentBasis>(mesh, FaceData<TangentBasis>::Uninitialized{});
  faceTangentBasesFromPositions(MeshView(mesh), vertexPositions.raw().data(), faceNormals.raw().data(),
                                faceTangentBasis.raw().data());
}

// The vertex frame of halfedgeVectorsInVertex on every mesh; on a general mesh, where that frame
// is undefined, N.buildTangentBasis() (the reference's frame on every vertex of a general mesh).
void EmbeddedGeometryInterface::computeVertexTangentBasis() {
  vertexPositionsQ.ensureHave();
  vertexNormalsQ.ensureHave();
  halfedgeVectorsInVertexQ.ensureHave();
  cornerScaledAnglesQ.ensureHave();
  vertexTangentBasis = VertexData<TangentBasis>(mesh, VertexData<TangentBasis>::Uninitialized{}); // kernel zeroes
  vertexTangentBasesFromVertexVectors(MeshView(mesh), vertexPositions.raw().data(), vertexNormals.raw().data(),
                                      halfedgeVectorsInVertex.raw().data(), cornerScaledAngles.raw().data(),
                                      vertexTangentBasis.raw().data());
}

void EmbeddedGeometryInterface::computeVertexDualMeanCurvatureNormals() {
  MeshView view(mesh);
  requireTriangular(view, "vertexDualMeanCurvatureNormals");
  edgeCotanWeightsQ.ensureHave();
  vertexPositionsQ.ensureHave();
  vertexDualMeanCurvatureNormals = VertexData<Vector3>(mesh, VertexData<Vector3>::Uninitialized{});
  meanCurvatureNormalsFromCotanWeights(view, vertexPositions.raw().data(), edgeCotanWeights.raw().data(),
                                       vertexDualMeanCurvatureNormals.raw().data());
}

} // namespace surface
} // namespace geometrycentral
