// de Goes et al. 2020 polygon operators: per-face matrices and their assembly.

#include "operators/polygon_degoes.h"

#include "geometrycentral/surface/polygon_mesh_helpers.h"
#include "operators/polygon_assembly.h"

#include <Eigen/Geometry>

namespace geometrycentral {
namespace surface {

Eigen::MatrixXd polygonGradient(const Eigen::MatrixXd& X, const Eigen::Vector3d& n, double area) {
  const size_t d = X.rows();
  const Eigen::MatrixXd E = polygonDerivativeMatrix(d) * X;
  return (1. / area) * bracket(n) * E.transpose() * polygonAveragingMatrix(d);
}

Eigen::MatrixXd polygonSharp(const Eigen::MatrixXd& X, const Eigen::Vector3d& n, double area) {
  const size_t d = X.rows();
  const Eigen::MatrixXd midpoints = polygonAveragingMatrix(d) * X;
  const Eigen::RowVector3d centroid = X.colwise().mean();
  return (1. / area) * bracket(n) * (midpoints.rowwise() - centroid).transpose();
}

Eigen::MatrixXd polygonFlat(const Eigen::MatrixXd& X, const Eigen::Vector3d& n) {
  const Eigen::MatrixXd E = polygonDerivativeMatrix(X.rows()) * X;
  return E * (Eigen::Matrix3d::Identity() - n * n.transpose());
}

Eigen::MatrixXd polygonInnerProduct(const Eigen::MatrixXd& X, const Eigen::Vector3d& n, double area, double lambda) {
  const Eigen::MatrixXd U = polygonSharp(X, n, area);
  const Eigen::MatrixXd P = Eigen::MatrixXd::Identity(X.rows(), X.rows()) - polygonFlat(X, n) * U;
  return area * U.transpose() * U + lambda * P.transpose() * P;
}

Eigen::MatrixXd polygonLocalLaplacian(const Eigen::MatrixXd& X, const Eigen::Vector3d& n, double area, double lambda) {
  const Eigen::MatrixXd D = polygonDerivativeMatrix(X.rows());
  return D.transpose() * polygonInnerProduct(X, n, area, lambda) * D;
}

Eigen::Matrix<double, 3, 2> vertexBasisInFacePlane(const Eigen::Vector3d& faceNormal, const Eigen::Vector3d& vertexNormal,
                                                   const std::array<Vector3, 2>& vertexBasis) {
  Eigen::Matrix<double, 3, 2> T;
  T.col(0) = toEigen(vertexBasis[0]);
  T.col(1) = toEigen(vertexBasis[1]);

  const double c = vertexNormal.dot(faceNormal);
  Eigen::Matrix3d Q;
  if (std::abs(c + 1.) < 1e-5) {
    Q = -Eigen::Matrix3d::Identity();
  } else {
    const Eigen::Matrix3d A = bracket(vertexNormal.cross(faceNormal));
    Q = Eigen::Matrix3d::Identity() + A + (1. / (1. + c)) * A * A;
  }
  const Eigen::Matrix3d toFacePlane = Eigen::Matrix3d::Identity() - faceNormal * faceNormal.transpose();
  return toFacePlane * Q * T;
}

namespace {

// The connection Laplacian writes each d×d block entry and its conjugate transpose.
size_t twiceSquareOfDegree(size_t degree) { return 2 * degree * degree; }

} // namespace

Eigen::SparseMatrix<double> assemblePolygonLaplacian(const MeshView& m, const Vector3* positions,
                                                     const Vector3* faceNormals, const double* faceAreas,
                                                     double lambda) {
  return assemblePerFace<double>(
      m, positions, m.nVertices, m.nVertices, squareOfDegree,
      [&](size_t f, const PolygonFace& face, Eigen::Triplet<double>* out) {
        writeBlock(out, face.vertices, face.vertices,
                   polygonLocalLaplacian(face.X, toEigen(faceNormals[f]), faceAreas[f], lambda));
      });
}

Eigen::SparseMatrix<double> assemblePolygonGradient(const MeshView& m, const Vector3* positions,
                                                    const Vector3* faceNormals, const double* faceAreas) {
  return assemblePerFace<double>(m, positions, 3 * m.nFaces, m.nVertices, threeTimesDegree,
                                 [&](size_t f, const PolygonFace& face, Eigen::Triplet<double>* out) {
                                   const std::vector<size_t> rows = {3 * f, 3 * f + 1, 3 * f + 2};
                                   writeBlock(out, rows, face.vertices,
                                              polygonGradient(face.X, toEigen(faceNormals[f]), faceAreas[f]));
                                 });
}

Eigen::SparseMatrix<double> assemblePolygonDivergence(const MeshView& m, const Vector3* positions,
                                                      const Vector3* faceNormals, const double* faceAreas) {
  return assemblePerFace<double>(
      m, positions, m.nVertices, 3 * m.nFaces, threeTimesDegree,
      [&](size_t f, const PolygonFace& face, Eigen::Triplet<double>* out) {
        const std::vector<size_t> cols = {3 * f, 3 * f + 1, 3 * f + 2};
        Eigen::MatrixXd G = polygonGradient(face.X, toEigen(faceNormals[f]), faceAreas[f]);
        writeBlock(out, face.vertices, cols, Eigen::MatrixXd(faceAreas[f] * G.transpose()));
      });
}

Eigen::SparseMatrix<double> assemblePolygonInnerProduct(const MeshView& m, const Vector3* positions,
                                                        const Vector3* faceNormals, const double* faceAreas,
                                                        double lambda) {
  return assemblePerFace<double>(
      m, positions, m.nHalfedges, m.nHalfedges, squareOfDegree,
      [&](size_t f, const PolygonFace& face, Eigen::Triplet<double>* out) {
        writeBlock(out, face.halfedges, face.halfedges,
                   polygonInnerProduct(face.X, toEigen(faceNormals[f]), faceAreas[f], lambda));
      });
}

void computeAreaWeightedVertexNormals(const MeshView& m, const Vector3* faceNormals, const double* faceAreas,
                                      Vector3* vertexNormals) {
  // A serial scatter over the faces' corners: O(H) additions, cheaper than building adjacency.
  for (size_t v = 0; v < m.nVertices; v++) vertexNormals[v] = Vector3::zero();
  for (size_t f = 0; f < m.nFaces; f++) {
    size_t h = m.fHalfedge[f];
    do {
      vertexNormals[m.heVertex[h]] += faceAreas[f] * faceNormals[f];
      h = m.heNext[h];
    } while (h != m.fHalfedge[f]);
  }
  for (size_t v = 0; v < m.nVertices; v++) vertexNormals[v] = unit(vertexNormals[v]);
}

// With the face frame T_f (3×2), the reference builds G̃ = ((T_fᵀ G_f) ⊗ I₂) R_f and
// P̃ = ((P_f D_f) ⊗ I₂) R_f, R_f = blockdiag_i(T_fᵀ S_i), and L̃ = A G̃ᵀG̃ + λ P̃ᵀP̃. Since G_f's
// columns lie in the face plane, T_f T_fᵀ G_f = G_f, and U_f D_f = −G_f, so
// L̃ = R_fᵀ ((D_fᵀ M_f D_f) ⊗ I₂) R_f, whose block (i, j) is L_f(i, j) · S_iᵀ T_f T_fᵀ S_j
// = L_f(i, j) · S_iᵀ S_j: the face frame drops out, so polygons need no face tangent basis.
Eigen::SparseMatrix<std::complex<double>>
assemblePolygonConnectionLaplacian(const MeshView& m, const Vector3* positions, const Vector3* faceNormals,
                                   const double* faceAreas, double lambda, const Vector3* vertexNormals,
                                   const std::array<Vector3, 2>* vertexBases) {
  using Complex = std::complex<double>;
  return assemblePerFace<Complex>(
      m, positions, m.nVertices, m.nVertices, twiceSquareOfDegree,
      [&](size_t f, const PolygonFace& face, Eigen::Triplet<Complex>* out) {
        const size_t d = face.degree();
        const Eigen::Vector3d n = toEigen(faceNormals[f]);
        const Eigen::MatrixXd L = polygonLocalLaplacian(face.X, n, faceAreas[f], lambda);
        std::vector<Eigen::Matrix<double, 3, 2>> S(d);
        for (size_t i = 0; i < d; i++) {
          size_t v = face.vertices[i];
          S[i] = vertexBasisInFacePlane(n, toEigen(vertexNormals[v]), vertexBases[v]);
        }
        for (size_t j = 0; j < d; j++) {
          for (size_t i = 0; i < d; i++) {
            Complex z = L(i, j) * Complex(S[i].col(0).dot(S[j].col(0)), S[i].col(1).dot(S[j].col(0)));
            *out++ = Eigen::Triplet<Complex>(face.vertices[i], face.vertices[j], 0.5 * z);
            *out++ = Eigen::Triplet<Complex>(face.vertices[j], face.vertices[i], 0.5 * std::conj(z));
          }
        }
      });
}

} // namespace surface
} // namespace geometrycentral
