// Crouzeix–Raviart operators (see crouzeix_raviart_operators.h).

#include "operators/crouzeix_raviart_operators.h"

#include "operators/coupling_pattern.h"
#include "operators/diagonal_matrices.h"
#include "operators/edge_walks.h"

#include <utility>

namespace geometrycentral {
namespace surface {

namespace {
// An E×E matrix with one coupling per interior halfedge h (the corner opposite it), between
// a = e(h.next()) (side 0) and b = e(h.next().next()).
template <typename T, typename ContributionF>
void assembleOnCorners(const MeshView& m, ContributionF contribution, Eigen::SparseMatrix<T>& matrix) {
  auto ends = [&](size_t h) {
    if (!m.isInterior(h)) return std::make_pair(INVALID_IND, INVALID_IND);
    size_t hA = m.heNext[h];
    return std::make_pair(m.edge(hA), m.edge(m.heNext[hA]));
  };
  if (!m.implicitTwin) {
    assembleCoupledMatrix<T>(m.nEdges, m.nHalfedges, ends, contribution, matrix);
    return;
  }
  // Manifold: in the face of each interior halfedge g of edge e, with n1 = g.next() and
  // n2 = n1.next(), e is end a of coupling n2 (other end e(n1)) and end b of coupling n1 (other
  // end e(n2)).
  auto keysOf = [&](size_t e, auto push) {
    for (size_t g : {2 * e, 2 * e + 1}) {
      if (!m.isInterior(g)) continue;
      const size_t n1 = m.heNext[g], n2 = m.heNext[n1];
      push((uint64_t(n1 >> 1) << 32) | (2 * n2));
      push((uint64_t(n2 >> 1) << 32) | (2 * n1 + 1));
    }
  };
  assembleCoupledMatrixByColumn<T>(m.nEdges, m.nHalfedges, keysOf, contribution, matrix);
}
} // namespace

void assembleCrouzeixRaviartLaplacian(const MeshView& m, const double* halfedgeCotanWeights,
                                      Eigen::SparseMatrix<double>& L) {
  auto contribution = [&](size_t h, int) {
    double w = 4. * halfedgeCotanWeights[h];
    return CouplingContribution<double>{w, -w};
  };
  assembleOnCorners<double>(m, contribution, L);
}

void assembleCrouzeixRaviartMassMatrix(const MeshView& m, const double* faceAreas, Eigen::SparseMatrix<double>& M) {
  diagonalMatrixFrom(
      m.nEdges, [&](size_t e) { return edgeFaceAreaSum(m, faceAreas, e) / 3.; }, M);
}

void assembleCrouzeixRaviartConnectionLaplacian(const MeshView& m, const double* halfedgeCotanWeights,
                                                const double* edgeLengths, const double* faceAreas,
                                                Eigen::SparseMatrix<std::complex<double>>& L) {
  using Complex = std::complex<double>;
  // −w·ρ·s for the corner opposite h: the entry (a, b); the entry (b, a) is its conjugate.
  auto rowAColumnB = [&](size_t h) {
    size_t hA = m.heNext[h], hB = m.heNext[hA];
    double lOpposite = edgeLengths[m.edge(h)], lA = edgeLengths[m.edge(hA)], lB = edgeLengths[m.edge(hB)];
    double cosTheta = (lA * lA + lB * lB - lOpposite * lOpposite) / (2. * lA * lB);
    double sinTheta = 2. * faceAreas[m.heFace[h]] / (lA * lB);
    double s = halfedgeOrientation(m, hA) == halfedgeOrientation(m, hB) ? 1. : -1.;
    return -4. * halfedgeCotanWeights[h] * s * Complex(-cosTheta, sinTheta);
  };
  auto contribution = [&](size_t h, int side) {
    Complex entry = rowAColumnB(h);
    return CouplingContribution<Complex>{Complex(4. * halfedgeCotanWeights[h]), side == 1 ? entry : std::conj(entry)};
  };
  assembleOnCorners<Complex>(m, contribution, L);
}

} // namespace surface
} // namespace geometrycentral
