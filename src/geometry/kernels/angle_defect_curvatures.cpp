#include "geometry/kernels/angle_defect_curvatures.h"
#include "utilities/parallel_for.h"

#include "geometrycentral/utilities/utilities.h"

namespace geometrycentral {
namespace surface {

void vertexAngleDefects(const MeshView& m, const double* angleSum, const char* vertexIsBoundary, double* curvature) {
  MESHQ_PARALLEL_FOR(m.nVertices)
  for (size_t v = 0; v < m.nVertices; v++) curvature[v] = vertexIsBoundary[v] ? 0. : 2. * PI - angleSum[v];
}

void faceAngleDefects(const MeshView& m, const double* scaledAngle, double* curvature) {
  MESHQ_PARALLEL_FOR(m.nFaces)
  for (size_t f = 0; f < m.nFaces; f++) {
    size_t h0 = m.fHalfedge[f];
    size_t h1 = m.heNext[h0];
    size_t h2 = m.heNext[h1];
    curvature[f] = -PI + scaledAngle[h0] + scaledAngle[h1] + scaledAngle[h2];
  }
}

} // namespace surface
} // namespace geometrycentral
