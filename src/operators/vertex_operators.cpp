// V×V operators assembled on the vertex–edge pattern (see vertex_operators.h).

#include "operators/vertex_operators.h"

#include "operators/coupling_pattern.h"
#include "operators/edge_walks.h"

#include <utility>

namespace geometrycentral {
namespace surface {

namespace {
// A V×V matrix with one coupling per edge, between the tail (side 0) and the tip of e.halfedge().
template <typename T, typename ContributionF>
void assembleOnEdges(const MeshView& m, ContributionF contribution, Eigen::SparseMatrix<T>& matrix) {
  auto ends = [&](size_t e) {
    size_t h = m.edgeHalfedge(e);
    return std::make_pair(m.tail(h), m.tip(h));
  };
  assembleCoupledMatrix<T>(m.nVertices, m.nEdges, ends, contribution, matrix);
}
} // namespace

void assembleCotanLaplacian(const MeshView& m, const double* edgeCotanWeights, Eigen::SparseMatrix<double>& L) {
  auto contribution = [&](size_t e, int) {
    double w = edgeCotanWeights[e];
    return CouplingContribution<double>{w, -w};
  };
  assembleOnEdges<double>(m, contribution, L);
}

void assembleVertexGalerkinMassMatrix(const MeshView& m, const double* faceAreas, Eigen::SparseMatrix<double>& M) {
  auto contribution = [&](size_t e, int) {
    double mass = edgeFaceAreaSum(m, faceAreas, e) / 12.;
    return CouplingContribution<double>{mass, mass};
  };
  assembleOnEdges<double>(m, contribution, M);
}

void assembleVertexConnectionLaplacian(const MeshView& m, const double* edgeCotanWeights, const Vector2* transportAlong,
                                       Eigen::SparseMatrix<std::complex<double>>& L) {
  using Complex = std::complex<double>;
  auto contribution = [&](size_t e, int side) {
    double w = edgeCotanWeights[e];
    Vector2 r = transportAlong[m.edgeHalfedge(e)];
    // side 0: column tail, row tip, entry −w·r_{tail→tip}; side 1: the conjugate.
    Complex tailToTip(r.x, r.y);
    return CouplingContribution<Complex>{Complex(w), -w * (side == 0 ? tailToTip : std::conj(tailToTip))};
  };
  assembleOnEdges<Complex>(m, contribution, L);
}

} // namespace surface
} // namespace geometrycentral
