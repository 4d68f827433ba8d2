#include "geometry/kernels/normals.h"
#include "utilities/parallel_for.h"

#include <algorithm>

namespace geometrycentral {
namespace surface {

void faceNormalsFromPositions(const MeshView& m, const Vector3* positions, Vector3* faceNormals) {
  MESHQ_PARALLEL_FOR(m.nFaces)
  for (size_t f = 0; f < m.nFaces; f++) faceNormals[f] = faceNormalAt(m, positions, f);
}

void vertexNormalsFromFaceNormals(const MeshView& m, const Vector3* faceNormals, const double* cornerAngles,
                                  Vector3* vertexNormals) {
  // The weighted sums: a serial scatter in corner order (sequential, and the same order for any
  // thread count); then each vertex normalises its own sum.
  std::fill(vertexNormals, vertexNormals + m.nVertices, Vector3::zero());
  for (size_t h = 0; h < m.nHalfedges; h++) {
    if (!m.isInterior(h)) continue;
    const Vector3& n = faceNormals[m.heFace[h]];
    if (n.isFinite()) vertexNormals[m.tail(h)] += cornerAngles[h] * n;
  }
  MESHQ_PARALLEL_FOR(m.nVertices)
  for (size_t v = 0; v < m.nVertices; v++) vertexNormals[v] = unit(vertexNormals[v]);
}

} // namespace surface
} // namespace geometrycentral
