// Vertex tangent spaces where meshq deviates from the reference (docs/CONVENTIONS.md):
// - general meshes, where the reference throws: a frame exists exactly at the vertices whose
//   corners form one fan across manifold, consistently oriented edges; elsewhere NaN;
// - polygon faces, where the reference's walk h → twin(next(next(h))) leaves the vertex: the walk
//   goes to twin(prev(h)), so the frames follow the polygon corners' scaled angles.
// On a closed manifold surface the general-mesh frames equal the manifold-mesh ones (v.halfedge()
// is the same corner); with boundary they differ by one rotation per vertex.

#include "intrinsic_test_helpers.h"

#include "geometrycentral/surface/meshio.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <utility>

using namespace geometrycentral;
using namespace geometrycentral::surface;
using namespace meshq_test;

namespace {

// The halfedge from a to b (tail, tip); unique on the simplicial meshes used here.
std::map<std::pair<size_t, size_t>, Halfedge> halfedgesByEnds(SurfaceMesh& mesh) {
  std::map<std::pair<size_t, size_t>, Halfedge> out;
  for (Halfedge h : mesh.interiorHalfedges()) out[{h.tailVertex().getIndex(), h.tipVertex().getIndex()}] = h;
  return out;
}

Halfedge counterpart(const std::map<std::pair<size_t, size_t>, Halfedge>& byEnds, Halfedge h) {
  return byEnds.at({h.tailVertex().getIndex(), h.tipVertex().getIndex()});
}

// The general and the manifold mesh of one polygon list, with the same geometry.
struct BothModes {
  IntrinsicSurface<SurfaceMesh> general;
  IntrinsicSurface<ManifoldSurfaceMesh> manifold;
};

BothModes bothModes(const TestMesh& m) { return {intrinsicGeneral(m), intrinsicManifold(m)}; }

// Compares general-mesh frames with manifold-mesh frames. At each vertex the general frame is
// the manifold frame turned so that the general v.halfedge() has angle 0:
// V_G[h] = V_M[h] · ρ_v with ρ_v = conj(unit(V_M[h₀])), h₀ the general v.halfedge(). Transport
// conjugates accordingly: T_G[h] = ρ_tip · T_M[h] / ρ_tail. Returns the number of vertices whose
// v.halfedge() differs between the two meshes (where ρ_v ≠ 1).
size_t expectGeneralFramesAreRotatedManifoldFrames(IntrinsicGeometryInterface& general,
                                                   IntrinsicGeometryInterface& manifold) {
  general.requireHalfedgeVectorsInVertex();
  general.requireTransportVectorsAlongHalfedge();
  manifold.requireHalfedgeVectorsInVertex();
  manifold.requireTransportVectorsAlongHalfedge();
  std::map<std::pair<size_t, size_t>, Halfedge> manifoldByEnds = halfedgesByEnds(manifold.mesh);
  const HalfedgeData<Vector2>& VG = general.halfedgeVectorsInVertex;
  const HalfedgeData<Vector2>& VM = manifold.halfedgeVectorsInVertex;

  std::vector<Vector2> rho(general.mesh.nVertices());
  size_t nRotated = 0;
  for (Vertex v : general.mesh.vertices()) {
    Halfedge firstInManifold = counterpart(manifoldByEnds, v.halfedge());
    rho[v.getIndex()] = unit(VM[firstInManifold]).conj();
    if (firstInManifold != manifold.mesh.vertex(v.getIndex()).halfedge())
      nRotated++;
    else
      EXPECT_LT(distance(rho[v.getIndex()], Vector2{1., 0.}), 1e-15) << "vertex " << v;
  }
  size_t nBad = 0;
  for (Halfedge h : general.mesh.halfedges()) {
    Halfedge hM = counterpart(manifoldByEnds, h);
    const double length = general.edgeLengths[h.edge()];
    Vector2 expectedVector = VM[hM] * rho[h.tailVertex().getIndex()];
    Vector2 expectedTransport =
        rho[h.tipVertex().getIndex()] * manifold.transportVectorsAlongHalfedge[hM] / rho[h.tailVertex().getIndex()];
    bool good = distance(VG[h], expectedVector) <= 1e-12 * length &&
                distance(general.transportVectorsAlongHalfedge[h], expectedTransport) <= 1e-12;
    if (!good && nBad++ < 5) {
      ADD_FAILURE() << "halfedge " << h << ": vector " << VG[h] << " expected " << expectedVector << ", transport "
                    << general.transportVectorsAlongHalfedge[h] << " expected " << expectedTransport;
    }
  }
  return nRotated;
}

// The predicate written with mesh handles: v's faces form one edge-connected fan over manifold
// edges (Vertex::isManifold) and every incident edge is oriented.
bool hasOrientedFan(Vertex v) {
  if (!v.isManifold()) return false;
  for (Edge e : v.adjacentEdges()) {
    if (!e.isOriented()) return false;
  }
  return true;
}

// Frames are finite exactly where the predicate holds, NaN elsewhere; transport along an edge is
// finite exactly where both ends have frames (and the edge has at most two halfedges).
void expectFramesExactlyAtOrientedFans(IntrinsicGeometryInterface& geometry, size_t expectedWithout) {
  geometry.requireHalfedgeVectorsInVertex();
  geometry.requireTransportVectorsAlongHalfedge();
  size_t nWithout = 0;
  for (Vertex v : geometry.mesh.vertices()) {
    bool framed = hasOrientedFan(v);
    if (!framed) nWithout++;
    for (Halfedge h : v.outgoingHalfedges()) {
      const Vector2 z = geometry.halfedgeVectorsInVertex[h];
      if (framed) {
        EXPECT_TRUE(z.isFinite()) << "halfedge " << h << " at framed vertex " << v;
      } else {
        EXPECT_TRUE(std::isnan(z.x) && std::isnan(z.y)) << "halfedge " << h << " at unframed vertex " << v;
      }
    }
  }
  EXPECT_EQ(nWithout, expectedWithout);
  for (Edge e : geometry.mesh.edges()) {
    bool framed = hasOrientedFan(e.firstVertex()) && hasOrientedFan(e.secondVertex()) && e.isManifold();
    for (Halfedge h : e.adjacentHalfedges()) {
      EXPECT_EQ(geometry.transportVectorsAlongHalfedge[h].isFinite(), framed) << "halfedge " << h;
    }
  }
}

double saddle(double x, double y) { return x * x - y * y; }

} // namespace

// Closed surfaces: every vertex's v.halfedge() is the same corner in both modes, so the
// general-mesh frames and transports are the manifold ones.
TEST(IntrinsicGeneralFrames, ClosedSurfacesMatchManifoldMeshes) {
  for (const TestMesh& m : {tetrahedron(), icosphere(2), torus(3., 1., 20, 9), uvSphere(7, 10)}) {
    BothModes s = bothModes(m);
    EXPECT_EQ(expectGeneralFramesAreRotatedManifoldFrames(*s.general.geometry, *s.manifold.geometry), 0u);
  }
}

// With boundary: the manifold v.halfedge() of a boundary vertex leaves along the boundary, the
// general one is the last corner's; the frames differ by that rotation and nothing else
// (this also checks the general mesh's transport along boundary edges, which have one halfedge).
TEST(IntrinsicGeneralFrames, BoundaryVerticesAreRotatedManifoldFrames) {
  size_t nRotated = 0;
  for (const TestMesh& m : {planarGrid(5, 4), cylinder(1., 1., 12, 3), annulus(0.4, 1., 14, 3),
                            heightField(6, 6, saddle), singleTriangle()}) {
    BothModes s = bothModes(m);
    nRotated += expectGeneralFramesAreRotatedManifoldFrames(*s.general.geometry, *s.manifold.geometry);
  }
  EXPECT_GT(nRotated, 0u); // the case the rotation is about does occur
}

// The same on real meshes, closed and with boundary.
TEST(IntrinsicGeneralFrames, RealMeshesMatchManifoldMeshes) {
  MESHQ_REQUIRE_SHARED_MESHES();
  for (const std::string name : {"tet.obj", "spot.obj", "bob_small.ply", "sphere_small.ply", "fox.ply", "cat_head.obj",
                                 "lego.ply", "stanford-bunny.obj"}) {
    SCOPED_TRACE(name);
    std::unique_ptr<SurfaceMesh> general;
    std::unique_ptr<ManifoldSurfaceMesh> manifold;
    std::unique_ptr<VertexPositionGeometry> generalPositions, manifoldPositions;
    std::tie(general, generalPositions) = readSurfaceMesh(sharedMeshPath(name));
    std::tie(manifold, manifoldPositions) = readManifoldSurfaceMesh(sharedMeshPath(name));
    EdgeLengthGeometry generalGeometry(*general, edgeLengthsOf(*general, generalPositions->inputVertexPositions));
    EdgeLengthGeometry manifoldGeometry(*manifold, edgeLengthsOf(*manifold, manifoldPositions->inputVertexPositions));
    size_t nRotated = expectGeneralFramesAreRotatedManifoldFrames(generalGeometry, manifoldGeometry);
    if (!general->hasBoundary()) EXPECT_EQ(nRotated, 0u);
  }
}

// Non-manifold and non-orientable generated meshes: NaN exactly at the vertices without an
// oriented fan, frames everywhere else.
TEST(IntrinsicGeneralFrames, NaNExactlyWithoutOrientedFan) {
  struct Case {
    const char* name;
    TestMesh mesh;
    size_t nWithoutFrame;
  };
  for (const Case& c : {Case{"nonManifoldFan", nonManifoldFan(3), 2}, // both ends of the shared edge
                        Case{"bowtie", bowtie(), 1},                  // the pinch vertex
                        Case{"hourglass", hourglass(), 1},            // the shared apex
                        Case{"flippedFaceTet", flippedFaceTet(), 3},  // the flipped face's vertices
                        Case{"mobiusStrip", mobiusStrip(12, 2), 3},   // the vertices on the seam
                        Case{"twoComponents", twoComponents(), 0}}) {
    SCOPED_TRACE(c.name);
    IntrinsicSurface<SurfaceMesh> s = intrinsicGeneral(c.mesh);
    expectFramesExactlyAtOrientedFans(*s.geometry, c.nWithoutFrame);
  }
}

// The same rule on every real mesh read as a general mesh (positions give the angles, so the
// quad-dominant moebius is included).
TEST(IntrinsicGeneralFrames, RealMeshesNaNExactlyWithoutOrientedFan) {
  MESHQ_REQUIRE_SHARED_MESHES();
  struct Case {
    const char* name;
    bool expectSomeWithout;
  };
  for (const Case& c : {Case{"moebius.obj", true}, Case{"hourglass_ico.obj", true}, Case{"fan3.obj", true},
                        Case{"triple_vierbein.obj", true}, Case{"cow.obj", true}, Case{"teapot.obj", true},
                        Case{"platonic_shelf.obj", false}, Case{"spot.obj", false}}) {
    SCOPED_TRACE(c.name);
    std::unique_ptr<SurfaceMesh> mesh;
    std::unique_ptr<VertexPositionGeometry> geometry;
    std::tie(mesh, geometry) = readSurfaceMesh(sharedMeshPath(c.name));
    size_t expected = 0;
    for (Vertex v : mesh->vertices()) expected += hasOrientedFan(v) ? 0 : 1;
    EXPECT_EQ(expected > 0, c.expectSomeWithout);
    expectFramesExactlyAtOrientedFans(*geometry, expected);
  }
}

// Wherever frames exist on a general mesh, transport along an edge and back is the identity and
// transport around a face turns by its curvature (2 − d)π + Σθ̃ (interior or boundary faces,
// triangles or the quads of moebius).
TEST(IntrinsicGeneralFrames, TransportIdentitiesHoldWhereFramesExist) {
  MESHQ_REQUIRE_SHARED_MESHES();
  for (const std::string name : {"hourglass_ico.obj", "teapot.obj", "cow.obj", "moebius.obj"}) {
    SCOPED_TRACE(name);
    std::unique_ptr<SurfaceMesh> mesh;
    std::unique_ptr<VertexPositionGeometry> geometry;
    std::tie(mesh, geometry) = readSurfaceMesh(sharedMeshPath(name));
    geometry->requireTransportVectorsAlongHalfedge();
    geometry->requireCornerScaledAngles();
    const HalfedgeData<Vector2>& T = geometry->transportVectorsAlongHalfedge;
    size_t nFaces = 0;
    for (Face f : mesh->faces()) {
      Vector2 holonomy{1., 0.};
      double curvature = (2. - double(f.degree())) * PI;
      for (Halfedge h : f.adjacentHalfedges()) {
        holonomy = T[h] * holonomy;
        curvature += geometry->cornerScaledAngles[h.corner()];
      }
      if (!holonomy.isFinite()) continue;
      EXPECT_NEAR(wrapAngle(rotationAngle(holonomy) - curvature), 0., 1e-11) << "face " << f;
      nFaces++;
    }
    EXPECT_GT(nFaces, mesh->nFaces() / 2);
    for (Edge e : mesh->edges()) {
      Halfedge a = e.halfedge(), b = a.sibling();
      if (a == b || !T[a].isFinite()) continue;
      EXPECT_LT(distance(T[a] * T[b], Vector2{1., 0.}), 1e-14);
    }
  }
}

// Polygon faces (both modes): the frame turns by each polygon corner's scaled angle. On the cube
// every corner is π/2, so θ̃ = 2π/3 and the three edges at a vertex sit at 0, 2π/3, 4π/3; around
// each square the transport turns by Σθ̃ − 2π = 2π/3, and the six faces make 4π = 2πχ.
TEST(IntrinsicGeneralFrames, PolygonFacesFollowPolygonCorners) {
  auto check = [](IntrinsicGeometryInterface& geometry) {
    geometry.requireHalfedgeVectorsInVertex();
    geometry.requireTransportVectorsAlongHalfedge();
    const HalfedgeData<Vector2>& V = geometry.halfedgeVectorsInVertex;
    for (Vertex v : geometry.mesh.vertices()) {
      Halfedge h = v.halfedge();
      for (int k = 0; k < 3; k++) {
        EXPECT_LT(distance(V[h], Vector2::fromAngle(2. * PI * k / 3.)), 1e-14) << "vertex " << v << " step " << k;
        Halfedge entering = h;
        while (entering.next() != h) entering = entering.next();
        h = entering.twin();
      }
      EXPECT_EQ(h, v.halfedge());
    }
    double total = 0.;
    for (Face f : geometry.mesh.faces()) {
      Vector2 holonomy{1., 0.};
      for (Halfedge h : f.adjacentHalfedges()) holonomy = geometry.transportVectorsAlongHalfedge[h] * holonomy;
      EXPECT_NEAR(rotationAngle(holonomy), 2. * PI / 3., 1e-13);
      total += rotationAngle(holonomy);
    }
    EXPECT_NEAR(total, 4. * PI, 1e-12);
  };
  {
    SCOPED_TRACE("general");
    auto [mesh, geometry] = makeGeneral(cubeQuads());
    check(*geometry);
  }
  {
    SCOPED_TRACE("manifold");
    auto [mesh, geometry] = makeManifold(cubeQuads());
    check(*geometry);
  }
}
