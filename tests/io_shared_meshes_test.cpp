// Every mesh in ../shared/meshes loads with the right counts. The expected counts were taken
// independently of meshq: v / f line counts (grep) for OBJ, the header for PLY, 3 x facets for STL.

#include "io_test_helpers.h"

using namespace meshq_io_test;

namespace {

struct SharedMesh {
  const char* name;
  size_t vertices, faces, corners;
  bool hasUVs;
};

const SharedMesh sharedMeshes[] = {
    {"bob_small.ply", 250, 500, 1500, false},           {"cat_head.obj", 131, 248, 744, false},
    {"cow.obj", 2903, 5804, 17412, false},              {"dodecahedron_poly.obj", 20, 12, 60, false},
    {"fan3.obj", 5, 3, 9, false},                       {"fandisk.obj", 6475, 12946, 38838, false},
    {"fox.ply", 313, 622, 1866, false},                 {"homer.obj", 6002, 12000, 36000, false},
    {"hourglass_ico.obj", 23, 40, 120, false},          {"lego.ply", 1649, 3072, 9216, false},
    {"moebius.obj", 280, 224, 896, false},              {"platonic_shelf.obj", 50, 50, 180, false},
    {"rocker-arm.obj", 10044, 20088, 60264, false},     {"sphere_small.ply", 162, 320, 960, false},
    {"spot.obj", 2930, 5856, 17568, true},              {"stanford-bunny.obj", 35947, 69451, 208353, false},
    {"stl_box_ascii.stl", 36, 12, 36, false},           {"stl_box_binary.stl", 36, 12, 36, false},
    {"teapot.obj", 3644, 6320, 18960, false},           {"tet.obj", 4, 4, 12, false},
    {"triple_vierbein.obj", 75, 108, 324, false},
};

std::string sharedDir() { return MESHQ_SHARED_MESH_DIR; }

} // namespace

TEST(IoSharedMeshes, EveryFileLoadsWithTheRightCounts) {
  if (!std::filesystem::is_directory(sharedDir())) GTEST_SKIP() << "skipped: ../shared/meshes not found";
  size_t listed = 0;
  for (const auto& entry : std::filesystem::directory_iterator(sharedDir())) {
    if (entry.is_regular_file()) listed++;
  }
  EXPECT_EQ(listed, sizeof(sharedMeshes) / sizeof(sharedMeshes[0])) << "a shared mesh is missing from this table";
  for (const SharedMesh& expected : sharedMeshes) {
    SCOPED_TRACE(expected.name);
    SimplePolygonMesh m(sharedDir() + "/" + expected.name);
    EXPECT_EQ(m.nVertices(), expected.vertices);
    EXPECT_EQ(m.nFaces(), expected.faces);
    size_t corners = 0;
    for (const auto& face : m.polygons) corners += face.size();
    EXPECT_EQ(corners, expected.corners);
    EXPECT_EQ(m.hasParameterization(), expected.hasUVs);
    if (expected.hasUVs) EXPECT_EQ(m.paramCoordinates.size(), m.nFaces());
  }
}

// The two STL boxes hold the same 12 triangles; after merging both are the 8-vertex cube.
TEST(IoSharedMeshes, StlBoxesAgree) {
  if (!std::filesystem::is_directory(sharedDir())) GTEST_SKIP() << "skipped: ../shared/meshes not found";
  SimplePolygonMesh ascii(sharedDir() + "/stl_box_ascii.stl");
  SimplePolygonMesh binary(sharedDir() + "/stl_box_binary.stl");
  expectSameMesh(ascii, binary);
  binary.mergeIdenticalVertices();
  EXPECT_EQ(binary.nVertices(), 8u);
}

// Every shared mesh survives a write/read in every format with the same counts, order and bits.
TEST(IoSharedMeshes, RoundTripEveryFormat) {
  if (!std::filesystem::is_directory(sharedDir())) GTEST_SKIP() << "skipped: ../shared/meshes not found";
  for (const SharedMesh& expected : sharedMeshes) {
    SCOPED_TRACE(expected.name);
    SimplePolygonMesh m(sharedDir() + "/" + expected.name);
    for (const char* type : {"obj", "ply", "off"}) {
      SimplePolygonMesh back = parse(writeToString(m, type), type);
      expectSameMesh(m, back);
      if (std::string(type) == "obj") EXPECT_EQ(back.hasParameterization(), m.hasParameterization());
    }
  }
}
