#include "geometry/kernels/mean_curvature_normals.h"

namespace geometrycentral {
namespace surface {

void meanCurvatureNormalsFromCotanWeights(const MeshView& m, const IncidentEdges& incident, const Vector3* positions,
                                          const double* edgeCotanWeights, Vector3* meanCurvatureNormals) {
#pragma omp parallel for schedule(static)
  for (size_t v = 0; v < m.nVertices; v++) {
    const Vector3 pv = positions[v];
    Vector3 sum = Vector3::zero();
    incident.forEach(v, [&](size_t e, size_t other) { sum += edgeCotanWeights[e] * (pv - positions[other]); });
    meanCurvatureNormals[v] = 0.5 * sum;
  }
}

} // namespace surface
} // namespace geometrycentral
