#pragma once
// Helpers for the operator tests (tests/operators_*_test.cpp): dense views of sparse matrices,
// structural comparisons, spectra, and the flat-torus and parallel-field constructions.

#include "test_support.h"

#include "geometrycentral/surface/edge_length_geometry.h"
#include "geometrycentral/surface/manifold_surface_mesh.h"
#include "geometrycentral/surface/vertex_position_geometry.h"

#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <memory>
#include <vector>

namespace meshq_test {

using Complex = std::complex<double>;
using RealSparse = Eigen::SparseMatrix<double>;
using ComplexSparse = Eigen::SparseMatrix<Complex>;

template <typename T>
Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> dense(const Eigen::SparseMatrix<T>& m) {
  return Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>(m);
}

// Largest |stored entry| (NaN entries ignored).
template <typename T>
double maxAbsEntry(const Eigen::SparseMatrix<T>& m) {
  double best = 0;
  for (Eigen::Index k = 0; k < m.nonZeros(); k++) {
    double a = std::abs(m.valuePtr()[k]);
    if (a > best) best = a;
  }
  return best;
}

// Same compressed structure (outer and inner arrays) — the sparsity pattern, not the values.
template <typename A, typename B>
::testing::AssertionResult samePattern(const Eigen::SparseMatrix<A>& a, const Eigen::SparseMatrix<B>& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) return ::testing::AssertionFailure() << "sizes differ";
  if (!a.isCompressed() || !b.isCompressed()) return ::testing::AssertionFailure() << "not compressed";
  if (a.nonZeros() != b.nonZeros()) {
    return ::testing::AssertionFailure() << "nnz " << a.nonZeros() << " vs " << b.nonZeros();
  }
  for (Eigen::Index j = 0; j <= a.cols(); j++) {
    if (a.outerIndexPtr()[j] != b.outerIndexPtr()[j])
      return ::testing::AssertionFailure() << "column " << j << " differs";
  }
  for (Eigen::Index k = 0; k < a.nonZeros(); k++) {
    if (a.innerIndexPtr()[k] != b.innerIndexPtr()[k])
      return ::testing::AssertionFailure() << "entry " << k << " differs";
  }
  return ::testing::AssertionSuccess();
}

// max |a − b| over entries, relative to max |b|.
template <typename T>
double relativeDifference(const Eigen::SparseMatrix<T>& a, const Eigen::SparseMatrix<T>& b) {
  Eigen::SparseMatrix<T> d = a - b;
  double scale = maxAbsEntry(b);
  return maxAbsEntry(d) / (scale > 0 ? scale : 1.);
}

// Every stored entry satisfies m_ij == conj(m_ji) bit for bit.
template <typename T>
::testing::AssertionResult exactlyHermitian(const Eigen::SparseMatrix<T>& m) {
  Eigen::SparseMatrix<T> adjoint = m.adjoint();
  if (!samePattern(m, adjoint)) return ::testing::AssertionFailure() << "pattern is not symmetric";
  for (Eigen::Index k = 0; k < m.nonZeros(); k++) {
    T a = m.valuePtr()[k], b = adjoint.valuePtr()[k];
    if (!(a == b) && !(std::isnan(std::abs(a)) && std::isnan(std::abs(b)))) {
      return ::testing::AssertionFailure() << "entry " << k << ": " << a << " vs " << b;
    }
  }
  return ::testing::AssertionSuccess();
}

// Eigenvalues of a Hermitian (or real symmetric) sparse matrix, ascending (small meshes only).
template <typename T>
Eigen::VectorXd hermitianEigenvalues(const Eigen::SparseMatrix<T>& m) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>> solver(dense(m),
                                                                                         Eigen::EigenvaluesOnly);
  return solver.eigenvalues();
}

// Total area Σ A_f.
inline double totalArea(geometrycentral::surface::IntrinsicGeometryInterface& geometry) {
  geometry.requireFaceAreas();
  double area = 0;
  for (size_t f = 0; f < geometry.mesh.nFaces(); f++) area += geometry.faceAreas[f];
  geometry.unrequireFaceAreas();
  return area;
}

// Sum of every stored entry.
inline double entrySum(const RealSparse& m) {
  return Eigen::Map<const Eigen::VectorXd>(m.valuePtr(), m.nonZeros()).sum();
}

// Runs body(mesh, geometry) on a generated surface loaded as a general and as a manifold mesh.
template <typename BodyF>
void forBothModes(const TestMesh& surface, BodyF body) {
  {
    SCOPED_TRACE("general mesh");
    auto [mesh, geometry] = makeGeneral(surface);
    body(static_cast<SurfaceMesh&>(*mesh), *geometry);
  }
  {
    SCOPED_TRACE("manifold mesh");
    auto [mesh, geometry] = makeManifold(surface);
    body(static_cast<SurfaceMesh&>(*mesh), *geometry);
  }
}

// Flat tori: `copies` disjoint copies of the connectivity of torus(…, nu, nv), with the edge
// lengths of the periodic planar grid where vertex (i, j) sits at (i + shear·j, aspect·j), so every
// vertex angle sum is 2π and every curvature 0.
struct FlatTorus {
  std::unique_ptr<geometrycentral::surface::ManifoldSurfaceMesh> mesh;
  std::unique_ptr<geometrycentral::surface::EdgeLengthGeometry> geometry;
};
inline FlatTorus flatTorus(int nu, int nv, double aspect, double shear, int copies = 1) {
  const long perCopy = long(nu) * nv;
  std::vector<std::vector<size_t>> polygons;
  for (int c = 0; c < copies; c++) {
    for (std::vector<size_t> face : torus(3., 1., nu, nv, true).polygons) {
      for (size_t& v : face) v += c * perCopy;
      polygons.push_back(face);
    }
  }
  // Grid steps between neighbours, wrapped around the periods (vertex index = i·nv + j in a copy).
  auto wrappedStep = [](long d, long period) { return d > 1 ? d - period : (d < -1 ? d + period : d); };
  FlatTorus out;
  out.mesh = std::make_unique<geometrycentral::surface::ManifoldSurfaceMesh>(polygons);
  geometrycentral::surface::EdgeData<double> lengths(*out.mesh);
  for (geometrycentral::surface::Edge e : out.mesh->edges()) {
    long a = long(e.firstVertex().getIndex()) % perCopy, b = long(e.secondVertex().getIndex()) % perCopy;
    long di = wrappedStep(b / nv - a / nv, nu), dj = wrappedStep(b % nv - a % nv, nv);
    lengths[e] = std::hypot(di + shear * dj, aspect * dj);
  }
  out.geometry = std::make_unique<geometrycentral::surface::EdgeLengthGeometry>(*out.mesh, lengths);
  return out;
}

// A unit "parallel" field for a connection Laplacian whose off-diagonal entries are −w·r with r
// the rotation from the column's frame to the row's: x_0 = 1 on each connected component, then
// x_i = r_{j→i} x_j along a breadth-first tree of entries with w ≠ 0, reading r = −L_ij / w_ij.
// `scalar` gives the weights w_ij = −scalar_ij.
inline Eigen::VectorXcd parallelField(const ComplexSparse& connection, const RealSparse& scalar) {
  const Eigen::Index n = connection.rows();
  Eigen::VectorXcd x = Eigen::VectorXcd::Zero(n);
  std::vector<bool> seen(n, false);
  for (Eigen::Index root = 0; root < n; root++) {
    if (seen[root]) continue;
    seen[root] = true;
    x[root] = 1.;
    std::vector<Eigen::Index> queue{root};
    for (size_t q = 0; q < queue.size(); q++) {
      Eigen::Index j = queue[q];
      for (ComplexSparse::InnerIterator it(connection, j); it; ++it) {
        Eigen::Index i = it.row();
        double w = -scalar.coeff(i, j);
        if (seen[i] || i == j || w == 0.) continue;
        seen[i] = true;
        x[i] = (-it.value() / w) * x[j];
        queue.push_back(i);
      }
    }
  }
  return x;
}

} // namespace meshq_test
