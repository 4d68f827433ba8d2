// de Goes et al. 2020 polygon operators: the per-face matrices (fixed-size for triangles and quads)
// and their assembly.

#include "operators/polygon_degoes.h"

#include "geometrycentral/surface/polygon_mesh_helpers.h"
#include "operators/polygon_face_blocks.h"

#include <Eigen/Geometry>

namespace geometrycentral {
namespace surface {

namespace {

Eigen::Index previous(Eigen::Index i, Eigen::Index d) { return i == 0 ? d - 1 : i - 1; }
Eigen::Index following(Eigen::Index i, Eigen::Index d) { return i + 1 == d ? 0 : i + 1; }

// M = A UᵀU + λ PᵀP (see polygon_degoes.h).
template <int D>
SquareMatrix<D> innerProduct(const CornerMatrix<D>& X, const Eigen::Vector3d& n, double area, double lambda) {
  const Eigen::Index d = X.rows();
  const Eigen::RowVector3d centroid = X.colwise().mean();
  CornerMatrix<D> E(d, 3);
  Eigen::Matrix<double, 3, D> U(3, d);
  for (Eigen::Index i = 0; i < d; i++) {
    const Eigen::Index j = following(i, d);
    E.row(i) = X.row(j) - X.row(i);
    const Eigen::RowVector3d midpoint = 0.5 * (X.row(i) + X.row(j));
    U.col(i) = (1. / area) * n.cross((midpoint - centroid).transpose());
  }
  const CornerMatrix<D> V = E - (E * n) * n.transpose();
  const SquareMatrix<D> P = SquareMatrix<D>::Identity(d, d) - V * U;
  return area * U.transpose() * U + lambda * P.transpose() * P;
}

// L = Dᵀ M D: (M D)(i, j) = M(i, j−1) − M(i, j) and L(i, j) = (M D)(i−1, j) − (M D)(i, j); L is
// symmetric, so the lower half is mirrored.
template <int D>
SquareMatrix<D> localLaplacian(const SquareMatrix<D>& M) {
  const Eigen::Index d = M.rows();
  SquareMatrix<D> MD(d, d), L(d, d);
  for (Eigen::Index j = 0; j < d; j++) {
    for (Eigen::Index i = 0; i < d; i++) MD(i, j) = M(i, previous(j, d)) - M(i, j);
  }
  for (Eigen::Index j = 0; j < d; j++) {
    for (Eigen::Index i = 0; i <= j; i++) L(i, j) = L(j, i) = MD(previous(i, d), j) - MD(i, j);
  }
  return L;
}

// Column j of face f's G: (1/2A) n × (p_{j+1} − p_{j−1}).
Vector3 gradientColumn(const PolygonCorners& corners, const Vector3* positions, const Vector3& normal, double area,
                       size_t f, size_t j) {
  const uint32_t* vertex = corners.vertices(f);
  const size_t d = corners.degree(f);
  const Vector3 across = positions[vertex[following(j, d)]] - positions[vertex[previous(j, d)]];
  return (0.5 / area) * cross(normal, across);
}

// S_i (polygon_degoes.h): vertex basis T carried into the plane of the face with normal n_f.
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

} // namespace

void assemblePolygonLaplacian(const PolygonCorners& corners, const Vector3* positions, const Vector3* faceNormals,
                              const double* faceAreas, double lambda, Eigen::SparseMatrix<double>& L) {
  const FaceBlocks<double> blocks =
      computeFaceBlocks<double>(corners, positions, squareOfDegree, [&](size_t f, const auto& X) {
        return localLaplacian(innerProduct(X, toEigen(faceNormals[f]), faceAreas[f], lambda));
      });
  assembleOnFaceVertices(corners, blocks, L);
}

void assemblePolygonGradient(const PolygonCorners& corners, const Vector3* positions, const Vector3* faceNormals,
                             const double* faceAreas, Eigen::SparseMatrix<double>& G) {
  assembleByColumns<double>(
      3 * corners.nFaces, corners.nVertices,
      [&](size_t v, auto emit) {
        for (uint32_t k = corners.vertexStart[v]; k < corners.vertexStart[v + 1]; k++) {
          const uint32_t c = corners.vertexCorners[k];
          const size_t f = corners.face(c);
          const Vector3 g = gradientColumn(corners, positions, faceNormals[f], faceAreas[f], f, corners.slot(c));
          emit(3 * size_t(f), g.x);
          emit(3 * size_t(f) + 1, g.y);
          emit(3 * size_t(f) + 2, g.z);
        }
      },
      G);
}

void assemblePolygonDivergence(const PolygonCorners& corners, const Vector3* positions, const Vector3* faceNormals,
                               const double* faceAreas, Eigen::SparseMatrix<double>& divergence) {
  assembleByColumns<double>(
      corners.nVertices, 3 * corners.nFaces,
      [&](size_t column, auto emit) {
        const size_t f = column / 3, k = column % 3;
        const uint32_t* vertex = corners.vertices(f);
        for (size_t i = 0; i < corners.degree(f); i++) {
          const Vector3 g = gradientColumn(corners, positions, faceNormals[f], faceAreas[f], f, i);
          emit(vertex[i], faceAreas[f] * g[k]);
        }
      },
      divergence);
}

void assemblePolygonInnerProduct(const PolygonCorners& corners, const Vector3* positions, const Vector3* faceNormals,
                                 const double* faceAreas, double lambda, Eigen::SparseMatrix<double>& M) {
  const FaceBlocks<double> blocks =
      computeFaceBlocks<double>(corners, positions, squareOfDegree, [&](size_t f, const auto& X) {
        return innerProduct(X, toEigen(faceNormals[f]), faceAreas[f], lambda);
      });
  assembleOnFaceHalfedges(corners, blocks, M);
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
// Face f's complex block C(i, j) = ½z_ij + ½conj(z_ji) collects both of its entries at (v_i, v_j).
void assemblePolygonConnectionLaplacian(const PolygonCorners& corners, const Vector3* positions, const Vector3* faceNormals,
                                        const double* faceAreas, double lambda, const Vector3* vertexNormals,
                                        const std::array<Vector3, 2>* vertexBases,
                                        Eigen::SparseMatrix<std::complex<double>>& L) {
  using Complex = std::complex<double>;
  const FaceBlocks<Complex> blocks =
      computeFaceBlocks<Complex>(corners, positions, squareOfDegree, [&](size_t f, const auto& X) {
        constexpr int D = rowsOf<decltype(X)>;
        constexpr int twiceD = D == Eigen::Dynamic ? Eigen::Dynamic : 2 * D;
        const Eigen::Index d = X.rows();
        const Eigen::Vector3d n = toEigen(faceNormals[f]);
        const SquareMatrix<D> Lf = localLaplacian(innerProduct(X, n, faceAreas[f], lambda));
        const uint32_t* vertex = corners.vertices(f);
        Eigen::Matrix<double, 3, twiceD> S(3, 2 * d); // columns 2i, 2i + 1: S_i
        for (Eigen::Index i = 0; i < d; i++) {
          S.template middleCols<2>(2 * i) =
              vertexBasisInFacePlane(n, toEigen(vertexNormals[vertex[i]]), vertexBases[vertex[i]]);
        }
        const Eigen::Matrix<double, twiceD, twiceD> gram = S.transpose() * S;
        auto z = [&](Eigen::Index i, Eigen::Index j) { return Lf(i, j) * Complex(gram(2 * i, 2 * j), gram(2 * i + 1, 2 * j)); };
        Eigen::Matrix<Complex, D, D> C(d, d);
        for (Eigen::Index j = 0; j < d; j++) {
          for (Eigen::Index i = 0; i < d; i++) C(i, j) = 0.5 * z(i, j) + 0.5 * std::conj(z(j, i));
        }
        return C;
      });
  assembleOnFaceVertices(corners, blocks, L);
}

} // namespace surface
} // namespace geometrycentral
