// Bunge et al. 2020 virtual refinement: the virtual vertex, the per-face fan matrices and their assembly.

#include "operators/polygon_virtual_refinement.h"

#include "geometrycentral/surface/polygon_mesh_helpers.h"
#include "operators/polygon_assembly.h"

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

// The virtual vertex of relative positions X: Σ w_i X.row(i).
Eigen::RowVector3d virtualVertex(const Eigen::MatrixXd& X, const Eigen::VectorXd& w) { return w.transpose() * X; }

// Calls triangle(i, j, pi, pj) for each fan triangle (p_i, p_{i+1}, x) with j = i+1 mod d; the
// virtual vertex is local node d.
template <typename TriangleFn>
void forEachFanTriangle(const Eigen::MatrixXd& X, TriangleFn triangle) {
  const Eigen::Index d = X.rows();
  for (Eigen::Index i = 0; i < d; i++) {
    Eigen::Index j = (i + 1) % d;
    triangle(i, j, Eigen::Vector3d(X.row(i).transpose()), Eigen::Vector3d(X.row(j).transpose()));
  }
}

// Pᵀ F P with P = [I_d; wᵀ]: F is (d+1)×(d+1) on the corners and the virtual vertex.
Eigen::MatrixXd prolongate(const Eigen::MatrixXd& fan, const Eigen::VectorXd& w) {
  const Eigen::Index d = w.size();
  Eigen::MatrixXd P(d + 1, d);
  P.topRows(d).setIdentity();
  P.row(d) = w.transpose();
  return P.transpose() * fan * P;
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

Eigen::MatrixXd virtualRefinementStiffness(const Eigen::MatrixXd& X, const Eigen::VectorXd& w) {
  const Eigen::Index d = X.rows();
  const Eigen::Vector3d x = virtualVertex(X, w).transpose();
  Eigen::MatrixXd fan = Eigen::MatrixXd::Zero(d + 1, d + 1);
  forEachFanTriangle(X, [&](Eigen::Index i, Eigen::Index j, const Eigen::Vector3d& pi, const Eigen::Vector3d& pj) {
    const double doubleArea = (pj - pi).cross(x - pi).norm();
    if (doubleArea <= 1e-7) return;
    // Edge (a, b) opposite corner o gets ½cot θ_o = (p_a − p_o)·(p_b − p_o) / (2 · doubleArea).
    const Eigen::Index node[3] = {i, j, d};
    const Eigen::Vector3d pos[3] = {pi, pj, x};
    for (int o = 0; o < 3; o++) {
      int a = (o + 1) % 3, b = (o + 2) % 3;
      double weight = (pos[a] - pos[o]).dot(pos[b] - pos[o]) / (2. * doubleArea);
      fan(node[a], node[a]) += weight;
      fan(node[b], node[b]) += weight;
      fan(node[a], node[b]) -= weight;
      fan(node[b], node[a]) -= weight;
    }
  });
  return prolongate(fan, w);
}

Eigen::MatrixXd virtualRefinementMass(const Eigen::MatrixXd& X, const Eigen::VectorXd& w) {
  const Eigen::Index d = X.rows();
  const Eigen::Vector3d x = virtualVertex(X, w).transpose();
  Eigen::MatrixXd fan = Eigen::MatrixXd::Zero(d + 1, d + 1);
  forEachFanTriangle(X, [&](Eigen::Index i, Eigen::Index j, const Eigen::Vector3d& pi, const Eigen::Vector3d& pj) {
    const double area = 0.5 * (pj - pi).cross(x - pi).norm();
    const Eigen::Index node[3] = {i, j, d};
    for (int a = 0; a < 3; a++) {
      for (int b = 0; b < 3; b++) fan(node[a], node[b]) += (a == b ? area / 6. : area / 12.);
    }
  });
  return prolongate(fan, w);
}

namespace {

// The weights of face f, corner by corner.
Eigen::VectorXd faceWeights(const PolygonFace& face, const double* weights) {
  Eigen::VectorXd w(face.degree());
  for (size_t i = 0; i < face.degree(); i++) w[i] = weights[face.halfedges[i]];
  return w;
}

} // namespace

void computeVirtualVertexWeights(const MeshView& m, const Vector3* positions, double* weights) {
#pragma omp parallel if (m.nFaces >= kMinParallelIterations)
  {
    PolygonFace face;
#pragma omp for schedule(static)
    for (long long f = 0; f < static_cast<long long>(m.nFaces); f++) {
      gatherPolygonFace(m, positions, f, face);
      Eigen::VectorXd w = simplePolygonVirtualVertex(face.X);
      for (size_t i = 0; i < face.degree(); i++) weights[face.halfedges[i]] = w[i];
    }
  }
}

Eigen::SparseMatrix<double> assembleVirtualRefinementLaplacian(const MeshView& m, const Vector3* positions,
                                                               const double* weights) {
  return assemblePerFace<double>(m, positions, m.nVertices, m.nVertices, squareOfDegree,
                                 [&](size_t, const PolygonFace& face, Eigen::Triplet<double>* out) {
                                   writeBlock(out, face.vertices, face.vertices,
                                              virtualRefinementStiffness(face.X, faceWeights(face, weights)));
                                 });
}

Eigen::SparseMatrix<double> assembleVirtualRefinementGalerkinMass(const MeshView& m, const Vector3* positions,
                                                                  const double* weights) {
  return assemblePerFace<double>(m, positions, m.nVertices, m.nVertices, squareOfDegree,
                                 [&](size_t, const PolygonFace& face, Eigen::Triplet<double>* out) {
                                   writeBlock(out, face.vertices, face.vertices,
                                              virtualRefinementMass(face.X, faceWeights(face, weights)));
                                 });
}

Eigen::SparseMatrix<double> assembleVirtualRefinementLumpedMass(const MeshView& m, const Vector3* positions,
                                                                const double* weights) {
  return assemblePerFaceDiagonal(m, positions, [&](size_t, const PolygonFace& face, double* out) {
    const Eigen::VectorXd rowSums = virtualRefinementMass(face.X, faceWeights(face, weights)).rowwise().sum();
    for (size_t i = 0; i < face.degree(); i++) out[i] = rowSums[i];
  });
}

} // namespace surface
} // namespace geometrycentral
