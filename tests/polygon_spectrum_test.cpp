// Convergence of the polygon Laplacians' spectra on a quad-meshed sphere.
//
// On the unit sphere −Δ has eigenvalues l(l+1) with multiplicity 2l+1: 0, 2 (×3), 6 (×5), 12 (×7).
// quadSphere(n) is the cube cut into n×n quads per face and projected to the sphere; the generalised
// problems L u = λ M u (M lumped) should converge to these values as n grows, at second order.

#include "polygon_test_support.h"

#include <gtest/gtest.h>

#include <functional>

using namespace geometrycentral;
using namespace geometrycentral::surface;

namespace meshq_test {
namespace {

// max_k |λ_k − l(l+1)| / l(l+1) over the 15 nonzero eigenvalues with l ≤ 3.
double sphereSpectrumError(const Eigen::VectorXd& lambda) {
  EXPECT_NEAR(lambda[0], 0., 1e-9);
  double error = 0;
  size_t k = 1;
  for (int l = 1; l <= 3; l++) {
    for (int copy = 0; copy < 2 * l + 1; copy++, k++) error = std::max(error, std::fabs(lambda[k] / (l * (l + 1)) - 1.));
  }
  return error;
}

using Operators = std::function<std::pair<RealSparse, RealSparse>(VertexPositionGeometry&)>;

// Errors at n = 4, 8, 16 (V = 98, 386, 1538).
std::vector<double> errorsUnderRefinement(const Operators& operators) {
  std::vector<double> errors;
  for (int n : {4, 8, 16}) {
    auto [mesh, g] = makeManifold(quadSphere(n));
    auto [L, M] = operators(*g);
    errors.push_back(sphereSpectrumError(eigenvaluesWithLumpedMass(L, M)));
  }
  return errors;
}

TEST(PolygonSpectrum, VirtualRefinementLaplacianConvergesOnTheQuadSphere) {
  std::vector<double> errors = errorsUnderRefinement([](VertexPositionGeometry& g) {
    g.requireSimplePolygonLaplacian();
    g.requireSimplePolygonVertexLumpedMassMatrix();
    return std::make_pair(g.simplePolygonLaplacian, g.simplePolygonVertexLumpedMassMatrix);
  });
  // Observed: 0.158, 0.0455, 0.0118 (ratios 0.29, 0.26: order 1.8 then 1.95).
  EXPECT_LT(errors[0], 0.17);
  EXPECT_LT(errors[1], 0.3 * errors[0]);
  EXPECT_LT(errors[2], 0.3 * errors[1]);
}

TEST(PolygonSpectrum, DeGoesLaplacianConvergesOnTheQuadSphere) {
  std::vector<double> errors = errorsUnderRefinement([](VertexPositionGeometry& g) {
    g.requirePolygonLaplacian();
    g.requirePolygonVertexLumpedMassMatrix();
    return std::make_pair(g.polygonLaplacian, g.polygonVertexLumpedMassMatrix);
  });
  // Observed: 0.166, 0.0537, 0.0146 (ratios 0.32, 0.27: order 1.6 then 1.9).
  EXPECT_LT(errors[0], 0.18);
  EXPECT_LT(errors[1], 0.35 * errors[0]);
  EXPECT_LT(errors[2], 0.3 * errors[1]);
}

} // namespace
} // namespace meshq_test
