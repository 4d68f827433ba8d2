// Mutations of ManifoldSurfaceMesh (src/mesh/manifold_mesh_mutation.cpp).
//
// Each operation on small hand-built meshes: exact count changes, the Euler characteristic
// V − E + F + B (unchanged by every operation), the returned element's properties, refusals that
// leave every raw array bit-identical, and disallowed calls that throw naming the element. Then
// seeded random edit sequences with validateConnectivity() after every edit, compress() at random
// points and MeshData containers that must keep holding their own element's index; and the
// connectivity after a fixed seeded sequence compared with geometry-central's (recorded below).

#include "geometrycentral/surface/manifold_surface_mesh.h"
#include "geometrycentral/surface/meshio.h"

#include "test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <set>
#include <string>
#include <vector>

using namespace geometrycentral;
using namespace geometrycentral::surface;
using meshq_test::errorOf;

// ---- BEGIN shared edit driver (the same text is compiled against geometry-central, see the
// reference test at the end of this file)

// Triangulated n × n grid on (n + 1)² vertices, row-major, each cell split along its diagonal.
std::vector<std::vector<size_t>> diagonalGrid(size_t n) {
  std::vector<std::vector<size_t>> polygons;
  auto id = [&](size_t i, size_t j) { return j * (n + 1) + i; };
  for (size_t j = 0; j < n; j++) {
    for (size_t i = 0; i < n; i++) {
      polygons.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      polygons.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  }
  return polygons;
}

// A seeded sequence of edits of a triangle mesh, which stays a triangle mesh (merged faces are
// triangulated again). Elements are chosen as the k-th live element in index order, k from a
// std::mt19937_64 (whose output the standard fixes), so two meshes with the same raw layout make
// the same choices. `after(name, changed)` runs after every edit; changed is false when the edit
// was skipped or refused (the mesh is then unchanged). withCuts adds separateEdge and
// removeFaceAlongBoundary.
template <typename Mesh, typename After>
void seededEdits(Mesh& mesh, uint64_t seed, int nEdits, bool withCuts, After after) {
  std::mt19937_64 rng(seed);
  auto pickVertex = [&]() {
    std::vector<Vertex> all;
    for (Vertex v : mesh.vertices()) all.push_back(v);
    return all[rng() % all.size()];
  };
  auto pickEdge = [&]() {
    std::vector<Edge> all;
    for (Edge e : mesh.edges()) all.push_back(e);
    return all[rng() % all.size()];
  };
  auto pickFace = [&]() {
    std::vector<Face> all;
    for (Face f : mesh.faces()) all.push_back(f);
    return all[rng() % all.size()];
  };
  for (int i = 0; i < nEdits; i++) {
    const int op = int(rng() % (withCuts ? 10 : 8));
    const bool shrinks = op == 2 || op == 3 || op == 5 || op == 6 || op == 8;
    if (shrinks && mesh.nFaces() < 16) {
      after("skipped", false);
      continue;
    }
    bool changed = true;
    std::string name;
    switch (op) {
    case 0:
    case 1:
      name = "splitEdgeTriangular";
      mesh.splitEdgeTriangular(pickEdge());
      break;
    case 2:
    case 3:
      name = "collapseEdgeTriangular";
      try {
        changed = mesh.collapseEdgeTriangular(pickEdge()) != Vertex();
      } catch (const std::runtime_error&) { // an interior vertex of degree < 3
        changed = false;
      }
      break;
    case 4:
      name = "insertVertex";
      mesh.insertVertex(pickFace());
      break;
    case 5: {
      name = "removeVertex";
      Vertex v = pickVertex();
      changed = !v.isBoundary();
      if (changed) {
        Face f = mesh.removeVertex(v);
        changed = f != Face();
        if (changed) mesh.triangulate(f);
      }
      break;
    }
    case 6: {
      name = "removeEdge";
      Edge e = pickEdge();
      // Distinct apexes, so the merged quad has four distinct corners.
      changed = !e.isBoundary() && e.halfedge().next().tipVertex() != e.halfedge().twin().next().tipVertex();
      if (changed) {
        Face f = mesh.removeEdge(e);
        changed = f != Face();
        if (changed) mesh.triangulate(f);
      }
      break;
    }
    case 7: {
      name = "switchHalfedgeSides";
      Edge e = pickEdge();
      changed = !e.isBoundary();
      if (changed) mesh.switchHalfedgeSides(e);
      break;
    }
    case 8: {
      name = "removeFaceAlongBoundary"; // a face with a boundary edge
      std::vector<Face> besideBoundary;
      for (Face f : mesh.faces()) {
        bool beside = false;
        for (Halfedge he : f.adjacentHalfedges()) beside = beside || !he.twin().isInterior();
        if (beside) besideBoundary.push_back(f);
      }
      changed = !besideBoundary.empty() &&
                mesh.removeFaceAlongBoundary(besideBoundary[rng() % besideBoundary.size()]);
      break;
    }
    default: {
      name = "separateEdge";
      Edge e = pickEdge();
      changed = !e.isBoundary() && !(e.firstVertex().isBoundary() && e.secondVertex().isBoundary());
      if (changed) mesh.separateEdge(e);
      break;
    }
    }
    after(name, changed);
  }
}

// ---- END shared edit driver

namespace {

// Every raw array and counter a refused edit must leave untouched.
struct RawState {
  std::vector<size_t> next, vertex, face, vHalfedge, fHalfedge;
  std::vector<size_t> counts;
  bool compressed;
  uint64_t tick;
  explicit RawState(const ManifoldSurfaceMesh& m)
      : next(m.rawHalfedgeNext()), vertex(m.rawHalfedgeVertex()), face(m.rawHalfedgeFace()),
        vHalfedge(m.rawVertexHalfedge()), fHalfedge(m.rawFaceHalfedge()),
        counts{m.nHalfedges(),         m.nInteriorHalfedges(),   m.nVertices(),         m.nEdges(),
               m.nFaces(),             m.nBoundaryLoops(),       m.halfedgeIndexSize(), m.vertexIndexSize(),
               m.edgeIndexSize(),      m.faceIndexSize(),        m.boundaryLoopIndexSize(),
               m.nEdgesCapacity()},
        compressed(m.isCompressed()), tick(m.modificationTick()) {}
  bool operator==(const RawState& o) const {
    return next == o.next && vertex == o.vertex && face == o.face && vHalfedge == o.vHalfedge &&
           fHalfedge == o.fHalfedge && counts == o.counts && compressed == o.compressed && tick == o.tick;
  }
};

struct Counts {
  long v, e, f, b;
  explicit Counts(const SurfaceMesh& m)
      : v(long(m.nVertices())), e(long(m.nEdges())), f(long(m.nFaces())), b(long(m.nBoundaryLoops())) {}
  Counts(long v_, long e_, long f_, long b_) : v(v_), e(e_), f(f_), b(b_) {}
  Counts operator+(const Counts& d) const { return {v + d.v, e + d.e, f + d.f, b + d.b}; }
  bool operator==(const Counts& o) const { return v == o.v && e == o.e && f == o.f && b == o.b; }
};
std::ostream& operator<<(std::ostream& out, const Counts& c) {
  return out << "V " << c.v << " E " << c.e << " F " << c.f << " B " << c.b;
}

std::unique_ptr<ManifoldSurfaceMesh> build(const std::vector<std::vector<size_t>>& polygons) {
  return std::unique_ptr<ManifoldSurfaceMesh>(new ManifoldSurfaceMesh(polygons));
}

// The mesh is valid, its counts moved by `delta` from `before`, and χ = V − E + F + B is unchanged.
void expectEdited(ManifoldSurfaceMesh& mesh, const Counts& before, const Counts& delta) {
  ASSERT_NO_THROW(mesh.validateConnectivity());
  EXPECT_EQ(Counts(mesh), before + delta);
  EXPECT_EQ(mesh.eulerCharacteristic(), before.v - before.e + before.f + before.b);
  EXPECT_FALSE(mesh.isCompressed());
}

std::vector<size_t> faceVertices(Face f) {
  std::vector<size_t> out;
  for (Vertex v : f.adjacentVertices()) out.push_back(v.getIndex());
  return out;
}

// Hexagonal fan: centre 6, rim 0..5 (boundary).
std::vector<std::vector<size_t>> hexagonFan() {
  std::vector<std::vector<size_t>> polygons;
  for (size_t i = 0; i < 6; i++) polygons.push_back({6, i, (i + 1) % 6});
  return polygons;
}
// Two triangles on the square 0-1-2-3, diagonal 0-2.
const std::vector<std::vector<size_t>> kSquare{{0, 1, 2}, {0, 2, 3}};
// Triangular bipyramid: ring 0, 1, 2, poles 3 (above) and 4 (below).
const std::vector<std::vector<size_t>> kBipyramid{{0, 1, 3}, {1, 2, 3}, {2, 0, 3}, {1, 0, 4}, {2, 1, 4}, {0, 2, 4}};

Edge edgeFrom(ManifoldSurfaceMesh& mesh, size_t a, size_t b) {
  Edge e = mesh.connectingEdge(mesh.vertex(a), mesh.vertex(b));
  if (e == Edge()) throw std::logic_error("test mesh has no edge " + std::to_string(a) + "-" + std::to_string(b));
  return e;
}
Halfedge halfedgeFrom(ManifoldSurfaceMesh& mesh, size_t a, size_t b) {
  for (Halfedge he : mesh.vertex(a).outgoingHalfedges()) {
    if (he.tipVertex().getIndex() == b) return he;
  }
  throw std::logic_error("test mesh has no halfedge " + std::to_string(a) + "->" + std::to_string(b));
}

} // namespace

// ---- insertVertexAlongEdge

TEST(ManifoldMutation, InsertVertexAlongInteriorEdge) {
  auto mesh = build(meshq_test::octahedron().polygons);
  Edge e = edgeFrom(*mesh, 0, 2);
  Halfedge old = e.halfedge();
  const size_t tail = old.vertex().getIndex(), tip = old.tipVertex().getIndex();
  const size_t fA = old.face().getIndex(), fB = old.twin().face().getIndex();
  const Counts before(*mesh);
  Halfedge he = mesh->insertVertexAlongEdge(e);
  expectEdited(*mesh, before, {1, 1, 0, 0});
  EXPECT_EQ(he, e.halfedge());
  EXPECT_EQ(he.edge().halfedge(), he);
  EXPECT_EQ(he.vertex().getIndex(), 6u); // the new vertex
  EXPECT_EQ(he.tipVertex().getIndex(), tip);
  EXPECT_EQ(he.vertex().degree(), 2u);
  Halfedge tailSide = he.prevOrbitFace();
  EXPECT_EQ(tailSide.vertex().getIndex(), tail);
  EXPECT_EQ(tailSide.edge().getIndex(), 12u); // the new edge
  EXPECT_EQ(tailSide.edge().halfedge(), tailSide);
  EXPECT_EQ(mesh->face(fA).degree(), 4u);
  EXPECT_EQ(mesh->face(fB).degree(), 4u);
}

TEST(ManifoldMutation, InsertVertexAlongBoundaryEdge) {
  auto mesh = build(kSquare);
  Edge e = edgeFrom(*mesh, 0, 1);
  const size_t loopDegree = mesh->boundaryLoop(0).degree();
  const Counts before(*mesh);
  Halfedge he = mesh->insertVertexAlongEdge(e);
  expectEdited(*mesh, before, {1, 1, 0, 0});
  EXPECT_EQ(he.vertex().getIndex(), 4u);
  EXPECT_TRUE(he.vertex().isBoundary());
  EXPECT_EQ(he.vertex().halfedge(), he); // its halfedge along the boundary
  EXPECT_EQ(mesh->boundaryLoop(0).degree(), loopDegree + 1);
  EXPECT_EQ(mesh->nExteriorHalfedges(), 5u);
}

// ---- splitEdgeTriangular

TEST(ManifoldMutation, SplitInteriorEdge) {
  auto mesh = build(meshq_test::octahedron().polygons);
  Edge e = edgeFrom(*mesh, 0, 2);
  const size_t tail = e.halfedge().vertex().getIndex(), tip = e.halfedge().tipVertex().getIndex();
  const Counts before(*mesh);
  Halfedge he = mesh->splitEdgeTriangular(e);
  expectEdited(*mesh, before, {1, 3, 2, 0});
  EXPECT_EQ(he, e.halfedge());
  EXPECT_EQ(he.vertex().getIndex(), 6u);
  EXPECT_EQ(he.tipVertex().getIndex(), tip);
  EXPECT_EQ(he.prevOrbitFace().prevOrbitFace().vertex().getIndex(), tip);
  EXPECT_EQ(he.vertex().degree(), 4u);
  EXPECT_TRUE(mesh->isTriangular());
  // The new vertex's neighbours: both old endpoints and both apexes (4 and 5).
  std::set<size_t> around;
  for (Vertex w : he.vertex().adjacentVertices()) around.insert(w.getIndex());
  EXPECT_EQ(around, (std::set<size_t>{tail, tip, 4, 5}));
}

TEST(ManifoldMutation, SplitBoundaryEdge) {
  auto mesh = build(kSquare);
  Edge e = edgeFrom(*mesh, 1, 2);
  const Counts before(*mesh);
  Halfedge he = mesh->splitEdgeTriangular(e);
  expectEdited(*mesh, before, {1, 2, 1, 0});
  EXPECT_EQ(he.vertex().getIndex(), 4u);
  EXPECT_EQ(he.tipVertex().getIndex(), 2u);
  EXPECT_EQ(he.vertex().degree(), 3u);
  EXPECT_TRUE(he.vertex().isBoundary());
  EXPECT_TRUE(mesh->isTriangular());
}

TEST(ManifoldMutation, SplitBesideAPolygonThrowsUnchanged) {
  auto mesh = build(meshq_test::planarQuadGrid(2, 2).polygons);
  const RawState before(*mesh);
  Edge e = edgeFrom(*mesh, 1, 4);
  const std::string message = errorOf([&] { mesh->splitEdgeTriangular(e); });
  EXPECT_NE(message.find("splitEdgeTriangular(e_" + std::to_string(e.getIndex()) + "): f_"), std::string::npos)
      << message;
  EXPECT_TRUE(RawState(*mesh) == before);
}

// ---- insertVertex

TEST(ManifoldMutation, InsertVertexInQuad) {
  auto mesh = build(meshq_test::planarQuadGrid(2, 2).polygons);
  Face f = mesh->face(3);
  Halfedge first = f.halfedge();
  const Counts before(*mesh);
  Vertex c = mesh->insertVertex(f);
  expectEdited(*mesh, before, {1, 4, 3, 0});
  EXPECT_EQ(c.getIndex(), 9u);
  EXPECT_EQ(c.degree(), 4u);
  EXPECT_TRUE(f.isTriangle());
  EXPECT_EQ(f.halfedge(), first);
  EXPECT_EQ(c.halfedge().tipVertex(), first.vertex());
  for (Face g : c.adjacentFaces()) EXPECT_TRUE(g.isTriangle());
  EXPECT_NE(errorOf([&] { mesh->insertVertex(mesh->boundaryLoop(0).asFace()); }).find("insertVertex(f_"),
            std::string::npos);
}

// ---- connectVertices

TEST(ManifoldMutation, ConnectVerticesSplitsFace) {
  auto mesh = build(meshq_test::planarQuadGrid(2, 2).polygons); // face 0 = (0, 1, 4, 3)
  Halfedge heA = halfedgeFrom(*mesh, 0, 1), heB = halfedgeFrom(*mesh, 4, 3);
  const Counts before(*mesh);
  Halfedge h = mesh->connectVertices(heA, heB);
  expectEdited(*mesh, before, {0, 1, 1, 0});
  EXPECT_EQ(h.vertex().getIndex(), 0u);
  EXPECT_EQ(h.tipVertex().getIndex(), 4u);
  EXPECT_EQ(h.face().getIndex(), 0u);
  EXPECT_EQ(h.face().halfedge(), h);
  EXPECT_EQ(heB.face(), h.face());
  EXPECT_EQ(h.twin().face().getIndex(), 4u);
  EXPECT_EQ(heA.face(), h.twin().face());
  EXPECT_EQ(faceVertices(h.face()), (std::vector<size_t>{0, 4, 3}));
  EXPECT_EQ(faceVertices(h.twin().face()), (std::vector<size_t>{4, 0, 1}));
}

TEST(ManifoldMutation, ConnectVerticesRefusalsThrowUnchanged) {
  auto mesh = build(meshq_test::planarQuadGrid(2, 2).polygons);
  const RawState before(*mesh);
  Halfedge h01 = halfedgeFrom(*mesh, 0, 1), h14 = halfedgeFrom(*mesh, 1, 4), h12 = halfedgeFrom(*mesh, 1, 2);
  const std::string name = "connectVertices(he_" + std::to_string(h01.getIndex()) + ", he_";
  EXPECT_NE(errorOf([&] { mesh->connectVertices(h01, h14); }).find("adjacent"), std::string::npos);
  EXPECT_NE(errorOf([&] { mesh->connectVertices(h01, h12); }).find("different faces"), std::string::npos);
  EXPECT_NE(errorOf([&] { mesh->connectVertices(h01, h01); }).find(name), std::string::npos);
  EXPECT_NE(errorOf([&] { mesh->connectVertices(h01.twin(), h12.twin()); }).find("boundary loop"), std::string::npos);
  EXPECT_TRUE(RawState(*mesh) == before);
}

// ---- separateEdge

TEST(ManifoldMutation, SeparateEdgeWithInteriorEndpointsMakesALoop) {
  auto mesh = build(meshq_test::octahedron().polygons);
  Edge e = edgeFrom(*mesh, 0, 2);
  const Face fA = e.halfedge().face(), fB = e.halfedge().twin().face();
  const Counts before(*mesh);
  Halfedge h1, h2;
  std::tie(h1, h2) = mesh->separateEdge(e);
  expectEdited(*mesh, before, {0, 1, 0, 1});
  EXPECT_EQ(h1.face(), fA);
  EXPECT_EQ(h2.face(), fB);
  EXPECT_FALSE(h1.twin().isInterior());
  EXPECT_FALSE(h2.twin().isInterior());
  EXPECT_EQ(h1.twin().face(), h2.twin().face());
  EXPECT_EQ(mesh->boundaryLoop(0).degree(), 2u);
  EXPECT_TRUE(mesh->vertex(0).isBoundary());
  EXPECT_TRUE(mesh->vertex(2).isBoundary());
}

TEST(ManifoldMutation, SeparateEdgeAtBoundaryVertexSplitsIt) {
  for (bool fromRim : {false, true}) {
    auto mesh = build(hexagonFan());
    Edge e = edgeFrom(*mesh, 6, 2);
    // Orient the call both ways: e.halfedge() leaving the centre, or leaving the rim.
    if (fromRim != (e.halfedge().vertex().getIndex() == 2)) mesh->switchHalfedgeSides(e);
    ASSERT_EQ(e.halfedge().vertex().getIndex(), fromRim ? 2u : 6u);
    const Face fA = e.halfedge().face(), fB = e.halfedge().twin().face();
    const Counts before(*mesh);
    Halfedge h1, h2;
    std::tie(h1, h2) = mesh->separateEdge(e);
    expectEdited(*mesh, before, {1, 1, 0, 0});
    EXPECT_EQ(h1.face(), fA);
    EXPECT_EQ(h2.face(), fB);
    EXPECT_FALSE(h1.twin().isInterior());
    EXPECT_FALSE(h2.twin().isInterior());
    EXPECT_EQ(mesh->boundaryLoop(0).degree(), 8u);
    EXPECT_TRUE(mesh->vertex(6).isBoundary());
    EXPECT_EQ(mesh->vertex(7).degree(), 2u); // the rim vertex's copy
    EXPECT_EQ(mesh->vertex(2).degree(), 2u);
  }
}

TEST(ManifoldMutation, SeparateEdgeAtBoundaryVertexOfQuads) {
  auto mesh = build(meshq_test::planarQuadGrid(3, 3).polygons); // boundary vertex 1, interior 5
  Edge e = edgeFrom(*mesh, 1, 5);
  const Counts before(*mesh);
  mesh->separateEdge(e);
  expectEdited(*mesh, before, {1, 1, 0, 0});
  EXPECT_EQ(mesh->boundaryLoop(0).degree(), 14u);
  EXPECT_EQ(mesh->vertex(1).degree() + mesh->vertex(16).degree(), 3u + 1u);
}

TEST(ManifoldMutation, SeparateEdgeRefusalsThrowUnchanged) {
  auto mesh = build(kSquare);
  const RawState before(*mesh);
  Edge boundary = edgeFrom(*mesh, 0, 1), diagonal = edgeFrom(*mesh, 0, 2);
  const std::string message = errorOf([&] { mesh->separateEdge(boundary); });
  EXPECT_NE(message.find("separateEdge(e_" + std::to_string(boundary.getIndex()) + "): the edge is already on"),
            std::string::npos)
      << message;
  EXPECT_NE(errorOf([&] { mesh->separateEdge(diagonal); }).find("both endpoints"), std::string::npos);
  EXPECT_TRUE(RawState(*mesh) == before);
}

// ---- collapseEdgeTriangular

TEST(ManifoldMutation, CollapseInteriorEdge) {
  auto mesh = build(meshq_test::icosahedron().polygons);
  Edge e = mesh->edge(7);
  const Vertex tail = e.halfedge().vertex(), tip = e.halfedge().tipVertex();
  const Counts before(*mesh);
  Vertex kept = mesh->collapseEdgeTriangular(e);
  expectEdited(*mesh, before, {-1, -3, -2, 0});
  EXPECT_EQ(kept, tip);
  EXPECT_TRUE(tail.isDead());
  EXPECT_EQ(kept.degree(), 5u + 5u - 4u);
  EXPECT_TRUE(mesh->isTriangular());
}

TEST(ManifoldMutation, CollapseTetrahedronEdgeLeavesAPillow) {
  auto mesh = build(meshq_test::tetrahedron().polygons); // every vertex of degree 3
  const Counts before(*mesh);
  Vertex kept = mesh->collapseEdgeTriangular(mesh->edge(0));
  expectEdited(*mesh, before, {-1, -3, -2, 0});
  EXPECT_EQ(kept.degree(), 2u);
  // Collapsing again would remove an interior vertex of degree 2: refused with an exception.
  const RawState pillow(*mesh);
  EXPECT_NE(errorOf([&] { mesh->collapseEdgeTriangular(*mesh->edges().begin()); }).find("degree 2"), std::string::npos);
  EXPECT_TRUE(RawState(*mesh) == pillow);
}

TEST(ManifoldMutation, CollapseInteriorEdgeTowardsBoundary) {
  auto mesh = build(hexagonFan());
  Edge e = edgeFrom(*mesh, 6, 2);
  const Counts before(*mesh);
  Vertex kept = mesh->collapseEdgeTriangular(e); // the centre (interior) goes, the rim vertex stays
  expectEdited(*mesh, before, {-1, -3, -2, 0});
  EXPECT_EQ(kept.getIndex(), 2u);
  EXPECT_TRUE(mesh->vertex(6).isDead());
  EXPECT_EQ(kept.degree(), 5u);
}

TEST(ManifoldMutation, CollapseBoundaryEdge) {
  auto mesh = build(hexagonFan());
  Edge e = edgeFrom(*mesh, 1, 2);
  const Vertex tail = e.halfedge().vertex(), tip = e.halfedge().tipVertex();
  const Counts before(*mesh);
  Vertex kept = mesh->collapseEdgeTriangular(e);
  expectEdited(*mesh, before, {-1, -2, -1, 0});
  EXPECT_EQ(kept, tip);
  EXPECT_TRUE(tail.isDead());
  EXPECT_EQ(mesh->boundaryLoop(0).degree(), 5u);
}

TEST(ManifoldMutation, CollapseEarCollapsesItsOtherBoundaryEdge) {
  auto mesh = build(kSquare); // vertex 1 has degree 2
  Edge e = edgeFrom(*mesh, 1, 2);
  ASSERT_EQ(e.halfedge().vertex().getIndex(), 1u);
  const Counts before(*mesh);
  Vertex kept = mesh->collapseEdgeTriangular(e);
  expectEdited(*mesh, before, {-1, -2, -1, 0});
  EXPECT_EQ(kept.getIndex(), 1u);
  EXPECT_TRUE(mesh->vertex(0).isDead());
}

TEST(ManifoldMutation, CollapseRefusalsLeaveMeshBitIdentical) {
  struct Case {
    std::vector<std::vector<size_t>> polygons;
    size_t a, b;
    const char* why;
  };
  const std::vector<Case> cases{
      {kSquare, 0, 2, "interior edge, both endpoints on the boundary"},
      {{{0, 1, 2}}, 0, 1, "a boundary loop of three"},
      {kBipyramid, 0, 1, "ring vertex 2 is a third common neighbour"},
  };
  for (const Case& c : cases) {
    auto mesh = build(c.polygons);
    const RawState before(*mesh);
    EXPECT_EQ(mesh->collapseEdgeTriangular(edgeFrom(*mesh, c.a, c.b)), Vertex()) << c.why;
    EXPECT_TRUE(RawState(*mesh) == before) << c.why;
  }
  auto quads = build(meshq_test::planarQuadGrid(2, 2).polygons);
  EXPECT_NE(errorOf([&] { quads->collapseEdgeTriangular(quads->edge(0)); }).find("collapseEdgeTriangular(e_0)"),
            std::string::npos);
}

// ---- removeVertex

TEST(ManifoldMutation, RemoveInteriorVertexMergesItsFaces) {
  auto mesh = build(hexagonFan());
  Vertex c = mesh->vertex(6);
  const Face expected = c.halfedge().face();
  const Counts before(*mesh);
  Face f = mesh->removeVertex(c);
  expectEdited(*mesh, before, {-1, -6, -5, 0});
  EXPECT_EQ(f, expected);
  EXPECT_EQ(f.degree(), 6u);
  // Counter-clockwise like the fan: cyclically 0, 1, ..., 5.
  std::vector<size_t> ring = faceVertices(f);
  for (size_t i = 0; i < 6; i++) EXPECT_EQ(ring[(i + 1) % 6], (ring[i] + 1) % 6);
  EXPECT_TRUE(c.isDead());
}

TEST(ManifoldMutation, RemoveVertexOfOctahedron) {
  auto mesh = build(meshq_test::octahedron().polygons);
  const Counts before(*mesh);
  Face f = mesh->removeVertex(mesh->vertex(4));
  expectEdited(*mesh, before, {-1, -4, -3, 0});
  EXPECT_EQ(f.degree(), 4u);
}

TEST(ManifoldMutation, RemoveVertexRefusals) {
  auto mesh = build(meshq_test::tetrahedron().polygons);
  Face f = mesh->removeVertex(mesh->vertex(3)); // a pillow: two triangles on vertices 0, 1, 2
  ASSERT_NE(f, Face());
  ASSERT_NO_THROW(mesh->validateConnectivity());
  EXPECT_EQ(Counts(*mesh), Counts(3, 3, 2, 0));
  const RawState pillow(*mesh);
  EXPECT_EQ(mesh->removeVertex(mesh->vertex(0)), Face()); // its far edge would occur twice
  EXPECT_TRUE(RawState(*mesh) == pillow);

  auto fan = build(hexagonFan());
  EXPECT_NE(errorOf([&] { fan->removeVertex(fan->vertex(0)); }).find("removeVertex(v_0): a boundary vertex"),
            std::string::npos);
}

// ---- removeEdge

TEST(ManifoldMutation, RemoveEdgeMergesFaces) {
  auto mesh = build(meshq_test::octahedron().polygons);
  Edge e = edgeFrom(*mesh, 0, 2);
  const Face kept = e.halfedge().face();
  const Counts before(*mesh);
  Face f = mesh->removeEdge(e);
  expectEdited(*mesh, before, {0, -1, -1, 0});
  EXPECT_EQ(f, kept);
  EXPECT_EQ(f.degree(), 4u);
}

TEST(ManifoldMutation, RemoveEdgeRefusals) {
  auto mesh = build(meshq_test::tetrahedron().polygons);
  mesh->removeVertex(mesh->vertex(3)); // pillow
  Face quad = mesh->removeEdge(*mesh->edges().begin()); // both faces share all edges: a degenerate quad
  ASSERT_NE(quad, Face());
  ASSERT_NO_THROW(mesh->validateConnectivity());
  // Now an edge has the same face on both sides.
  Edge spike;
  for (Edge e : mesh->edges()) {
    if (e.halfedge().face() == e.halfedge().twin().face()) spike = e;
  }
  ASSERT_NE(spike, Edge());
  const RawState before(*mesh);
  EXPECT_EQ(mesh->removeEdge(spike), Face());
  EXPECT_TRUE(RawState(*mesh) == before);
  // The quad (b, c, a, c) passes twice through c, on the two spikes c-a and c-b. Switching a spike
  // (its halfedges both in the quad) points quad.halfedge() at the spike's old halfedge().
  std::vector<size_t> corners = faceVertices(quad);
  ASSERT_EQ(corners.size(), 4u);
  const size_t c = corners[0] == corners[2] ? corners[0] : corners[1];
  Edge s1 = spike;
  if (s1.halfedge().vertex().getIndex() != c) mesh->switchHalfedgeSides(s1);
  mesh->switchHalfedgeSides(s1);
  ASSERT_NO_THROW(mesh->validateConnectivity());
  ASSERT_EQ(quad.halfedge().vertex().getIndex(), c);
  const RawState fromC(*mesh);
  EXPECT_NE(errorOf([&] { mesh->triangulate(quad); }).find("passes twice through v_" + std::to_string(c)),
            std::string::npos);
  EXPECT_TRUE(RawState(*mesh) == fromC);
  mesh->switchHalfedgeSides(s1); // now from the spike's other end
  ASSERT_NE(quad.halfedge().vertex().getIndex(), c);
  EXPECT_EQ(mesh->triangulate(quad).size(), 2u);
  ASSERT_NO_THROW(mesh->validateConnectivity());

  auto square = build(kSquare);
  Edge boundary = edgeFrom(*square, 0, 1);
  EXPECT_NE(errorOf([&] { square->removeEdge(boundary); })
                .find("removeEdge(e_" + std::to_string(boundary.getIndex()) + "): a boundary edge"),
            std::string::npos);
}

// ---- switchHalfedgeSides

TEST(ManifoldMutation, SwitchHalfedgeSidesMirrorsTheEdge) {
  auto mesh = build(meshq_test::octahedron().polygons);
  Edge e = edgeFrom(*mesh, 0, 2);
  const Vertex tail = e.halfedge().vertex(), tip = e.halfedge().tipVertex();
  const Face fA = e.halfedge().face(), fB = e.halfedge().twin().face();
  const uint64_t tick = mesh->modificationTick();
  Halfedge he = mesh->switchHalfedgeSides(e);
  ASSERT_NO_THROW(mesh->validateConnectivity());
  EXPECT_EQ(he, e.halfedge());
  EXPECT_EQ(he.vertex(), tip);
  EXPECT_EQ(he.tipVertex(), tail);
  EXPECT_EQ(he.face(), fB);
  EXPECT_EQ(he.twin().face(), fA);
  EXPECT_TRUE(mesh->isCompressed()); // nothing created or removed (as in the reference)
  EXPECT_GT(mesh->modificationTick(), tick);

  auto square = build(kSquare);
  EXPECT_NE(errorOf([&] { square->switchHalfedgeSides(edgeFrom(*square, 0, 1)); }).find("a boundary edge"),
            std::string::npos);
}

// ---- removeFaceAlongBoundary

TEST(ManifoldMutation, RemoveFaceAlongBoundaryGrowsTheHole) {
  auto mesh = build(diagonalGrid(3)); // 16 vertices, interior ones 5, 6, 9, 10
  // Face (1, 2, 6): one boundary edge 1-2, apex 6 interior.
  Face f = halfedgeFrom(*mesh, 1, 2).face();
  const Counts before(*mesh);
  const size_t loopDegree = mesh->boundaryLoop(0).degree();
  EXPECT_TRUE(mesh->removeFaceAlongBoundary(f));
  expectEdited(*mesh, before, {0, -1, -1, 0});
  EXPECT_TRUE(f.isDead());
  EXPECT_TRUE(mesh->vertex(6).isBoundary());
  EXPECT_EQ(mesh->boundaryLoop(0).degree(), loopDegree + 1);
}

TEST(ManifoldMutation, RemoveQuadAlongBoundary) {
  auto mesh = build(meshq_test::planarQuadGrid(3, 3).polygons); // face 1 = (1, 2, 6, 5)
  const Counts before(*mesh);
  EXPECT_TRUE(mesh->removeFaceAlongBoundary(mesh->face(1)));
  expectEdited(*mesh, before, {0, -1, -1, 0}); // validates the new boundary vertices 5 and 6
  EXPECT_TRUE(mesh->vertex(5).isBoundary());
  EXPECT_TRUE(mesh->vertex(6).isBoundary());
  EXPECT_EQ(mesh->boundaryLoop(0).degree(), 12u + 2u);
}

TEST(ManifoldMutation, RemoveFaceAlongBoundaryRefusals) {
  auto mesh = build(diagonalGrid(3));
  const RawState before(*mesh);
  EXPECT_FALSE(mesh->removeFaceAlongBoundary(halfedgeFrom(*mesh, 2, 3).face())) << "an ear (two boundary edges)";
  EXPECT_TRUE(RawState(*mesh) == before);
  Face interior = halfedgeFrom(*mesh, 5, 6).face();
  const std::string message = errorOf([&] { mesh->removeFaceAlongBoundary(interior); });
  EXPECT_NE(message.find("removeFaceAlongBoundary(f_" + std::to_string(interior.getIndex()) + "): the face has no"),
            std::string::npos)
      << message;

  // Face (0, 1, 4) of a one-row strip: its apex is on the boundary too (the result would be a bowtie).
  auto strip = build({{0, 1, 4}, {0, 4, 3}, {1, 2, 5}, {1, 5, 4}});
  const RawState stripBefore(*strip);
  EXPECT_FALSE(strip->removeFaceAlongBoundary(strip->face(3)));
  EXPECT_TRUE(RawState(*strip) == stripBefore);
}

// ---- triangulate

TEST(ManifoldMutation, TriangulateQuadGrid) {
  auto mesh = build(meshq_test::planarQuadGrid(4, 3).polygons);
  const Counts before(*mesh);
  std::vector<Face> faces;
  for (Face f : mesh->faces()) faces.push_back(f);
  for (Face f : faces) {
    std::vector<Face> out = mesh->triangulate(f);
    ASSERT_EQ(out.size(), 2u);
    EXPECT_EQ(out[0], f);
  }
  expectEdited(*mesh, before, {0, before.f, before.f, 0});
  EXPECT_TRUE(mesh->isTriangular());
}

TEST(ManifoldMutation, TriangulateHexagonIsAFan) {
  auto mesh = build({{0, 1, 2, 3, 4, 5}});
  Face f = mesh->face(0);
  std::vector<Face> out = mesh->triangulate(f);
  ASSERT_NO_THROW(mesh->validateConnectivity());
  ASSERT_EQ(out.size(), 4u);
  EXPECT_EQ(out[0], f);
  // New faces in fan order (0 1 2), (0 2 3), (0 3 4); f ends as the last triangle (0 4 5).
  std::vector<std::set<size_t>> corners;
  for (Face g : out) {
    std::vector<size_t> c = faceVertices(g);
    corners.push_back(std::set<size_t>(c.begin(), c.end()));
  }
  EXPECT_EQ(corners[0], (std::set<size_t>{0, 4, 5}));
  EXPECT_EQ(corners[1], (std::set<size_t>{0, 1, 2}));
  EXPECT_EQ(corners[2], (std::set<size_t>{0, 2, 3}));
  EXPECT_EQ(corners[3], (std::set<size_t>{0, 3, 4}));
  EXPECT_EQ(mesh->triangulate(out[1]), std::vector<Face>{out[1]}); // a triangle: as is
  EXPECT_EQ(Counts(*mesh), Counts(6, 9, 4, 1));
}

TEST(ManifoldMutation, TriangulateRealPolygonMesh) {
  MESHQ_REQUIRE_SHARED_MESHES();
  std::unique_ptr<ManifoldSurfaceMesh> mesh;
  std::unique_ptr<VertexPositionGeometry> geometry;
  std::tie(mesh, geometry) = readManifoldSurfaceMesh(meshq_test::sharedMeshPath("dodecahedron_poly.obj"));
  const Counts before(*mesh);
  long extraFaces = 0;
  std::vector<Face> faces;
  for (Face f : mesh->faces()) {
    faces.push_back(f);
    extraFaces += long(f.degree()) - 3;
  }
  for (Face f : faces) mesh->triangulate(f);
  expectEdited(*mesh, before, {0, extraFaces, extraFaces, 0});
  EXPECT_TRUE(mesh->isTriangular());
  mesh->compress();
  ASSERT_NO_THROW(mesh->validateConnectivity());
}

// ---- The direct splitEdgeTriangular and triangulate against their definitions

namespace {

// splitEdgeTriangular as the reference defines it: insertVertexAlongEdge, then connectVertices
// across the triangle on each side of the edge.
Halfedge splitByComposition(ManifoldSurfaceMesh& mesh, Edge e) {
  Halfedge he = mesh.insertVertexAlongEdge(e);
  mesh.connectVertices(he, he.next().next());
  if (he.twin().isInterior()) {
    Halfedge heFirst = he.twin().next();
    mesh.connectVertices(heFirst, heFirst.next().next());
  }
  return he;
}

// triangulate as the reference defines it: a fan of connectVertices from f.halfedge()'s tail.
std::vector<Face> triangulateByComposition(ManifoldSurfaceMesh& mesh, Face f) {
  std::vector<Halfedge> sides;
  for (Halfedge he : f.adjacentHalfedges()) sides.push_back(he);
  std::vector<Face> faces{f};
  Halfedge connectHe = f.halfedge();
  for (size_t i = 2; i + 1 < sides.size(); i++) {
    connectHe = mesh.connectVertices(connectHe, sides[i]);
    faces.push_back(connectHe.twin().face());
  }
  return faces;
}

// A closed n-gonal prism: caps 0 .. n-1 (bottom, facing down) and n .. 2n-1, n quads between.
std::vector<std::vector<size_t>> prism(size_t n) {
  std::vector<std::vector<size_t>> polygons(2);
  for (size_t i = 0; i < n; i++) {
    polygons[0].push_back(n - 1 - i);
    polygons[1].push_back(n + i);
    polygons.push_back({i, (i + 1) % n, n + (i + 1) % n, n + i});
  }
  return polygons;
}

} // namespace

TEST(ManifoldMutation, SplitEqualsItsCompositionBitForBit) {
  // Random edges (old and new) of a grid with boundary and of a closed sphere, split on two copies
  // in lockstep through several growths of every buffer: every array, counter and capacity agrees.
  for (const auto& polygons : {diagonalGrid(5), meshq_test::icosphere(1).polygons}) {
    auto direct = build(polygons), composed = build(polygons);
    std::mt19937_64 rng(18);
    const size_t nSplits = 4 * direct->nEdges();
    size_t boundarySplits = 0;
    for (size_t k = 0; k < nSplits; k++) {
      const size_t e = rng() % direct->nEdges(); // splits remove nothing: every index is live
      boundarySplits += direct->edge(e).isBoundary() ? 1 : 0;
      const Halfedge he = direct->splitEdgeTriangular(direct->edge(e));
      ASSERT_EQ(he.getIndex(), splitByComposition(*composed, composed->edge(e)).getIndex()) << "split " << k;
      ASSERT_TRUE(RawState(*direct) == RawState(*composed)) << "split " << k << " of e_" << e;
    }
    ASSERT_NO_THROW(direct->validateConnectivity());
    EXPECT_TRUE(direct->isTriangular());
    EXPECT_EQ(direct->nFaces(), polygons.size() + 2 * nSplits - boundarySplits);
  }
}

TEST(ManifoldMutation, TriangulateEqualsItsCompositionBitForBit) {
  // Quads, a hexagon and prisms whose caps have 5 to 40 sides, triangulated face by face on two
  // copies in lockstep: the same faces returned, every array, counter and capacity equal.
  std::vector<std::vector<std::vector<size_t>>> meshes{meshq_test::planarQuadGrid(7, 5).polygons,
                                                       {{0, 1, 2, 3, 4, 5}}};
  for (size_t n : {5, 16, 17, 40}) meshes.push_back(prism(n));
  for (const auto& polygons : meshes) {
    auto direct = build(polygons), composed = build(polygons);
    long extraFaces = 0;
    for (size_t f = 0; f < polygons.size(); f++) {
      extraFaces += long(polygons[f].size()) - 3;
      const std::vector<Face> a = direct->triangulate(direct->face(f));
      const std::vector<Face> b = triangulateByComposition(*composed, composed->face(f));
      ASSERT_EQ(a.size(), polygons[f].size() - 2);
      ASSERT_EQ(a.size(), b.size());
      for (size_t i = 0; i < a.size(); i++) ASSERT_EQ(a[i].getIndex(), b[i].getIndex()) << "face " << f;
      ASSERT_TRUE(RawState(*direct) == RawState(*composed)) << "face " << f << " of degree " << polygons[f].size();
    }
    ASSERT_NO_THROW(direct->validateConnectivity());
    EXPECT_TRUE(direct->isTriangular());
    EXPECT_EQ(long(direct->nFaces()), long(polygons.size()) + extraFaces);
  }
}

// ---- Dead and foreign elements

TEST(ManifoldMutation, DeadOrForeignElementsThrowNamingThem) {
  auto mesh = build(meshq_test::icosahedron().polygons);
  Edge e = mesh->edge(7);
  const Vertex gone = e.halfedge().vertex();
  const Face goneFace = e.halfedge().face();
  ASSERT_NE(mesh->collapseEdgeTriangular(e), Vertex());
  const RawState before(*mesh);
  const std::string deadEdge = "(" + std::to_string(e) + "): the element is dead";
  const std::string deadVertex = "(" + std::to_string(gone) + "): the element is dead";
  const std::string deadFace = "(" + std::to_string(goneFace) + "): the element is dead";
  EXPECT_NE(errorOf([&] { mesh->splitEdgeTriangular(e); }).find("splitEdgeTriangular" + deadEdge), std::string::npos);
  EXPECT_NE(errorOf([&] { mesh->collapseEdgeTriangular(e); }).find(deadEdge), std::string::npos);
  EXPECT_NE(errorOf([&] { mesh->insertVertexAlongEdge(e); }).find(deadEdge), std::string::npos);
  EXPECT_NE(errorOf([&] { mesh->separateEdge(e); }).find(deadEdge), std::string::npos);
  EXPECT_NE(errorOf([&] { mesh->removeEdge(e); }).find(deadEdge), std::string::npos);
  EXPECT_NE(errorOf([&] { mesh->switchHalfedgeSides(e); }).find(deadEdge), std::string::npos);
  EXPECT_NE(errorOf([&] { mesh->removeVertex(gone); }).find("removeVertex" + deadVertex), std::string::npos);
  EXPECT_NE(errorOf([&] { mesh->insertVertex(goneFace); }).find(deadFace), std::string::npos);
  EXPECT_NE(errorOf([&] { mesh->triangulate(goneFace); }).find(deadFace), std::string::npos);
  EXPECT_NE(errorOf([&] { mesh->removeFaceAlongBoundary(goneFace); }).find(deadFace), std::string::npos);
  EXPECT_NE(errorOf([&] { mesh->insertVertex(mesh->face(1000)); }).find("(f_1000): the element is dead"),
            std::string::npos); // beyond the buffers
  auto other = build(meshq_test::icosahedron().polygons);
  EXPECT_NE(errorOf([&] { mesh->splitEdgeTriangular(other->edge(0)); }).find("(e_0): the element is not of this mesh"),
            std::string::npos);
  EXPECT_TRUE(RawState(*mesh) == before);
}

// ---- Whole-mesh edits

namespace {
// Each face as its vertex cycle rotated to start at its smallest vertex.
std::set<std::vector<size_t>> faceCycles(SurfaceMesh& mesh) {
  std::set<std::vector<size_t>> out;
  for (const std::vector<size_t>& f : mesh.getFaceVertexList()) {
    const size_t k = size_t(std::min_element(f.begin(), f.end()) - f.begin());
    std::vector<size_t> rotated(f.begin() + k, f.end());
    rotated.insert(rotated.end(), f.begin(), f.begin() + k);
    out.insert(rotated);
  }
  return out;
}
} // namespace

TEST(ManifoldMutation, SplitEveryEdgeOfASphereThenCollapseBack) {
  auto mesh = build(meshq_test::icosphere(2).polygons);
  const Counts before(*mesh);
  ASSERT_EQ(before, Counts(162, 480, 320, 0));
  const std::set<std::vector<size_t>> originalFaces = faceCycles(*mesh);
  std::vector<size_t> splitEdges;
  for (Edge e : mesh->edges()) splitEdges.push_back(e.getIndex());
  for (size_t k = 0; k < splitEdges.size(); k++) {
    Halfedge he = mesh->splitEdgeTriangular(mesh->edge(splitEdges[k]));
    ASSERT_EQ(he.vertex().getIndex(), 162 + k);
  }
  expectEdited(*mesh, before, {480, 3 * 480, 2 * 480, 0});
  mesh->compress(); // nothing was removed: every index stays
  ASSERT_NO_THROW(mesh->validateConnectivity());
  EXPECT_TRUE(mesh->isCompressed());
  EXPECT_EQ(Counts(*mesh), Counts(162 + 480, 4 * 480, 320 + 2 * 480, 0));
  EXPECT_EQ(mesh->nHalfedgesCapacity(), 2u * 4 * 480);

  // Collapse back, last split first: split k's edge runs from its new vertex to the old tip, and
  // collapsing it removes that vertex and restores the mesh as it was before split k.
  for (size_t k = splitEdges.size(); k-- > 0;) {
    Edge e = mesh->edge(splitEdges[k]);
    ASSERT_EQ(e.halfedge().vertex().getIndex(), 162 + k);
    const Vertex tip = e.halfedge().tipVertex();
    ASSERT_EQ(mesh->collapseEdgeTriangular(e), tip) << "split " << k;
    ASSERT_TRUE(mesh->vertex(162 + k).isDead());
  }
  expectEdited(*mesh, Counts(162 + 480, 4 * 480, 320 + 2 * 480, 0), {-480, -3 * 480, -2 * 480, 0});
  mesh->compress();
  ASSERT_NO_THROW(mesh->validateConnectivity());
  EXPECT_EQ(faceCycles(*mesh), originalFaces); // the same triangles on the same vertices
}

namespace {

// Containers holding each element's own index: checked after every edit (new elements hold the
// default and are labelled then) and across compress() (labels follow their elements).
struct Labels {
  VertexData<size_t> v;
  EdgeData<size_t> e;
  FaceData<size_t> f;
  HalfedgeData<size_t> h;
  explicit Labels(ManifoldSurfaceMesh& mesh)
      : v(mesh, INVALID_IND), e(mesh, INVALID_IND), f(mesh, INVALID_IND), h(mesh, INVALID_IND) {
    label(mesh);
  }
  template <typename Range, typename Data>
  static std::string check(Range range, Data& data, const char* kind) {
    for (auto x : range) {
      if (data[x] == INVALID_IND) data[x] = x.getIndex();
      if (data[x] != x.getIndex()) {
        return std::string(kind) + " " + std::to_string(x.getIndex()) + " holds " + std::to_string(data[x]);
      }
    }
    return "";
  }
  std::string label(ManifoldSurfaceMesh& mesh) {
    return check(mesh.vertices(), v, "vertex") + check(mesh.edges(), e, "edge") + check(mesh.faces(), f, "face") +
           check(mesh.halfedges(), h, "halfedge");
  }
  // compress(), checking that the live elements' labels moved with them (in order); then relabel.
  template <typename Range, typename Data>
  static std::vector<size_t> inOrder(Range range, Data& data) {
    std::vector<size_t> out;
    for (auto x : range) out.push_back(data[x]);
    return out;
  }
  std::string compress(ManifoldSurfaceMesh& mesh) {
    auto vs = inOrder(mesh.vertices(), v), es = inOrder(mesh.edges(), e), fs = inOrder(mesh.faces(), f),
         hs = inOrder(mesh.halfedges(), h);
    mesh.compress();
    if (inOrder(mesh.vertices(), v) != vs || inOrder(mesh.edges(), e) != es || inOrder(mesh.faces(), f) != fs ||
        inOrder(mesh.halfedges(), h) != hs) {
      return "labels did not follow compress()";
    }
    for (Vertex x : mesh.vertices()) v[x] = x.getIndex();
    for (Edge x : mesh.edges()) e[x] = x.getIndex();
    for (Face x : mesh.faces()) f[x] = x.getIndex();
    for (Halfedge x : mesh.halfedges()) h[x] = x.getIndex();
    return "";
  }
};

// Runs a seeded sequence with every check after every edit; returns the number of edits applied.
int runCheckedSequence(ManifoldSurfaceMesh& mesh, uint64_t seed, int nEdits, bool withCuts) {
  Labels labels(mesh);
  std::mt19937_64 compressDice(seed * 7 + 1);
  int applied = 0, step = 0;
  const int chi = mesh.eulerCharacteristic();
  seededEdits(mesh, seed, nEdits, withCuts, [&](const std::string& op, bool changed) {
    step++;
    if (changed) applied++;
    if (::testing::Test::HasFatalFailure()) return;
    const std::string where = "edit " + std::to_string(step) + " (" + op + ")";
    ASSERT_NO_THROW(mesh.validateConnectivity()) << where;
    ASSERT_EQ(mesh.eulerCharacteristic(), chi) << where;
    ASSERT_TRUE(mesh.isTriangular()) << where;
    ASSERT_EQ(labels.label(mesh), "") << where;
    if (compressDice() % 50 == 0) {
      ASSERT_EQ(labels.compress(mesh), "") << where;
      ASSERT_TRUE(mesh.isCompressed());
      ASSERT_NO_THROW(mesh.validateConnectivity()) << where << " then compress()";
    }
  });
  return applied;
}

} // namespace

TEST(ManifoldMutation, RandomEditsOnGeneratedMeshes) {
  struct Case {
    const char* name;
    std::vector<std::vector<size_t>> polygons;
    bool withCuts;
  };
  const std::vector<Case> cases{
      {"icosphere(2)", meshq_test::icosphere(2).polygons, false},
      {"icosphere(2) with cuts", meshq_test::icosphere(2).polygons, true},
      {"torus", meshq_test::torus(1., 0.3, 16, 10).polygons, true},
      {"cylinder", meshq_test::cylinder(1., 2., 12, 6).polygons, true},
      {"grid", diagonalGrid(10), true},
      {"annulus", meshq_test::annulus(0.5, 1., 16, 4).polygons, true},
  };
  for (const Case& c : cases) {
    for (uint64_t seed : {1u, 2u, 3u}) {
      auto mesh = build(c.polygons);
      const int applied = runCheckedSequence(*mesh, seed, 1500, c.withCuts);
      ASSERT_FALSE(HasFatalFailure()) << c.name << " seed " << seed;
      EXPECT_GT(applied, 800) << c.name << " seed " << seed; // the sequence really edits
      mesh->compress();
      ASSERT_NO_THROW(mesh->validateConnectivity()) << c.name;
    }
  }
}

TEST(ManifoldMutation, RandomEditsOnRealMeshes) {
  MESHQ_REQUIRE_SHARED_MESHES();
  for (const char* name : {"sphere_small.ply", "bob_small.ply", "cat_head.obj"}) {
    std::unique_ptr<ManifoldSurfaceMesh> mesh;
    std::unique_ptr<VertexPositionGeometry> geometry;
    std::tie(mesh, geometry) = readManifoldSurfaceMesh(meshq_test::sharedMeshPath(name));
    ASSERT_TRUE(mesh->isTriangular()) << name;
    const int applied = runCheckedSequence(*mesh, 11, 1000, mesh->hasBoundary());
    ASSERT_FALSE(HasFatalFailure()) << name;
    EXPECT_GT(applied, 500) << name;
  }
}

// ---- Comparison with geometry-central
//
// The expected connectivity below was produced by geometry-central (commit 56152a8 of
// github.com/nmwsharp/geometry-central) running the edit driver above, its text compiled
// unchanged against geometry-central in a throwaway program outside this repository: build
// ManifoldSurfaceMesh(polygons), seededEdits(mesh, seed, nEdits, withCuts, no-op), compress(),
// then print getFaceVertexList() and, per edge in order, e.halfedge()'s (tail, tip). Equal lists
// mean every choice (which element each operation reuses, where new ones go, each halfedge()
// pointer the driver's next choice depends on) matched along the way.

namespace {
struct ReferenceRun {
  const char* name;
  uint64_t seed;
  int nEdits;
  bool withCuts;
  std::vector<std::vector<size_t>> faces, edges;
};
const std::vector<ReferenceRun> kReferenceRuns{
{"icosahedron", 5, 80, false,
 {{8,2,3},{9,4,2},{12,6,3},{5,2,4},{3,2,16},{5,1,13},{11,1,10},{1,5,4},{15,0,6},{8,3,6},{4,0,3},{10,4,3},{14,7,12},
  {0,8,6},{9,0,4},{0,9,2},{4,10,1},{1,11,3},{11,10,3},{7,6,12},{14,3,0},{17,1,3},{17,5,13},{7,14,0},{3,14,12},
  {6,7,15},{0,15,7},{2,5,16},{5,3,16},{2,8,0},{1,17,13},{5,17,3},},
 {{0,3},{2,0},{2,5},{2,3},{9,2},{7,0},{2,4},{5,1},{5,4},{3,5},{3,1},{10,1},{3,4},{8,6},{6,0},{6,3},{4,1},{12,7},
  {6,7},{8,0},{8,3},{9,0},{9,4},{4,0},{3,10},{10,4},{11,3},{10,11},{11,1},{3,12},{12,6},{14,0},{1,13},{17,13},
  {5,13},{12,14},{14,7},{14,3},{6,15},{7,15},{15,0},{2,16},{5,16},{3,16},{8,2},{3,17},{17,1},{17,5},}},
{"icosahedron with cuts", 6, 80, true,
 {{26,5,0},{4,5,8},{11,12,5},{24,18,17},{19,3,6},{1,5,12},{3,5,1},{25,11,2},{20,3,4},{13,24,9},{11,6,2},{13,16,1},
  {21,24,13},{6,7,14},{1,10,15},{26,6,11},{18,24,17},{24,18,9},{15,13,1},{16,13,9},{3,19,4},{22,19,6},{14,7,2},
  {24,21,10},{6,14,2},{3,7,6},{1,7,3},{23,1,16},{23,9,24},{18,24,9},{19,22,0},{9,23,16},{23,7,1},{0,4,19},{4,0,5},
  {11,25,12},{6,26,0},{5,26,11},{5,3,8},{21,15,10},{13,15,21},},
 {{0,6},{11,5},{5,0},{19,4},{12,11},{7,6},{4,3},{3,6},{3,1},{5,1},{5,12},{10,24},{7,2},{3,8},{5,8},{16,9},{24,9},
  {1,10},{13,9},{8,4},{22,0},{25,12},{11,2},{26,0},{12,1},{21,13},{13,1},{24,13},{2,14},{6,14},{7,14},{1,15},
  {10,15},{1,16},{11,6},{18,17},{24,17},{9,18},{18,24},{13,16},{6,19},{19,3},{19,0},{4,20},{20,3},{10,21},{21,24},
  {6,2},{7,3},{7,1},{23,16},{24,9},{24,18},{6,22},{22,19},{24,23},{23,9},{23,1},{4,5},{23,7},{0,4},{2,25},{25,11},
  {11,26},{26,6},{26,5},{3,5},{15,21},{15,13},{21,15},}},
{"diagonalGrid(4) with cuts", 7, 80, true,
 {{0,1,6},{6,7,23},{36,2,3},{7,2,8},{3,37,32},{34,3,15},{22,10,12},{23,10,5},{10,13,12},{14,13,10},{16,11,17},
  {12,13,20},{18,12,25},{19,14,15},{13,29,20},{11,21,17},{33,24,17},{38,22,9},{7,10,23},{30,28,21},{17,24,12},
  {26,14,35},{5,10,22},{12,24,28},{24,21,28},{34,7,8},{9,30,21},{26,15,14},{7,15,10},{14,19,13},{30,31,28},
  {28,31,12},{6,23,5},{7,6,1},{32,4,15},{15,3,32},{17,21,33},{24,33,21},{31,30,9},{9,12,31},{36,34,8},{7,34,15},
  {12,9,22},{14,10,35},{10,26,35},{2,36,8},{34,36,3},{12,18,17},{15,26,10},{29,13,19},{22,38,27},},
 {{0,1},{1,6},{6,0},{5,6},{7,2},{1,7},{2,3},{36,8},{8,2},{8,7},{3,37},{4,15},{15,3},{5,10},{22,9},{38,27},{7,10},
  {34,8},{10,12},{11,21},{13,10},{13,12},{14,10},{14,13},{15,14},{12,17},{17,11},{17,16},{16,11},{13,20},{20,12},
  {19,13},{29,20},{15,19},{18,17},{25,18},{30,21},{21,9},{21,17},{27,22},{22,12},{6,23},{7,23},{10,23},{21,24},
  {12,24},{24,17},{12,25},{10,26},{22,10},{22,5},{12,28},{24,28},{21,28},{26,14},{19,29},{30,9},{30,28},{15,10},
  {15,7},{19,14},{12,31},{31,9},{31,28},{5,23},{6,7},{37,32},{15,32},{3,32},{17,33},{21,33},{33,24},{30,31},{15,34},
  {34,3},{34,7},{9,12},{14,35},{10,35},{26,35},{3,36},{2,36},{36,34},{18,12},{26,15},{32,4},{13,29},{9,38},{38,22},}
  },
{"diagonalGrid(4) with cuts, long", 8, 400, true,
 {{43,23,2},{99,22,74},{14,6,8},{12,6,14},{39,8,9},{33,23,9},{52,11,32},{6,12,15},{67,6,37},{65,7,6},{91,5,25},
  {40,7,10},{7,19,15},{23,63,2},{46,3,34},{9,17,22},{54,8,6},{94,92,17},{26,22,29},{3,67,64},{77,51,27},{12,52,32},
  {41,0,62},{31,27,18},{102,42,31},{27,31,73},{55,21,12},{33,16,23},{44,4,34},{56,49,35},{87,45,35},{22,26,74},
  {21,32,78},{37,62,0},{64,37,0},{38,40,89},{86,34,4},{50,8,66},{7,40,81},{71,41,25},{31,42,51},{23,43,20},
  {60,23,24},{69,33,9},{34,23,44},{76,23,47},{101,70,35},{17,9,8},{86,17,46},{20,24,23},{13,50,39},{8,48,13},
  {49,3,53},{82,68,3},{57,8,61},{17,70,98},{97,42,58},{31,51,30},{12,7,15},{68,49,53},{50,13,48},{23,16,47},
  {56,8,96},{49,54,6},{12,32,55},{21,55,32},{8,56,35},{54,49,103},{75,57,72},{8,57,48},{27,0,84},{51,59,30},
  {77,30,59},{80,23,60},{91,41,7},{8,50,61},{72,61,50},{41,62,6},{79,23,85},{79,2,63},{0,27,64},{7,65,19},{8,39,66},
  {39,50,66},{6,67,3},{64,67,37},{3,68,53},{49,68,35},{7,12,21},{83,74,69},{99,83,9},{74,33,69},{35,70,8},
  {61,72,93},{48,75,72},{30,90,31},{90,27,73},{75,48,57},{23,76,44},{51,77,59},{30,77,95},{78,28,36},{63,23,79},
  {79,1,2},{41,6,88},{23,80,9},{40,5,81},{5,7,81},{17,92,3},{68,82,35},{9,83,69},{0,18,84},{18,27,84},{17,86,4},
  {34,86,46},{35,17,87},{17,98,87},{6,7,88},{7,41,88},{40,10,89},{10,38,89},{3,49,6},{36,21,78},{31,90,73},
  {27,90,30},{5,91,7},{41,91,25},{3,46,17},{94,17,35},{3,92,82},{72,57,93},{57,61,93},{82,94,35},{77,27,95},
  {27,30,95},{8,54,96},{54,56,96},{50,48,72},{42,97,51},{83,99,74},{22,99,9},{49,56,100},{56,54,100},{70,101,98},
  {42,102,58},{92,94,82},{70,17,8},{49,100,103},{100,54,103},{62,37,6},},
 {{1,2},{6,3},{8,6},{9,8},{21,7},{10,40},{38,40},{36,21},{13,8},{9,23},{8,14},{14,6},{14,12},{12,7},{12,6},{23,85},
  {12,15},{15,6},{15,7},{23,16},{19,15},{7,6},{5,25},{0,27},{64,3},{7,5},{40,5},{17,9},{4,17},{0,18},{22,29},
  {65,19},{19,7},{43,20},{20,23},{7,10},{17,22},{23,2},{20,24},{80,9},{47,23},{34,23},{22,74},{41,25},{25,71},
  {91,7},{39,13},{9,22},{70,8},{56,35},{17,3},{26,74},{29,26},{64,0},{18,27},{30,27},{21,12},{11,32},{12,52},
  {31,30},{18,31},{102,58},{16,47},{31,27},{21,32},{12,32},{74,33},{33,23},{33,9},{3,34},{34,4},{17,35},{82,3},
  {35,8},{26,22},{28,36},{37,6},{67,3},{0,37},{62,6},{64,37},{10,38},{86,4},{9,39},{39,8},{7,40},{6,41},{71,41},
  {51,42},{42,58},{31,42},{2,43},{23,43},{24,23},{69,9},{34,44},{23,44},{76,44},{17,98},{45,35},{46,17},{34,46},
  {44,4},{50,48},{13,48},{8,48},{49,6},{35,49},{39,50},{50,8},{8,17},{30,51},{97,51},{51,31},{52,11},{52,32},
  {68,53},{49,53},{53,3},{101,98},{13,50},{6,54},{54,8},{49,54},{12,55},{32,55},{55,21},{54,56},{8,56},{56,49},
  {72,57},{48,57},{57,8},{51,27},{77,59},{59,51},{59,30},{24,60},{60,23},{7,41},{8,61},{50,61},{57,61},{0,62},
  {62,41},{63,23},{79,63},{2,63},{27,64},{6,65},{65,7},{8,66},{39,66},{50,66},{37,67},{6,67},{67,64},{35,68},{68,3},
  {68,49},{99,74},{74,69},{69,33},{98,70},{70,35},{41,0},{50,72},{72,61},{48,75},{31,73},{90,73},{27,73},{33,16},
  {72,75},{75,57},{47,76},{76,23},{27,77},{77,51},{77,30},{32,78},{78,28},{36,78},{85,79},{79,23},{79,2},{60,80},
  {80,23},{40,81},{5,81},{7,81},{35,82},{17,92},{82,68},{69,83},{83,74},{83,9},{0,84},{18,84},{27,84},{79,1},
  {46,86},{86,17},{86,34},{35,87},{17,87},{98,87},{6,88},{7,88},{41,88},{40,89},{10,89},{38,89},{49,3},{78,21},
  {30,90},{90,31},{90,27},{25,91},{91,5},{91,41},{46,3},{82,92},{94,35},{92,3},{72,93},{57,93},{61,93},{94,82},
  {94,17},{77,95},{27,95},{30,95},{8,96},{54,96},{56,96},{72,48},{58,97},{97,42},{87,45},{9,99},{99,83},{99,22},
  {49,100},{56,100},{54,100},{35,101},{101,70},{31,102},{102,42},{94,92},{17,70},{49,103},{100,103},{54,103},
  {37,62},}},
};
} // namespace

TEST(ManifoldMutation, SeededEditsMatchGeometryCentral) {
  for (const ReferenceRun& run : kReferenceRuns) {
    const std::string name = run.name;
    auto mesh = build(name.rfind("icosahedron", 0) == 0 ? meshq_test::icosahedron().polygons : diagonalGrid(4));
    seededEdits(*mesh, run.seed, run.nEdits, run.withCuts, [&](const std::string& op, bool) {
      ASSERT_NO_THROW(mesh->validateConnectivity()) << name << " after " << op;
    });
    mesh->compress();
    ASSERT_NO_THROW(mesh->validateConnectivity()) << name;
    EXPECT_EQ(mesh->getFaceVertexList(), run.faces) << name;
    std::vector<std::vector<size_t>> edges;
    for (Edge e : mesh->edges()) edges.push_back({e.firstVertex().getIndex(), e.secondVertex().getIndex()});
    EXPECT_EQ(edges, run.edges) << name;
  }
}
