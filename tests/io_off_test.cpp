// OFF reader and writer.

#include "io_test_helpers.h"

using namespace meshq_io_test;

TEST(IoOff, CommentsBlankLinesAndCountsOnHeaderLine) {
  SimplePolygonMesh m = parse("# a cube-ish thing\nOFF 4 2 0 # counts here\n\n# vertices\n0 0 0\n1 0 0\n"
                              "\n1 1 0 # comment\n0 1 0\n# faces\n4 0 1 2 3\n3 0 2 3\n# the end\n\n",
                              "off");
  ASSERT_EQ(m.nVertices(), 4u);
  std::vector<std::vector<size_t>> expected = {{0, 1, 2, 3}, {0, 2, 3}};
  EXPECT_EQ(m.polygons, expected);
}

TEST(IoOff, CountsOnTheirOwnLineWithCrlf) {
  SimplePolygonMesh m = parse("OFF\r\n3 1\r\n0 0 0\r\n1 0 0\r\n0 1 0\r\n3 0 1 2\r\n", "off");
  EXPECT_EQ(m.nVertices(), 3u);
  EXPECT_EQ(m.nFaces(), 1u);
}

// COFF vertex colours and per-face colours after the indices (Stella) are ignored.
TEST(IoOff, ColourVariants) {
  SimplePolygonMesh m = parse("COFF\n3 1 3\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0 0 0 255 255\n"
                              "3 2 1 0 0.5 0.5 0.5\n",
                              "off");
  EXPECT_EQ(m.vertexCoordinates[1].x, 1.);
  std::vector<std::vector<size_t>> expected = {{2, 1, 0}};
  EXPECT_EQ(m.polygons, expected);
  EXPECT_EQ(parse("NOFF\n3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n", "off").nFaces(), 1u);
  EXPECT_EQ(parse("STCNOFF\n3 1 0\n0 0 0 0 0 1 1 1 1 1 0 0\n1 0 0 0 0 1 1 1 1 1 0 0\n0 1 0 0 0 1 1 1 1 1 0 0\n3 0 1 2\n",
                  "off")
                .nFaces(),
            1u);
}

TEST(IoOff, HeaderKeywordIsOptional) {
  SimplePolygonMesh m = parse("3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "off");
  EXPECT_EQ(m.nFaces(), 1u);
}

TEST(IoOff, RoundTripIsExact) {
  SimplePolygonMesh m = awkwardMesh();
  expectSameMesh(m, parse(writeToString(m, "off"), "off"));
}
