#include "geometry/kernels/mean_and_principal_curvatures.h"
#include "utilities/parallel_for.h"

namespace geometrycentral {
namespace surface {

// A serial scatter in halfedge order: one sequential pass (a per-vertex walk of the fan costs
// several random loads per edge), and a fixed summation order for any thread count.
void meanCurvaturesFromDihedralAngles(const MeshView& m, const double* edgeLengths, const double* dihedralAngles,
                                      double* meanCurvatures) {
  std::fill(meanCurvatures, meanCurvatures + m.nVertices, 0.);
  for (size_t h = 0; h < m.nHalfedges; h++) {
    const size_t e = m.edge(h);
    meanCurvatures[m.tail(h)] += 0.25 * dihedralAngles[e] * edgeLengths[e];
  }
}

void principalCurvaturesFromMeanAndGaussian(size_t nVertices, PrincipalCurvature which, const double* meanCurvatures,
                                            const double* gaussianCurvatures, const double* dualAreas,
                                            double* curvatures) {
  MESHQ_PARALLEL_FOR(nVertices)
  for (size_t v = 0; v < nVertices; v++) {
    curvatures[v] = principalCurvature(which, meanCurvatures[v], gaussianCurvatures[v], dualAreas[v]);
  }
}

} // namespace surface
} // namespace geometrycentral
