// IntrinsicGeometryInterface: face and vertex tangent spaces, transport across and along
// halfedges. The frame conventions are stated in geometry/kernels/{face,vertex}_tangent_spaces.h.

#include "geometrycentral/surface/intrinsic_geometry_interface.h"

#include "geometry/kernels/face_tangent_spaces.h"
#include "geometry/kernels/vertex_tangent_spaces.h"
#include "mesh/mesh_view.h"
#include "geometry/quantity_checks.h"

namespace geometrycentral {
namespace surface {

void IntrinsicGeometryInterface::computeHalfedgeVectorsInFace() {
  MeshView view(mesh);
  requireTriangular(view, "halfedgeVectorsInFace");
  edgeLengthsQ.ensureHave();
  faceAreasQ.ensureHave();
  halfedgeVectorsInFace = HalfedgeData<Vector2>(mesh);
  halfedgeVectorsInFaceFromLengths(view, edgeLengths.raw().data(), faceAreas.raw().data(),
                                   halfedgeVectorsInFace.raw().data());
}

void IntrinsicGeometryInterface::computeTransportVectorsAcrossHalfedge() {
  MeshView view(mesh);
  requireTriangular(view, "transportVectorsAcrossHalfedge");
  halfedgeVectorsInFaceQ.ensureHave();
  transportVectorsAcrossHalfedge = HalfedgeData<Vector2>(mesh, Vector2::undefined());
  transportAcrossHalfedgesFromFaceVectors(view, halfedgeVectorsInFace.raw().data(),
                                          transportVectorsAcrossHalfedge.raw().data());
}

// Unlike the reference, this works on general meshes (NaN at vertices without a consistent fan)
// and on polygon faces; see docs/CONVENTIONS.md.
void IntrinsicGeometryInterface::computeHalfedgeVectorsInVertex() {
  edgeLengthsQ.ensureHave();
  cornerScaledAnglesQ.ensureHave();
  // On a manifold mesh every halfedge is in its tail's fan and gets written.
  halfedgeVectorsInVertex = mesh.usesImplicitTwin() ? HalfedgeData<Vector2>(mesh, HalfedgeData<Vector2>::Uninitialized{})
                                                     : HalfedgeData<Vector2>(mesh, Vector2::undefined());
  halfedgeVectorsInVertexFromScaledAngles(MeshView(mesh), edgeLengths.raw().data(), cornerScaledAngles.raw().data(),
                                          halfedgeVectorsInVertex.raw().data());
}

void IntrinsicGeometryInterface::computeTransportVectorsAlongHalfedge() {
  halfedgeVectorsInVertexQ.ensureHave();
  cornerScaledAnglesQ.ensureHave(); // for the tip side of a general mesh's boundary edges
  transportVectorsAlongHalfedge = HalfedgeData<Vector2>(mesh, Vector2::undefined());
  transportAlongHalfedgesFromVertexVectors(MeshView(mesh), halfedgeVectorsInVertex.raw().data(),
                                           cornerScaledAngles.raw().data(), transportVectorsAlongHalfedge.raw().data());
}

} // namespace surface
} // namespace geometrycentral
