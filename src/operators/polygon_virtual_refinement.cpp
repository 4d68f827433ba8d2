// Bunge et al. 2020 virtual refinement: the virtual vertex, the per-face fan matrices (fixed-size for
// triangles and quads) and their assembly.

#include "operators/polygon_virtual_refinement.h"

#include "geometrycentral/surface/polygon_mesh_helpers.h"
#include "operators/polygon_face_blocks.h"

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <Eigen/SVD>

namespace geometrycentral {
namespace surface {

namespace {

// Least-norm least-squares solution of M y = rhs for a 3×3 M; singular values below 1e-12 × the
// largest count as zero, so a polygon that is planar (or collinear) up to rounding is treated as
// exactly planar (collinear).
Eigen::Vector3d leastNormSolution(const Eigen::Matrix3d& M, const Eigen::Vector3d& rhs) {
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
  svd.setThreshold(1e-12);
  return svd.solve(rhs);
}

} // namespace

// Writing q_i = p_i − c (c the corner average) and x = c + y, the fan's squared areas sum to
// ¼ Σ_i |d_i × (y − q_i)|² with d_i = q_{i+1} − q_i, whose minimisers solve the 3×3 normal equations
// Σ_i (|d_i|² I − d_i d_iᵀ)(y − q_i) = 0. Affine weights w = 1/d + z express x when Qᵀ z = y (Q has
// rows q_i); the least-norm such z is orthogonal to 1 (so Σ w_i = 1) and gives the least-norm w.
// For a triangle the three fan area vectors ½ d_i × (x − q_i) always sum to the triangle's area
// vector, so their squared norms sum to a minimum when they are equal: at the centroid, whose
// barycentric coordinates are 1/3 each (a collinear triangle gets the same from the least-norm
// solution below), so triangles skip the solves.
Eigen::VectorXd simplePolygonVirtualVertex(const Eigen::MatrixXd& poly) {
  const Eigen::Index d = poly.rows();
  if (d == 3) return Eigen::VectorXd::Constant(3, 1. / 3.);
  // Centre through corner 0, so that the rows of Q sum to zero to full relative precision even far
  // from the origin (a column of Q along 1 would leak into z and break Σ w = 1).
  const Eigen::MatrixXd relative = poly.rowwise() - poly.row(0);
  const Eigen::MatrixXd Q = relative.rowwise() - relative.colwise().mean();

  Eigen::Matrix3d normalMatrix = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  for (Eigen::Index i = 0; i < d; i++) {
    Eigen::Vector3d side = (Q.row((i + 1) % d) - Q.row(i)).transpose();
    Eigen::Matrix3d C = side.squaredNorm() * Eigen::Matrix3d::Identity() - side * side.transpose();
    normalMatrix += C;
    rhs += C * Q.row(i).transpose();
  }
  const Eigen::Vector3d y = leastNormSolution(normalMatrix, rhs);
  // Q = H [R; 0] (Householder QR, R 3×3), so Qᵀ z = Rᵀ r with r = the first three entries of Hᵀ z:
  // the least-norm z is H [r; 0] with r the least-norm solution of Rᵀ r = y.
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(Q);
  const Eigen::Matrix3d R = qr.matrixQR().topRows<3>().triangularView<Eigen::Upper>();
  Eigen::VectorXd r = Eigen::VectorXd::Zero(d);
  r.head<3>() = leastNormSolution(R.transpose(), y);
  return Eigen::VectorXd::Constant(d, 1. / double(d)) + qr.householderQ() * r;
}

namespace {

template <int D>
constexpr int withVirtualVertex = D == Eigen::Dynamic ? Eigen::Dynamic : D + 1;

// The weights of face f, corner by corner; a triangle's are 1/3 (simplePolygonVirtualVertex), read from nowhere.
template <int D>
CornerVector<D> faceWeights(const PolygonCorners& corners, const double* weights, size_t f, Eigen::Index d) {
  if constexpr (D == 3) {
    return CornerVector<3>::Constant(1. / 3.);
  } else {
    CornerVector<D> w(d);
    const uint32_t* side = corners.halfedges(f);
    for (Eigen::Index i = 0; i < d; i++) w[i] = weights[side[i]];
    return w;
  }
}

// Pᵀ F P with P = [I_d; wᵀ] (see polygon_virtual_refinement.h); node d of F is the virtual vertex.
template <int D>
SquareMatrix<D> prolongate(const SquareMatrix<withVirtualVertex<D>>& F, const CornerVector<D>& w) {
  const Eigen::Index d = w.size();
  SquareMatrix<D> S(d, d);
  for (Eigen::Index b = 0; b < d; b++) {
    for (Eigen::Index a = 0; a < d; a++) S(a, b) = F(a, b) + w[a] * F(d, b) + F(a, d) * w[b] + w[a] * w[b] * F(d, d);
  }
  return S;
}

// Calls triangle(node, pos) for each fan triangle (p_i, p_{i+1}, x): node = {i, i+1 mod d, d}.
template <int D, typename TriangleFn>
void forEachFanTriangle(const CornerMatrix<D>& X, const Eigen::Vector3d& x, TriangleFn triangle) {
  const Eigen::Index d = X.rows();
  for (Eigen::Index i = 0; i < d; i++) {
    const Eigen::Index j = i + 1 == d ? 0 : i + 1;
    const Eigen::Index node[3] = {i, j, d};
    const Eigen::Vector3d pos[3] = {X.row(i).transpose(), X.row(j).transpose(), x};
    triangle(node, pos);
  }
}

template <int D>
SquareMatrix<D> fanStiffness(const CornerMatrix<D>& X, const CornerVector<D>& w) {
  const Eigen::Index d = X.rows();
  const Eigen::Vector3d x = X.transpose() * w;
  SquareMatrix<withVirtualVertex<D>> F = SquareMatrix<withVirtualVertex<D>>::Zero(d + 1, d + 1);
  forEachFanTriangle(X, x, [&](const Eigen::Index* node, const Eigen::Vector3d* pos) {
    const double doubleArea = (pos[1] - pos[0]).cross(pos[2] - pos[0]).norm();
    if (doubleArea <= 1e-7) return;
    // Edge (a, b) opposite corner o gets ½cot θ_o = (p_a − p_o)·(p_b − p_o) / (2 · doubleArea).
    for (int o = 0; o < 3; o++) {
      const int a = (o + 1) % 3, b = (o + 2) % 3;
      const double weight = (pos[a] - pos[o]).dot(pos[b] - pos[o]) / (2. * doubleArea);
      F(node[a], node[a]) += weight;
      F(node[b], node[b]) += weight;
      F(node[a], node[b]) -= weight;
      F(node[b], node[a]) -= weight;
    }
  });
  return prolongate<D>(F, w);
}

template <int D>
SquareMatrix<D> fanMass(const CornerMatrix<D>& X, const CornerVector<D>& w) {
  const Eigen::Index d = X.rows();
  const Eigen::Vector3d x = X.transpose() * w;
  SquareMatrix<withVirtualVertex<D>> F = SquareMatrix<withVirtualVertex<D>>::Zero(d + 1, d + 1);
  forEachFanTriangle(X, x, [&](const Eigen::Index* node, const Eigen::Vector3d* pos) {
    const double area = 0.5 * (pos[1] - pos[0]).cross(pos[2] - pos[0]).norm();
    for (int a = 0; a < 3; a++) {
      for (int b = 0; b < 3; b++) F(node[a], node[b]) += (a == b ? area / 6. : area / 12.);
    }
  });
  return prolongate<D>(F, w);
}

} // namespace

// Triangles get 1/3 without looking at their positions.
void computeVirtualVertexWeights(const MeshView& m, const Vector3* positions, double* weights) {
#pragma omp parallel if (m.nFaces >= kMinParallelIterations)
  {
    std::vector<size_t> sides;
MESHQ_OMP_FOR_CHUNKS
    for (long long f = 0; f < static_cast<long long>(m.nFaces); f++) {
      sides.clear();
      size_t h = m.fHalfedge[f];
      do {
        sides.push_back(h);
        h = m.heNext[h];
      } while (h != m.fHalfedge[f]);
      if (sides.size() == 3) {
        for (size_t side : sides) weights[side] = 1. / 3.;
        continue;
      }
      Eigen::MatrixXd poly(sides.size(), 3);
      for (size_t i = 0; i < sides.size(); i++) {
        const Vector3 p = positions[m.heVertex[sides[i]]];
        poly.row(i) << p.x, p.y, p.z;
      }
      const Eigen::VectorXd w = simplePolygonVirtualVertex(poly);
      for (size_t i = 0; i < sides.size(); i++) weights[sides[i]] = w[i];
    }
  }
}

namespace {
// V×V Σ_f fan(X_f, w_f), for fan = fanStiffness or fanMass.
template <typename FanF>
void assembleFanMatrices(const PolygonCorners& corners, const Vector3* positions, const double* weights, FanF fan,
                         Eigen::SparseMatrix<double>& matrix) {
  const FaceBlocks<double> blocks =
      computeFaceBlocks<double>(corners, positions, squareOfDegree, [&](size_t f, const auto& X) {
        return fan(X, faceWeights<rowsOf<decltype(X)>>(corners, weights, f, X.rows()));
      });
  assembleOnFaceVertices(corners, blocks, matrix);
}
} // namespace

void assembleVirtualRefinementLaplacian(const PolygonCorners& corners, const Vector3* positions, const double* weights,
                                        Eigen::SparseMatrix<double>& L) {
  assembleFanMatrices(
      corners, positions, weights, [](const auto& X, const auto& w) { return fanStiffness(X, w); }, L);
}

void assembleVirtualRefinementGalerkinMass(const PolygonCorners& corners, const Vector3* positions, const double* weights,
                                           Eigen::SparseMatrix<double>& M) {
  assembleFanMatrices(
      corners, positions, weights, [](const auto& X, const auto& w) { return fanMass(X, w); }, M);
}

void assembleVirtualRefinementLumpedMass(const PolygonCorners& corners, const Vector3* positions, const double* weights,
                                         Eigen::SparseMatrix<double>& M) {
  // One row sum per corner, so face f's block starts at its first corner.
  const FaceBlocks<double> rowSums =
      computeFaceBlocks<double>(corners, positions, [](size_t degree) { return degree; }, [&](size_t f, const auto& X) {
        constexpr int D = rowsOf<decltype(X)>;
        return CornerVector<D>(fanMass<D>(X, faceWeights<D>(corners, weights, f, X.rows())).rowwise().sum());
      });
  assembleCornerSumDiagonal(corners, [&](uint32_t c) { return rowSums.values[c]; }, M);
}

} // namespace surface
} // namespace geometrycentral
