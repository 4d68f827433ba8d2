// Counts, topology, predicates and navigation invariants on generated meshes of every kind.
// Expected values are written out from the construction of each surface, not computed by meshq.

#include "test_support.h"

#include <gtest/gtest.h>

#include <set>

using namespace geometrycentral;
using namespace geometrycentral::surface;
using namespace meshq_test;

namespace {

struct Expected {
  size_t V, E, F;
  int chi;        // V − E + F + boundary loops (boundary loops counted as faces)
  int genus;
  size_t components;
  size_t boundaryLoops; // manifold meshes
};

// Invariants every mesh satisfies, whatever its kind.
void checkNavigationInvariants(SurfaceMesh& mesh) {
  mesh.validateConnectivity();
  size_t sumFaceDegrees = 0;
  for (Face f : mesh.faces()) {
    size_t k = 0;
    for (Halfedge h : f.adjacentHalfedges()) {
      EXPECT_EQ(h.face(), f);
      EXPECT_EQ(h.next().vertex(), h.tipVertex());
      EXPECT_EQ(h.prevOrbitFace().next(), h);
      EXPECT_EQ(h.prevOrbitVertex(), h.prevOrbitFace());
      k++;
    }
    EXPECT_EQ(k, f.degree());
    sumFaceDegrees += k;
  }
  EXPECT_EQ(sumFaceDegrees, mesh.nCorners());
  // Sibling cycles stay on the edge and contain e.halfedge().
  for (Edge e : mesh.edges()) {
    size_t k = 0;
    for (Halfedge h : e.adjacentHalfedges()) {
      EXPECT_EQ(h.edge(), e);
      k++;
    }
    EXPECT_GE(k, 1u);
    std::set<size_t> ends{e.firstVertex().getIndex(), e.secondVertex().getIndex()};
    EXPECT_EQ(ends.size(), 2u);
  }
  // Each halfedge leaves exactly one vertex walk, and arrives in exactly one.
  std::vector<int> outSeen(mesh.nHalfedgesCapacity(), 0), inSeen(mesh.nHalfedgesCapacity(), 0);
  for (Vertex v : mesh.vertices()) {
    for (Halfedge h : v.outgoingHalfedges()) {
      EXPECT_EQ(h.vertex(), v);
      outSeen[h.getIndex()]++;
    }
    for (Halfedge h : v.incomingHalfedges()) {
      EXPECT_EQ(h.tipVertex(), v);
      inSeen[h.getIndex()]++;
    }
    std::set<size_t> neighbours;
    for (Vertex w : v.adjacentVertices()) neighbours.insert(w.getIndex());
    EXPECT_EQ(neighbours.size(), v.degree()); // simplicial inputs: each neighbour once
  }
  for (Halfedge h : mesh.halfedges()) {
    EXPECT_EQ(outSeen[h.getIndex()], 1);
    EXPECT_EQ(inSeen[h.getIndex()], 1);
  }
  // Ranges visit each element exactly once.
  size_t n = 0;
  for (Vertex v : mesh.vertices()) n += v.isDead() ? 0 : 1;
  EXPECT_EQ(n, mesh.nVertices());
  n = 0;
  for (Corner c : mesh.corners()) n += c.halfedge().isInterior() ? 1 : 0;
  EXPECT_EQ(n, mesh.nCorners());
  n = 0;
  for (Halfedge h : mesh.exteriorHalfedges()) n += h.isInterior() ? 0 : 1;
  EXPECT_EQ(n, mesh.nExteriorHalfedges());
}

void checkCounts(SurfaceMesh& mesh, const Expected& x, bool manifold) {
  EXPECT_EQ(mesh.nVertices(), x.V);
  EXPECT_EQ(mesh.nEdges(), x.E);
  EXPECT_EQ(mesh.nFaces(), x.F);
  EXPECT_EQ(mesh.nConnectedComponents(), x.components);
  EXPECT_EQ(mesh.genus(), x.genus);
  if (manifold) {
    EXPECT_EQ(mesh.nHalfedges(), 2 * x.E);
    EXPECT_EQ(mesh.nBoundaryLoops(), x.boundaryLoops);
    EXPECT_EQ(mesh.eulerCharacteristic(), x.chi);
    EXPECT_EQ(mesh.hasBoundary(), x.boundaryLoops > 0);
    size_t exterior = 0;
    for (BoundaryLoop bl : mesh.boundaryLoops()) {
      for (Halfedge h : bl.adjacentHalfedges()) {
        EXPECT_FALSE(h.isInterior());
        EXPECT_EQ(h.face(), bl.asFace());
        exterior++;
      }
    }
    EXPECT_EQ(exterior, mesh.nExteriorHalfedges());
  } else {
    EXPECT_EQ(mesh.nHalfedges(), mesh.nCorners());
    EXPECT_EQ(mesh.nBoundaryLoops(), 0u);
    EXPECT_EQ(mesh.eulerCharacteristic(), int(x.V) - int(x.E) + int(x.F)); // no boundary loops on G
  }
}

void checkBothModes(const TestMesh& m, const Expected& x) {
  SurfaceMesh general(m.polygons);
  checkNavigationInvariants(general);
  checkCounts(general, x, false);
  ManifoldSurfaceMesh manifold(m.polygons);
  checkNavigationInvariants(manifold);
  checkCounts(manifold, x, true);
  EXPECT_TRUE(general.isManifold());
  EXPECT_TRUE(general.isOriented());
}

} // namespace

TEST(MeshTopology, Tetrahedron) { checkBothModes(tetrahedron(), {4, 6, 4, 2, 0, 1, 0}); }
TEST(MeshTopology, CubeOfQuads) {
  checkBothModes(cubeQuads(), {8, 12, 6, 2, 0, 1, 0});
  SurfaceMesh mesh(cubeQuads().polygons);
  EXPECT_FALSE(mesh.isTriangular());
  for (Face f : mesh.faces()) EXPECT_EQ(f.degree(), 4u);
}
TEST(MeshTopology, Icosphere) { checkBothModes(icosphere(1), {42, 120, 80, 2, 0, 1, 0}); }
TEST(MeshTopology, Torus) {
  checkBothModes(torus(3., 1., 8, 6), {48, 144, 96, 0, 1, 1, 0});
  checkBothModes(torus(3., 1., 8, 6, false), {48, 96, 48, 0, 1, 1, 0});
}
TEST(MeshTopology, PlanarGridWithBoundary) {
  checkBothModes(planarGrid(3, 2), {12, 23, 12, 2, 0, 1, 1});
  ManifoldSurfaceMesh mesh(planarGrid(3, 2).polygons);
  // Boundary vertices: v.halfedge() is the interior halfedge along the boundary.
  size_t nBoundary = 0;
  for (Vertex v : mesh.vertices()) {
    if (!v.isBoundary()) continue;
    nBoundary++;
    EXPECT_TRUE(v.halfedge().isInterior());
    EXPECT_FALSE(v.halfedge().twin().isInterior());
  }
  EXPECT_EQ(nBoundary, 10u);
  EXPECT_EQ(mesh.nInteriorVertices(), 2u);
  EXPECT_EQ(mesh.boundaryLoop(0).degree(), 10u);
}
TEST(MeshTopology, AnnulusHasGenusZero) {
  // The reference gives genus −1 here (docs/CONVENTIONS.md); meshq gives the true genus.
  checkBothModes(annulus(1., 2., 8, 2), {24, 56, 32, 2, 0, 1, 2});
}
TEST(MeshTopology, SeveralComponents) {
  // The reference counts a lone triangle on a general mesh as 3 components (docs/CONVENTIONS.md).
  checkBothModes(twoComponents(), {7, 9, 5, 4, 0, 2, 1});
  checkBothModes(singleTriangle(), {3, 3, 1, 2, 0, 1, 1});
}

TEST(MeshTopology, MobiusStripIsGeneralOnly) {
  TestMesh m = mobiusStrip(8, 2);
  SurfaceMesh mesh(m.polygons);
  checkNavigationInvariants(mesh);
  EXPECT_EQ(mesh.nVertices(), 24u);
  EXPECT_EQ(mesh.nEdges(), 56u);
  EXPECT_EQ(mesh.nFaces(), 32u);
  EXPECT_TRUE(mesh.isManifold());
  EXPECT_FALSE(mesh.isOriented());
  EXPECT_EQ(mesh.nConnectedComponents(), 1u);
  size_t nUnoriented = 0;
  for (Edge e : mesh.edges()) nUnoriented += e.isOriented() ? 0 : 1;
  EXPECT_EQ(nUnoriented, 2u); // the two edges of the seam where the strip closes with a half twist
  EXPECT_THROW(mesh.toManifoldMesh(), std::runtime_error);
}

TEST(MeshTopology, NonManifoldEdgeFan) {
  SurfaceMesh mesh(nonManifoldFan(3).polygons);
  checkNavigationInvariants(mesh);
  EXPECT_EQ(mesh.nVertices(), 5u);
  EXPECT_EQ(mesh.nEdges(), 7u);
  EXPECT_FALSE(mesh.isEdgeManifold());
  EXPECT_FALSE(mesh.isManifold());
  EXPECT_FALSE(mesh.isOriented());
  Edge spine = mesh.connectingEdge(mesh.vertex(0), mesh.vertex(1));
  ASSERT_NE(spine.getIndex(), INVALID_IND);
  EXPECT_EQ(spine.degree(), 3u);
  EXPECT_FALSE(spine.isManifold());
  size_t nAdjacent = 0;
  for (Face g : mesh.face(0).adjacentFaces()) nAdjacent += g != mesh.face(0) ? 1 : 0;
  EXPECT_EQ(nAdjacent, 2u); // Σ over sides of (edge degree − 1)
  EXPECT_FALSE(mesh.vertex(0).isManifold());
  EXPECT_TRUE(mesh.vertex(2).isManifold());
}

TEST(MeshTopology, BowtieAndHourglassVertices) {
  SurfaceMesh bow(bowtie().polygons);
  checkNavigationInvariants(bow);
  EXPECT_TRUE(bow.isEdgeManifold());
  EXPECT_FALSE(bow.vertex(0).isManifold());
  EXPECT_TRUE(bow.vertex(1).isManifold());
  EXPECT_FALSE(bow.isManifold());
  SurfaceMesh hour(hourglass().polygons);
  checkNavigationInvariants(hour);
  EXPECT_TRUE(hour.isEdgeManifold());
  EXPECT_TRUE(hour.isOriented());
  EXPECT_FALSE(hour.vertex(0).isManifold());
  EXPECT_FALSE(hour.isManifold());
}

TEST(MeshTopology, PredicatesOnManifoldVertices) {
  SurfaceMesh grid(planarGrid(3, 3).polygons);
  for (Vertex v : grid.vertices()) {
    EXPECT_TRUE(v.isManifold());
    // A boundary vertex of a general mesh has no closed twin().next() walk.
    EXPECT_EQ(v.isManifoldAndOriented(), !v.isBoundary());
  }
  SurfaceMesh sphere(icosphere(1).polygons);
  for (Vertex v : sphere.vertices()) EXPECT_TRUE(v.isManifoldAndOriented());
  VertexData<bool> boundary = grid.getVertexBoundaryStatus();
  size_t nBoundary = 0;
  for (Vertex v : grid.vertices()) nBoundary += boundary[v] ? 1 : 0;
  EXPECT_EQ(nBoundary, 12u);
  EXPECT_EQ(grid.nInteriorVertices(), 4u);
}

TEST(MeshTopology, ManifoldWalkOrders) {
  // Exterior next() runs around the hole opposite to the faces: triangle (0,1,2) gives
  // 1->0, 0->2, 2->1 (docs/CONVENTIONS.md, Meshes).
  ManifoldSurfaceMesh tri(singleTriangle().polygons);
  for (Halfedge h : tri.exteriorHalfedges()) {
    size_t a = h.tailVertex().getIndex(), b = h.tipVertex().getIndex();
    EXPECT_EQ((a + 3 - b) % 3, 1u) << a << "->" << b;
    EXPECT_EQ(h.next().tailVertex(), h.tipVertex());
  }
  // Edge enumeration by first encounter: side poly[0]->poly[1] of face 0 is halfedge 0.
  ManifoldSurfaceMesh tet(tetrahedron().polygons);
  EXPECT_EQ(tet.face(0).halfedge().getIndex(), 0u);
  EXPECT_EQ(tet.edge(0).firstVertex().getIndex(), 0u);
  EXPECT_EQ(tet.edge(0).secondVertex().getIndex(), 1u);
  // Outgoing walks turn clockwise: h -> h.twin().next().
  for (Vertex v : tet.vertices()) {
    Halfedge prev = v.halfedge();
    bool first = true;
    for (Halfedge h : v.outgoingHalfedges()) {
      if (!first) EXPECT_EQ(prev.twin().next(), h);
      prev = h;
      first = false;
    }
  }
}

TEST(MeshTopology, GeneralMeshEnumeration) {
  // Halfedges face by face, side by side; edges at first encounter; v.halfedge() at the last corner.
  SurfaceMesh mesh(tetrahedron().polygons);
  size_t h = 0;
  for (Face f : mesh.faces()) {
    EXPECT_EQ(f.halfedge().getIndex(), h);
    h += f.degree();
  }
  EXPECT_EQ(mesh.edge(0).halfedge().getIndex(), 0u);
  EXPECT_EQ(mesh.edge(1).halfedge().getIndex(), 1u);
  EXPECT_EQ(mesh.edge(2).halfedge().getIndex(), 2u);
  EXPECT_EQ(mesh.vertex(0).halfedge().getIndex(), 6u); // face 2 = (0,3,1) is v0's last corner
  for (Halfedge g : mesh.halfedges()) EXPECT_EQ(g.orientation(), g.vertex() == g.edge().halfedge().vertex());
}

TEST(MeshTopology, CopiesAndConversion) {
  ManifoldSurfaceMesh mesh(torus(3., 1., 6, 5).polygons);
  std::unique_ptr<ManifoldSurfaceMesh> copy = mesh.copy();
  copy->validateConnectivity();
  EXPECT_EQ(copy->nEdges(), mesh.nEdges());
  std::unique_ptr<SurfaceMesh> asBase = static_cast<SurfaceMesh&>(mesh).copy();
  EXPECT_TRUE(asBase->usesImplicitTwin()); // keeps the dynamic type
  SurfaceMesh general(torus(3., 1., 6, 5).polygons);
  std::unique_ptr<ManifoldSurfaceMesh> converted = general.toManifoldMesh();
  converted->validateConnectivity();
  EXPECT_EQ(converted->nEdges(), general.nEdges());
  EXPECT_EQ(converted->getFaceVertexList(), general.getFaceVertexList());
}

TEST(MeshTopology, FaceVertexListsAndMatrices) {
  TestMesh m = tetrahedron();
  ManifoldSurfaceMesh mesh(m.polygons);
  EXPECT_EQ(mesh.getFaceVertexList(), m.polygons);
  Eigen::MatrixXi F = mesh.getFaceVertexMatrix<int>();
  EXPECT_EQ(F.rows(), 4);
  EXPECT_EQ(F(3, 2), 2);
  SurfaceMesh fromMatrix(F);
  EXPECT_EQ(fromMatrix.getFaceVertexList(), m.polygons);
  ManifoldSurfaceMesh manifoldFromMatrix(F);
  EXPECT_EQ(manifoldFromMatrix.nEdges(), 6u);
  Eigen::Matrix<long, Eigen::Dynamic, Eigen::Dynamic> negative(1, 3);
  negative << 0, -1, 2;
  EXPECT_THROW(SurfaceMesh bad(negative), std::runtime_error);
}

TEST(MeshTopology, ElementPrinting) {
  SurfaceMesh mesh(tetrahedron().polygons);
  EXPECT_EQ(std::to_string(mesh.vertex(3)), "v_3");
  EXPECT_EQ(std::to_string(mesh.halfedge(2)), "he_2");
  EXPECT_EQ(std::to_string(mesh.corner(1)), "c_1");
  EXPECT_EQ(std::to_string(mesh.edge(0)), "e_0");
  EXPECT_EQ(std::to_string(mesh.face(1)), "f_1");
  std::ostringstream out;
  out << mesh.face(2);
  EXPECT_EQ(out.str(), "f_2");
  EXPECT_EQ(Vertex(), Vertex());
  EXPECT_LT(mesh.vertex(1), mesh.vertex(2));
}
