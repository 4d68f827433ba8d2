#include "geometry/kernels/normals.h"

namespace geometrycentral {
namespace surface {

void faceNormalsFromPositions(const MeshView& m, const Vector3* positions, Vector3* faceNormals) {
#pragma omp parallel for schedule(static)
  for (size_t f = 0; f < m.nFaces; f++) faceNormals[f] = faceNormalAt(m, positions, f);
}

void vertexNormalsFromFaceNormals(const MeshView& m, const OutgoingHalfedges& outgoing, const Vector3* faceNormals,
                                  const double* cornerAngles, Vector3* vertexNormals) {
#pragma omp parallel for schedule(static)
  for (size_t v = 0; v < m.nVertices; v++) {
    Vector3 sum = Vector3::zero();
    outgoing.forEach(v, [&](size_t h) {
      if (!m.isInterior(h)) return;
      const Vector3& n = faceNormals[m.heFace[h]];
      if (n.isFinite()) sum += cornerAngles[h] * n;
    });
    vertexNormals[v] = unit(sum);
  }
}

} // namespace surface
} // namespace geometrycentral
