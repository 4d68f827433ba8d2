#include "geometry/kernels/vertex_angle_area_sums.h"
#include "utilities/parallel_for.h"

#include "geometrycentral/utilities/utilities.h"

#include <algorithm>

namespace geometrycentral {
namespace surface {

// The two sums below scatter corner values onto vertices. They run serially: the loop is one
// pass over memory, and a fixed order keeps the result independent of the thread count (and
// equal, bit for bit, to the reference's face-by-face and corner-by-corner order).

void vertexDualAreasFromFaceAreas(const MeshView& m, const double* faceArea, double* dualArea) {
  std::fill(dualArea, dualArea + m.nVertices, 0.);
  for (size_t f = 0; f < m.nFaces; f++) {
    double third = faceArea[f] / 3.;
    size_t first = m.fHalfedge[f];
    size_t h = first;
    do {
      dualArea[m.tail(h)] += third;
      h = m.heNext[h];
    } while (h != first);
  }
}

void vertexAngleSumsFromCornerAngles(const MeshView& m, const double* cornerAngle, double* angleSum) {
  std::fill(angleSum, angleSum + m.nVertices, 0.);
  for (size_t h = 0; h < m.nHalfedges; h++) {
    if (m.isInterior(h)) angleSum[m.tail(h)] += cornerAngle[h];
  }
}

void cornerScaledAnglesFromAngleSums(const MeshView& m, const double* cornerAngle, const double* angleSum,
                                     const char* vertexIsBoundary, double* scaledAngle) {
  MESHQ_PARALLEL_FOR(m.nHalfedges)
  for (size_t h = 0; h < m.nHalfedges; h++) {
    if (!m.isInterior(h)) continue;
    size_t v = m.tail(h);
    double scale = (vertexIsBoundary[v] ? PI : 2. * PI) / angleSum[v];
    scaledAngle[h] = scale * cornerAngle[h];
  }
}

} // namespace surface
} // namespace geometrycentral
