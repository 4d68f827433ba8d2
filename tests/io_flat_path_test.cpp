// readSurfaceMesh / readManifoldSurfaceMesh build from the readers' flat soup; these tests pin that
// path to the SimplePolygonMesh one: the same meshes (after the same cleaning) and the same errors.

#include "geometrycentral/surface/meshio.h"
#include "geometrycentral/surface/surface_mesh_factories.h"

#include "io_test_helpers.h"
#include "test_support.h"

#include <fstream>

using namespace meshq_io_test;
using meshq_test::errorOf;
using namespace geometrycentral::surface;

namespace {

// Connectivity arrays and positions of a mesh, for exact comparison.
std::vector<std::vector<size_t>> arrays(const SurfaceMesh& m) {
  return {m.rawHalfedgeNext(), m.rawHalfedgeVertex(),  m.rawHalfedgeFace(), m.rawHalfedgeEdge(),
          m.rawHalfedgeSibling(), m.rawVertexHalfedge(), m.rawFaceHalfedge(), m.rawEdgeHalfedge()};
}

std::vector<Vector3> positions(SurfaceMesh& mesh, VertexPositionGeometry& geometry) {
  std::vector<Vector3> out;
  for (Vertex v : mesh.vertices()) out.push_back(geometry.inputVertexPositions[v]);
  return out;
}

// Mixed degrees, an unreferenced vertex (4) and, in STL, shared corners that merging rejoins.
SimplePolygonMesh mixedDegreeMesh() {
  return SimplePolygonMesh({{0, 1, 2, 3}, {0, 5, 1}, {1, 5, 2}, {2, 5, 3}, {3, 5, 0}},
                           {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {7, 7, 7}, {0.5, 0.5, 1}});
}

} // namespace

TEST(IoFlatPath, ReadFunctionsMatchTheSimplePolygonMeshPath) {
  TempDir dir;
  for (std::string type : {"obj", "ply", "off", "stl"}) {
    SCOPED_TRACE(type);
    std::string path = dir.file("awkward." + type);
    mixedDegreeMesh().writeMesh(path);
    SimplePolygonMesh soup(path);
    soup.stripUnusedVertices();
    if (type == "stl") soup.mergeIdenticalVertices();
    {
      auto [expected, expectedGeometry] = makeSurfaceMeshAndGeometry(soup.polygons, soup.vertexCoordinates);
      auto [mesh, geometry] = readSurfaceMesh(path);
      EXPECT_EQ(arrays(*mesh), arrays(*expected));
      EXPECT_EQ(positions(*mesh, *geometry), positions(*expected, *expectedGeometry));
    }
    auto [expected, expectedGeometry] = makeManifoldSurfaceMeshAndGeometry(soup.polygons, soup.vertexCoordinates);
    std::ifstream in(path, std::ios::binary);
    auto [mesh, geometry] = readManifoldSurfaceMesh(in, type);
    EXPECT_EQ(arrays(*mesh), arrays(*expected));
    EXPECT_EQ(positions(*mesh, *geometry), positions(*expected, *expectedGeometry));
    EXPECT_EQ(mesh->nVertices(), 5u);
  }
}

TEST(IoFlatPath, PointSetsGiveEmptyMeshes) {
  std::istringstream in("v 0 0 0\nv 1 0 0\n");
  auto [mesh, geometry] = readSurfaceMesh(in, "obj");
  EXPECT_EQ(mesh->nVertices(), 0u);
  EXPECT_EQ(mesh->nFaces(), 0u);
}

// Construction errors come out of the read functions as from the constructors, after the file name.
TEST(IoFlatPath, ConstructionErrorsNameTheFile) {
  TempDir dir;
  const std::pair<const char*, meshq_test::TestMesh> cases[] = {
      {"fan", meshq_test::nonManifoldFan(3)},       {"flipped", meshq_test::flippedFaceTet()},
      {"mobius", meshq_test::mobiusStrip(8, 2)},    {"bowtie", meshq_test::bowtie()},
      {"hourglass", meshq_test::hourglass()},       {"degenerate", {{{0, 1, 2}, {0, 2, 0}}, {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}}},
  };
  for (const auto& [name, m] : cases) {
    SCOPED_TRACE(name);
    for (std::string type : {"obj", "ply", "off"}) {
      std::string path = dir.file(std::string(name) + "." + type);
      SimplePolygonMesh(m.polygons, m.positions).writeMesh(path);
      std::string expected = errorOf([&] { ManifoldSurfaceMesh built(m.polygons); });
      ASSERT_FALSE(expected.empty());
      EXPECT_EQ(errorOf([&] { readManifoldSurfaceMesh(path); }), path + ": " + expected);
      std::string general = errorOf([&] { SurfaceMesh built(m.polygons); });
      EXPECT_EQ(errorOf([&] { readSurfaceMesh(path); }), general.empty() ? "" : path + ": " + general);
    }
  }
}
