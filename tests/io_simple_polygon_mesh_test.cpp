// SimplePolygonMesh cleaning utilities, unionMeshes, and file-level read/write.

#include "geometrycentral/surface/polygon_soup_mesh.h"

#include "io_test_helpers.h"

using namespace meshq_io_test;
using geometrycentral::INVALID_IND;

TEST(IoSimplePolygonMesh, MergeIdenticalVerticesKeepsFirstOccurrence) {
  SimplePolygonMesh m({{0, 1, 2}, {3, 4, 5}}, {{1, 0, 0}, {0, 0, 0}, {0, 1, 0}, {0, 0, 0}, {-0.0, 1, 0}, {2, 2, 2}});
  m.mergeIdenticalVertices();
  std::vector<Vector3> expectedPositions = {{1, 0, 0}, {0, 0, 0}, {0, 1, 0}, {2, 2, 2}};
  ASSERT_EQ(m.nVertices(), 4u);
  for (size_t i = 0; i < 4; i++) EXPECT_EQ(m.vertexCoordinates[i], expectedPositions[i]);
  std::vector<std::vector<size_t>> expected = {{0, 1, 2}, {1, 2, 3}};
  EXPECT_EQ(m.polygons, expected);
}

TEST(IoSimplePolygonMesh, StripUnusedVerticesReturnsMap) {
  SimplePolygonMesh m({{4, 1, 2}}, {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {4, 0, 0}});
  std::vector<size_t> map = m.stripUnusedVertices();
  std::vector<size_t> expectedMap = {INVALID_IND, 0, 1, INVALID_IND, 2};
  EXPECT_EQ(map, expectedMap);
  std::vector<std::vector<size_t>> expected = {{2, 0, 1}};
  EXPECT_EQ(m.polygons, expected);
  EXPECT_EQ(m.vertexCoordinates[2].x, 4.);
}

TEST(IoSimplePolygonMesh, StripFaces) {
  std::vector<Vector3> p(4, Vector3{0, 0, 0});
  std::vector<std::vector<size_t>> faces = {{0, 1, 2}, {0, 1, 1}, {0, 1}, {0, 1, 7}, {1, 2, 3}};
  std::vector<std::vector<Vector2>> uvs;
  for (const auto& f : faces) uvs.push_back(std::vector<Vector2>(f.size(), Vector2{double(f.size()), 0}));
  SimplePolygonMesh a(faces, p, uvs);
  a.stripFacesWithDuplicateVertices();
  std::vector<std::vector<size_t>> afterDup = {{0, 1, 2}, {0, 1}, {0, 1, 7}, {1, 2, 3}};
  EXPECT_EQ(a.polygons, afterDup);
  EXPECT_EQ(a.paramCoordinates[1].size(), 2u);
  SimplePolygonMesh b(faces, p, uvs);
  b.stripInvalidFaces();
  std::vector<std::vector<size_t>> valid = {{0, 1, 2}, {1, 2, 3}};
  EXPECT_EQ(b.polygons, valid);
  EXPECT_EQ(b.paramCoordinates.size(), 2u);
}

TEST(IoSimplePolygonMesh, StripDuplicateFacesSortsBySet) {
  std::vector<Vector3> p(5, Vector3{0, 0, 0});
  SimplePolygonMesh m({{3, 4, 2}, {2, 1, 0}, {0, 1, 2}, {4, 2, 3}, {1, 2, 0}}, p);
  m.stripDuplicateFaces();
  std::vector<std::vector<size_t>> expected = {{2, 1, 0}, {3, 4, 2}};
  EXPECT_EQ(m.polygons, expected);
}

TEST(IoSimplePolygonMesh, TriangulateFansAndCarriesUVs) {
  SimplePolygonMesh m({{0, 1, 2, 3, 4}}, std::vector<Vector3>(5, Vector3{0, 0, 0}),
                      {{{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}}});
  m.triangulate();
  std::vector<std::vector<size_t>> expected = {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}};
  EXPECT_EQ(m.polygons, expected);
  ASSERT_EQ(m.paramCoordinates.size(), 3u);
  EXPECT_EQ(m.paramCoordinates[2][2].x, 4.);
  SimplePolygonMesh bad({{0, 1}}, std::vector<Vector3>(2, Vector3{0, 0, 0}));
  EXPECT_THROW(bad.triangulate(), std::runtime_error);
}

TEST(IoSimplePolygonMesh, ConsistentlyOrientFacesOutward) {
  // An octahedron with alternating faces flipped, and reversed entirely: must come back outward.
  std::vector<Vector3> p = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  std::vector<std::vector<size_t>> outward = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                                              {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  std::vector<std::vector<size_t>> scrambled = outward;
  for (size_t f = 0; f < scrambled.size(); f++) {
    if (f % 2 == 0) std::reverse(scrambled[f].begin(), scrambled[f].end());
  }
  SimplePolygonMesh m(scrambled, p);
  m.consistentlyOrientFaces(true);
  for (size_t f = 0; f < outward.size(); f++) {
    // Same cyclic order as the outward face.
    auto rotated = m.polygons[f];
    std::rotate(rotated.begin(), std::find(rotated.begin(), rotated.end(), outward[f][0]), rotated.end());
    EXPECT_EQ(rotated, outward[f]) << "face " << f;
  }
  // Without outwardOrient face 0 keeps its (inward) orientation and the others follow it.
  SimplePolygonMesh n(scrambled, p);
  n.consistentlyOrientFaces(false);
  EXPECT_EQ(n.polygons[0], scrambled[0]);
  for (size_t f = 0; f < outward.size(); f++) {
    auto inward = outward[f];
    std::reverse(inward.begin(), inward.end());
    auto rotated = n.polygons[f];
    std::rotate(rotated.begin(), std::find(rotated.begin(), rotated.end(), inward[0]), rotated.end());
    EXPECT_EQ(rotated, inward) << "face " << f;
  }
}

TEST(IoSimplePolygonMesh, UnionMeshes) {
  SimplePolygonMesh a({{0, 1, 2}}, {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{{0, 0}, {1, 0}, {0, 1}}});
  SimplePolygonMesh b({{0, 1, 2}}, {{0, 0, 1}, {1, 0, 1}, {0, 1, 1}});
  auto u = geometrycentral::surface::unionMeshes({a, b});
  std::vector<std::vector<size_t>> expected = {{0, 1, 2}, {3, 4, 5}};
  EXPECT_EQ(u->polygons, expected);
  EXPECT_EQ(u->nVertices(), 6u);
  EXPECT_FALSE(u->hasParameterization());
  EXPECT_TRUE(geometrycentral::surface::unionMeshes({a, a})->hasParameterization());
}

TEST(IoSimplePolygonMesh, FileRoundTripEveryFormat) {
  TempDir dir;
  geometrycentral::surface::PolygonSoupMesh m = awkwardMesh();
  for (const char* type : {"obj", "ply", "off"}) {
    std::string file = dir.file(std::string("mesh.") + type);
    m.writeMesh(file);
    expectSameMesh(m, SimplePolygonMesh(file));
    std::ifstream in(file, std::ios::binary);
    expectSameMesh(m, SimplePolygonMesh(in, type));
  }
  std::string stl = dir.file("mesh.stl");
  m.writeMesh(stl);
  SimplePolygonMesh fromStl(stl);
  EXPECT_EQ(fromStl.nFaces(), 12u); // 5 quads + 2 triangles, fan-triangulated
  EXPECT_EQ(fromStl.nVertices(), 36u);
}
