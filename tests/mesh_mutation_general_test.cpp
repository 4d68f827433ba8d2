// Mutations of SurfaceMesh (src/mesh/surface_mesh_mutation.cpp): flip on general and manifold
// meshes; invertOrientation, duplicateFace, separateToNewEdge, separateNonmanifoldEdges /
// Vertices and greedilyOrientFaces on general meshes.
// - Hand-built meshes with their expected connectivity (vertex lists, counts, Euler
//   characteristic, orientation and manifold predicates), failure returns and errors.
// - Seeded random edit sequences with validateConnectivity() after every edit, compress() at
//   random points and MeshData containers that must keep mapping each element to its own label.
// - The repair chain (separate edges, separate vertices, orient) on the non-manifold shared meshes.
// - Connectivity hashes of fixed seeded edit sequences, recorded from geometry-central.

#include "geometrycentral/surface/manifold_surface_mesh.h"
#include "geometrycentral/surface/meshio.h"

#include "test_support.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <algorithm>
#include <filesystem>
#include <numeric>
#include <random>

using namespace geometrycentral;
using namespace geometrycentral::surface;
using namespace meshq_test;

namespace {

std::unique_ptr<SurfaceMesh> general(const std::vector<std::vector<size_t>>& polygons) {
  return std::make_unique<SurfaceMesh>(polygons);
}
std::unique_ptr<ManifoldSurfaceMesh> manifold(const std::vector<std::vector<size_t>>& polygons) {
  return std::make_unique<ManifoldSurfaceMesh>(polygons);
}

using FaceList = std::vector<std::vector<size_t>>;

// Everything an edit may change, read through the raw arrays and the handles.
struct Snapshot {
  std::vector<size_t> next, vertex, face, edge, sibling, vertexHe, faceHe, edgeHe, counts;
  std::vector<bool> orientation;
  bool compressed;
  bool operator==(const Snapshot& o) const {
    return next == o.next && vertex == o.vertex && face == o.face && edge == o.edge && sibling == o.sibling &&
           vertexHe == o.vertexHe && faceHe == o.faceHe && edgeHe == o.edgeHe && counts == o.counts &&
           orientation == o.orientation && compressed == o.compressed;
  }
};

Snapshot snapshot(SurfaceMesh& m) {
  Snapshot s{m.rawHalfedgeNext(), m.rawHalfedgeVertex(), m.rawHalfedgeFace(), m.rawHalfedgeEdge(),
             m.rawHalfedgeSibling(), m.rawVertexHalfedge(), m.rawFaceHalfedge(), m.rawEdgeHalfedge(),
             {m.nVertices(), m.nEdges(), m.nFaces(), m.nHalfedges(), m.nCorners(), m.nBoundaryLoops()},
             {}, m.isCompressed()};
  for (Halfedge h : m.halfedges()) s.orientation.push_back(h.orientation());
  return s;
}

int chi(SurfaceMesh& m) { return m.eulerCharacteristic(); }

// Cyclic order of a face's vertex list, reversed or not, is what orientation comparisons need.
bool sameCycle(std::vector<size_t> a, const std::vector<size_t>& b) {
  for (size_t r = 0; r < a.size(); r++) {
    if (a == b) return true;
    std::rotate(a.begin(), a.begin() + 1, a.end());
  }
  return false;
}
std::vector<size_t> reversed(std::vector<size_t> a) {
  std::reverse(a.begin(), a.end());
  return a;
}

// ---- Containers holding their own element's index: after edits each live element must still
// read its index (new elements first read the default, INVALID_IND); this mesh's edits delete
// nothing, so compress() keeps every index, and the containers must survive its shrinking too.
struct Labels {
  VertexData<size_t> v;
  HalfedgeData<size_t> h;
  CornerData<size_t> c;
  EdgeData<size_t> e;
  FaceData<size_t> f;
  explicit Labels(SurfaceMesh& m)
      : v(m, INVALID_IND), h(m, INVALID_IND), c(m, INVALID_IND), e(m, INVALID_IND), f(m, INVALID_IND) {
    check(m, 0, 0, 0, 0, 0);
  }
  size_t nV = 0, nH = 0, nE = 0, nF = 0;
  // Elements below the previous index sizes must read their own index; newer ones the default.
  template <typename Data, typename Range>
  static void checkOne(Data& data, Range range, size_t oldSize, const char* kind) {
    for (auto x : range) {
      const size_t want = x.getIndex() < oldSize ? x.getIndex() : INVALID_IND;
      ASSERT_EQ(data[x], want) << kind << " " << x.getIndex();
      data[x] = x.getIndex();
    }
  }
  void check(SurfaceMesh& m, size_t oldV, size_t oldH, size_t oldE, size_t oldF, size_t oldC) {
    checkOne(v, m.vertices(), oldV, "vertex");
    checkOne(h, m.halfedges(), oldH, "halfedge");
    checkOne(c, m.corners(), oldC, "corner");
    checkOne(e, m.edges(), oldE, "edge");
    checkOne(f, m.faces(), oldF, "face");
    nV = m.vertexIndexSize();
    nH = m.halfedgeIndexSize();
    nE = m.edgeIndexSize();
    nF = m.faceIndexSize();
  }
  void check(SurfaceMesh& m) { check(m, nV, nH, nE, nF, nH); }
};

// After every edit: the whole invariant check, the containers, and after compress() tight buffers.
struct EditChecker {
  SurfaceMesh& mesh;
  Labels labels;
  size_t edits = 0;
  explicit EditChecker(SurfaceMesh& m) : mesh(m), labels(m) {}
  void operator()() {
    edits++;
    ASSERT_NO_THROW(mesh.validateConnectivity()) << "after edit " << edits;
    labels.check(mesh);
    if (mesh.isCompressed()) {
      ASSERT_EQ(mesh.nVerticesCapacity(), mesh.vertexIndexSize());
      ASSERT_EQ(mesh.nFacesCapacity(), mesh.nFaces());
    }
  }
};

// ---- Seeded edit sequences, shared with the geometry-central program that recorded the hashes
// below (the same draws from std::mt19937_64, whose output the standard fixes).

uint64_t connectivityHash(SurfaceMesh& mesh) {
  // FNV-1a over the compressed connectivity: counts, then per halfedge next, vertex, edge,
  // sibling, face (boundary loops offset by 10^9), whether it runs along its edge's halfedge();
  // then the halfedge of each vertex, edge, face and boundary loop.
  mesh.compress();
  uint64_t h = 1469598103934665603ull;
  auto add = [&](uint64_t x) {
    h ^= x;
    h *= 1099511628211ull;
  };
  for (size_t n : {mesh.nVertices(), mesh.nEdges(), mesh.nFaces(), mesh.nHalfedges(), mesh.nBoundaryLoops()}) add(n);
  for (Halfedge he : mesh.halfedges()) {
    add(he.next().getIndex());
    add(he.vertex().getIndex());
    add(he.edge().getIndex());
    add(he.sibling().getIndex());
    add(he.isInterior() ? he.face().getIndex() : 1000000000ull + he.face().asBoundaryLoop().getIndex());
    add(he.orientation() == he.edge().halfedge().orientation());
  }
  for (Vertex v : mesh.vertices()) add(v.halfedge().getIndex());
  for (Edge e : mesh.edges()) add(e.halfedge().getIndex());
  for (Face f : mesh.faces()) add(f.halfedge().getIndex());
  for (BoundaryLoop bl : mesh.boundaryLoops()) add(bl.halfedge().getIndex());
  return h;
}

// Flips of random edges (a flip creates and deletes nothing, so edge(i), i < nEdges(), is live).
template <typename AfterEdit>
size_t flipSequence(SurfaceMesh& mesh, uint64_t seed, size_t steps, AfterEdit afterEdit) {
  std::mt19937_64 rng(seed);
  size_t ok = 0;
  for (size_t s = 0; s < steps; s++) {
    size_t i = rng() % mesh.nEdges();
    if (mesh.flip(mesh.edge(i))) ok++;
    afterEdit();
  }
  return ok;
}

// The two flips where meshq and the reference part ways (both on diamonds of triangles with
// preventSelfEdges): when the opposite vertices coincide (faces (a, b, c) and (b, a, c), e.g. a face
// and its duplicate) meshq refuses, the reference makes a loop edge; when the faces disagree in
// orientation and c–d exists, both refuse but the reference has re-pointed the vertices of the
// first face (it inverts the face twice around its failed attempt). The sequences compared with the
// reference skip these flips.
template <typename M, typename E>
bool flipDiffersFromReference(M& mesh, E e) {
  const auto h = e.halfedge(), s = h.sibling();
  if (s == h || s.sibling() != h || h.next().next().next() != h || s.next().next().next() != s) return false;
  if (h.next() == s || s.next() == h) return false; // degree-1 endpoint: refused by both
  const auto c = h.next().next().vertex(), d = s.next().next().vertex();
  if (c == d) return true;
  return h.orientation() == s.orientation() && mesh.connectingEdge(c, d) != decltype(e)();
}

// General meshes: every edit at random. None deletes, so indices stay dense. Returns how many of
// each took effect: flips, inversions, duplicated faces, separateToNewEdge, separateNonmanifold-
// Edges, separateNonmanifoldEdges + Vertices, greedilyOrientFaces, compress.
template <typename AfterEdit>
std::vector<size_t> generalSequence(SurfaceMesh& mesh, uint64_t seed, size_t steps, AfterEdit afterEdit) {
  std::mt19937_64 rng(seed);
  std::vector<size_t> done(8, 0);
  const size_t nFaces0 = mesh.nFaces();
  for (size_t s = 0; s < steps; s++) {
    const uint64_t op = rng() % 100;
    if (op < 60) {
      const Edge e = mesh.edge(rng() % mesh.nEdges());
      if (!flipDiffersFromReference(mesh, e) && mesh.flip(e)) done[0]++;
    } else if (op < 75) {
      mesh.invertOrientation(mesh.face(rng() % mesh.nFaces()));
      done[1]++;
    } else if (op < 80) {
      const size_t f = rng() % mesh.nFaces();
      if (mesh.nFaces() < nFaces0 + nFaces0 / 4 + 2) {
        mesh.duplicateFace(mesh.face(f));
        done[2]++;
      }
    } else if (op < 88) {
      Edge e = mesh.edge(rng() % mesh.nEdges());
      const size_t degree = e.degree();
      const size_t k = 1 + rng() % (degree > 1 ? degree - 1 : 1);
      if (degree >= 3) {
        Halfedge heA = e.halfedge(), heB = heA;
        for (size_t i = 0; i < k; i++) heB = heB.sibling();
        mesh.separateToNewEdge(heA, heB);
        done[3]++;
      }
    } else if (op < 90) {
      mesh.separateNonmanifoldEdges();
      done[4]++;
    } else if (op < 91) {
      mesh.separateNonmanifoldEdges();
      mesh.separateNonmanifoldVertices();
      done[5]++;
    } else if (op < 93) {
      mesh.greedilyOrientFaces();
      done[6]++;
    } else {
      mesh.compress();
      done[7]++;
    }
    afterEdit();
  }
  return done;
}

// The diamond a = 0, b = 1, c = 2, d = 3: faces (a, b, c) and (b, a, d), counter-clockwise in the
// plane z = 0 with a, d, b, c counter-clockwise around it.
const std::vector<std::vector<size_t>> diamond = {{0, 1, 2}, {1, 0, 3}};
const std::vector<Vector3> diamondPositions = {{0, -1, 0}, {0, 1, 0}, {-1, 0, 0}, {1, 0, 0}};

} // namespace

// ---- flip

TEST(MeshMutationFlip, DiamondTurnsClockwiseOnBothMeshKinds) {
  for (bool isManifold : {false, true}) {
    SCOPED_TRACE(isManifold ? "manifold" : "general");
    std::unique_ptr<SurfaceMesh> m = isManifold ? std::unique_ptr<SurfaceMesh>(manifold(diamond)) : general(diamond);
    Edge e = m->connectingEdge(m->vertex(0), m->vertex(1));
    const size_t eIndex = e.getIndex(), a1 = e.halfedge().getIndex(), b1 = e.halfedge().sibling().getIndex();
    const uint64_t tick = m->modificationTick();
    const int chiBefore = chi(*m);
    ASSERT_TRUE(m->flip(e));
    m->validateConnectivity();
    // h = e.halfedge() now runs c -> d; fa = (c, d, b), fb = (d, c, a), the faces pointing to h and its sibling.
    EXPECT_EQ(e.getIndex(), eIndex);
    EXPECT_EQ(e.halfedge().getIndex(), a1);
    EXPECT_EQ(e.halfedge().sibling().getIndex(), b1);
    EXPECT_EQ(e.halfedge().tailVertex().getIndex(), 2u);
    EXPECT_EQ(e.halfedge().tipVertex().getIndex(), 3u);
    EXPECT_EQ(m->getFaceVertexList(), (FaceList{{2, 3, 1}, {3, 2, 0}}));
    EXPECT_EQ(m->face(0).halfedge().getIndex(), a1);
    EXPECT_EQ(m->face(1).halfedge().getIndex(), b1);
    EXPECT_EQ(m->connectingEdge(m->vertex(0), m->vertex(1)), Edge());
    // The directed edge turned clockwise: (b − a) × (d − c) points down (−z).
    const Vector3 before = diamondPositions[1] - diamondPositions[0], after = diamondPositions[3] - diamondPositions[2];
    EXPECT_LT(cross(before, after).z, 0.);
    // Nothing created: counts, χ, compression kept; the tick moved.
    EXPECT_EQ(m->nVertices(), 4u);
    EXPECT_EQ(m->nEdges(), 5u);
    EXPECT_EQ(m->nFaces(), 2u);
    EXPECT_EQ(chi(*m), chiBefore);
    EXPECT_TRUE(m->isCompressed());
    EXPECT_GT(m->modificationTick(), tick);
    if (isManifold) {
      EXPECT_EQ(m->nBoundaryLoops(), 1u);
      EXPECT_EQ(m->boundaryLoop(0).degree(), 4u);
    }
    // Flipping back (c, d) -> (b, a) per the same rule: h runs d' -> c' of the new diamond.
    ASSERT_TRUE(m->flip(e));
    m->validateConnectivity();
    EXPECT_EQ(e.halfedge().tailVertex().getIndex(), 1u); // c of (c, d, b) is its third vertex b
    EXPECT_EQ(e.halfedge().tipVertex().getIndex(), 0u);
  }
}

TEST(MeshMutationFlip, VertexPointersFollowTheReferenceRule) {
  // General construction points each vertex to the halfedge leaving its last corner: b = 1 to
  // b1 = 1 -> 0 (face 1), a = 0 to 0 -> 3. After the flip b points to a2 = b -> c, a keeps its own.
  auto m = general(diamond);
  Edge e = m->connectingEdge(m->vertex(0), m->vertex(1));
  Halfedge a1 = e.halfedge(), a2 = a1.next(), b1 = a1.sibling();
  ASSERT_EQ(m->vertex(1).halfedge(), b1);
  const Halfedge aHe = m->vertex(0).halfedge();
  ASSERT_NE(aHe, a1);
  ASSERT_TRUE(m->flip(e));
  EXPECT_EQ(m->vertex(1).halfedge(), a2);
  EXPECT_EQ(m->vertex(0).halfedge(), aHe);
}

TEST(MeshMutationFlip, ImpossibleFlipsReturnFalseAndChangeNothing) {
  auto expectRefused = [](SurfaceMesh& m, Edge e, bool preventSelfEdges, const char* what) {
    SCOPED_TRACE(what);
    const Snapshot before = snapshot(m);
    const uint64_t tick = m.modificationTick();
    EXPECT_FALSE(m.flip(e, preventSelfEdges));
    EXPECT_TRUE(snapshot(m) == before);
    EXPECT_EQ(m.modificationTick(), tick);
    m.validateConnectivity();
  };
  {
    auto g = general(diamond);
    auto mm = manifold(diamond);
    for (SurfaceMesh* m : {static_cast<SurfaceMesh*>(g.get()), static_cast<SurfaceMesh*>(mm.get())}) {
      expectRefused(*m, m->connectingEdge(m->vertex(1), m->vertex(2)), true, "boundary edge");
      expectRefused(*m, m->connectingEdge(m->vertex(0), m->vertex(3)), false, "boundary edge");
    }
  }
  {
    const std::vector<std::vector<size_t>> quadAndTriangle = {{0, 1, 2, 3}, {1, 0, 4}};
    auto g = general(quadAndTriangle);
    auto mm = manifold(quadAndTriangle);
    expectRefused(*g, g->connectingEdge(g->vertex(0), g->vertex(1)), true, "quad beside the edge (general)");
    expectRefused(*mm, mm->connectingEdge(mm->vertex(0), mm->vertex(1)), true, "quad beside the edge (manifold)");
    const std::vector<std::vector<size_t>> triangleAndQuad = {{1, 0, 4}, {0, 1, 2, 3}};
    auto g2 = general(triangleAndQuad);
    expectRefused(*g2, g2->connectingEdge(g2->vertex(0), g2->vertex(1)), true, "quad on the sibling's side");
  }
  {
    auto fan = general(nonManifoldFan(3).polygons);
    expectRefused(*fan, fan->connectingEdge(fan->vertex(0), fan->vertex(1)), false, "three faces on the edge");
  }
  {
    // In a tetrahedron c and d are always joined already.
    for (bool isManifold : {false, true}) {
      std::unique_ptr<SurfaceMesh> m =
          isManifold ? std::unique_ptr<SurfaceMesh>(manifold(tetrahedron().polygons)) : general(tetrahedron().polygons);
      for (Edge e : m->edges()) expectRefused(*m, e, true, "edge c-d exists");
    }
    // Faces disagreeing across the edge: still refused with everything kept, vertex pointers
    // included (the reference re-points the first face's vertices on this failure).
    auto flipped = general(flippedFaceTet().polygons);
    size_t disagreeing = 0;
    for (Edge e : flipped->edges()) {
      if (e.isOriented()) continue;
      disagreeing++;
      expectRefused(*flipped, e, true, "disagreeing faces, edge c-d exists");
    }
    EXPECT_EQ(disagreeing, 3u);
  }
}

TEST(MeshMutationFlip, WithoutPreventSelfEdgesDuplicatesAndLoopsAppear) {
  // Tetrahedron: the flip makes a second edge between c and d (a multigraph), as the reference.
  for (bool isManifold : {false, true}) {
    SCOPED_TRACE(isManifold ? "manifold" : "general");
    std::unique_ptr<SurfaceMesh> m =
        isManifold ? std::unique_ptr<SurfaceMesh>(manifold(tetrahedron().polygons)) : general(tetrahedron().polygons);
    Edge e = m->edge(0);
    Halfedge h = e.halfedge();
    const Vertex c = h.next().next().vertex(), d = h.sibling().next().next().vertex();
    ASSERT_TRUE(m->flip(e, false));
    m->validateConnectivity();
    EXPECT_EQ(e.halfedge().tailVertex(), c);
    EXPECT_EQ(e.halfedge().tipVertex(), d);
    size_t cd = 0;
    for (Edge x : m->edges()) cd += (x.firstVertex() == c && x.secondVertex() == d) || (x.firstVertex() == d && x.secondVertex() == c);
    EXPECT_EQ(cd, 2u);
    EXPECT_EQ(chi(*m), 2);
  }
  // Pillow (a, b, c), (b, a, c): across a–b, c == d. preventSelfEdges refuses the loop; without it
  // the edge becomes the loop c–c and b is left with a single edge, inside one face: flipping that
  // edge is refused as a degree-1 endpoint, whatever preventSelfEdges says.
  const std::vector<std::vector<size_t>> pillow = {{0, 1, 2}, {1, 0, 2}};
  for (bool isManifold : {false, true}) {
    SCOPED_TRACE(isManifold ? "manifold" : "general");
    std::unique_ptr<SurfaceMesh> m = isManifold ? std::unique_ptr<SurfaceMesh>(manifold(pillow)) : general(pillow);
    Edge ab = m->connectingEdge(m->vertex(0), m->vertex(1));
    const Snapshot before = snapshot(*m);
    EXPECT_FALSE(m->flip(ab, true));
    EXPECT_TRUE(snapshot(*m) == before);
    ASSERT_TRUE(m->flip(ab, false));
    m->validateConnectivity();
    EXPECT_EQ(ab.firstVertex().getIndex(), 2u);
    EXPECT_EQ(ab.secondVertex().getIndex(), 2u);
    EXPECT_EQ(m->getFaceVertexList(), (FaceList{{2, 2, 1}, {2, 2, 0}}));
    EXPECT_EQ(m->vertex(1).degree(), 1u);
    Edge bc = m->vertex(1).halfedge().edge();
    const Snapshot looped = snapshot(*m);
    EXPECT_FALSE(m->flip(bc, false));
    EXPECT_FALSE(m->flip(bc, true));
    EXPECT_TRUE(snapshot(*m) == looped);
  }
}

TEST(MeshMutationFlip, DisagreeingFacesOnAGeneralMesh) {
  // (a, b, c) and (a, b, d) both run a -> b: the reference inverts fa, flips and inverts fa back,
  // so the faces still disagree. Expected lists and vertex halfedges: geometry-central's, from the
  // same polygons (a throwaway program linking geometry-central 56152a8).
  const std::vector<std::vector<size_t>> disagreeing = {{0, 1, 2}, {0, 1, 3}};
  auto m = general(disagreeing);
  Edge e = m->connectingEdge(m->vertex(0), m->vertex(1));
  ASSERT_FALSE(e.isOriented());
  ASSERT_TRUE(m->flip(e));
  m->validateConnectivity();
  EXPECT_FALSE(e.isOriented());
  EXPECT_EQ(m->getFaceVertexList(), (FaceList{{3, 2, 0}, {3, 2, 1}}));
  EXPECT_EQ(e.halfedge().tailVertex().getIndex(), 3u);
  EXPECT_EQ(e.halfedge().tipVertex().getIndex(), 2u);
  std::vector<size_t> vertexHalfedges;
  for (Vertex v : m->vertices()) vertexHalfedges.push_back(v.halfedge().getIndex());
  EXPECT_EQ(vertexHalfedges, (std::vector<size_t>{5, 4, 2, 0}));
  EXPECT_TRUE(m->isCompressed());
  m->greedilyOrientFaces();
  EXPECT_TRUE(m->isOriented());
}

TEST(MeshMutationFlip, BadHandlesThrowNamingTheEdge) {
  auto m = general(diamond);
  auto other = general(diamond);
  EXPECT_NE(errorOf([&] { m->flip(Edge()); }).find("flip(e_null)"), std::string::npos);
  EXPECT_NE(errorOf([&] { m->flip(other->edge(0)); }).find("flip(e_0): not a live element of this mesh"),
            std::string::npos);
  EXPECT_THROW(m->flip(Edge(m.get(), 99)), std::invalid_argument);
}

// ---- invertOrientation, duplicateFace

TEST(MeshMutationGeneral, InvertOrientationReversesTheFaceInPlace) {
  const std::vector<std::vector<size_t>> quadAndTriangle = {{0, 1, 2, 3}, {0, 3, 4}};
  auto m = general(quadAndTriangle);
  ASSERT_TRUE(m->isOriented());
  Face f = m->face(0);
  const Halfedge first = f.halfedge();
  const uint64_t tick = m->modificationTick();
  m->invertOrientation(f);
  m->validateConnectivity();
  EXPECT_EQ(f.halfedge(), first);
  EXPECT_EQ(m->getFaceVertexList(), (FaceList{{1, 0, 3, 2}, {0, 3, 4}}));
  for (Vertex v : f.adjacentVertices()) EXPECT_EQ(v.halfedge().face(), f) << "vertex " << v.getIndex();
  EXPECT_FALSE(m->isOriented());
  EXPECT_FALSE(m->connectingEdge(m->vertex(0), m->vertex(3)).isOriented());
  EXPECT_TRUE(m->isManifold());
  EXPECT_TRUE(m->isCompressed());
  EXPECT_GT(m->modificationTick(), tick);
  m->invertOrientation(f);
  m->validateConnectivity();
  EXPECT_EQ(m->getFaceVertexList(), quadAndTriangle);
  EXPECT_TRUE(m->isOriented());
  // Inverting every face of a closed surface keeps it oriented (the other way round).
  auto tet = general(tetrahedron().polygons);
  for (Face g : tet->faces()) tet->invertOrientation(g);
  tet->validateConnectivity();
  EXPECT_TRUE(tet->isOriented());
  FaceList faces = tet->getFaceVertexList();
  for (size_t i = 0; i < faces.size(); i++) EXPECT_TRUE(sameCycle(faces[i], reversed(tetrahedron().polygons[i])));
}

TEST(MeshMutationGeneral, DuplicateFaceSharesVerticesAndEdges) {
  auto m = general(tetrahedron().polygons);
  Face f = m->face(1);
  std::vector<Halfedge> sides;
  for (Halfedge h : f.adjacentHalfedges()) sides.push_back(h);
  Face copy = m->duplicateFace(f);
  m->validateConnectivity();
  EXPECT_EQ(copy.getIndex(), 4u);
  EXPECT_EQ(m->nFaces(), 5u);
  EXPECT_EQ(m->nHalfedges(), 15u);
  EXPECT_EQ(m->nCorners(), 15u);
  EXPECT_EQ(m->nEdges(), 6u);
  EXPECT_EQ(m->nVertices(), 4u);
  EXPECT_EQ(chi(*m), 3);
  EXPECT_FALSE(m->isCompressed());
  EXPECT_EQ(m->getFaceVertexList()[4], m->getFaceVertexList()[1]);
  size_t i = 0;
  for (Halfedge h : copy.adjacentHalfedges()) {
    EXPECT_EQ(h.edge(), sides[i].edge());
    EXPECT_EQ(sides[i].sibling(), h); // right after its original in the sibling cycle
    EXPECT_EQ(h.orientation(), sides[i].orientation());
    EXPECT_EQ(h.edge().degree(), 3u);
    i++;
  }
  EXPECT_FALSE(m->isEdgeManifold());
  m->compress();
  m->validateConnectivity();
  EXPECT_EQ(m->nFacesCapacity(), 5u);
}

TEST(MeshMutationGeneral, ManifoldMeshesRefuseGeneralEditsNamingTheElement) {
  auto m = manifold(tetrahedron().polygons);
  const Snapshot before = snapshot(*m);
  std::string msg = errorOf([&] { m->invertOrientation(m->face(2)); });
  EXPECT_NE(msg.find("invertOrientation(f_2)"), std::string::npos) << msg;
  msg = errorOf([&] { m->duplicateFace(m->face(3)); });
  EXPECT_NE(msg.find("duplicateFace(f_3)"), std::string::npos) << msg;
  msg = errorOf([&] { m->separateToNewEdge(m->halfedge(0), m->halfedge(1)); });
  EXPECT_NE(msg.find("separateToNewEdge(he_0, he_1)"), std::string::npos) << msg;
  EXPECT_THROW(m->invertOrientation(m->face(0)), std::runtime_error);
  // The repairs are no-ops on a manifold mesh; every vertex is its own parent.
  m->separateNonmanifoldEdges();
  VertexData<Vertex> parents = m->separateNonmanifoldVertices();
  m->greedilyOrientFaces();
  for (Vertex v : m->vertices()) EXPECT_EQ(parents[v], v);
  EXPECT_TRUE(snapshot(*m) == before);
  // A dead or foreign face is named as such on a general mesh.
  auto g = general(tetrahedron().polygons);
  msg = errorOf([&] { g->invertOrientation(Face(g.get(), 7)); });
  EXPECT_NE(msg.find("invertOrientation(f_7): not a live element"), std::string::npos) << msg;
  msg = errorOf([&] { g->duplicateFace(m->face(0)); });
  EXPECT_NE(msg.find("duplicateFace(f_0): not a live element of this mesh (it belongs to another mesh)"),
            std::string::npos)
      << msg;
}

// ---- separateToNewEdge, separateNonmanifoldEdges / Vertices

TEST(MeshMutationGeneral, SeparateToNewEdgePeelsTwoHalfedges) {
  auto m = general(nonManifoldFan(4).polygons);
  Edge e = m->connectingEdge(m->vertex(0), m->vertex(1));
  ASSERT_EQ(e.degree(), 4u);
  std::vector<Halfedge> cycle;
  for (Halfedge h : e.adjacentHalfedges()) cycle.push_back(h);
  const size_t nEdges = m->nEdges();
  Edge fresh = m->separateToNewEdge(cycle[0], cycle[2]);
  m->validateConnectivity();
  EXPECT_EQ(fresh.getIndex(), nEdges);
  EXPECT_EQ(m->nEdges(), nEdges + 1);
  EXPECT_EQ(fresh.halfedge(), cycle[0]);
  EXPECT_EQ(e.halfedge(), cycle[1]); // the first of the others along the old cycle
  EXPECT_EQ(cycle[0].sibling(), cycle[2]);
  EXPECT_EQ(cycle[1].sibling(), cycle[3]);
  EXPECT_EQ(e.degree(), 2u);
  EXPECT_EQ(fresh.degree(), 2u);
  EXPECT_TRUE(e.isManifold());
  EXPECT_TRUE(fresh.isManifold());
  EXPECT_FALSE(fresh.isOriented()); // the fan's faces all run 0 -> 1
  EXPECT_EQ(chi(*m), 6 - 10 + 4);
  // Two halfedges only: the edge itself, nothing changes.
  m->compress();
  const Snapshot before = snapshot(*m);
  EXPECT_EQ(m->separateToNewEdge(e.halfedge(), e.halfedge().sibling()), e);
  EXPECT_TRUE(snapshot(*m) == before);
  // Errors name the halfedges.
  std::string msg = errorOf([&] { m->separateToNewEdge(cycle[1], cycle[1]); });
  EXPECT_NE(msg.find("separateToNewEdge(he_" + std::to_string(cycle[1].getIndex()) + ", he_" +
                     std::to_string(cycle[1].getIndex()) + "): the two halfedges must be distinct"),
            std::string::npos)
      << msg;
  msg = errorOf([&] { m->separateToNewEdge(cycle[1], cycle[1].next()); });
  EXPECT_NE(msg.find("lie on different edges (e_"), std::string::npos) << msg;
  EXPECT_THROW(m->separateToNewEdge(cycle[1], cycle[1].next()), std::invalid_argument);
}

TEST(MeshMutationGeneral, SeparatingAFanOfFiveGivesThreeDisks) {
  auto m = general(nonManifoldFan(5).polygons); // faces (0, 1, k + 2)
  ASSERT_EQ(chi(*m), 7 - 11 + 5);
  // Separating vertices first is refused: the edge 0–1 has five faces.
  std::string msg = errorOf([&] { m->separateNonmanifoldVertices(); });
  EXPECT_NE(msg.find("separateNonmanifoldVertices: e_0 has 5 faces"), std::string::npos) << msg;
  m->separateNonmanifoldEdges();
  m->validateConnectivity();
  // Peeled (face 0, face 4), then (face 3, face 2); face 1 keeps the old edge alone.
  EXPECT_EQ(m->nEdges(), 13u);
  EXPECT_TRUE(m->isEdgeManifold());
  EXPECT_FALSE(m->isManifold()); // vertices 0 and 1 still join three fans each
  EXPECT_EQ(m->edge(0).degree(), 1u);
  EXPECT_EQ(m->edge(11).degree(), 2u);
  EXPECT_EQ(m->edge(12).degree(), 2u);
  VertexData<Vertex> parents = m->separateNonmanifoldVertices();
  m->validateConnectivity();
  EXPECT_EQ(m->nVertices(), 11u);
  EXPECT_TRUE(m->isManifold());
  EXPECT_EQ(m->nConnectedComponents(), 3u);
  EXPECT_EQ(chi(*m), 3); // three disks
  // Fans meet in corner order: face 0 keeps 0 and 1, face 1 gets 7, 8, faces 2 and 3 get 9, 10.
  EXPECT_EQ(m->getFaceVertexList(), (FaceList{{0, 1, 2}, {7, 8, 3}, {9, 10, 4}, {9, 10, 5}, {0, 1, 6}}));
  std::vector<size_t> parentIndex;
  for (Vertex v : m->vertices()) parentIndex.push_back(parents[v].getIndex());
  EXPECT_EQ(parentIndex, (std::vector<size_t>{0, 1, 2, 3, 4, 5, 6, 0, 1, 0, 1}));
  // Every vertex points to its last corner.
  for (Vertex v : m->vertices()) {
    size_t last = 0;
    for (Corner c : m->corners()) {
      if (c.vertex() == v) last = c.getIndex();
    }
    EXPECT_EQ(v.halfedge().getIndex(), last) << "vertex " << v.getIndex();
  }
  // The pairs peeled together ran 0 -> 1 both: orient, then the mesh converts.
  EXPECT_FALSE(m->isOriented());
  m->greedilyOrientFaces();
  EXPECT_TRUE(m->isOriented());
  std::unique_ptr<ManifoldSurfaceMesh> mm;
  ASSERT_NO_THROW(mm = m->toManifoldMesh());
  EXPECT_EQ(mm->nBoundaryLoops(), 3u);
}

TEST(MeshMutationGeneral, SeparateNonmanifoldVerticesSplitsBowtieAndHourglass) {
  auto bow = general(bowtie().polygons);
  ASSERT_FALSE(bow->isManifold());
  VertexData<Vertex> parents = bow->separateNonmanifoldVertices();
  bow->validateConnectivity();
  EXPECT_EQ(bow->nVertices(), 6u);
  EXPECT_EQ(bow->getFaceVertexList(), (FaceList{{0, 1, 2}, {5, 3, 4}}));
  EXPECT_EQ(parents[bow->vertex(5)], bow->vertex(0));
  EXPECT_EQ(parents[bow->vertex(3)], bow->vertex(3));
  EXPECT_TRUE(bow->isManifold());
  EXPECT_EQ(chi(*bow), 2);
  auto glass = general(hourglass().polygons);
  ASSERT_EQ(chi(*glass), 3);
  glass->separateNonmanifoldVertices();
  glass->validateConnectivity();
  EXPECT_EQ(glass->nVertices(), 8u);
  EXPECT_EQ(chi(*glass), 4); // two spheres
  EXPECT_TRUE(glass->isManifold());
  EXPECT_EQ(glass->nConnectedComponents(), 2u);
  // On a manifold general mesh nothing splits; vertices may re-point, to their last corner.
  auto sphere = general(icosahedron().polygons);
  const FaceList faces = sphere->getFaceVertexList();
  parents = sphere->separateNonmanifoldVertices();
  sphere->validateConnectivity();
  EXPECT_EQ(sphere->getFaceVertexList(), faces);
  EXPECT_TRUE(sphere->isCompressed());
  for (Vertex v : sphere->vertices()) EXPECT_EQ(parents[v], v);
}

// ---- greedilyOrientFaces

TEST(MeshMutationGeneral, GreedilyOrientFacesRepairsInversions) {
  auto tet = general(flippedFaceTet().polygons);
  ASSERT_FALSE(tet->isOriented());
  tet->greedilyOrientFaces();
  tet->validateConnectivity();
  EXPECT_TRUE(tet->isOriented());
  EXPECT_EQ(tet->getFaceVertexList()[2], (std::vector<size_t>{1, 0, 3})); // (0, 1, 3) inverted from its 0 -> 1 side
  ASSERT_NO_THROW(tet->toManifoldMesh());

  // An icosphere with a seeded third of its faces inverted comes back consistently oriented: every
  // face agrees with the original, or every face is reversed.
  const TestMesh ico = icosphere(2);
  auto m = general(ico.polygons);
  std::mt19937_64 rng(7);
  for (Face f : m->faces()) {
    if (rng() % 3 == 0) m->invertOrientation(f);
  }
  ASSERT_FALSE(m->isOriented());
  m->greedilyOrientFaces();
  m->validateConnectivity();
  EXPECT_TRUE(m->isOriented());
  const FaceList faces = m->getFaceVertexList();
  size_t same = 0, opposite = 0;
  for (size_t i = 0; i < faces.size(); i++) {
    same += sameCycle(faces[i], ico.polygons[i]);
    opposite += sameCycle(faces[i], reversed(ico.polygons[i]));
  }
  EXPECT_TRUE(same == faces.size() || opposite == faces.size()) << same << " agree, " << opposite << " reversed";
  EXPECT_TRUE(m->toManifoldMesh() != nullptr);

  // A Möbius strip cannot be oriented: some manifold edge keeps disagreeing faces.
  auto strip = general(mobiusStrip(12, 3).polygons);
  strip->greedilyOrientFaces();
  strip->validateConnectivity();
  EXPECT_FALSE(strip->isOriented());
  EXPECT_TRUE(strip->isManifold());
  size_t disagreeing = 0;
  for (Edge e : strip->edges()) disagreeing += !e.isOriented();
  EXPECT_GE(disagreeing, 1u);
}

// ---- Random edit sequences, validated after every edit

TEST(MeshMutationRandom, GeneralEditsOnGeneratedMeshes) {
  const std::vector<std::pair<const char*, TestMesh>> meshes = {
      {"icosphere(1)", icosphere(1)},         {"torus", torus(2, 1, 8, 6)},
      {"planarGrid", planarGrid(5, 4)},       {"annulus", annulus(0.5, 1, 10, 2)},
      {"mobiusStrip", mobiusStrip(12, 3)},    {"flippedFaceTet", flippedFaceTet()},
      {"nonManifoldFan(5)", nonManifoldFan(5)}, {"hourglass", hourglass()},
      {"bowtie", bowtie()},                   {"twoComponents", twoComponents()},
      {"cubeQuads", cubeQuads()},
  };
  size_t total = 0;
  for (size_t i = 0; i < meshes.size(); i++) {
    SCOPED_TRACE(meshes[i].first);
    auto m = general(meshes[i].second.polygons);
    EditChecker check(*m);
    std::vector<size_t> done = generalSequence(*m, 100 + i, 400, [&] { check(); });
    ASSERT_FALSE(testing::Test::HasFatalFailure());
    total += check.edits;
    if (std::string(meshes[i].first) == "icosphere(1)") {
      EXPECT_GT(done[0], 50u); // flips happen
      EXPECT_GT(done[2], 0u);  // faces are duplicated
    }
  }
  EXPECT_EQ(total, 400 * meshes.size());
}

TEST(MeshMutationRandom, FlipsOnManifoldMeshesKeepBoundaryInvariants) {
  const std::vector<std::pair<const char*, TestMesh>> meshes = {
      {"icosphere(1)", icosphere(1)}, {"torus", torus(2, 1, 8, 6)},       {"planarGrid", planarGrid(5, 4)},
      {"cylinder", cylinder(1, 2, 8, 3)}, {"annulus", annulus(0.5, 1, 10, 2)},
  };
  for (size_t i = 0; i < meshes.size(); i++) {
    SCOPED_TRACE(meshes[i].first);
    auto m = manifold(meshes[i].second.polygons);
    const int chi0 = chi(*m);
    const size_t loops = m->nBoundaryLoops();
    std::vector<size_t> loopDegrees;
    for (BoundaryLoop bl : m->boundaryLoops()) loopDegrees.push_back(bl.degree());
    EditChecker check(*m);
    const size_t flips = flipSequence(*m, 200 + i, 400, [&] { check(); });
    ASSERT_FALSE(testing::Test::HasFatalFailure());
    EXPECT_GT(flips, 100u);
    EXPECT_EQ(chi(*m), chi0);
    EXPECT_TRUE(m->isCompressed());
    EXPECT_EQ(m->nBoundaryLoops(), loops);
    std::vector<size_t> after;
    for (BoundaryLoop bl : m->boundaryLoops()) after.push_back(bl.degree());
    EXPECT_EQ(after, loopDegrees); // flips never touch the boundary
  }
}

TEST(MeshMutationRandom, FlipsWithoutPreventSelfEdgesMakeValidMultigraphs) {
  // Duplicate edges and loops appear (Δ-complexes); every invariant must still hold, and flips
  // never change the counts or χ.
  size_t loopsSeen = 0;
  for (bool isManifold : {false, true}) {
    for (const TestMesh& mesh : {icosphere(1), torus(2, 1, 6, 4), planarGrid(4, 3)}) {
      SCOPED_TRACE(isManifold ? "manifold" : "general");
      std::unique_ptr<SurfaceMesh> m =
          isManifold ? std::unique_ptr<SurfaceMesh>(manifold(mesh.polygons)) : general(mesh.polygons);
      const int chi0 = chi(*m);
      EditChecker check(*m);
      std::mt19937_64 rng(400 + isManifold);
      size_t flips = 0;
      for (int s = 0; s < 300; s++) {
        Edge e = m->edge(rng() % m->nEdges());
        flips += m->flip(e, rng() % 2 == 0);
        check();
        ASSERT_FALSE(testing::Test::HasFatalFailure());
        loopsSeen += e.firstVertex() == e.secondVertex();
      }
      EXPECT_GT(flips, 50u);
      EXPECT_EQ(chi(*m), chi0);
      EXPECT_TRUE(m->isCompressed());
    }
  }
  EXPECT_GT(loopsSeen, 0u); // the sequences do reach loop edges
}

TEST(MeshMutationRandom, SharedMeshes) {
  MESHQ_REQUIRE_SHARED_MESHES();
  for (const char* name : {"fan3.obj", "hourglass_ico.obj", "triple_vierbein.obj", "moebius.obj", "tet.obj"}) {
    SCOPED_TRACE(name);
    std::unique_ptr<SurfaceMesh> m;
    std::unique_ptr<VertexPositionGeometry> geometry;
    std::tie(m, geometry) = readSurfaceMesh(sharedMeshPath(name));
    EditChecker check(*m);
    generalSequence(*m, 300, 300, [&] { check(); });
    ASSERT_FALSE(testing::Test::HasFatalFailure());
  }
  for (const char* name : {"cat_head.obj", "sphere_small.ply", "fox.ply"}) {
    SCOPED_TRACE(name);
    std::unique_ptr<ManifoldSurfaceMesh> m;
    std::unique_ptr<VertexPositionGeometry> geometry;
    std::tie(m, geometry) = readManifoldSurfaceMesh(sharedMeshPath(name));
    EditChecker check(*m);
    const int chi0 = chi(*m);
    flipSequence(*m, 301, 400, [&] { check(); });
    ASSERT_FALSE(testing::Test::HasFatalFailure());
    EXPECT_EQ(chi(*m), chi0);
  }
}

// ---- The repair chain on every non-manifold shared mesh

namespace {

// Per face, whether its edge-connected component (through manifold interior edges) is orientable,
// by the orientation double cover: node (f, s) for face f taken as listed (s = 0) or reversed
// (s = 1); across an edge whose faces run it the same way (f, s) joins (g, 1 - s), else (g, s). A
// component is orientable iff (f, 0) and (f, 1) stay apart. Independent of greedilyOrientFaces.
std::vector<bool> orientableComponents(SurfaceMesh& m) {
  m.compress();
  const size_t nF = m.nFaces();
  std::vector<size_t> parent(2 * nF);
  std::iota(parent.begin(), parent.end(), size_t(0));
  auto find = [&](size_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (Edge e : m.edges()) {
    if (e.isBoundary() || !e.isManifold()) continue;
    const Halfedge h = e.halfedge(), s = h.sibling();
    const size_t f = h.face().getIndex(), g = s.face().getIndex();
    const bool sameWay = h.vertex() == s.vertex();
    parent[find(2 * f)] = find(2 * g + sameWay);
    parent[find(2 * f + 1)] = find(2 * g + !sameWay);
  }
  std::vector<bool> orientable(nF);
  for (size_t f = 0; f < nF; f++) orientable[f] = find(2 * f) != find(2 * f + 1);
  return orientable;
}

} // namespace

TEST(MeshMutationRepair, NonManifoldSharedMeshesBecomeManifoldAndOrientedWhereOrientable) {
  MESHQ_REQUIRE_SHARED_MESHES();
  std::vector<std::string> repaired;
  for (const auto& entry : std::filesystem::directory_iterator(MESHQ_SHARED_MESH_DIR)) {
    const std::string name = entry.path().filename().string();
    SCOPED_TRACE(name);
    std::unique_ptr<SurfaceMesh> m;
    std::unique_ptr<VertexPositionGeometry> geometry;
    std::tie(m, geometry) = readSurfaceMesh(entry.path().string());
    if (m->isManifold()) continue;
    repaired.push_back(name);
    const size_t nFaces = m->nFaces(), nCorners = m->nCorners();
    m->separateNonmanifoldEdges();
    m->validateConnectivity();
    EXPECT_TRUE(m->isEdgeManifold());
    m->separateNonmanifoldVertices();
    m->validateConnectivity();
    EXPECT_TRUE(m->isManifold());
    m->greedilyOrientFaces();
    m->validateConnectivity();
    EXPECT_TRUE(m->isManifold());
    EXPECT_EQ(m->nFaces(), nFaces); // faces are kept, only glued differently
    EXPECT_EQ(m->nCorners(), nCorners);
    // Every edge inside an orientable component is oriented; only non-orientable components (here
    // made by the reference's arbitrary pairing of a non-manifold edge's halfedges) keep
    // disagreeing edges, and then at least one.
    const std::vector<bool> orientable = orientableComponents(*m);
    size_t badInOrientable = 0, nonOrientableFaces = 0;
    for (Edge e : m->edges()) {
      if (!e.isOriented() && orientable[e.halfedge().face().getIndex()]) badInOrientable++;
    }
    for (bool o : orientable) nonOrientableFaces += !o;
    EXPECT_EQ(badInOrientable, 0u);
    EXPECT_EQ(m->isOriented(), nonOrientableFaces == 0);
    if (name == "triple_vierbein.obj") {
      EXPECT_GT(nonOrientableFaces, 0u); // the reference's result is non-orientable too
      EXPECT_THROW(m->toManifoldMesh(), std::runtime_error);
      continue;
    }
    EXPECT_TRUE(m->isOriented());
    std::unique_ptr<ManifoldSurfaceMesh> mm;
    ASSERT_NO_THROW(mm = m->toManifoldMesh());
    mm->validateConnectivity();
    EXPECT_EQ(mm->nVertices(), m->nVertices());
    EXPECT_EQ(mm->nEdges(), m->nEdges());
    EXPECT_EQ(mm->getFaceVertexList(), m->getFaceVertexList());
  }
  std::sort(repaired.begin(), repaired.end());
  EXPECT_EQ(repaired, (std::vector<std::string>{"cow.obj", "fan3.obj", "hourglass_ico.obj", "teapot.obj",
                                                "triple_vierbein.obj"}));
}

TEST(MeshMutationReference, SharedMeshesMatchGeometryCentral) {
  MESHQ_REQUIRE_SHARED_MESHES();
  // Recorded as above, from the polygons of the OBJ files (vertex and face order as listed).
  struct Repair {
    const char* name;
    size_t nVertices;
    uint64_t hash;
  };
  for (const Repair& c : {Repair{"fan3.obj", 7, 0xa0bba5e94c535c25ull}, Repair{"hourglass_ico.obj", 24, 0xe4fde051dc4b2e57ull},
                          Repair{"triple_vierbein.obj", 87, 0x50de6296b1b5b0f5ull}}) {
    SCOPED_TRACE(c.name);
    auto [m, geometry] = readSurfaceMesh(sharedMeshPath(c.name));
    m->separateNonmanifoldEdges();
    m->separateNonmanifoldVertices();
    m->greedilyOrientFaces();
    EXPECT_EQ(m->nVertices(), c.nVertices);
    EXPECT_EQ(connectivityHash(*m), c.hash);
  }
  {
    auto [m, geometry] = readSurfaceMesh(sharedMeshPath("triple_vierbein.obj"));
    EXPECT_EQ(generalSequence(*m, 21, 1000, [] {}), (std::vector<size_t>{274, 150, 29, 0, 19, 10, 28, 70}));
    EXPECT_EQ(m->nVertices(), 150u);
    EXPECT_EQ(connectivityHash(*m), 0x2b80a2ab48aa0d6full);
  }
  {
    auto [m, geometry] = readSurfaceMesh(sharedMeshPath("moebius.obj"));
    EXPECT_EQ(generalSequence(*m, 22, 1000, [] {}), (std::vector<size_t>{0, 159, 51, 1, 23, 15, 19, 80}));
    EXPECT_EQ(connectivityHash(*m), 0xc1934b5f5b18dc1bull);
  }
  {
    auto [m, geometry] = readManifoldSurfaceMesh(sharedMeshPath("cat_head.obj"));
    EXPECT_EQ(flipSequence(*m, 23, 2000, [] {}), 1514u);
    EXPECT_EQ(connectivityHash(*m), 0xb3eee3ef173113c0ull);
  }
}

// ---- Against geometry-central
//
// The hashes below were recorded by a throwaway program (outside the repository) that linked
// geometry-central 56152a8, built each mesh from the same polygons (written out from the
// generators of test_support.h), ran flipSequence / generalSequence above (the same code, the same
// std::mt19937_64 draws) and printed the counts and connectivityHash(). The hash covers every
// index after compress(), so it pins which halfedge each vertex, edge and face points to and which
// slots new elements take. Orientation enters only relative to the edge's halfedge() (the
// reference keeps absolute bits that meshq re-bases on e.halfedge()).

TEST(MeshMutationReference, FlipSequencesMatchGeometryCentral) {
  struct Case {
    const char* name;
    TestMesh mesh;
    bool manifold;
    uint64_t seed;
    size_t steps, flips, nEdges;
    uint64_t hash;
  };
  const Case cases[] = {
      {"icosphere(2), manifold", icosphere(2), true, 1, 2000, 1588, 480, 0x7c0c5eb14cdaa2feull},
      {"planarGrid(6, 4), manifold", planarGrid(6, 4), true, 2, 1000, 588, 82, 0x993ca2068a9fb185ull},
      {"torus, manifold", torus(2, 1, 8, 6), true, 3, 1000, 792, 144, 0xa30554029ecdce48ull},
      {"cylinder, manifold", cylinder(1, 2, 8, 3), true, 4, 1000, 597, 80, 0xd09986ba08ab83efull},
      {"icosphere(2), general", icosphere(2), false, 5, 2000, 1590, 480, 0x81bbec1507fd2a1ull},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    std::unique_ptr<SurfaceMesh> m =
        c.manifold ? std::unique_ptr<SurfaceMesh>(manifold(c.mesh.polygons)) : general(c.mesh.polygons);
    EXPECT_EQ(flipSequence(*m, c.seed, c.steps, [] {}), c.flips);
    m->validateConnectivity();
    EXPECT_EQ(m->nEdges(), c.nEdges);
    EXPECT_EQ(connectivityHash(*m), c.hash);
  }
}

TEST(MeshMutationReference, GeneralEditSequencesMatchGeometryCentral) {
  struct Case {
    const char* name;
    TestMesh mesh;
    uint64_t seed;
    size_t steps;
    std::vector<size_t> done;
    size_t nVertices, nEdges, nFaces;
    uint64_t hash;
  };
  const Case cases[] = {
      {"icosphere(1)", icosphere(1), 6, 1500, {493, 211, 22, 2, 20, 13, 29, 94}, 84, 174, 102, 0x3fca03f7e1d7839bull},
      {"mobiusStrip(12, 3)", mobiusStrip(12, 3), 7, 1500, {386, 218, 20, 1, 29, 10, 30, 90}, 92, 169, 92,
       0xd5eb66a3add867d9ull},
      {"nonManifoldFan(5)", nonManifoldFan(5), 8, 400, {3, 64, 3, 1, 7, 2, 7, 29}, 13, 15, 8, 0x570b924d371b0767ull},
      {"hourglass", hourglass(), 9, 400, {51, 61, 4, 0, 3, 9, 4, 34}, 11, 21, 12, 0x3f7443e5be54636ull},
      {"flippedFaceTet", flippedFaceTet(), 10, 300, {0, 48, 3, 0, 3, 4, 5, 22}, 10, 12, 7, 0x4aa70c0eaefb705cull},
      {"cubeQuads", cubeQuads(), 11, 300, {0, 42, 3, 0, 6, 5, 5, 17}, 16, 22, 9, 0x9a7757b337297c2full},
      {"annulus", annulus(0.5, 1, 10, 2), 12, 800, {197, 107, 12, 3, 15, 4, 22, 50}, 48, 92, 52, 0xa81e0d246ff3e32aull},
      {"twoComponents", twoComponents(), 13, 300, {1, 51, 3, 0, 8, 4, 7, 20}, 16, 17, 8, 0xf988de9b084ef040ull},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    auto m = general(c.mesh.polygons);
    EXPECT_EQ(generalSequence(*m, c.seed, c.steps, [] {}), c.done);
    m->validateConnectivity();
    EXPECT_EQ(m->nVertices(), c.nVertices);
    EXPECT_EQ(m->nEdges(), c.nEdges);
    EXPECT_EQ(m->nFaces(), c.nFaces);
    EXPECT_EQ(connectivityHash(*m), c.hash);
  }
}

TEST(MeshMutationReference, RepairChainMatchesGeometryCentral) {
  struct Case {
    const char* name;
    TestMesh mesh;
    std::vector<size_t> parents;
    uint64_t hash;
  };
  const Case cases[] = {
      {"nonManifoldFan(5)", nonManifoldFan(5), {0, 1, 2, 3, 4, 5, 6, 0, 1, 0, 1}, 0xd722ca096866c98ull},
      {"hourglass", hourglass(), {0, 1, 2, 3, 4, 5, 6, 0}, 0xc16eb882abd1c39ull},
      {"bowtie", bowtie(), {0, 1, 2, 3, 4, 0}, 0x89d9bb4890368f4bull},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    auto m = general(c.mesh.polygons);
    m->separateNonmanifoldEdges();
    VertexData<Vertex> parents = m->separateNonmanifoldVertices();
    m->greedilyOrientFaces();
    EXPECT_TRUE(m->isManifold() && m->isOriented());
    std::vector<size_t> parentIndex;
    for (Vertex v : m->vertices()) parentIndex.push_back(parents[v].getIndex());
    EXPECT_EQ(parentIndex, c.parents);
    EXPECT_EQ(connectivityHash(*m), c.hash);
  }
}
