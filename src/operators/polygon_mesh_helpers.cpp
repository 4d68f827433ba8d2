// The small dense matrices shared by the polygon operators (polygon_mesh_helpers.h).

#include "geometrycentral/surface/polygon_mesh_helpers.h"

#include "geometrycentral/surface/surface_mesh.h"

namespace geometrycentral {
namespace surface {

Eigen::MatrixXd polygonAveragingMatrix(const Face& f) {
  const size_t degree = f.degree();
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(degree, degree);
  for (size_t i = 0; i < degree; i++) {
    A(i, i) = 0.5;
    A(i, (i + 1) % degree) = 0.5;
  }
  return A;
}

Eigen::MatrixXd polygonDerivativeMatrix(const Face& f) {
  const size_t degree = f.degree();
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(degree, degree);
  for (size_t i = 0; i < degree; i++) {
    D(i, i) = -1.;
    D(i, (i + 1) % degree) = 1.;
  }
  return D;
}

Eigen::Matrix3d bracket(const Eigen::Vector3d& n) {
  Eigen::Matrix3d B;
  B << 0., -n.z(), n.y(), //
      n.z(), 0., -n.x(),  //
      -n.y(), n.x(), 0.;
  return B;
}

Eigen::Vector3d project(const Eigen::Vector3d& u, const Eigen::Vector3d& n) { return u - (u.dot(n) / n.squaredNorm()) * n; }

Eigen::MatrixXd kroneckerWithI2(const Eigen::MatrixXd& M) {
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(2 * M.rows(), 2 * M.cols());
  for (Eigen::Index i = 0; i < M.rows(); i++) {
    for (Eigen::Index j = 0; j < M.cols(); j++) {
      K(2 * i, 2 * j) = M(i, j);
      K(2 * i + 1, 2 * j + 1) = M(i, j);
    }
  }
  return K;
}

} // namespace surface
} // namespace geometrycentral
