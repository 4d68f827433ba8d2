// PLY reader and writer: every encoding and scalar type, the fixtures of user reports, round trips.

#include "io_test_helpers.h"

using namespace meshq_io_test;

namespace {

const std::string squareVertices = "0 0 0\n1 0 0\n1 1 0\n0 1 0\n";

std::string asciiHeader(const std::string& body) { return "ply\nformat ascii 1.0\n" + body + "end_header\n"; }

} // namespace

TEST(IoPly, AsciiQuadAndTriangle) {
  SimplePolygonMesh m = parse(asciiHeader("comment hi\nelement vertex 4\nproperty float x\nproperty float y\n"
                                          "property float z\nelement face 2\nproperty list uchar int vertex_indices\n") +
                                  squareVertices + "4 0 1 2 3\n3 0 2 3\n",
                              "ply");
  ASSERT_EQ(m.nVertices(), 4u);
  std::vector<std::vector<size_t>> expected = {{0, 1, 2, 3}, {0, 2, 3}};
  EXPECT_EQ(m.polygons, expected);
}

// Float32 properties hold float32 values, in ASCII files as in binary ones.
TEST(IoPly, AsciiFloatPropertiesAreFloat32) {
  SimplePolygonMesh m = parse(asciiHeader("element vertex 3\nproperty float x\nproperty double y\nproperty float z\n"
                                          "element face 1\nproperty list uchar int vertex_indices\n") +
                                  "0.1 0.1 0\n1 0 0\n0 1 0\n3 0 1 2\n",
                              "ply");
  EXPECT_EQ(m.vertexCoordinates[0].x, double(0.1f));
  EXPECT_EQ(m.vertexCoordinates[0].y, 0.1);
}

// vertex_index naming (Paul Bourke's example), uint and ushort list counts, and a scalar face
// property before the list (Open4D#22) plus a constant one after it.
TEST(IoPly, FaceListNamingCountTypesAndPropertyOrder) {
  for (const char* countType : {"uchar", "ushort", "uint", "char", "int"}) {
    SimplePolygonMesh m = parse(asciiHeader("element vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                                            "element face 2\nproperty int material_index\nproperty list " +
                                            std::string(countType) +
                                            " uint vertex_index\nproperty uchar flags\n") +
                                    squareVertices + "7 3 0 1 2 9\n8 3 0 2 3 9\n",
                                "ply");
    std::vector<std::vector<size_t>> expected = {{0, 1, 2}, {0, 2, 3}};
    EXPECT_EQ(m.polygons, expected) << countType;
  }
}

// PyMesh#13: the same property name in two elements; an extra element (meshio#1209) is skipped.
TEST(IoPly, SharedPropertyNamesAndExtraElements) {
  SimplePolygonMesh m = parse(asciiHeader("element camera 1\nproperty float view_px\nproperty list uchar float k\n"
                                          "element vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                                          "property uchar red\nelement face 1\nproperty list uchar int vertex_indices\n"
                                          "property uchar red\nelement edge 1\nproperty int vertex1\n"
                                          "property int vertex2\n") +
                                  "1.5 2 0.5 0.25\n0 0 0 255\n1 0 0 255\n1 1 0 255\n0 1 0 255\n4 0 1 2 3 128\n0 1\n",
                              "ply");
  ASSERT_EQ(m.nVertices(), 4u);
  ASSERT_EQ(m.nFaces(), 1u);
  EXPECT_EQ(m.polygons[0].size(), 4u);
}

TEST(IoPly, VerticesOnly) {
  SimplePolygonMesh m =
      parse(asciiHeader("element vertex 4\nproperty double x\nproperty double y\nproperty double z\n") + squareVertices,
            "ply");
  EXPECT_EQ(m.nVertices(), 4u);
  EXPECT_EQ(m.nFaces(), 0u);
}

TEST(IoPly, TriStripsWithRestarts) {
  SimplePolygonMesh m = parse(asciiHeader("element vertex 6\nproperty float x\nproperty float y\nproperty float z\n"
                                          "element tristrips 1\nproperty list int int vertex_indices\n") +
                                  "0 0 0\n1 0 0\n0 1 0\n1 1 0\n0 2 0\n1 2 0\n9 0 1 2 3 -1 2 3 4 5\n",
                              "ply");
  // Strip 0 1 2 3 -> (0,1,2), (2,1,3); strip 2 3 4 5 -> (2,3,4), (4,3,5).
  std::vector<std::vector<size_t>> expected = {{0, 1, 2}, {2, 1, 3}, {2, 3, 4}, {4, 3, 5}};
  EXPECT_EQ(m.polygons, expected);
}

namespace {

// A binary file with every scalar type: x as double, y as float, z as int16, an int8, uint16,
// uint32 and int32 vertex property, and faces with a uint8 material before a ushort-count list.
std::string binaryAllTypes(bool bigEndian) {
  std::string header = std::string("ply\nformat ") + (bigEndian ? "binary_big_endian" : "binary_little_endian") +
                       " 1.0\nelement vertex 3\nproperty double x\nproperty float y\nproperty short z\n"
                       "property char a\nproperty ushort b\nproperty uint c\nproperty int d\n"
                       "element face 1\nproperty uchar material\nproperty list ushort uint vertex_indices\n"
                       "property float quality\nend_header\n";
  std::string body;
  for (int v = 0; v < 3; v++) {
    appendScalar<double>(body, 0.1 + v, bigEndian);
    appendScalar<float>(body, 0.5f * float(v), bigEndian);
    appendScalar<int16_t>(body, int16_t(-v), bigEndian);
    appendScalar<int8_t>(body, int8_t(v), bigEndian);
    appendScalar<uint16_t>(body, uint16_t(v), bigEndian);
    appendScalar<uint32_t>(body, uint32_t(v), bigEndian);
    appendScalar<int32_t>(body, int32_t(-v), bigEndian);
  }
  appendScalar<uint8_t>(body, 7, bigEndian);
  appendScalar<uint16_t>(body, 3, bigEndian);
  for (uint32_t i : {2u, 0u, 1u}) appendScalar<uint32_t>(body, i, bigEndian);
  appendScalar<float>(body, 0.75f, bigEndian);
  return header + body;
}

} // namespace

TEST(IoPly, BinaryBothEndiannessesAllTypes) {
  for (bool bigEndian : {false, true}) {
    io::PropertyList vertexProps, faceProps;
    std::string file = binaryAllTypes(bigEndian);
    SimplePolygonMesh m;
    io::readPly(file.data(), file.size(), "t.ply", m, &vertexProps, &faceProps);
    ASSERT_EQ(m.nVertices(), 3u);
    EXPECT_EQ(m.vertexCoordinates[2].x, 2.1);
    EXPECT_EQ(m.vertexCoordinates[2].y, 1.0);
    EXPECT_EQ(m.vertexCoordinates[2].z, -2.0);
    std::vector<std::vector<size_t>> expected = {{2, 0, 1}};
    EXPECT_EQ(m.polygons, expected);
    ASSERT_EQ(vertexProps.size(), 4u);
    EXPECT_EQ(vertexProps[3].first, "d");
    EXPECT_EQ(vertexProps[3].second[2], -2.);
    ASSERT_EQ(faceProps.size(), 2u);
    EXPECT_EQ(faceProps[0].second[0], 7.);
    EXPECT_EQ(faceProps[1].second[0], 0.75);
  }
}

// The body starts right after "end_header\n", even when its first bytes look like text.
TEST(IoPly, HeaderFollowedDirectlyByBinary) {
  std::string file = "ply\r\nformat binary_little_endian 1.0\r\nelement vertex 3\r\nproperty uchar x\r\n"
                     "property uchar y\r\nproperty uchar z\r\nelement face 1\r\nproperty list uchar uchar "
                     "vertex_indices\r\nend_header\r\n";
  file += std::string("\n\n\n\r\r\r e\n", 9);
  file += std::string("\x03\x00\x01\x02", 4);
  SimplePolygonMesh m = parse(file, "ply");
  EXPECT_EQ(m.vertexCoordinates[0].x, 10.);
  EXPECT_EQ(m.vertexCoordinates[1].x, 13.);
  EXPECT_EQ(m.vertexCoordinates[2].x, 32.);
  EXPECT_EQ(m.vertexCoordinates[2].z, 10.);
  std::vector<std::vector<size_t>> expected = {{0, 1, 2}};
  EXPECT_EQ(m.polygons, expected);
}

TEST(IoPly, RoundTripBinaryIsBitExact) {
  SimplePolygonMesh m = awkwardMesh();
  expectSameMesh(m, parse(writeToString(m, "ply"), "ply"));
}

TEST(IoPly, RoundTripAsciiIsExact) {
  SimplePolygonMesh m = awkwardMesh();
  std::ostringstream out;
  io::writePly(m, out, false);
  expectSameMesh(m, parse(out.str(), "ply"));
}

TEST(IoPly, QuantitiesSurviveRoundTrip) {
  SimplePolygonMesh m = awkwardMesh();
  io::PropertyList vertexProps = {{"curvature", {}}, {"area", {}}};
  for (size_t v = 0; v < m.nVertices(); v++) {
    vertexProps[0].second.push_back(1. / (3. + double(v)));
    vertexProps[1].second.push_back(-double(v) * 1e-200);
  }
  io::PropertyList faceProps = {{"quality", {}}};
  for (size_t f = 0; f < m.nFaces(); f++) faceProps[0].second.push_back(std::sqrt(double(f)));
  for (bool binary : {true, false}) {
    std::ostringstream out;
    io::writePly(m, out, binary, vertexProps, faceProps);
    std::string file = out.str();
    SimplePolygonMesh back;
    io::PropertyList vBack, fBack;
    io::readPly(file.data(), file.size(), "q.ply", back, &vBack, &fBack);
    expectSameMesh(m, back);
    ASSERT_EQ(vBack.size(), 2u);
    ASSERT_EQ(fBack.size(), 1u);
    for (size_t k = 0; k < 2; k++) {
      EXPECT_EQ(vBack[k].first, vertexProps[k].first);
      for (size_t v = 0; v < m.nVertices(); v++) EXPECT_TRUE(sameBits(vBack[k].second[v], vertexProps[k].second[v]));
    }
    for (size_t f = 0; f < m.nFaces(); f++) EXPECT_TRUE(sameBits(fBack[0].second[f], faceProps[0].second[f]));
  }
}

TEST(IoPly, WriterRejectsBadProperties) {
  SimplePolygonMesh m = awkwardMesh();
  std::ostringstream out;
  EXPECT_THROW(io::writePly(m, out, true, {{"x", std::vector<double>(m.nVertices())}}), std::runtime_error);
  EXPECT_THROW(io::writePly(m, out, true, {{"a b", std::vector<double>(m.nVertices())}}), std::runtime_error);
  EXPECT_THROW(io::writePly(m, out, true, {{"short", std::vector<double>(2)}}), std::runtime_error);
}

TEST(IoPly, WideFacesUseWideCounts) {
  SimplePolygonMesh m;
  std::vector<size_t> big;
  for (size_t i = 0; i < 300; i++) {
    double t = 2 * geometrycentral::PI * double(i) / 300.;
    m.vertexCoordinates.push_back(Vector3{std::cos(t), std::sin(t), 0.});
    big.push_back(i);
  }
  m.polygons.push_back(big);
  expectSameMesh(m, parse(writeToString(m, "ply"), "ply"));
}
