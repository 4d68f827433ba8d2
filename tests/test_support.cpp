#include "test_support.h"

#include "geometrycentral/surface/surface_mesh_factories.h"

#include <cmath>
#include <map>
#include <sys/stat.h>

namespace meshq_test {

using geometrycentral::PI;

TestMesh tetrahedron() {
  return {{{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {1, 3, 2}},
          {{-1., -1., -1.}, {1., 1., -1.}, {1., -1., 1.}, {-1., 1., 1.}}};
}

TestMesh cubeQuads() {
  TestMesh m;
  for (int i = 0; i < 8; i++) m.positions.push_back({double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1)});
  // Outward, counter-clockwise seen from outside.
  m.polygons = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  return m;
}

TestMesh octahedron() {
  return {{{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}},
          {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}}};
}

TestMesh icosahedron() {
  const double t = (1. + std::sqrt(5.)) / 2.;
  TestMesh m;
  m.positions = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                 {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for (Vector3& p : m.positions) p = p / p.norm();
  m.polygons = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  return m;
}

TestMesh icosphere(int subdivisions, double radius) {
  TestMesh m = icosahedron();
  for (int level = 0; level < subdivisions; level++) {
    std::map<std::pair<size_t, size_t>, size_t> midpoint;
    auto mid = [&](size_t a, size_t b) {
      auto key = std::make_pair(std::min(a, b), std::max(a, b));
      auto it = midpoint.find(key);
      if (it != midpoint.end()) return it->second;
      Vector3 p = (m.positions[a] + m.positions[b]) / 2.;
      m.positions.push_back(p / p.norm());
      midpoint[key] = m.positions.size() - 1;
      return m.positions.size() - 1;
    };
    std::vector<std::vector<size_t>> faces;
    for (const auto& f : m.polygons) {
      size_t a = f[0], b = f[1], c = f[2];
      size_t ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
      faces.push_back({a, ab, ca});
      faces.push_back({ab, b, bc});
      faces.push_back({ca, bc, c});
      faces.push_back({ab, bc, ca});
    }
    m.polygons = faces;
  }
  for (Vector3& p : m.positions) p = p * radius;
  return m;
}

TestMesh uvSphere(int nLat, int nLon, double radius) {
  TestMesh m;
  m.positions.push_back({0, 0, radius});
  for (int i = 1; i < nLat; i++) {
    double theta = PI * i / nLat;
    for (int j = 0; j < nLon; j++) {
      double phi = 2 * PI * j / nLon;
      m.positions.push_back({radius * std::sin(theta) * std::cos(phi), radius * std::sin(theta) * std::sin(phi),
                             radius * std::cos(theta)});
    }
  }
  m.positions.push_back({0, 0, -radius});
  size_t south = m.positions.size() - 1;
  auto ring = [&](int i, int j) { return size_t(1 + (i - 1) * nLon + ((j % nLon) + nLon) % nLon); };
  for (int j = 0; j < nLon; j++) m.polygons.push_back({0, ring(1, j), ring(1, j + 1)});
  for (int i = 1; i < nLat - 1; i++) {
    for (int j = 0; j < nLon; j++) {
      m.polygons.push_back({ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)});
      m.polygons.push_back({ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)});
    }
  }
  for (int j = 0; j < nLon; j++) m.polygons.push_back({south, ring(nLat - 1, j + 1), ring(nLat - 1, j)});
  return m;
}

TestMesh ellipsoid(int subdivisions, double a, double b, double c) {
  TestMesh m = icosphere(subdivisions, 1.);
  for (Vector3& p : m.positions) p = Vector3{a * p.x, b * p.y, c * p.z};
  return m;
}

TestMesh torus(double R, double r, int nu, int nv, bool triangulate) {
  TestMesh m;
  for (int i = 0; i < nu; i++) {
    double u = 2 * PI * i / nu;
    for (int j = 0; j < nv; j++) {
      double v = 2 * PI * j / nv;
      m.positions.push_back({(R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v)});
    }
  }
  auto id = [&](int i, int j) { return size_t((i % nu) * nv + (j % nv)); };
  for (int i = 0; i < nu; i++) {
    for (int j = 0; j < nv; j++) {
      size_t a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if (triangulate) {
        m.polygons.push_back({a, b, c});
        m.polygons.push_back({a, c, d});
      } else {
        m.polygons.push_back({a, b, c, d});
      }
    }
  }
  return m;
}

TestMesh cylinder(double r, double h, int nTheta, int nZ) {
  TestMesh m;
  for (int k = 0; k <= nZ; k++) {
    for (int j = 0; j < nTheta; j++) {
      double t = 2 * PI * j / nTheta;
      m.positions.push_back({r * std::cos(t), r * std::sin(t), h * k / nZ});
    }
  }
  auto id = [&](int k, int j) { return size_t(k * nTheta + (j % nTheta)); };
  for (int k = 0; k < nZ; k++) {
    for (int j = 0; j < nTheta; j++) {
      m.polygons.push_back({id(k, j), id(k, j + 1), id(k + 1, j + 1)});
      m.polygons.push_back({id(k, j), id(k + 1, j + 1), id(k + 1, j)});
    }
  }
  return m;
}

TestMesh heightField(int nx, int ny, double (*height)(double, double)) {
  TestMesh m;
  for (int j = 0; j <= ny; j++) {
    for (int i = 0; i <= nx; i++) {
      double x = double(i) / nx - 0.5, y = double(j) / ny - 0.5;
      m.positions.push_back({x, y, height ? height(x, y) : 0.});
    }
  }
  auto id = [&](int i, int j) { return size_t(j * (nx + 1) + i); };
  for (int j = 0; j < ny; j++) {
    for (int i = 0; i < nx; i++) {
      m.polygons.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.polygons.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  }
  return m;
}

TestMesh planarGrid(int nx, int ny) {
  TestMesh m = heightField(nx, ny, nullptr);
  for (Vector3& p : m.positions) p = p + Vector3{0.5, 0.5, 0.};
  return m;
}

TestMesh planarQuadGrid(int nx, int ny) {
  TestMesh m;
  for (int j = 0; j <= ny; j++) {
    for (int i = 0; i <= nx; i++) m.positions.push_back({double(i) / nx, double(j) / ny, 0.});
  }
  auto id = [&](int i, int j) { return size_t(j * (nx + 1) + i); };
  for (int j = 0; j < ny; j++) {
    for (int i = 0; i < nx; i++) m.polygons.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  }
  return m;
}

TestMesh annulus(double rInner, double rOuter, int nTheta, int nR) {
  TestMesh m;
  for (int k = 0; k <= nR; k++) {
    double r = rInner + (rOuter - rInner) * k / nR;
    for (int j = 0; j < nTheta; j++) {
      double t = 2 * PI * j / nTheta;
      m.positions.push_back({r * std::cos(t), r * std::sin(t), 0.});
    }
  }
  auto id = [&](int k, int j) { return size_t(k * nTheta + (j % nTheta)); };
  for (int k = 0; k < nR; k++) {
    for (int j = 0; j < nTheta; j++) {
      m.polygons.push_back({id(k, j), id(k + 1, j), id(k + 1, j + 1)});
      m.polygons.push_back({id(k, j), id(k + 1, j + 1), id(k, j + 1)});
    }
  }
  return m;
}

TestMesh mobiusStrip(int nAround, int nAcross) {
  TestMesh m;
  for (int i = 0; i < nAround; i++) {
    double u = 2 * PI * i / nAround;
    for (int k = 0; k <= nAcross; k++) {
      double s = -0.5 + double(k) / nAcross;
      m.positions.push_back({(1 + s * std::cos(u / 2)) * std::cos(u), (1 + s * std::cos(u / 2)) * std::sin(u),
                             s * std::sin(u / 2)});
    }
  }
  auto id = [&](int i, int k) {
    if (i == nAround) return size_t(0 * (nAcross + 1) + (nAcross - k)); // the half twist
    return size_t(i * (nAcross + 1) + k);
  };
  for (int i = 0; i < nAround; i++) {
    for (int k = 0; k < nAcross; k++) {
      m.polygons.push_back({id(i, k), id(i + 1, k), id(i + 1, k + 1)});
      m.polygons.push_back({id(i, k), id(i + 1, k + 1), id(i, k + 1)});
    }
  }
  return m;
}

TestMesh nonManifoldFan(int nFaces) {
  TestMesh m;
  m.positions = {{0, 0, 0}, {0, 0, 1}};
  for (int k = 0; k < nFaces; k++) {
    double t = 2 * PI * k / nFaces;
    m.positions.push_back({std::cos(t), std::sin(t), 0.5});
    m.polygons.push_back({0, 1, size_t(2 + k)});
  }
  return m;
}

TestMesh bowtie() { return {{{0, 1, 2}, {0, 3, 4}}, {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {-1, 0, 0}, {-1, -1, 0}}}; }

TestMesh hourglass() {
  // Two closed pyramids over triangles, apex 0 shared: the apex has two separate fans.
  TestMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 1}, {-0.5, 0.8, 1}, {-0.5, -0.8, 1}, {1, 0, -1}, {-0.5, -0.8, -1}, {-0.5, 0.8, -1}};
  m.polygons = {{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {1, 3, 2}, {0, 4, 5}, {0, 5, 6}, {0, 6, 4}, {4, 6, 5}};
  return m;
}

TestMesh flippedFaceTet() {
  TestMesh m = tetrahedron();
  std::swap(m.polygons[2][1], m.polygons[2][2]);
  return m;
}

TestMesh twoComponents() {
  TestMesh m = tetrahedron();
  m.positions.push_back({5, 0, 0});
  m.positions.push_back({6, 0, 0});
  m.positions.push_back({5, 1, 0});
  m.polygons.push_back({4, 5, 6});
  return m;
}

TestMesh singleTriangle() { return {{{0, 1, 2}}, {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}}; }

std::tuple<std::unique_ptr<SurfaceMesh>, std::unique_ptr<VertexPositionGeometry>> makeGeneral(const TestMesh& m) {
  return geometrycentral::surface::makeSurfaceMeshAndGeometry(m.polygons, m.positions);
}

std::tuple<std::unique_ptr<ManifoldSurfaceMesh>, std::unique_ptr<VertexPositionGeometry>> makeManifold(const TestMesh& m) {
  return geometrycentral::surface::makeManifoldSurfaceMeshAndGeometry(m.polygons, m.positions);
}

bool sharedMeshesAvailable() {
  struct stat info;
  return stat(MESHQ_SHARED_MESH_DIR, &info) == 0 && S_ISDIR(info.st_mode);
}

std::string sharedMeshPath(const std::string& name) { return std::string(MESHQ_SHARED_MESH_DIR) + "/" + name; }

std::string testDataPath(const std::string& relative) { return std::string(MESHQ_TEST_DATA_DIR) + "/" + relative; }

} // namespace meshq_test
