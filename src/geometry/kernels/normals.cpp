#include "geometry/kernels/normals.h"
#include "mesh/triangle_gather.h"
#include "utilities/parallel_for.h"

#include <algorithm>

namespace geometrycentral {
namespace surface {

Vector3 faceNormalRescaled(const MeshView& m, const Vector3* p, size_t f) {
  const size_t h0 = m.fHalfedge[f];
  const bool triangle = m.allTriangles || m.heNext[m.heNext[m.heNext[h0]]] == h0;
  double largest = 0.; // over the sides p_{i+1} − p_i; the diagonals p_{i+2} − p_i are at most twice that
  size_t h = h0;
  do {
    largest = std::max(largest, maxAbsComponent(p[m.tip(h)] - p[m.tail(h)]));
    h = m.heNext[h];
  } while (h != h0);
  const int k = rescaleExponent(largest);
  Vector3 sum = Vector3::zero();
  h = h0;
  do {
    const size_t hNext = m.heNext[h];
    const Vector3& pi = p[m.tail(h)];
    sum += cross(ldexp(p[m.tail(hNext)] - pi, -k), ldexp(p[m.tip(hNext)] - pi, -k));
    h = hNext;
  } while (!triangle && h != h0);
  return unitScaleSafe(sum);
}

void faceNormalsFromPositions(const MeshView& m, const Vector3* positions, Vector3* faceNormals) {
  MESHQ_PARALLEL_FOR(m.nFaces)
  for (size_t f = 0; f < m.nFaces; f++) faceNormals[f] = faceNormalAt(m, positions, f);
}

void vertexNormalsFromFaceNormals(const MeshView& m, const Vector3* faceNormals, const double* cornerAngles,
                                  Vector3* vertexNormals) {
  // The weighted sums: a serial scatter in face order, each face's corners in order (the same
  // order for any thread count, and for a SurfaceMesh and a ManifoldSurfaceMesh of the same
  // faces); then each vertex normalises its own sum.
  std::fill(vertexNormals, vertexNormals + m.nVertices, Vector3::zero());
  if (m.allTriangles) {
    forEachTriangleInOrder(m, [&](size_t f, const TriangleCorners& c) {
      const Vector3 n = faceNormals[f];
      if (!n.isFinite()) return;
      for (int i = 0; i < 3; i++) vertexNormals[c.vertex[i]] += cornerAngles[c.halfedge[i]] * n;
    });
  } else {
    for (size_t f = 0; f < m.nFaces; f++) {
      const Vector3 n = faceNormals[f];
      if (!n.isFinite()) continue;
      const size_t first = m.fHalfedge[f];
      size_t h = first;
      do {
        vertexNormals[m.tail(h)] += cornerAngles[h] * n;
        h = m.heNext[h];
      } while (h != first);
    }
  }
  MESHQ_PARALLEL_FOR(m.nVertices)
  for (size_t v = 0; v < m.nVertices; v++) vertexNormals[v] = unit(vertexNormals[v]);
}

} // namespace surface
} // namespace geometrycentral
