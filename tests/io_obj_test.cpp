// OBJ reader and writer: features, fixtures from user reports, round trips, parallel determinism.

#include "io_test_helpers.h"

using namespace meshq_io_test;

TEST(IoObj, TokenFormsAndDegrees) {
  SimplePolygonMesh m = parse("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\n"
                              "vt 0 0\nvt 1 0\nvt 1 1\nvn 0 0 1\n"
                              "f 1 2 3\n"
                              "f 1/1 2/2 3/3 4/1\n"
                              "f 1/1/1 2/2/1 5/3/1\n"
                              "f 1//1 2//1 3//1\n"
                              "f 1// 2// 4//\n",
                              "obj");
  ASSERT_EQ(m.nVertices(), 5u);
  std::vector<std::vector<size_t>> expected = {{0, 1, 2}, {0, 1, 2, 3}, {0, 1, 4}, {0, 1, 2}, {0, 1, 3}};
  EXPECT_EQ(m.polygons, expected);
  ASSERT_TRUE(m.hasParameterization());
  ASSERT_EQ(m.paramCoordinates.size(), 5u);
  EXPECT_EQ(m.paramCoordinates[1][2].x, 1.);
  EXPECT_EQ(m.paramCoordinates[1][2].y, 1.);
  EXPECT_EQ(m.paramCoordinates[2][1].x, 1.);
  // Corners without a vt index get (0, 0).
  EXPECT_EQ(m.paramCoordinates[0].size(), 3u);
  EXPECT_EQ(m.paramCoordinates[0][1].x, 0.);
}

TEST(IoObj, NoUVsWithoutTextureIndices) {
  SimplePolygonMesh m = parse("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0.5 0.5\nf 1 2 3\n", "obj");
  EXPECT_FALSE(m.hasParameterization());
}

TEST(IoObj, CornerUVsDifferPerFace) {
  SimplePolygonMesh m = parse("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n"
                              "vt 0 0\nvt 1 0\nvt 0 1\nvt 0.5 0.5\nvt 0.25 0.75\n"
                              "f 1/1 2/2 3/3\nf 2/4 4/5 3/3\n",
                              "obj");
  ASSERT_EQ(m.paramCoordinates.size(), 2u);
  EXPECT_EQ(m.paramCoordinates[1][0].x, 0.5); // vertex 2 has a different UV in each face
  EXPECT_EQ(m.paramCoordinates[0][1].x, 1.);
  EXPECT_EQ(m.paramCoordinates[1][1].y, 0.75);
}

// trimesh PR#2556: relative indices resolve against the vertices read so far, in interleaved blocks.
TEST(IoObj, InterleavedRelativeIndices) {
  std::string text;
  for (int block = 0; block < 3; block++) {
    text += "v 0 0 " + std::to_string(block) + "\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\n";
  }
  SimplePolygonMesh m = parse(text, "obj");
  std::vector<std::vector<size_t>> expected = {{0, 1, 2}, {3, 4, 5}, {6, 7, 8}};
  EXPECT_EQ(m.polygons, expected);
}

TEST(IoObj, ColoursWhitespaceCrlfCommentsAndIgnoredRecords) {
  SimplePolygonMesh m = parse("# header comment\r\n"
                              "mtllib a.mtl\r\no obj\r\ng group\r\ns off\r\nusemtl red\r\n"
                              "v 0 0 0 1 0 0\r\n"
                              "v\t1   0\t0   0.5 0.5 0.5\r\n"
                              "  v 1 1 0 # trailing comment\r\n"
                              "\r\n"
                              "v 0 1 0 1.0\r\n"
                              "l 1 2\r\n"
                              "f  1\t2   3 4 \r\n"
                              "f 1 3 4",
                              "obj");
  ASSERT_EQ(m.nVertices(), 4u);
  EXPECT_EQ(m.vertexCoordinates[1].x, 1.);
  EXPECT_EQ(m.vertexCoordinates[2].y, 1.);
  std::vector<std::vector<size_t>> expected = {{0, 1, 2, 3}, {0, 2, 3}};
  EXPECT_EQ(m.polygons, expected);
}

TEST(IoObj, NumberForms) {
  SimplePolygonMesh m = parse("v +1.5 -2e3 .25\nv 1E-320 -0 1e-400\nv 3 4 5\nf 1 2 3\n", "obj");
  EXPECT_EQ(m.vertexCoordinates[0].x, 1.5);
  EXPECT_EQ(m.vertexCoordinates[0].y, -2000.);
  EXPECT_EQ(m.vertexCoordinates[0].z, 0.25);
  EXPECT_GT(m.vertexCoordinates[1].x, 0.);        // subnormal kept
  EXPECT_TRUE(std::signbit(m.vertexCoordinates[1].y)); // -0 kept
  EXPECT_EQ(m.vertexCoordinates[1].z, 0.);        // underflow to 0
}

TEST(IoObj, RoundTripIsExact) {
  SimplePolygonMesh m = awkwardMesh();
  expectSameMesh(m, parse(writeToString(m, "obj"), "obj"));
}

TEST(IoObj, RoundTripWithUVs) {
  SimplePolygonMesh m = awkwardMesh();
  for (const auto& face : m.polygons) {
    std::vector<Vector2> uvs;
    for (size_t i = 0; i < face.size(); i++) uvs.push_back(Vector2{0.1 * double(i), 1. / 7. + double(face[i])});
    m.paramCoordinates.push_back(uvs);
  }
  SimplePolygonMesh back = parse(writeToString(m, "obj"), "obj");
  expectSameMesh(m, back);
  ASSERT_EQ(back.paramCoordinates.size(), m.paramCoordinates.size());
  for (size_t f = 0; f < m.nFaces(); f++) {
    for (size_t c = 0; c < m.polygons[f].size(); c++) {
      EXPECT_TRUE(sameBits(m.paramCoordinates[f][c].x, back.paramCoordinates[f][c].x));
      EXPECT_TRUE(sameBits(m.paramCoordinates[f][c].y, back.paramCoordinates[f][c].y));
    }
  }
}

// A file large enough to be split into several chunks parses exactly like the same records one
// at a time would, including relative indices that reach back across chunk boundaries.
TEST(IoObj, ChunkedParseIsDeterministic) {
  std::string text;
  const size_t nBlocks = 40000;
  for (size_t b = 0; b < nBlocks; b++) {
    text += "v " + std::to_string(b) + " 0.5 0.25\nv " + std::to_string(b) + " 1.5 0.25\n";
    if (b % 2 == 1) text += "f -4 -3 -1 -2\nvt 0.5 " + std::to_string(b) + "\nf 1/1 2/-1 -1/1\n";
  }
  ASSERT_GT(text.size(), size_t(1) << 20);
  SimplePolygonMesh m = parse(text, "obj");
  ASSERT_EQ(m.nVertices(), 2 * nBlocks);
  ASSERT_EQ(m.nFaces(), nBlocks);
  for (size_t b = 1; b < nBlocks; b += 2) {
    size_t f = b - 1; // faces 2k, 2k+1 belong to block 2k+1
    std::vector<size_t> quad = {2 * b - 2, 2 * b - 1, 2 * b + 1, 2 * b};
    ASSERT_EQ(m.polygons[f], quad);
    std::vector<size_t> tri = {0, 1, 2 * b + 1};
    ASSERT_EQ(m.polygons[f + 1], tri);
    ASSERT_EQ(m.paramCoordinates[f + 1][1].y, double(b));
    ASSERT_EQ(m.vertexCoordinates[2 * b].x, double(b));
  }
  // An error deep in the file reports its true line number.
  std::string broken = text + "v 1 2 oops\n";
  size_t lines = size_t(std::count(text.begin(), text.end(), '\n'));
  std::string message = parseError(broken, "obj", "big.obj");
  EXPECT_NE(message.find("big.obj, line " + std::to_string(lines + 1) + ":"), std::string::npos) << message;
}

// Comments, blanks and CRLF on face lines, in every chunk of a large file.
TEST(IoObj, FaceCornerCountsWithCommentsAndBlanks) {
  std::string text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n";
  const char* const faceLines[] = {"f 1 2 3 # 4 5 6\n", "f\t1  2\t3 4 \r\n", "  f 2 3 4 #\n"};
  const std::vector<size_t> faces[] = {{0, 1, 2}, {0, 1, 2, 3}, {1, 2, 3}};
  const size_t nRepeats = 40000;
  std::vector<std::vector<size_t>> expected;
  for (size_t r = 0; r < nRepeats; r++) {
    for (size_t k = 0; k < 3; k++) {
      text += faceLines[k];
      expected.push_back(faces[k]);
    }
  }
  ASSERT_GT(text.size(), size_t(1) << 20);
  EXPECT_EQ(parse(text, "obj").polygons, expected);
  // A '#' inside a corner token is no comment: the token is not an index.
  std::string message = parseError(text + "f 1 2 3#4\n", "obj", "c.obj");
  EXPECT_NE(message.find("invalid vertex index '3#4'"), std::string::npos) << message;
}
