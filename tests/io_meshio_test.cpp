// meshio: every shared mesh through readSurfaceMesh / readManifoldSurfaceMesh, UVs, writers.
// Expected counts: vertices after dropping unreferenced ones (the bunny file has 1113) and, for
// STL, after merging identical positions; faces as in the file; edges = V + F - chi checked by hand
// for the closed manifold ones.

#include "geometrycentral/surface/meshio.h"

#include "io_test_helpers.h"

using namespace meshq_io_test;
using namespace geometrycentral::surface;

namespace {

struct MeshioCase {
  const char* name;
  size_t vertices, faces, edges;
  const char* manifoldError; // nullptr if the manifold reader accepts the file
};

const MeshioCase meshioCases[] = {
    {"bob_small.ply", 250, 500, 750, nullptr},
    {"cat_head.obj", 131, 248, 378, nullptr},
    {"cow.obj", 2903, 5804, 8706, "non-manifold vertex"},
    {"dodecahedron_poly.obj", 20, 12, 30, nullptr},
    {"fan3.obj", 5, 3, 7, "non-manifold edge"},
    {"fandisk.obj", 6475, 12946, 19419, nullptr},
    {"fox.ply", 313, 622, 933, nullptr},
    {"homer.obj", 6002, 12000, 18000, nullptr},
    {"hourglass_ico.obj", 23, 40, 60, "non-manifold vertex"},
    {"lego.ply", 1649, 3072, 4720, nullptr},
    {"moebius.obj", 280, 224, 504, "not orientable"},
    {"platonic_shelf.obj", 50, 50, 90, nullptr},
    {"rocker-arm.obj", 10044, 20088, 30132, nullptr},
    {"sphere_small.ply", 162, 320, 480, nullptr},
    {"spot.obj", 2930, 5856, 8784, nullptr},
    {"stanford-bunny.obj", 34834, 69451, 104288, nullptr},
    {"stl_box_ascii.stl", 8, 12, 18, nullptr},
    {"stl_box_binary.stl", 8, 12, 18, nullptr},
    {"teapot.obj", 3644, 6320, 9998, "non-manifold vertex"},
    {"tet.obj", 4, 4, 6, nullptr},
    {"triple_vierbein.obj", 75, 108, 182, "non-manifold edge"},
};

std::string sharedPath(const char* name) { return std::string(MESHQ_SHARED_MESH_DIR) + "/" + name; }

bool haveSharedMeshes() { return std::filesystem::is_directory(MESHQ_SHARED_MESH_DIR); }

} // namespace

TEST(IoMeshio, SharedMeshesLoadGeneralAndManifold) {
  if (!haveSharedMeshes()) GTEST_SKIP() << "skipped: ../shared/meshes not found";
  for (const MeshioCase& c : meshioCases) {
    SCOPED_TRACE(c.name);
    std::string path = sharedPath(c.name);
    auto [mesh, geometry] = readSurfaceMesh(path);
    EXPECT_EQ(mesh->nVertices(), c.vertices);
    EXPECT_EQ(mesh->nFaces(), c.faces);
    EXPECT_EQ(mesh->nEdges(), c.edges);
    if (c.manifoldError == nullptr) {
      auto [manifold, manifoldGeometry] = readManifoldSurfaceMesh(path);
      EXPECT_EQ(manifold->nVertices(), c.vertices);
      EXPECT_EQ(manifold->nFaces(), c.faces);
    } else {
      try {
        readManifoldSurfaceMesh(path);
        ADD_FAILURE() << "accepted by the manifold reader";
      } catch (const std::runtime_error& e) {
        std::string message = e.what();
        EXPECT_EQ(message.rfind(path + ": ", 0), 0u) << message;
        EXPECT_NE(message.find(c.manifoldError), std::string::npos) << message;
      }
    }
  }
}

TEST(IoMeshio, StreamsAndLegacyLoad) {
  if (!haveSharedMeshes()) GTEST_SKIP() << "skipped: ../shared/meshes not found";
  std::ifstream in(sharedPath("stl_box_binary.stl"), std::ios::binary);
  auto [mesh, geometry] = readSurfaceMesh(in, "stl");
  EXPECT_EQ(mesh->nVertices(), 8u);
  std::ifstream in2(sharedPath("tet.obj"), std::ios::binary);
  auto [tet, tetGeometry] = readManifoldSurfaceMesh(in2, "obj");
  EXPECT_EQ(tet->nFaces(), 4u);
  auto [legacy, legacyGeometry] = loadMesh(sharedPath("tet.obj"));
  EXPECT_EQ(legacy->nEdges(), 6u);
  std::istringstream bad("v 0 0 0\n");
  EXPECT_THROW(readSurfaceMesh(bad, ""), std::runtime_error);
}

TEST(IoMeshio, ParameterizedReadMatchesFileUVs) {
  if (!haveSharedMeshes()) GTEST_SKIP() << "skipped: ../shared/meshes not found";
  SimplePolygonMesh soup(sharedPath("spot.obj"));
  auto [mesh, geometry, uvs] = readParameterizedManifoldSurfaceMesh(sharedPath("spot.obj"));
  size_t f = 0;
  for (Face face : mesh->faces()) {
    size_t c = 0;
    for (Corner corner : face.adjacentCorners()) {
      ASSERT_EQ((*uvs)[corner], soup.paramCoordinates[f][c]) << "face " << f << " corner " << c;
      c++;
    }
    f++;
  }
  auto [general, generalGeometry, generalUVs] = readParameterizedSurfaceMesh(sharedPath("bob_small.ply"));
  for (Corner corner : general->corners()) ASSERT_EQ((*generalUVs)[corner], (Vector2{0., 0.}));
}

TEST(IoMeshio, WriteThenReadEveryFormat) {
  if (!haveSharedMeshes()) GTEST_SKIP() << "skipped: ../shared/meshes not found";
  TempDir dir;
  auto [mesh, geometry] = readSurfaceMesh(sharedPath("spot.obj"));
  for (const char* type : {"obj", "ply", "off"}) {
    std::string file = dir.file(std::string("spot.") + type);
    writeSurfaceMesh(*mesh, *geometry, file);
    auto [back, backGeometry] = readSurfaceMesh(file);
    ASSERT_EQ(back->nVertices(), mesh->nVertices());
    ASSERT_EQ(back->nFaces(), mesh->nFaces());
    EXPECT_EQ(back->getFaceVertexList(), mesh->getFaceVertexList()) << type;
    for (size_t v = 0; v < mesh->nVertices(); v++) {
      ASSERT_EQ(backGeometry->vertexPositions[back->vertex(v)], geometry->vertexPositions[mesh->vertex(v)]) << type;
    }
  }
  // UVs through OBJ, via a stream.
  auto [uvMesh, uvGeometry, uvs] = readParameterizedSurfaceMesh(sharedPath("spot.obj"));
  std::stringstream out;
  writeSurfaceMesh(*uvMesh, *uvGeometry, *uvs, out, "obj");
  SimplePolygonMesh soup(out, "obj");
  SimplePolygonMesh original(sharedPath("spot.obj"));
  EXPECT_EQ(soup.paramCoordinates, original.paramCoordinates);
}

TEST(IoMeshio, PackToParamAndPolyscopeHelpers) {
  if (!haveSharedMeshes()) GTEST_SKIP() << "skipped: ../shared/meshes not found";
  auto [mesh, geometry] = readManifoldSurfaceMesh(sharedPath("tet.obj"));
  VertexData<double> u(*mesh), w(*mesh);
  for (Vertex v : mesh->vertices()) {
    u[v] = double(v.getIndex());
    w[v] = -double(v.getIndex());
  }
  CornerData<Vector2> packed = packToParam(*mesh, u, w);
  CornerData<Vector2> packedU = packToParam(*mesh, u);
  for (Corner c : mesh->corners()) {
    EXPECT_EQ(packed[c], (Vector2{u[c.vertex()], w[c.vertex()]}));
    EXPECT_EQ(packedU[c], (Vector2{u[c.vertex()], 0.}));
  }
  auto perms = polyscopePermutations(*mesh);
  EXPECT_EQ(perms[0].first.size(), 4u);
  EXPECT_EQ(perms[2].first.size(), 6u);
  EXPECT_EQ(perms[3].first.size(), 12u);
  EdgeData<char> orientation = polyscopeEdgeOrientations(*mesh);
  for (Edge e : mesh->edges()) {
    EXPECT_EQ(bool(orientation[e]), e.halfedge().vertex().getIndex() < e.halfedge().next().vertex().getIndex());
  }
  TempDir dir;
  EXPECT_TRUE(WavefrontOBJ::write(dir.file("tet.obj"), *geometry, packed));
  SimplePolygonMesh back(dir.file("tet.obj"));
  EXPECT_EQ(back.nFaces(), 4u);
  EXPECT_TRUE(back.hasParameterization());
  EXPECT_FALSE(WavefrontOBJ::write(dir.file("no/such/dir/tet.obj"), *geometry));
}
