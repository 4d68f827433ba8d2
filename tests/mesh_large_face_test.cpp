// Meshes with faces of 200,000 sides. Every topological predicate and every construction step must
// be linear in the mesh size: a per-vertex walk around such a face (the previous halfedge found by
// walking the face, say) makes 200,000 walks of 200,000 steps, 4·10^10 in all, which no test run
// survives. The expected values follow from the construction of each surface.

#include "test_support.h"

#include <gtest/gtest.h>

#include <numeric>
#include <stdexcept>

using namespace geometrycentral;
using namespace geometrycentral::surface;

namespace {

constexpr size_t kSides = 200000;

// The polygon first, first + 1, ..., first + n − 1.
std::vector<size_t> polygonRun(size_t first, size_t n) {
  std::vector<size_t> polygon(n);
  std::iota(polygon.begin(), polygon.end(), first);
  return polygon;
}

// Predicates every vertex of a single-polygon disk satisfies: on the boundary, two neighbours, one
// face, one fan; its incoming walk yields halfedges arriving at it, one on a general mesh (the
// face's) and two on a manifold mesh (the face's and the exterior one). isManifoldAndOriented walks
// twin().next() around the vertex: closed through the exterior halfedges of a manifold mesh, but on
// a general mesh a boundary side is its own twin, so the walk leaves the vertex (false).
void checkDiskVertices(SurfaceMesh& mesh, size_t expectedIncoming, bool manifoldAndOriented) {
  size_t nBad = 0;
  for (Vertex v : mesh.vertices()) {
    size_t incoming = 0;
    for (Halfedge h : v.incomingHalfedges()) {
      nBad += h.tipVertex() == v ? 0 : 1;
      incoming++;
    }
    nBad += incoming == expectedIncoming ? 0 : 1;
    nBad += v.isBoundary() && v.isManifold() && v.isManifoldAndOriented() == manifoldAndOriented ? 0 : 1;
    nBad += v.degree() == 2 && v.faceDegree() == 1 ? 0 : 1;
  }
  EXPECT_EQ(nBad, 0u);
  VertexData<bool> manifold = mesh.getVertexManifoldStatus(), boundary = mesh.getVertexBoundaryStatus();
  EdgeData<bool> edgeManifold = mesh.getEdgeManifoldStatus(), oriented = mesh.getEdgeOrientedStatus();
  size_t nFalse = 0;
  for (Vertex v : mesh.vertices()) nFalse += (manifold[v] ? 0 : 1) + (boundary[v] ? 0 : 1);
  for (Edge e : mesh.edges()) nFalse += (edgeManifold[e] ? 0 : 1) + (oriented[e] ? 0 : 1);
  EXPECT_EQ(nFalse, 0u);
  EXPECT_EQ(mesh.nInteriorVertices(), 0u);
}

} // namespace

TEST(MeshLargeFace, OnePolygonGeneralMesh) {
  SurfaceMesh mesh({polygonRun(0, kSides)});
  EXPECT_EQ(mesh.nVertices(), kSides);
  EXPECT_EQ(mesh.nEdges(), kSides);
  EXPECT_EQ(mesh.nFaces(), 1u);
  EXPECT_TRUE(mesh.isEdgeManifold());
  EXPECT_TRUE(mesh.isManifold());
  EXPECT_TRUE(mesh.isOriented());
  EXPECT_TRUE(mesh.hasBoundary());
  EXPECT_FALSE(mesh.isTriangular());
  EXPECT_EQ(mesh.nConnectedComponents(), 1u);
  EXPECT_EQ(mesh.genus(), 0);
  EXPECT_EQ(mesh.eulerCharacteristic(), 1); // V − E + F: a general mesh counts no boundary loops
  EXPECT_EQ(mesh.face(0).degree(), kSides);
  checkDiskVertices(mesh, 1, false);
  mesh.validateConnectivity();
  std::unique_ptr<ManifoldSurfaceMesh> converted = mesh.toManifoldMesh();
  EXPECT_EQ(converted->nBoundaryLoops(), 1u);
}

TEST(MeshLargeFace, OnePolygonManifoldMesh) {
  ManifoldSurfaceMesh mesh({polygonRun(0, kSides)});
  EXPECT_EQ(mesh.nVertices(), kSides);
  EXPECT_EQ(mesh.nEdges(), kSides);
  EXPECT_EQ(mesh.nFaces(), 1u);
  EXPECT_EQ(mesh.nBoundaryLoops(), 1u);
  EXPECT_EQ(mesh.boundaryLoop(0).degree(), kSides);
  EXPECT_EQ(mesh.nExteriorHalfedges(), kSides);
  EXPECT_TRUE(mesh.isManifold());
  EXPECT_TRUE(mesh.isOriented());
  EXPECT_TRUE(mesh.hasBoundary());
  EXPECT_EQ(mesh.nConnectedComponents(), 1u);
  EXPECT_EQ(mesh.genus(), 0);
  EXPECT_EQ(mesh.eulerCharacteristic(), 2); // the boundary loop counts as a face
  checkDiskVertices(mesh, 2, true);
  mesh.validateConnectivity();
}

// Two such polygons sharing only vertex 0: two fans there, so the mesh is edge-manifold and
// oriented but not manifold; the manifold constructor refuses it and names the vertex.
TEST(MeshLargeFace, TwoPolygonsSharingAVertex) {
  std::vector<size_t> second = polygonRun(kSides - 1, kSides);
  second[0] = 0;
  std::vector<std::vector<size_t>> polygons = {polygonRun(0, kSides), second};
  SurfaceMesh mesh(polygons);
  EXPECT_EQ(mesh.nVertices(), 2 * kSides - 1);
  EXPECT_EQ(mesh.nEdges(), 2 * kSides);
  EXPECT_TRUE(mesh.isEdgeManifold());
  EXPECT_TRUE(mesh.isOriented());
  EXPECT_FALSE(mesh.isManifold());
  EXPECT_EQ(mesh.nConnectedComponents(), 1u);
  EXPECT_EQ(mesh.genus(), 0); // (2·1 − 1 boundary curve − (V − E + F = 1)) / 2
  VertexData<bool> manifold = mesh.getVertexManifoldStatus();
  size_t nonManifold = 0;
  for (Vertex v : mesh.vertices()) {
    EXPECT_EQ(manifold[v], v.getIndex() != 0) << v;
    nonManifold += v.isManifold() ? 0 : 1;
  }
  EXPECT_EQ(nonManifold, 1u);
  try {
    ManifoldSurfaceMesh refused(polygons);
    ADD_FAILURE() << "ManifoldSurfaceMesh accepted a vertex with two fans";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("vertex 0"), std::string::npos) << e.what();
  }
}

// Two such polygons glued along the edge {0, 1}, both running 0 → 1: manifold, not oriented, and
// exactly that edge is the one with inconsistent orientation.
TEST(MeshLargeFace, TwoPolygonsGluedAgainstOrientation) {
  std::vector<size_t> second = polygonRun(kSides - 2, kSides);
  second[0] = 0;
  second[1] = 1;
  std::vector<std::vector<size_t>> polygons = {polygonRun(0, kSides), second};
  SurfaceMesh mesh(polygons);
  EXPECT_EQ(mesh.nVertices(), 2 * kSides - 2);
  EXPECT_EQ(mesh.nEdges(), 2 * kSides - 1);
  EXPECT_TRUE(mesh.isEdgeManifold());
  EXPECT_TRUE(mesh.isManifold());
  EXPECT_FALSE(mesh.isOriented());
  EXPECT_EQ(mesh.nConnectedComponents(), 1u);
  EdgeData<bool> oriented = mesh.getEdgeOrientedStatus();
  size_t nUnoriented = 0;
  for (Edge e : mesh.edges()) {
    bool isEdge01 = std::min(e.firstVertex().getIndex(), e.secondVertex().getIndex()) == 0 &&
                    std::max(e.firstVertex().getIndex(), e.secondVertex().getIndex()) == 1;
    EXPECT_EQ(oriented[e], !isEdge01) << e;
    nUnoriented += oriented[e] ? 0 : 1;
  }
  EXPECT_EQ(nUnoriented, 1u);
  EXPECT_THROW(ManifoldSurfaceMesh refused(polygons), std::runtime_error);
}
