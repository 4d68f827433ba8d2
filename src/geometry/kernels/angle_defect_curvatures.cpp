#include "geometry/kernels/angle_defect_curvatures.h"
#include "mesh/triangle_gather.h"
#include "utilities/parallel_for.h"

#include "geometrycentral/utilities/utilities.h"

namespace geometrycentral {
namespace surface {

void vertexAngleDefects(const MeshView& m, const double* angleSum, const char* vertexIsBoundary, double* curvature) {
  MESHQ_PARALLEL_FOR(m.nVertices)
  for (size_t v = 0; v < m.nVertices; v++) curvature[v] = vertexIsBoundary[v] ? 0. : 2. * PI - angleSum[v];
}

void faceAngleDefects(const MeshView& m, const double* scaledAngle, double* curvature) {
  forEachTriangle(m, [&](size_t f, const TriangleCorners& c) {
    curvature[f] = -PI + scaledAngle[c.halfedge[0]] + scaledAngle[c.halfedge[1]] + scaledAngle[c.halfedge[2]];
  });
}

} // namespace surface
} // namespace geometrycentral
