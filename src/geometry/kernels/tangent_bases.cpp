#include "geometry/kernels/tangent_bases.h"

namespace geometrycentral {
namespace surface {

void faceTangentBasesFromPositions(const MeshView& m, const Vector3* positions, const Vector3* faceNormals,
                             TangentBasis3* bases) {
#pragma omp parallel for schedule(static)
  for (size_t f = 0; f < m.nFaces; f++) {
    const size_t h = m.fHalfedge[f];
    const Vector3 n = faceNormals[f];
    const Vector3 basisX = unit((positions[m.tip(h)] - positions[m.tail(h)]).removeComponent(n));
    bases[f] = {{basisX, cross(n, basisX)}};
  }
}

void vertexTangentBasesFromVertexVectors(const MeshView& m, const OutgoingHalfedges& outgoing, const Vector3* positions,
                               const Vector3* vertexNormals, const Vector2* halfedgeVectorsInVertex,
                               TangentBasis3* bases) {
#pragma omp parallel for schedule(static)
  for (size_t v = 0; v < m.nVertices; v++) {
    const Vector3 n = vertexNormals[v];
    Vector3 sum = Vector3::zero();
    outgoing.forEach(v, [&](size_t h) {
      const Vector2 z = halfedgeVectorsInVertex[h];
      if (!z.isDefined()) {
        sum = Vector3::undefined();
        return;
      }
      const double r = z.norm();
      if (!(r > 0.)) return;
      // Rotating a vector u ⊥ n by −φ about n: cos φ · u − sin φ · (n × u).
      const Vector3 u = (positions[m.tip(h)] - positions[m.tail(h)]).removeComponent(n);
      sum += (z.x / r) * u - (z.y / r) * cross(n, u);
    });
    const Vector3 basisX = unit(sum);
    bases[v] = {{basisX, cross(n, basisX)}};
  }
}

} // namespace surface
} // namespace geometrycentral
