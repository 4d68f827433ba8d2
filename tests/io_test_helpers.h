#pragma once
// Helpers shared by the tests/io_*_test.cpp files.

#include "geometrycentral/surface/simple_polygon_mesh.h"

#include "../src/io/mesh_formats.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <unistd.h>
#include <string>
#include <vector>

namespace meshq_io_test {

using geometrycentral::Vector2;
using geometrycentral::Vector3;
using geometrycentral::surface::SimplePolygonMesh;
namespace io = geometrycentral::surface::io;

// Parses `content` as `type`, naming it `source` in messages.
inline SimplePolygonMesh parse(const std::string& content, const std::string& type,
                               const std::string& source = "test-input") {
  SimplePolygonMesh mesh;
  io::readMesh(content.data(), content.size(), type, source, mesh);
  return mesh;
}

// The message of the runtime_error that parsing throws, or "" (and a test failure) if none.
inline std::string parseError(const std::string& content, const std::string& type,
                              const std::string& source = "test-input") {
  try {
    parse(content, type, source);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for " << type << " input of " << content.size() << " bytes";
  return "";
}

inline std::string writeToString(const SimplePolygonMesh& mesh, const std::string& type) {
  std::ostringstream out;
  io::writeMesh(mesh, out, type);
  return out.str();
}

// Bitwise equality of doubles (so -0 != 0 and every bit must survive a round trip).
inline bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

inline void expectSameMesh(const SimplePolygonMesh& expected, const SimplePolygonMesh& actual) {
  ASSERT_EQ(expected.nVertices(), actual.nVertices());
  ASSERT_EQ(expected.nFaces(), actual.nFaces());
  for (size_t v = 0; v < expected.nVertices(); v++) {
    for (int k = 0; k < 3; k++) {
      ASSERT_TRUE(sameBits(expected.vertexCoordinates[v][k], actual.vertexCoordinates[v][k]))
          << "vertex " << v << " component " << k << ": " << expected.vertexCoordinates[v][k] << " vs "
          << actual.vertexCoordinates[v][k];
    }
  }
  EXPECT_EQ(expected.polygons, actual.polygons);
}

// Same face structure and the same position at every corner (vertex numbering may differ).
inline void expectSameCornerPositions(const SimplePolygonMesh& expected, const SimplePolygonMesh& actual) {
  ASSERT_EQ(expected.nVertices(), actual.nVertices());
  ASSERT_EQ(expected.nFaces(), actual.nFaces());
  for (size_t f = 0; f < expected.nFaces(); f++) {
    ASSERT_EQ(expected.polygons[f].size(), actual.polygons[f].size());
    for (size_t c = 0; c < expected.polygons[f].size(); c++) {
      Vector3 a = expected.vertexCoordinates[expected.polygons[f][c]];
      Vector3 b = actual.vertexCoordinates[actual.polygons[f][c]];
      ASSERT_TRUE(sameBits(a.x, b.x) && sameBits(a.y, b.y) && sameBits(a.z, b.z)) << "face " << f << " corner " << c;
    }
  }
}

// Appends the bytes of a scalar in little- or big-endian order.
template <typename T>
void appendScalar(std::string& out, T value, bool bigEndian = false) {
  unsigned char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  if (bigEndian) {
    for (size_t i = 0; i < sizeof(T) / 2; i++) std::swap(bytes[i], bytes[sizeof(T) - 1 - i]);
  }
  out.append(reinterpret_cast<const char*>(bytes), sizeof(T));
}

// A fresh, empty directory under the system temp dir, removed when the object dies.
class TempDir {
public:
  TempDir() {
    static int counter = 0;
    path_ = std::filesystem::temp_directory_path() /
            ("meshq_io_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  std::string write(const std::string& name, const std::string& content) const {
    std::string p = file(name);
    std::FILE* f = std::fopen(p.c_str(), "wb");
    std::fwrite(content.data(), 1, content.size(), f);
    std::fclose(f);
    return p;
  }

private:
  std::filesystem::path path_;
};

// A small closed mesh with awkward coordinates (non-representable decimals, negative zero,
// tiny and huge magnitudes) and mixed polygon degrees: a cube with one face split in two.
inline SimplePolygonMesh awkwardMesh() {
  std::vector<Vector3> positions = {{0.1, -0.0, 1e-300},  {1. / 3., 0., 0.},        {1. / 3., 2. / 3., 0.},
                                    {0., 2. / 3., -0.0},  {0.1, 0., 12345.6789e10}, {1. / 3., 0., 12345.6789e10},
                                    {1. / 3., 2. / 3., 1e10}, {0., 2. / 3., 1e10}};
  std::vector<std::vector<size_t>> faces = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5},
                                            {2, 3, 7},    {2, 7, 6},    {3, 0, 4, 7}};
  return SimplePolygonMesh(faces, positions);
}

} // namespace meshq_io_test
