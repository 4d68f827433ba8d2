#pragma once
// Surfaces and matrix checks shared by the polygon-operator tests (tests/polygon_*_test.cpp).

#include "operators_test_helpers.h"
#include "test_support.h"

#include <Eigen/Dense>
#include <Eigen/SparseCore>

#include <cmath>
#include <complex>
#include <map>
#include <tuple>
#include <vector>

namespace meshq_test {

// A reproducible offset in [−1, 1] for index i (no global random state).
inline double jitter(size_t i) {
  double s = std::sin(12.9898 * double(i + 1)) * 43758.5453;
  return 2. * (s - std::floor(s)) - 1.;
}

// planarQuadGrid(n, n) with every interior vertex moved by up to `amount` cell widths in x and y.
inline TestMesh jitteredQuadGrid(int n, double amount) {
  TestMesh m = planarQuadGrid(n, n);
  for (int j = 1; j < n; j++) {
    for (int i = 1; i < n; i++) {
      size_t v = size_t(j * (n + 1) + i);
      m.positions[v].x += amount * jitter(2 * v) / n;
      m.positions[v].y += amount * jitter(2 * v + 1) / n;
    }
  }
  return m;
}

// A planar (z = 0) n×n grid over [0,1]² mixing triangles, quads, pentagons and hexagons: interior
// vertices are jittered, every third horizontal interior edge gets an extra (jittered) vertex that
// both cells beside it share, and every fourth cell is cut into two triangles when it has 4 corners.
inline TestMesh mixedPlanarMesh(int n) {
  TestMesh m = jitteredQuadGrid(n, 0.2);
  auto id = [&](int i, int j) { return size_t(j * (n + 1) + i); };
  // extra[(i, j)]: the vertex inserted on the horizontal edge from (i, j) to (i + 1, j).
  std::map<std::pair<int, int>, size_t> extra;
  for (int j = 1; j < n; j++) {
    for (int i = 0; i < n; i++) {
      if ((i + 2 * j) % 3 != 0) continue;
      Vector3 a = m.positions[id(i, j)], b = m.positions[id(i + 1, j)];
      Vector3 mid = 0.5 * (a + b);
      mid.y += 0.15 * jitter(extra.size() + 1000) / n;
      extra[{i, j}] = m.positions.size();
      m.positions.push_back(mid);
    }
  }
  m.polygons.clear();
  for (int j = 0; j < n; j++) {
    for (int i = 0; i < n; i++) {
      std::vector<size_t> poly = {id(i, j)};
      if (extra.count({i, j})) poly.push_back(extra[{i, j}]);
      poly.push_back(id(i + 1, j));
      poly.push_back(id(i + 1, j + 1));
      if (extra.count({i, j + 1})) poly.push_back(extra[{i, j + 1}]);
      poly.push_back(id(i, j + 1));
      if (poly.size() == 4 && (i + j) % 4 == 0) {
        m.polygons.push_back({poly[0], poly[1], poly[2]});
        m.polygons.push_back({poly[0], poly[2], poly[3]});
      } else {
        m.polygons.push_back(poly);
      }
    }
  }
  return m;
}

// The cube [−1,1]³ with each face cut into n×n quads, projected onto the sphere of the given radius.
inline TestMesh quadSphere(int n, double radius = 1.) {
  TestMesh m;
  std::map<std::tuple<int, int, int>, size_t> index; // lattice point in [0, n]³ -> vertex
  auto vertex = [&](int a, int b, int c) {
    auto key = std::make_tuple(a, b, c);
    auto it = index.find(key);
    if (it != index.end()) return it->second;
    Vector3 p{2. * a / n - 1., 2. * b / n - 1., 2. * c / n - 1.};
    m.positions.push_back(radius * geometrycentral::unit(p));
    return index[key] = m.positions.size() - 1;
  };
  // Each face: fixed axis k at level 0 or n; (u, v) the other two axes, ordered so u × v points out.
  for (int k = 0; k < 3; k++) {
    for (int side = 0; side < 2; side++) {
      int u = (k + 1) % 3, v = (k + 2) % 3;
      if (side == 0) std::swap(u, v);
      for (int i = 0; i < n; i++) {
        for (int j = 0; j < n; j++) {
          auto corner = [&](int di, int dj) {
            int c[3];
            c[k] = side == 0 ? 0 : n;
            c[u] = i + di;
            c[v] = j + dj;
            return vertex(c[0], c[1], c[2]);
          };
          m.polygons.push_back({corner(0, 0), corner(1, 0), corner(1, 1), corner(0, 1)});
        }
      }
    }
  }
  return m;
}

// A closed "house": a unit cube whose top is a gable roof. Two pentagons (front and back walls),
// four quads (side walls, roof halves) and two triangles (the floor, cut in two).
inline TestMesh gableHouse() {
  TestMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1},
                 {1, 1, 1}, {0, 1, 1}, {0.5, 0, 1.6}, {0.5, 1, 1.6}};
  m.polygons = {{0, 2, 1}, {0, 3, 2},       // floor (facing −z)
                {0, 1, 5, 8, 4},            // front wall (y = 0)
                {2, 3, 7, 9, 6},            // back wall (y = 1)
                {1, 2, 6, 5}, {3, 0, 4, 7}, // side walls
                {5, 6, 9, 8}, {4, 8, 9, 7}};
  return m;
}

// Closed and open triangle meshes, and meshes with non-triangular faces (closed, open, genus 1).
inline std::vector<TestMesh> triangleTestMeshes() {
  return {icosphere(2), torus(3., 1., 12, 8), planarGrid(5, 4), cylinder(1., 2., 10, 4), tetrahedron()};
}
inline std::vector<TestMesh> polygonTestMeshes() {
  return {quadSphere(3), gableHouse(), mixedPlanarMesh(5), torus(3., 1., 10, 6, false), cubeQuads()};
}

// The vertex values of one position coordinate (0 = x, 1 = y, 2 = z).
inline Eigen::VectorXd coordinate(const VertexPositionGeometry& g, int axis) {
  Eigen::VectorXd u(g.mesh.nVertices());
  for (size_t v = 0; v < g.mesh.nVertices(); v++) u[v] = g.vertexPositions[v][axis];
  return u;
}

// ---- Matrix helpers (beyond operators_test_helpers.h).
// Eigenvalues (ascending) of the generalised problem L u = λ M u for a diagonal mass M.
template <typename S>
Eigen::VectorXd eigenvaluesWithLumpedMass(const Eigen::SparseMatrix<S>& L, const Eigen::SparseMatrix<double>& M) {
  Eigen::VectorXd s = Eigen::VectorXd(M.diagonal()).cwiseSqrt().cwiseInverse();
  Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic> A = s.asDiagonal() * dense(L) * s.asDiagonal();
  return Eigen::SelfAdjointEigenSolver<decltype(A)>(A, Eigen::EigenvaluesOnly).eigenvalues();
}

} // namespace meshq_test
