#include "geometry/kernels/face_tangent_spaces.h"
#include "geometry/kernels/unit_rotation.h"
#include "mesh/triangle_gather.h"
#include "utilities/parallel_for.h"

namespace geometrycentral {
namespace surface {

void halfedgeVectorsInFaceFromLengths(const MeshView& m, const double* edgeLength, const double* faceArea,
                                      Vector2* halfedgeVector) {
  forEachTriangle(m, [&](size_t f, const TriangleCorners& c) {
    const size_t hAB = c.halfedge[0], hBC = c.halfedge[1], hCA = c.halfedge[2];
    double lAB = edgeLength[m.edge(hAB)];
    double lBC = edgeLength[m.edge(hBC)];
    double lCA = edgeLength[m.edge(hCA)];

    double height = 2. * faceArea[f] / lAB;
    double width = (lAB * lAB + lCA * lCA - lBC * lBC) / (2. * lAB);

    Vector2 pB{lAB, 0.};
    Vector2 pC{width, height};
    halfedgeVector[hAB] = pB;
    halfedgeVector[hBC] = pC - pB;
    halfedgeVector[hCA] = -pC;
  });

  forEachExteriorHalfedge(m, [&](size_t h) { halfedgeVector[h] = Vector2::undefined(); });
}

void transportAcrossHalfedgesFromFaceVectors(const MeshView& m, const Vector2* halfedgeVector, Vector2* transport) {
  MESHQ_PARALLEL_FOR(m.nEdges)
  for (size_t e = 0; e < m.nEdges; e++) {
    size_t a = m.edgeHalfedge(e);
    size_t b = m.twin(a); // a itself on a general mesh's boundary edge
    if (m.edgeIsBoundary(e)) {
      transport[a] = transport[b] = Vector2::undefined();
      continue;
    }
    // z_a and z_b are the same edge seen from its two faces, pointing opposite ways.
    Vector2 rotation = unitRotationBetween(halfedgeVector[a], -halfedgeVector[b]);
    transport[a] = rotation;
    transport[b] = rotation.conj();
  }
}

} // namespace surface
} // namespace geometrycentral
