// Exact identities of the intrinsic quantities, on generated surfaces in both mesh modes:
// Gauss–Bonnet (vertex and face curvature), area and angle sums, the face and vertex frames, and
// the transports (round trips, and holonomy equal to the enclosed curvature).

#include "intrinsic_test_helpers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

using namespace geometrycentral;
using namespace geometrycentral::surface;
using namespace meshq_test;

namespace {

struct NamedSurface {
  std::string name;
  TestMesh mesh;
};

double saddle(double x, double y) { return x * x - y * y; }

std::vector<NamedSurface> closedSurfaces() {
  return {{"tetrahedron", tetrahedron()},   {"octahedron", octahedron()},
          {"icosphere3", icosphere(3)},     {"uvSphere", uvSphere(9, 14, 2.)},
          {"torus", torus(3., 1., 30, 14)}, {"ellipsoid", ellipsoid(2, 1., 2., 0.5)}};
}

std::vector<NamedSurface> surfacesWithBoundary() {
  return {{"planarGrid", planarGrid(7, 5)},
          {"saddle", heightField(8, 8, saddle)},
          {"cylinder", cylinder(1., 2., 16, 5)},
          {"annulus", annulus(0.5, 1.5, 20, 4)},
          {"singleTriangle", singleTriangle()}};
}

// Runs `check` on the general and the manifold version of each surface.
void forGeneralAndManifold(const std::vector<NamedSurface>& surfaces,
                           const std::function<void(EdgeLengthGeometry&)>& check) {
  for (const NamedSurface& s : surfaces) {
    {
      SCOPED_TRACE(s.name + " (general)");
      IntrinsicSurface<SurfaceMesh> g = intrinsicGeneral(s.mesh);
      check(*g.geometry);
    }
    {
      SCOPED_TRACE(s.name + " (manifold)");
      IntrinsicSurface<ManifoldSurfaceMesh> m = intrinsicManifold(s.mesh);
      check(*m.geometry);
    }
  }
}

std::vector<NamedSurface> allSurfaces() {
  std::vector<NamedSurface> all = closedSurfaces();
  for (NamedSurface& s : surfacesWithBoundary()) all.push_back(s);
  return all;
}

// On a triangle mesh: the next outgoing halfedge counter-clockwise about h's tail.
Halfedge nextCounterClockwise(Halfedge h) { return h.next().next().twin(); }

} // namespace

// Σ_v K_v = 2πχ on closed meshes. The angle defects telescope, so only rounding remains.
TEST(IntrinsicIdentities, GaussBonnetOnClosedMeshes) {
  forGeneralAndManifold(closedSurfaces(), [](EdgeLengthGeometry& geometry) {
    geometry.requireVertexGaussianCurvatures();
    double total = 0.;
    for (Vertex v : geometry.mesh.vertices()) total += geometry.vertexGaussianCurvatures[v];
    EXPECT_NEAR(total, 2. * PI * openEulerCharacteristic(geometry.mesh), 1e-10);
  });
}

// With boundary, K_v = 0 on the boundary by convention; adding the boundary's geodesic
// curvature π − Θ_v restores Gauss–Bonnet for χ = V − E + F.
TEST(IntrinsicIdentities, GaussBonnetWithBoundaryCountsGeodesicCurvature) {
  forGeneralAndManifold(surfacesWithBoundary(), [](EdgeLengthGeometry& geometry) {
    geometry.requireVertexGaussianCurvatures();
    geometry.requireVertexAngleSums();
    double interior = 0., geodesic = 0.;
    size_t nBoundary = 0;
    for (Vertex v : geometry.mesh.vertices()) {
      if (v.isBoundary()) {
        EXPECT_EQ(geometry.vertexGaussianCurvatures[v], 0.);
        geodesic += PI - geometry.vertexAngleSums[v];
        nBoundary++;
      } else {
        EXPECT_NEAR(geometry.vertexGaussianCurvatures[v], 2. * PI - geometry.vertexAngleSums[v], 1e-14);
        interior += geometry.vertexGaussianCurvatures[v];
      }
    }
    EXPECT_GT(nBoundary, 0u);
    EXPECT_NEAR(interior + geodesic, 2. * PI * openEulerCharacteristic(geometry.mesh), 1e-10);
  });
}

// Σ_f K_f = Σ θ̃ − πF = 2πV_int + πV_bd − πF, which equals 2π(V − E + F) because 3F = 2E − V_bd.
// Exact up to rounding, with or without boundary.
TEST(IntrinsicIdentities, FaceGaussBonnet) {
  forGeneralAndManifold(allSurfaces(), [](EdgeLengthGeometry& geometry) {
    geometry.requireFaceGaussianCurvatures();
    double total = 0.;
    for (Face f : geometry.mesh.faces()) total += geometry.faceGaussianCurvatures[f];
    EXPECT_NEAR(total, 2. * PI * openEulerCharacteristic(geometry.mesh), 1e-10);
  });
}

TEST(IntrinsicIdentities, DualAreasSumToTotalArea) {
  forGeneralAndManifold(allSurfaces(), [](EdgeLengthGeometry& geometry) {
    geometry.requireFaceAreas();
    geometry.requireVertexDualAreas();
    double faces = 0., duals = 0.;
    for (Face f : geometry.mesh.faces()) faces += geometry.faceAreas[f];
    for (Vertex v : geometry.mesh.vertices()) duals += geometry.vertexDualAreas[v];
    EXPECT_GT(faces, 0.);
    EXPECT_NEAR(duals, faces, 1e-13 * faces);
  });
}

// The three angles of every triangle sum to π; Θ_v sums v's corners.
TEST(IntrinsicIdentities, AngleSums) {
  forGeneralAndManifold(allSurfaces(), [](EdgeLengthGeometry& geometry) {
    geometry.requireCornerAngles();
    geometry.requireVertexAngleSums();
    for (Face f : geometry.mesh.faces()) {
      double sum = 0.;
      for (Corner c : f.adjacentCorners()) sum += geometry.cornerAngles[c];
      EXPECT_NEAR(sum, PI, 1e-13);
    }
    for (Vertex v : geometry.mesh.vertices()) {
      double sum = 0.;
      for (Corner c : v.adjacentCorners()) sum += geometry.cornerAngles[c];
      EXPECT_NEAR(geometry.vertexAngleSums[v], sum, 1e-13);
    }
  });
}

// Scaled angles sum to 2π around interior vertices and π around boundary vertices.
TEST(IntrinsicIdentities, ScaledAnglesSumToFullOrHalfTurn) {
  forGeneralAndManifold(allSurfaces(), [](EdgeLengthGeometry& geometry) {
    geometry.requireCornerScaledAngles();
    for (Vertex v : geometry.mesh.vertices()) {
      double sum = 0.;
      for (Corner c : v.adjacentCorners()) sum += geometry.cornerScaledAngles[c];
      EXPECT_NEAR(sum, v.isBoundary() ? PI : 2. * PI, 1e-13);
    }
  });
}

// Each face's halfedge vectors close up, have the edge lengths, start along +x and turn
// counter-clockwise: cross(z_AB, z_BC) = 2A_f.
TEST(IntrinsicIdentities, HalfedgeVectorsInFaceLayOutEachTriangle) {
  forGeneralAndManifold(allSurfaces(), [](EdgeLengthGeometry& geometry) {
    geometry.requireHalfedgeVectorsInFace();
    geometry.requireFaceAreas();
    for (Face f : geometry.mesh.faces()) {
      Halfedge ab = f.halfedge();
      const Vector2 zAB = geometry.halfedgeVectorsInFace[ab];
      const Vector2 zBC = geometry.halfedgeVectorsInFace[ab.next()];
      const Vector2 zCA = geometry.halfedgeVectorsInFace[ab.next().next()];
      const double scale = geometry.edgeLengths[ab.edge()];
      EXPECT_EQ(zAB.y, 0.);
      EXPECT_GT(zAB.x, 0.);
      EXPECT_NEAR((zAB + zBC + zCA).norm(), 0., 1e-13 * scale);
      for (Halfedge h : f.adjacentHalfedges()) {
        EXPECT_NEAR(geometry.halfedgeVectorsInFace[h].norm(), geometry.edgeLengths[h.edge()], 1e-12 * scale);
      }
      EXPECT_NEAR(cross(zAB, zBC), 2. * geometry.faceAreas[f], 1e-12 * scale * scale);
    }
    for (Halfedge h : geometry.mesh.exteriorHalfedges()) {
      EXPECT_TRUE(std::isnan(geometry.halfedgeVectorsInFace[h].x) && std::isnan(geometry.halfedgeVectorsInFace[h].y));
    }
  });
}

// Across an interior edge: the rotation maps the edge's vector in one face to the reversed
// vector in the other, and the two directions compose to the identity. Boundary edges: NaN.
TEST(IntrinsicIdentities, TransportAcrossHalfedgeRoundTrip) {
  forGeneralAndManifold(allSurfaces(), [](EdgeLengthGeometry& geometry) {
    geometry.requireTransportVectorsAcrossHalfedge();
    geometry.requireHalfedgeVectorsInFace();
    const HalfedgeData<Vector2>& T = geometry.transportVectorsAcrossHalfedge;
    const HalfedgeData<Vector2>& z = geometry.halfedgeVectorsInFace;
    for (Edge e : geometry.mesh.edges()) {
      Halfedge a = e.halfedge(), b = a.twin();
      if (e.isBoundary()) {
        EXPECT_FALSE(T[a].isDefined());
        EXPECT_FALSE(T[b].isDefined());
        continue;
      }
      EXPECT_NEAR(T[a].norm(), 1., 1e-14);
      EXPECT_LT(distance(T[a] * T[b], Vector2{1., 0.}), 1e-14);
      EXPECT_LT(distance(T[a] * z[a], -z[b]), 1e-12 * geometry.edgeLengths[e]);
    }
  });
}

// Along every edge (boundary edges too): the rotation maps v's direction of the edge to the
// continuation at the other end, and back again gives the identity.
TEST(IntrinsicIdentities, TransportAlongHalfedgeRoundTrip) {
  forGeneralAndManifold(allSurfaces(), [](EdgeLengthGeometry& geometry) {
    geometry.requireTransportVectorsAlongHalfedge();
    geometry.requireHalfedgeVectorsInVertex();
    const HalfedgeData<Vector2>& T = geometry.transportVectorsAlongHalfedge;
    const HalfedgeData<Vector2>& V = geometry.halfedgeVectorsInVertex;
    for (Edge e : geometry.mesh.edges()) {
      Halfedge a = e.halfedge();
      EXPECT_NEAR(T[a].norm(), 1., 1e-14);
      if (geometry.mesh.usesImplicitTwin() || !e.isBoundary()) {
        Halfedge b = a.twin();
        EXPECT_LT(distance(T[a] * T[b], Vector2{1., 0.}), 1e-14);
        EXPECT_LT(distance(T[a] * V[a], -V[b]), 1e-12 * geometry.edgeLengths[e]);
      }
    }
  });
}

// The vertex frame: v.halfedge() at angle 0, consecutive outgoing halfedges counter-clockwise
// θ̃ apart, lengths ℓ_e; on a manifold mesh the exterior halfedge of a boundary vertex at π.
TEST(IntrinsicIdentities, VertexFramesFollowScaledAngles) {
  forGeneralAndManifold(allSurfaces(), [](EdgeLengthGeometry& geometry) {
    geometry.requireHalfedgeVectorsInVertex();
    geometry.requireCornerScaledAngles();
    const HalfedgeData<Vector2>& V = geometry.halfedgeVectorsInVertex;
    for (Vertex v : geometry.mesh.vertices()) {
      Halfedge first = v.halfedge();
      EXPECT_NEAR(V[first].x, geometry.edgeLengths[first.edge()], 1e-15 * geometry.edgeLengths[first.edge()]);
      EXPECT_EQ(V[first].y, 0.);
      for (Halfedge h : v.outgoingHalfedges()) {
        if (!h.isInterior()) {
          EXPECT_NEAR(wrapAngle(rotationAngle(V[h]) - PI), 0., 1e-12);
          continue;
        }
        EXPECT_NEAR(V[h].norm(), geometry.edgeLengths[h.edge()], 1e-13 * geometry.edgeLengths[h.edge()]);
        Halfedge next = h.next().next().twin();
        if (next == h.next().next()) continue; // general mesh: boundary edge, no halfedge leaves v there
        double turn = wrapAngle(rotationAngle(V[next]) - rotationAngle(V[h]));
        EXPECT_NEAR(turn, wrapAngle(geometry.cornerScaledAngles[h.corner()]), 1e-12);
      }
    }
  });
}

// Transporting across the faces around an interior vertex, counter-clockwise, rotates by the
// angle defect: R = e^{iK_v} (the unfolded fan falls short of a full turn by K_v).
TEST(IntrinsicIdentities, HolonomyOfFaceTransportAroundVertexIsAngleDefect) {
  forGeneralAndManifold(allSurfaces(), [](EdgeLengthGeometry& geometry) {
    geometry.requireTransportVectorsAcrossHalfedge();
    geometry.requireVertexGaussianCurvatures();
    size_t nChecked = 0;
    for (Vertex v : geometry.mesh.vertices()) {
      if (v.isBoundary()) continue;
      Vector2 holonomy{1., 0.};
      Halfedge h = v.halfedge();
      do {
        Halfedge entering = h.next().next();
        holonomy = geometry.transportVectorsAcrossHalfedge[entering] * holonomy;
        h = entering.twin();
      } while (h != v.halfedge());
      EXPECT_NEAR(wrapAngle(rotationAngle(holonomy) - geometry.vertexGaussianCurvatures[v]), 0., 1e-11);
      nChecked++;
    }
    if (!geometry.mesh.hasBoundary()) EXPECT_EQ(nChecked, geometry.mesh.nVertices());
  });
}

// Transporting along a triangle's sides, counter-clockwise, rotates by its face curvature
// (R = e^{iK_f}); around the link of an interior vertex, by the sum over the enclosed faces.
TEST(IntrinsicIdentities, HolonomyOfVertexTransportIsFaceCurvature) {
  forGeneralAndManifold(allSurfaces(), [](EdgeLengthGeometry& geometry) {
    geometry.requireTransportVectorsAlongHalfedge();
    geometry.requireFaceGaussianCurvatures();
    const HalfedgeData<Vector2>& T = geometry.transportVectorsAlongHalfedge;
    for (Face f : geometry.mesh.faces()) {
      Vector2 holonomy{1., 0.};
      for (Halfedge h : f.adjacentHalfedges()) holonomy = T[h] * holonomy;
      EXPECT_NEAR(wrapAngle(rotationAngle(holonomy) - geometry.faceGaussianCurvatures[f]), 0., 1e-11);
    }
    for (Vertex v : geometry.mesh.vertices()) {
      if (v.isBoundary()) continue;
      Vector2 holonomy{1., 0.};
      double enclosed = 0.;
      Halfedge h = v.halfedge();
      do {
        holonomy = T[h.next()] * holonomy;
        enclosed += geometry.faceGaussianCurvatures[h.face()];
        h = nextCounterClockwise(h);
      } while (h != v.halfedge());
      EXPECT_NEAR(wrapAngle(rotationAngle(holonomy) - enclosed), 0., 1e-11);
    }
  });
}

// The length scales: √(total area) and the mean edge length.
TEST(IntrinsicIdentities, LengthScales) {
  forGeneralAndManifold(allSurfaces(), [](EdgeLengthGeometry& geometry) {
    EXPECT_EQ(geometry.shapeLengthScale, -1.);
    EXPECT_EQ(geometry.meshLengthScale, -1.);
    geometry.requireShapeLengthScale();
    geometry.requireMeshLengthScale();
    geometry.requireFaceAreas();
    double area = 0., length = 0.;
    for (Face f : geometry.mesh.faces()) area += geometry.faceAreas[f];
    for (Edge e : geometry.mesh.edges()) length += geometry.edgeLengths[e];
    EXPECT_NEAR(geometry.shapeLengthScale, std::sqrt(area), 1e-14 * std::sqrt(area));
    EXPECT_NEAR(geometry.meshLengthScale, length / geometry.mesh.nEdges(), 1e-14 * length);
  });
}
