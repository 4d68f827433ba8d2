#include "geometry/kernels/embedded_lengths_areas_angles.h"
#include "mesh/triangle_gather.h"
#include "utilities/parallel_for.h"

#include <algorithm>

namespace geometrycentral {
namespace surface {

double faceAreaRescaled(const MeshView& m, const Vector3* p, size_t f) {
  const size_t h0 = m.fHalfedge[f];
  const Vector3& p0 = p[m.tail(h0)];
  double largest = 0.;
  for (size_t h = m.heNext[h0]; h != h0; h = m.heNext[h]) {
    largest = std::max(largest, maxAbsComponent(p[m.tail(h)] - p0));
  }
  const int k = rescaleExponent(largest);
  Vector3 doubleVectorArea = Vector3::zero();
  for (size_t h = m.heNext[h0]; m.heNext[h] != h0; h = m.heNext[h]) {
    doubleVectorArea += cross(ldexp(p[m.tail(h)] - p0, -k), ldexp(p[m.tip(h)] - p0, -k));
  }
  return std::ldexp(0.5 * normScaleSafe(doubleVectorArea), 2 * k);
}

CornerAngleTerms cornerAngleTermsRescaled(const Vector3& u, const Vector3& v) {
  const Vector3 a = ldexp(u, -rescaleExponent(maxAbsComponent(u)));
  const Vector3 b = ldexp(v, -rescaleExponent(maxAbsComponent(v)));
  return {normScaleSafe(cross(a, b)), dot(a, b)};
}

void edgeLengthsFromPositions(const MeshView& m, const Vector3* positions, double* edgeLengths) {
  MESHQ_PARALLEL_FOR(m.nEdges)
  for (size_t e = 0; e < m.nEdges; e++) edgeLengths[e] = edgeLengthAt(m, positions, e);
}

void faceAreasFromPositions(const MeshView& m, const Vector3* positions, double* faceAreas) {
  MESHQ_PARALLEL_FOR(m.nFaces)
  for (size_t f = 0; f < m.nFaces; f++) faceAreas[f] = faceAreaAt(m, positions, f);
}

void cornerAnglesFromPositions(const MeshView& m, const Vector3* positions, double* cornerAngles) {
  if (m.allTriangles) {
    // A block's atan2 arguments first, then their atan2 in one call.
    forEachTriangleBlock(m, [&](size_t, size_t nInBlock, const TriangleCorners* block) {
      double sine[3 * kTriangleBlock], cosine[3 * kTriangleBlock];
      for (size_t i = 0; i < nInBlock; i++) {
        const TriangleCorners& c = block[i];
        const Vector3 &p0 = positions[c.vertex[0]], &p1 = positions[c.vertex[1]], &p2 = positions[c.vertex[2]];
        const CornerAngleTerms t[3] = {cornerAngleTermsBetween(p2, p0, p1), cornerAngleTermsBetween(p0, p1, p2),
                                       cornerAngleTermsBetween(p1, p2, p0)};
        for (int k = 0; k < 3; k++) {
          sine[3 * i + k] = t[k].sine;
          cosine[3 * i + k] = t[k].cosine;
        }
      }
      atan2Array(sine, cosine, sine, 3 * nInBlock);
      for (size_t i = 0; i < nInBlock; i++) {
        for (int k = 0; k < 3; k++) cornerAngles[block[i].halfedge[k]] = sine[3 * i + k];
      }
    });
    return;
  }
  // Per face, walking its sides: side h = (a -> b) and its successor (b -> c) give the corner at b.
  MESHQ_PARALLEL_FOR(m.nFaces)
  for (size_t f = 0; f < m.nFaces; f++) {
    const size_t h0 = m.fHalfedge[f];
    size_t h = h0;
    do {
      size_t hNext = m.heNext[h];
      cornerAngles[hNext] = cornerAngleBetween(positions[m.tail(h)], positions[m.tail(hNext)], positions[m.tip(hNext)]);
      h = hNext;
    } while (h != h0);
  }
}

} // namespace surface
} // namespace geometrycentral
