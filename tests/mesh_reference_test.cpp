// Element enumeration and topology of every real mesh against the reference dumps: the same
// halfedge, edge, face and boundary-loop numbering, the same next/twin/sibling/vertex/face arrays,
// the same v/e/f/bl.halfedge() choices and vertex walks — tangent frames and matrix layouts
// depend on all of it. Deliberate deviations (docs/CONVENTIONS.md) are checked the meshq way.

#include "reference_dump.h"
#include "test_support.h"

#include "geometrycentral/surface/simple_polygon_mesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

using namespace geometrycentral;
using namespace geometrycentral::surface;
using namespace meshq_test;

namespace {

const std::vector<std::string> kFullDumpMeshes = {"tet.obj", "cat_head.obj", "dodecahedron_poly.obj",
                                                  "platonic_shelf.obj", "moebius.obj", "hourglass_ico.obj",
                                                  "triple_vierbein.obj", "fan3.obj", "stl_box_ascii.stl",
                                                  "stl_box_binary.stl", "bob_small.ply", "sphere_small.ply"};

const std::vector<std::string> kAllMeshes = {
    "bob_small.ply", "cat_head.obj",  "cow.obj",           "dodecahedron_poly.obj", "fan3.obj",
    "fandisk.obj",   "fox.ply",       "homer.obj",         "hourglass_ico.obj",     "lego.ply",
    "moebius.obj",   "platonic_shelf.obj", "rocker-arm.obj", "sphere_small.ply",     "spot.obj",
    "stanford-bunny.obj", "stl_box_ascii.stl", "stl_box_binary.stl", "teapot.obj", "tet.obj",
    "triple_vierbein.obj"};

bool fileExists(const std::string& path) { return std::ifstream(path).good(); }

// The polygon soup readSurfaceMesh builds from (unused vertices stripped, STL welded).
SimplePolygonMesh loadSoup(const std::string& name) {
  SimplePolygonMesh soup(sharedMeshPath(name));
  soup.stripUnusedVertices();
  if (name.size() > 4 && name.substr(name.size() - 4) == ".stl") soup.mergeIdenticalVertices();
  return soup;
}

std::unique_ptr<SurfaceMesh> build(const SimplePolygonMesh& soup, bool manifold) {
  if (manifold) return std::unique_ptr<SurfaceMesh>(new ManifoldSurfaceMesh(soup.polygons));
  return std::unique_ptr<SurfaceMesh>(new SurfaceMesh(soup.polygons));
}

// Calls check(mesh, ref) for every mesh and mode that has a dump of this kind; where the
// reference failed to build the mesh, meshq must refuse it too. A listed mesh without a dump of
// this kind in either mode fails (a dump missing from tests/data must not pass unnoticed); returns
// the number of dumps seen.
template <typename Check>
size_t forEachReferenceDump(const std::vector<std::string>& meshes, const std::string& kind, Check check) {
  size_t nDumps = 0;
  for (const std::string& name : meshes) {
    SimplePolygonMesh soup = loadSoup(name);
    size_t nDumpsOfMesh = 0;
    for (bool manifold : {false, true}) {
      std::string path = referenceDumpPath(name, manifold ? "manifold" : "general", kind);
      if (!fileExists(path)) continue;
      nDumpsOfMesh++;
      SCOPED_TRACE(path);
      ReferenceDump ref = loadReferenceDump(path);
      if (!ref.loadError.empty()) {
        EXPECT_THROW(build(soup, manifold), std::runtime_error);
        continue;
      }
      std::unique_ptr<SurfaceMesh> mesh = build(soup, manifold);
      mesh->validateConnectivity();
      check(*mesh, ref, name);
    }
    if (nDumpsOfMesh == 0) ADD_FAILURE() << "no " << kind << " reference dump of " << name << " in either mode";
    nDumps += nDumpsOfMesh;
  }
  return nDumps;
}

void checkCountsAgainst(SurfaceMesh& mesh, const ReferenceDump& ref, const std::string& what) {
  SCOPED_TRACE(what);
  EXPECT_EQ((long long)mesh.nVertices(), ref.count("nVertices"));
  EXPECT_EQ((long long)mesh.nHalfedges(), ref.count("nHalfedges"));
  EXPECT_EQ((long long)mesh.nInteriorHalfedges(), ref.count("nInteriorHalfedges"));
  EXPECT_EQ((long long)mesh.nExteriorHalfedges(), ref.count("nExteriorHalfedges"));
  EXPECT_EQ((long long)mesh.nCorners(), ref.count("nCorners"));
  EXPECT_EQ((long long)mesh.nEdges(), ref.count("nEdges"));
  EXPECT_EQ((long long)mesh.nFaces(), ref.count("nFaces"));
  EXPECT_EQ((long long)mesh.nBoundaryLoops(), ref.count("nBoundaryLoops"));
  EXPECT_EQ(mesh.hasBoundary(), ref.count("hasBoundary") != 0);
  EXPECT_EQ(mesh.isTriangular(), ref.count("isTriangular") != 0);
  EXPECT_EQ(mesh.isManifold(), ref.count("isManifold") != 0);
  EXPECT_EQ(mesh.isEdgeManifold(), ref.count("isEdgeManifold") != 0);
  EXPECT_EQ(mesh.isOriented(), ref.count("isOriented") != 0);
  if (mesh.usesImplicitTwin()) {
    EXPECT_EQ(mesh.eulerCharacteristic(), ref.count("eulerCharacteristic"));
    // Capacities equal the counts on manifold meshes (general meshes: docs/CONVENTIONS.md allows exact sizes).
    EXPECT_EQ((long long)mesh.nHalfedgesCapacity(), ref.count("nHalfedgesCapacity"));
    EXPECT_EQ((long long)mesh.nEdgesCapacity(), ref.count("nEdgesCapacity"));
    EXPECT_EQ((long long)mesh.nFacesCapacity(), ref.count("nFacesCapacity"));
    // The reference's genus is wrong with boundary (docs/CONVENTIONS.md); it is right on closed meshes.
    if (!mesh.hasBoundary() && mesh.nConnectedComponents() == 1) EXPECT_EQ(mesh.genus(), ref.count("genus"));
    EXPECT_EQ((long long)mesh.nConnectedComponents(), ref.count("nConnectedComponents"));
  }
}

void checkConnectivityAgainst(SurfaceMesh& mesh, const ReferenceDump& ref) {
  size_t nBad = 0;
  auto expectEq = [&](size_t mine, double theirs, const char* what, size_t element) {
    if (double(mine) == theirs) return;
    if (nBad++ < 10) ADD_FAILURE() << what << " of element " << element << ": meshq " << mine << ", reference " << theirs;
  };
  for (const auto& r : ref.records.at("h")) {
    Halfedge h = mesh.halfedge(size_t(r[0]));
    expectEq(h.next().getIndex(), r[1], "next", h.getIndex());
    expectEq(h.twin().getIndex(), r[2], "twin", h.getIndex());
    expectEq(h.sibling().getIndex(), r[3], "sibling", h.getIndex());
    expectEq(h.vertex().getIndex(), r[4], "vertex", h.getIndex());
    expectEq(h.edge().getIndex(), r[5], "edge", h.getIndex());
    expectEq(h.face().getIndex(), r[6], "face", h.getIndex());
    expectEq(h.orientation(), r[7], "orientation", h.getIndex());
    expectEq(h.isInterior(), r[8], "isInterior", h.getIndex());
  }
  for (const auto& r : ref.records.at("v")) expectEq(mesh.vertex(size_t(r[0])).halfedge().getIndex(), r[1], "v.halfedge", size_t(r[0]));
  for (const auto& r : ref.records.at("e")) expectEq(mesh.edge(size_t(r[0])).halfedge().getIndex(), r[1], "e.halfedge", size_t(r[0]));
  for (const auto& r : ref.records.at("f")) expectEq(mesh.face(size_t(r[0])).halfedge().getIndex(), r[1], "f.halfedge", size_t(r[0]));
  if (ref.records.count("bl")) {
    for (const auto& r : ref.records.at("bl"))
      expectEq(mesh.boundaryLoop(size_t(r[0])).halfedge().getIndex(), r[1], "bl.halfedge", size_t(r[0]));
  }
  for (const auto& r : ref.records.at("vout")) {
    Vertex v = mesh.vertex(size_t(r[0]));
    size_t k = 1;
    for (Halfedge h : v.outgoingHalfedges()) {
      if (k < r.size()) expectEq(h.getIndex(), r[k], "outgoing walk", v.getIndex());
      k++;
    }
    expectEq(k, double(r.size()), "outgoing walk length", v.getIndex());
  }
  for (const auto& r : ref.records.at("vflags")) {
    Vertex v = mesh.vertex(size_t(r[0]));
    expectEq(v.isManifold(), r[1], "isManifold", v.getIndex());
    expectEq(v.isManifoldAndOriented(), r[2], "isManifoldAndOriented", v.getIndex());
    expectEq(v.isBoundary(), r[3], "isBoundary", v.getIndex());
    expectEq(v.degree(), r[4], "degree", v.getIndex());
    expectEq(v.faceDegree(), r[5], "faceDegree", v.getIndex());
  }
  for (const auto& r : ref.records.at("eflags")) {
    Edge e = mesh.edge(size_t(r[0]));
    expectEq(e.isManifold(), r[1], "isManifold", e.getIndex());
    expectEq(e.isOriented(), r[2], "isOriented", e.getIndex());
    expectEq(e.isBoundary(), r[3], "isBoundary", e.getIndex());
  }
}

} // namespace

TEST(MeshReference, EnumerationMatchesOnFullDumps) {
  MESHQ_REQUIRE_SHARED_MESHES();
  forEachReferenceDump(kFullDumpMeshes, "full", [](SurfaceMesh& mesh, const ReferenceDump& ref, const std::string& name) {
    checkCountsAgainst(mesh, ref, name);
    checkConnectivityAgainst(mesh, ref);
  });
}

TEST(MeshReference, CountsMatchOnEveryMesh) {
  MESHQ_REQUIRE_SHARED_MESHES();
  // Summary dumps exist for both modes of every mesh.
  EXPECT_EQ(forEachReferenceDump(kAllMeshes, "summary", checkCountsAgainst), 2 * kAllMeshes.size());
}

TEST(MeshReference, KnownTopologyOfRealMeshes) {
  MESHQ_REQUIRE_SHARED_MESHES();
  struct Known {
    const char* name;
    size_t V, F;
    int chi, genus;
    size_t components;
  };
  // Counts from the files' vertex/face records; χ and genus from the surfaces they depict
  // (platonic_shelf: the five Platonic solids, V − E + F = 50 − 90 + 50).
  for (Known k : std::vector<Known>{{"tet.obj", 4, 4, 2, 0, 1},
                                    {"spot.obj", 2930, 5856, 2, 0, 1},
                                    {"bob_small.ply", 250, 500, 0, 1, 1},
                                    {"dodecahedron_poly.obj", 20, 12, 2, 0, 1},
                                    {"platonic_shelf.obj", 50, 50, 10, 0, 5}}) {
    SCOPED_TRACE(k.name);
    ManifoldSurfaceMesh mesh(loadSoup(k.name).polygons);
    EXPECT_EQ(mesh.nVertices(), k.V);
    EXPECT_EQ(mesh.nFaces(), k.F);
    EXPECT_EQ(mesh.eulerCharacteristic(), k.chi);
    EXPECT_EQ(mesh.genus(), k.genus);
    EXPECT_EQ(mesh.nConnectedComponents(), k.components);
  }
}

namespace {

// The statistics of a summary dump line: n, ncomp, Σx, Σ|x|, Σ(i+1)(k+1)x, min, max.
std::vector<double> summarize(const std::vector<std::vector<double>>& rows, size_t nComponents) {
  double sum = 0., sumAbs = 0., weighted = 0., lo = 1e300, hi = -1e300;
  for (size_t i = 0; i < rows.size(); i++) {
    for (size_t k = 0; k < rows[i].size(); k++) {
      double x = rows[i][k];
      sum += x;
      sumAbs += std::fabs(x);
      weighted += double(i + 1) * double(k + 1) * x;
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
  }
  return {double(rows.size()), double(nComponents), sum, sumAbs, weighted, lo, hi};
}

void expectSummary(const ReferenceDump& ref, const std::string& name, const std::vector<std::vector<double>>& rows,
                   size_t nComponents) {
  ASSERT_TRUE(ref.summaries.count(name)) << name;
  const std::vector<std::string>& fields = ref.summaries.at(name).fields;
  std::vector<double> mine = summarize(rows, nComponents);
  size_t nCompare = rows.empty() ? 5 : mine.size();
  for (size_t i = 0; i < nCompare; i++) {
    double theirs = std::stod(fields.at(i));
    EXPECT_NEAR(mine[i], theirs, 1e-12 * std::max(1., std::fabs(theirs))) << name << " field " << i;
  }
}

} // namespace

TEST(MeshReference, ConnectivitySummariesMatchOnEveryMesh) {
  MESHQ_REQUIRE_SHARED_MESHES();
  auto check = [](SurfaceMesh& mesh, const ReferenceDump& ref, const std::string&) {
    std::vector<std::vector<double>> he, v, e, f, bl, vflags, eflags;
    for (Halfedge h : mesh.halfedges()) {
      he.push_back({double(h.next().getIndex()), double(h.twin().getIndex()), double(h.sibling().getIndex()),
                    double(h.vertex().getIndex()), double(h.edge().getIndex()), double(h.face().getIndex()),
                    double(h.orientation()), double(h.isInterior())});
    }
    for (Vertex x : mesh.vertices()) {
      v.push_back({double(x.halfedge().getIndex())});
      vflags.push_back({double(x.isManifold()), double(x.isManifoldAndOriented()), double(x.isBoundary()),
                        double(x.degree()), double(x.faceDegree())});
    }
    for (Edge x : mesh.edges()) {
      e.push_back({double(x.halfedge().getIndex())});
      eflags.push_back({double(x.isManifold()), double(x.isOriented()), double(x.isBoundary())});
    }
    for (Face x : mesh.faces()) f.push_back({double(x.halfedge().getIndex())});
    for (BoundaryLoop x : mesh.boundaryLoops()) bl.push_back({double(x.halfedge().getIndex())});
    expectSummary(ref, "conn.halfedge", he, 8);
    expectSummary(ref, "conn.vertex", v, 1);
    expectSummary(ref, "conn.edge", e, 1);
    expectSummary(ref, "conn.face", f, 1);
    expectSummary(ref, "conn.boundaryLoop", bl, 1);
    expectSummary(ref, "conn.vertexFlags", vflags, 5);
    expectSummary(ref, "conn.edgeFlags", eflags, 3);
  };
  EXPECT_EQ(forEachReferenceDump(kAllMeshes, "summary", check), 2 * kAllMeshes.size());
}
