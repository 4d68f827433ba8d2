#include "geometry/kernels/mean_curvature_normals.h"

#include <algorithm>

namespace geometrycentral {
namespace surface {

// A serial scatter in edge order: one sequential pass over the edges, each adding its term to
// both ends, in the same order for any thread count.
void meanCurvatureNormalsFromCotanWeights(const MeshView& m, const Vector3* positions, const double* edgeCotanWeights,
                                          Vector3* meanCurvatureNormals) {
  std::fill(meanCurvatureNormals, meanCurvatureNormals + m.nVertices, Vector3::zero());
  for (size_t e = 0; e < m.nEdges; e++) {
    const size_t h = m.edgeHalfedge(e);
    const size_t i = m.tail(h), j = m.tip(h);
    const Vector3 term = 0.5 * edgeCotanWeights[e] * (positions[i] - positions[j]);
    meanCurvatureNormals[i] += term;
    meanCurvatureNormals[j] -= term;
  }
}

} // namespace surface
} // namespace geometrycentral
