#include "geometry/kernels/face_tangent_spaces.h"
#include "utilities/parallel_for.h"

namespace geometrycentral {
namespace surface {

void halfedgeVectorsInFaceFromLengths(const MeshView& m, const double* edgeLength, const double* faceArea,
                                      Vector2* halfedgeVector) {
  MESHQ_PARALLEL_FOR(m.nFaces)
  for (size_t f = 0; f < m.nFaces; f++) {
    size_t hAB = m.fHalfedge[f];
    size_t hBC = m.heNext[hAB];
    size_t hCA = m.heNext[hBC];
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
  }

  if (!m.implicitTwin) return; // general meshes have no exterior halfedges
  MESHQ_PARALLEL_FOR(m.nHalfedges)
  for (size_t h = 0; h < m.nHalfedges; h++) {
    if (!m.isInterior(h)) halfedgeVector[h] = Vector2::undefined();
  }
}

void transportAcrossHalfedgesFromFaceVectors(const MeshView& m, const Vector2* halfedgeVector, Vector2* transport) {
  MESHQ_PARALLEL_FOR(m.nEdges)
  for (size_t e = 0; e < m.nEdges; e++) {
    if (m.edgeIsBoundary(e)) continue;
    size_t a = m.edgeHalfedge(e);
    size_t b = m.twin(a);
    // z_a and z_b are the same edge seen from its two faces, pointing opposite ways.
    Vector2 rotation = unit(-halfedgeVector[b] / halfedgeVector[a]);
    transport[a] = rotation;
    transport[b] = rotation.inv();
  }
}

} // namespace surface
} // namespace geometrycentral
