#include "geometry/kernels/embedded_cotan_weights.h"
#include "mesh/triangle_gather.h"
#include "utilities/parallel_for.h"

#include <algorithm>

namespace geometrycentral {
namespace surface {

void halfedgeCotanWeightsFromPositions(const MeshView& m, const Vector3* positions, double* halfedgeWeights) {
  forEachTriangle(m, [&](size_t, const TriangleCorners& c) {
    const Vector3 &p0 = positions[c.vertex[0]], &p1 = positions[c.vertex[1]], &p2 = positions[c.vertex[2]];
    halfedgeWeights[c.halfedge[0]] = halfCotanOpposite(p0, p1, p2);
    halfedgeWeights[c.halfedge[1]] = halfCotanOpposite(p1, p2, p0);
    halfedgeWeights[c.halfedge[2]] = halfCotanOpposite(p2, p0, p1);
  });
}

void edgeCotanWeightsFromPositions(const MeshView& m, const Vector3* positions, double* edgeWeights) {
  if (!m.implicitTwin) {
    MESHQ_PARALLEL_FOR(m.nEdges)
    for (size_t e = 0; e < m.nEdges; e++) edgeWeights[e] = edgeCotanWeightAt(m, positions, e);
    return;
  }
  // Manifold: edge e = (i, j) is halfedges 2e (i -> j) and 2e + 1 (j -> i); the corner opposite
  // halfedge h is the tip of next(h). Blocks of edges first gather their four vertices, a loop of
  // independent loads the processor overlaps, then compute.
  constexpr size_t kBlock = 256;
  const size_t nBlocks = (m.nEdges + kBlock - 1) / kBlock;
  MESHQ_PARALLEL_FOR_BLOCKS(m.nEdges, kBlock)
  for (size_t b = 0; b < nBlocks; b++) {
    const size_t begin = b * kBlock, end = std::min(m.nEdges, begin + kBlock);
    size_t opposite[2 * kBlock];
    for (size_t h = 2 * begin; h < 2 * end; h++) {
      opposite[h - 2 * begin] = m.isInterior(h) ? m.heVertex[m.heNext[h] ^ 1] : INVALID_IND;
    }
    for (size_t e = begin; e < end; e++) {
      const size_t h = 2 * e;
      const Vector3 &pi = positions[m.heVertex[h]], &pj = positions[m.heVertex[h + 1]];
      const size_t k = opposite[h - 2 * begin], l = opposite[h + 1 - 2 * begin];
      double w = 0.;
      if (k != INVALID_IND) w += halfCotanOpposite(pi, pj, positions[k]);
      if (l != INVALID_IND) w += halfCotanOpposite(pj, pi, positions[l]);
      edgeWeights[e] = w;
    }
  }
}

} // namespace surface
} // namespace geometrycentral
