#include "geometry/kernels/mean_and_principal_curvatures.h"

namespace geometrycentral {
namespace surface {

void meanCurvaturesFromDihedralAngles(const MeshView& m, const OutgoingHalfedges& outgoing, const double* edgeLengths,
                                      const double* dihedralAngles, double* meanCurvatures) {
#pragma omp parallel for schedule(static)
  for (size_t v = 0; v < m.nVertices; v++) {
    double sum = 0.;
    outgoing.forEach(v, [&](size_t h) {
      const size_t e = m.edge(h);
      sum += dihedralAngles[e] * edgeLengths[e];
    });
    meanCurvatures[v] = 0.25 * sum;
  }
}

void principalCurvaturesFromMeanAndGaussian(size_t nVertices, PrincipalCurvature which, const double* meanCurvatures,
                                            const double* gaussianCurvatures, const double* dualAreas,
                                            double* curvatures) {
#pragma omp parallel for schedule(static)
  for (size_t v = 0; v < nVertices; v++) {
    curvatures[v] = principalCurvature(which, meanCurvatures[v], gaussianCurvatures[v], dualAreas[v]);
  }
}

} // namespace surface
} // namespace geometrycentral
