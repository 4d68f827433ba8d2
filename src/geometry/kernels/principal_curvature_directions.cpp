#include "geometry/kernels/principal_curvature_directions.h"

namespace geometrycentral {
namespace surface {

namespace {

// Adds edge e's term −β z²/ℓ to the running sum (the ¼ is applied by the caller).
inline void addCreaseTerm(Vector2& sum, const Vector2& z, double length, double dihedral) {
  if (!z.isDefined()) {
    sum = Vector2::undefined();
  } else if (dihedral != 0.) {
    sum += -z * z / length * dihedral;
  }
}

} // namespace

void vertexPrincipalDirectionsFromDihedralAngles(const MeshView& m, const OutgoingHalfedges& outgoing,
                                                 const double* edgeLengths, const double* dihedralAngles,
                                                 const Vector2* halfedgeVectorsInVertex, Vector2* directions) {
#pragma omp parallel for schedule(static)
  for (size_t v = 0; v < m.nVertices; v++) {
    Vector2 sum = Vector2::zero();
    outgoing.forEach(v, [&](size_t h) {
      const size_t e = m.edge(h);
      addCreaseTerm(sum, halfedgeVectorsInVertex[h], edgeLengths[e], dihedralAngles[e]);
    });
    directions[v] = sum / 4.;
  }
}

void facePrincipalDirectionsFromDihedralAngles(const MeshView& m, const double* edgeLengths,
                                               const double* dihedralAngles, const Vector2* halfedgeVectorsInFace,
                                               Vector2* directions) {
#pragma omp parallel for schedule(static)
  for (size_t f = 0; f < m.nFaces; f++) {
    Vector2 sum = Vector2::zero();
    const size_t h0 = m.fHalfedge[f];
    size_t h = h0;
    do {
      const size_t e = m.edge(h);
      addCreaseTerm(sum, halfedgeVectorsInFace[h], edgeLengths[e], dihedralAngles[e]);
      h = m.heNext[h];
    } while (h != h0);
    directions[f] = sum / 4.;
  }
}

} // namespace surface
} // namespace geometrycentral
