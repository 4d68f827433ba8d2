// V×V operators assembled on the vertex–edge pattern (see vertex_operators.h).

#include "operators/vertex_operators.h"

#include "operators/coupling_pattern.h"
#include "operators/edge_walks.h"

#include <vector>

namespace geometrycentral {
namespace surface {

namespace {
// One coupling per edge, between the tail and the tip of e.halfedge() (side 0 = tail).
CouplingPattern vertexEdgePattern(const MeshView& m) {
  std::vector<size_t> ends(2 * m.nEdges);
#pragma omp parallel for schedule(static)
  for (size_t e = 0; e < m.nEdges; e++) {
    size_t h = m.edgeHalfedge(e);
    ends[2 * e] = m.tail(h);
    ends[2 * e + 1] = m.tip(h);
  }
  return CouplingPattern(m.nVertices, ends);
}
} // namespace

Eigen::SparseMatrix<double> assembleCotanLaplacian(const MeshView& m, const double* edgeCotanWeights) {
  return vertexEdgePattern(m).assemble<double>([&](size_t e, int) {
    double w = edgeCotanWeights[e];
    return CouplingContribution<double>{w, -w};
  });
}

Eigen::SparseMatrix<double> assembleVertexGalerkinMassMatrix(const MeshView& m, const double* faceAreas) {
  std::vector<double> edgeAreas = edgeFaceAreaSums(m, faceAreas);
  return vertexEdgePattern(m).assemble<double>([&](size_t e, int) {
    double mass = edgeAreas[e] / 12.;
    return CouplingContribution<double>{mass, mass};
  });
}

Eigen::SparseMatrix<std::complex<double>> assembleVertexConnectionLaplacian(const MeshView& m,
                                                                          const double* edgeCotanWeights,
                                                                          const Vector2* transportAlong) {
  using Complex = std::complex<double>;
  return vertexEdgePattern(m).assemble<Complex>([&](size_t e, int side) {
    double w = edgeCotanWeights[e];
    Vector2 r = transportAlong[m.edgeHalfedge(e)];
    // side 0: column tail, row tip, entry −w·r_{tail→tip}; side 1: the conjugate.
    Complex tailToTip(r.x, r.y);
    return CouplingContribution<Complex>{Complex(w), -w * (side == 0 ? tailToTip : std::conj(tailToTip))};
  });
}

} // namespace surface
} // namespace geometrycentral
