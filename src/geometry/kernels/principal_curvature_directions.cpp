#include "geometry/kernels/principal_curvature_directions.h"
#include "utilities/parallel_for.h"

#include <algorithm>

namespace geometrycentral {
namespace surface {

namespace {

// Edge e's term −¼ β z²/ℓ of halfedge vector z.
inline Vector2 creaseTerm(const Vector2& z, double length, double dihedral) {
  if (!z.isDefined()) return Vector2::undefined();
  if (dihedral == 0.) return Vector2::zero();
  return -z * z / length * (0.25 * dihedral);
}

} // namespace

// A serial scatter in halfedge order (each halfedge adds its term to its tail): sequential, and
// the same summation order for any thread count.
void vertexPrincipalDirectionsFromDihedralAngles(const MeshView& m, const double* edgeLengths,
                                                 const double* dihedralAngles, const Vector2* halfedgeVectorsInVertex,
                                                 Vector2* directions) {
  std::fill(directions, directions + m.nVertices, Vector2::zero());
  for (size_t h = 0; h < m.nHalfedges; h++) {
    const size_t e = m.edge(h);
    directions[m.tail(h)] += creaseTerm(halfedgeVectorsInVertex[h], edgeLengths[e], dihedralAngles[e]);
  }
}

void facePrincipalDirectionsFromDihedralAngles(const MeshView& m, const double* edgeLengths,
                                               const double* dihedralAngles, const Vector2* halfedgeVectorsInFace,
                                               Vector2* directions) {
  // Triangles only (the face vectors need them): two next() loads per face, not a loop of three.
  MESHQ_PARALLEL_FOR(m.nFaces)
  for (size_t f = 0; f < m.nFaces; f++) {
    const size_t h0 = m.fHalfedge[f];
    const size_t h1 = m.heNext[h0];
    const size_t h2 = m.heNext[h1];
    Vector2 sum = Vector2::zero();
    for (size_t h : {h0, h1, h2}) {
      const size_t e = m.edge(h);
      sum += creaseTerm(halfedgeVectorsInFace[h], edgeLengths[e], dihedralAngles[e]);
    }
    directions[f] = sum;
  }
}

} // namespace surface
} // namespace geometrycentral
