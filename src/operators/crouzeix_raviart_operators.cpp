// Crouzeix–Raviart operators (see crouzeix_raviart_operators.h).

#include "operators/crouzeix_raviart_operators.h"

#include "operators/coupling_pattern.h"
#include "operators/diagonal_matrices.h"
#include "operators/edge_walks.h"

#include <vector>

namespace geometrycentral {
namespace surface {

namespace {
// One coupling per interior halfedge h (the corner opposite it), between a = e(h.next()) (side 0)
// and b = e(h.next().next()).
CouplingPattern edgesAtCornerPattern(const MeshView& m) {
  std::vector<size_t> ends(2 * m.nHalfedges);
#pragma omp parallel for schedule(static)
  for (size_t h = 0; h < m.nHalfedges; h++) {
    bool interior = m.isInterior(h);
    size_t hA = m.heNext[h];
    ends[2 * h] = interior ? m.edge(hA) : INVALID_IND;
    ends[2 * h + 1] = interior ? m.edge(m.heNext[hA]) : INVALID_IND;
  }
  return CouplingPattern(m.nEdges, ends);
}
} // namespace

Eigen::SparseMatrix<double> assembleCrouzeixRaviartLaplacian(const MeshView& m, const double* halfedgeCotanWeights) {
  return edgesAtCornerPattern(m).assemble<double>([&](size_t h, int) {
    double w = 4. * halfedgeCotanWeights[h];
    return CouplingContribution<double>{w, -w};
  });
}

Eigen::SparseMatrix<double> assembleCrouzeixRaviartMassMatrix(const MeshView& m, const double* faceAreas) {
  std::vector<double> edgeAreas = edgeFaceAreaSums(m, faceAreas);
  return diagonalMatrixFrom(m.nEdges, [&](size_t e) { return edgeAreas[e] / 3.; });
}

Eigen::SparseMatrix<std::complex<double>> assembleCrouzeixRaviartConnectionLaplacian(const MeshView& m,
                                                                                   const double* halfedgeCotanWeights,
                                                                                   const double* edgeLengths,
                                                                                   const double* faceAreas) {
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
  return edgesAtCornerPattern(m).assemble<Complex>([&](size_t h, int side) {
    Complex entry = rowAColumnB(h);
    return CouplingContribution<Complex>{Complex(4. * halfedgeCotanWeights[h]), side == 1 ? entry : std::conj(entry)};
  });
}

} // namespace surface
} // namespace geometrycentral
