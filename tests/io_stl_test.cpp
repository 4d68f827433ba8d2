// STL reader and writer.

#include "io_test_helpers.h"

using namespace meshq_io_test;

namespace {

// A binary STL of the given triangles (normal, 3 corners each), with the given 80-byte header text.
std::string binaryStl(const std::string& headerText, const std::vector<std::array<Vector3, 4>>& triangles) {
  std::string file = headerText;
  file.resize(80, ' ');
  appendScalar<uint32_t>(file, uint32_t(triangles.size()));
  for (const auto& t : triangles) {
    for (const Vector3& v : t) {
      appendScalar<float>(file, float(v.x));
      appendScalar<float>(file, float(v.y));
      appendScalar<float>(file, float(v.z));
    }
    appendScalar<uint16_t>(file, 0);
  }
  return file;
}

const std::vector<std::array<Vector3, 4>> twoTriangles = {
    {{{0, 0, 1}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}}},
    // Stored normal opposes the geometric one: read reversed.
    {{{0, 0, 1}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}}},
};

} // namespace

// pmp#170, gpytoolbox PR#179: a binary file whose header starts with "solid" is still binary.
TEST(IoStl, BinaryWithSolidHeader) {
  SimplePolygonMesh m = parse(binaryStl("solid exported by CAD", twoTriangles), "stl");
  ASSERT_EQ(m.nVertices(), 6u);
  std::vector<std::vector<size_t>> expected = {{0, 1, 2}, {5, 4, 3}};
  EXPECT_EQ(m.polygons, expected);
  m.mergeIdenticalVertices();
  EXPECT_EQ(m.nVertices(), 4u);
  std::vector<std::vector<size_t>> merged = {{0, 1, 2}, {3, 2, 1}};
  EXPECT_EQ(m.polygons, merged);
}

// numpy-stl#156: leading whitespace before "solid"; upper-case keywords; two solids.
TEST(IoStl, AsciiLeadingWhitespaceAndCase) {
  std::string text = "  solid part\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n"
                     "   vertex 0 1 0\n  endloop\n endfacet\nendsolid part\n"
                     "SOLID second\nFACET NORMAL 0 0 1\nOUTER LOOP\nVERTEX 1 0 0\nVERTEX 0 1 0\nVERTEX 1 1 0\n"
                     "ENDLOOP\nENDFACET\nENDSOLID second\n";
  SimplePolygonMesh m = parse(text, "stl");
  ASSERT_EQ(m.nVertices(), 6u);
  std::vector<std::vector<size_t>> expected = {{0, 1, 2}, {5, 4, 3}};
  EXPECT_EQ(m.polygons, expected);
}

TEST(IoStl, NanNormalOrientsNothing) {
  std::string text = "solid s\nfacet normal nan nan nan\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
                     "endloop\nendfacet\nendsolid s\n";
  std::vector<std::vector<size_t>> expected = {{0, 1, 2}};
  EXPECT_EQ(parse(text, "stl").polygons, expected);
}

// NVIDIA/warp PR#1369: ASCII and binary files of the same triangles weld the same way.
TEST(IoStl, AsciiAndBinaryAgree) {
  SimplePolygonMesh m = awkwardMesh();
  for (Vector3& p : m.vertexCoordinates) {
    for (int k = 0; k < 3; k++) p[k] = double(float(p[k])); // binary STL holds float32
  }
  std::ostringstream ascii;
  io::writeStl(m, ascii, false);
  SimplePolygonMesh fromAscii = parse(ascii.str(), "stl");
  SimplePolygonMesh fromBinary = parse(writeToString(m, "stl"), "stl");
  expectSameMesh(fromAscii, fromBinary);
  fromBinary.mergeIdenticalVertices();
  SimplePolygonMesh triangulated = m;
  triangulated.triangulate();
  expectSameCornerPositions(triangulated, fromBinary);
}

TEST(IoStl, AsciiRoundTripKeepsDoubles) {
  SimplePolygonMesh m = awkwardMesh();
  m.triangulate();
  std::ostringstream ascii;
  io::writeStl(m, ascii, false);
  SimplePolygonMesh back = parse(ascii.str(), "stl");
  back.mergeIdenticalVertices();
  expectSameCornerPositions(m, back);
}
