// IntrinsicGeometryInterface: face and vertex tangent spaces, transport across and along
// halfedges. The frame conventions are stated in geometry/kernels/{face,vertex}_tangent_spaces.h.

#include "geometrycentral/surface/intrinsic_geometry_interface.h"

#include "geometry/kernels/face_tangent_spaces.h"
#include "geometry/kernels/vertex_tangent_spaces.h"
#include "mesh/mesh_view.h"
#include "geometry/quantity_checks.h"

namespace geometrycentral {
namespace surface {

namespace {
// The vertex-frame and transport kernels write every halfedge of a manifold mesh, so there the
// array is left uninitialised; on a general mesh the halfedges they do not reach keep NaN.
HalfedgeData<Vector2> halfedgeVectorData(SurfaceMesh& mesh) {
  if (mesh.usesImplicitTwin()) return HalfedgeData<Vector2>(mesh, HalfedgeData<Vector2>::Uninitialized{});
  return HalfedgeData<Vector2>(mesh, Vector2::undefined());
}
} // namespace

void IntrinsicGeometryInterface::computeHalfedgeVectorsInFace() {
  MeshView view(mesh);
  requireTriangular(view, "halfedgeVectorsInFace");
  edgeLengthsQ.ensureHave();
  faceAreasQ.ensureHave();
  halfedgeVectorsInFace = HalfedgeData<Vector2>(mesh, HalfedgeData<Vector2>::Uninitialized{}); // all written
  halfedgeVectorsInFaceFromLengths(view, edgeLengths.raw().data(), faceAreas.raw().data(),
                                   halfedgeVectorsInFace.raw().data());
}

void IntrinsicGeometryInterface::computeTransportVectorsAcrossHalfedge() {
  MeshView view(mesh);
  requireTriangular(view, "transportVectorsAcrossHalfedge");
  halfedgeVectorsInFaceQ.ensureHave();
  transportVectorsAcrossHalfedge = halfedgeVectorData(mesh);
  transportAcrossHalfedgesFromFaceVectors(view, halfedgeVectorsInFace.raw().data(),
                                          transportVectorsAcrossHalfedge.raw().data());
}

// Unlike the reference, this works on general meshes (NaN at vertices without a consistent fan)
// and on polygon faces; see docs/CONVENTIONS.md.
void IntrinsicGeometryInterface::computeHalfedgeVectorsInVertex() {
  edgeLengthsQ.ensureHave();
  cornerScaledAnglesQ.ensureHave();
  halfedgeVectorsInVertex = halfedgeVectorData(mesh);
  halfedgeVectorsInVertexFromScaledAngles(MeshView(mesh), edgeLengths.raw().data(), cornerScaledAngles.raw().data(),
                                          halfedgeVectorsInVertex.raw().data());
}

void IntrinsicGeometryInterface::computeTransportVectorsAlongHalfedge() {
  halfedgeVectorsInVertexQ.ensureHave();
  cornerScaledAnglesQ.ensureHave(); // for the tip side of a general mesh's boundary edges
  transportVectorsAlongHalfedge = halfedgeVectorData(mesh);
  transportAlongHalfedgesFromVertexVectors(MeshView(mesh), halfedgeVectorsInVertex.raw().data(),
                                           cornerScaledAngles.raw().data(), transportVectorsAlongHalfedge.raw().data());
}

} // namespace surface
} // namespace geometrycentral
