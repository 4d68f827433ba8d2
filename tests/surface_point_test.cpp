// SurfacePoint: interpolation of affine data from each kind of point, conversions between the
// kinds, validation, printing, comparisons and adjacency (checked against a brute-force search
// over the faces).

#include "geometrycentral/surface/surface_point.h"

#include "test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

using namespace geometrycentral;
using namespace geometrycentral::surface;
using namespace meshq_test;

namespace {

struct Built {
  std::unique_ptr<SurfaceMesh> mesh;
  std::unique_ptr<VertexPositionGeometry> geometry;
};

Built build(const TestMesh& m, bool manifold) {
  Built b;
  if (manifold) {
    std::unique_ptr<ManifoldSurfaceMesh> mm;
    std::tie(mm, b.geometry) = makeManifold(m);
    b.mesh = std::move(mm);
  } else {
    std::tie(b.mesh, b.geometry) = makeGeneral(m);
  }
  return b;
}

// Triangle meshes of every kind: closed, with boundary, and (general only) non-manifold or
// inconsistently oriented, where an edge's sides can run the same way.
std::vector<std::pair<TestMesh, bool>> triangleMeshes() {
  return {{icosphere(1), true},       {icosphere(1), false},   {planarGrid(3, 2), true}, {planarGrid(3, 2), false},
          {flippedFaceTet(), false}, {nonManifoldFan(3), false}, {bowtie(), false},       {mobiusStrip(6, 2), false}};
}

// f(p) = a·p + c, an affine function of position.
double affine(const Vector3& p) { return 0.7 * p.x - 1.3 * p.y + 2.1 * p.z + 0.4; }

// The corners of a triangle in order: f.halfedge()'s tail, then onward.
std::array<Vertex, 3> corners(Face f) {
  std::array<Vertex, 3> c;
  int i = 0;
  for (Vertex v : f.adjacentVertices()) c[i++] = v;
  return c;
}

} // namespace

TEST(SurfacePoint, InterpolationReproducesAffineFunctionsFromEveryKindOfPoint) {
  for (const auto& [testMesh, manifold] : triangleMeshes()) {
    Built b = build(testMesh, manifold);
    const VertexData<Vector3>& P = b.geometry->inputVertexPositions;
    VertexData<double> F(*b.mesh);
    for (Vertex v : b.mesh->vertices()) F[v] = affine(P[v]);

    for (Vertex v : b.mesh->vertices()) {
      EXPECT_EQ(SurfacePoint(v).interpolate(P), P[v]);
      EXPECT_EQ(SurfacePoint(v).interpolate(F), F[v]);
    }
    for (Edge e : b.mesh->edges()) {
      for (double t : {0., 0.25, 0.5, 0.9, 1.}) {
        SurfacePoint p(e, t);
        Vector3 expected = (1. - t) * P[e.firstVertex()] + t * P[e.secondVertex()];
        EXPECT_EQ(p.interpolate(P), expected);
        EXPECT_NEAR(p.interpolate(F), affine(expected), 1e-14);
      }
    }
    for (Face f : b.mesh->faces()) {
      std::array<Vertex, 3> c = corners(f);
      for (Vector3 bary : {Vector3{1., 0., 0.}, Vector3{0.2, 0.3, 0.5}, Vector3{0., 0.6, 0.4}, Vector3{1. / 3, 1. / 3, 1. / 3}}) {
        SurfacePoint p(f, bary);
        Vector3 expected = bary.x * P[c[0]] + bary.y * P[c[1]] + bary.z * P[c[2]];
        EXPECT_EQ(p.interpolate(P), expected);
        EXPECT_NEAR(p.interpolate(F), affine(expected), 1e-14);
      }
    }
  }
}

TEST(SurfacePoint, HalfedgeConstructorMeasuresAlongTheHalfedge) {
  // (h, t) is the point (1 − t) p_tail(h) + t p_tip(h) for every side of every edge, including
  // sides that run the same way as e.halfedge() without being it (flippedFaceTet, the Möbius strip).
  size_t sameWaySiblings = 0;
  for (const auto& [testMesh, manifold] : triangleMeshes()) {
    Built b = build(testMesh, manifold);
    const VertexData<Vector3>& P = b.geometry->inputVertexPositions;
    for (Halfedge h : b.mesh->halfedges()) {
      if (h.orientation() && h != h.edge().halfedge()) sameWaySiblings++;
      for (double t : {0., 0.3, 1.}) {
        SurfacePoint p(h, t);
        EXPECT_EQ(p.type, SurfacePointType::Edge);
        EXPECT_EQ(p.edge, h.edge());
        EXPECT_NEAR((p.interpolate(P) - ((1. - t) * P[h.tailVertex()] + t * P[h.tipVertex()])).norm(), 0., 1e-15);
      }
    }
  }
  EXPECT_GT(sameWaySiblings, 0u); // the case the reference's rule gets wrong is exercised
}

TEST(SurfacePoint, ConversionsKeepThePointAndRoundTrip) {
  for (const auto& [testMesh, manifold] : triangleMeshes()) {
    Built b = build(testMesh, manifold);
    const VertexData<Vector3>& P = b.geometry->inputVertexPositions;
    for (Vertex v : b.mesh->vertices()) {
      SurfacePoint p(v);
      SurfacePoint some = p.inSomeFace();
      EXPECT_EQ(some.type, SurfacePointType::Face);
      EXPECT_EQ(some.face, v.halfedge().face());
      EXPECT_EQ(some.nearestVertex(), v);
      for (Face f : v.adjacentFaces()) {
        SurfacePoint q = p.inFace(f);
        EXPECT_EQ(q.interpolate(P), P[v]);
        EXPECT_EQ(q.nearestVertex(), v); // vertex -> face -> vertex
        EXPECT_NO_THROW(q.validate());
      }
      for (Edge e : v.adjacentEdges()) {
        SurfacePoint q = p.inEdge(e);
        EXPECT_EQ(q.tEdge, e.firstVertex() == v ? 0. : 1.);
        EXPECT_EQ(q.interpolate(P), P[v]);
        EXPECT_EQ(q.nearestVertex(), v); // vertex -> edge -> vertex
      }
    }
    for (Edge e : b.mesh->edges()) {
      for (double t : {0.1, 0.5, 0.8}) {
        SurfacePoint p(e, t);
        EXPECT_EQ(p.inEdge(e), p);
        Vector3 x = p.interpolate(P);
        SurfacePoint some = p.inSomeFace();
        EXPECT_EQ(some.type, SurfacePointType::Face);
        EXPECT_TRUE(some.face.getIndex() < b.mesh->nFaces());
        for (Face f : e.adjacentFaces()) {
          SurfacePoint q = p.inFace(f);
          EXPECT_NEAR((q.interpolate(P) - x).norm(), 0., 1e-15);
          EXPECT_NO_THROW(q.validate());
          // The coordinate opposite the edge is 0 and the other two are 1 − t and t.
          std::vector<double> coords{q.faceCoords.x, q.faceCoords.y, q.faceCoords.z};
          std::sort(coords.begin(), coords.end());
          EXPECT_EQ(coords[0], 0.);
          EXPECT_NEAR(coords[1], std::min(t, 1. - t), 1e-15);
          EXPECT_NEAR(coords[2], std::max(t, 1. - t), 1e-15);
        }
      }
      EXPECT_EQ(SurfacePoint(e, 0.2).nearestVertex(), e.firstVertex());
      EXPECT_EQ(SurfacePoint(e, 0.7).nearestVertex(), e.secondVertex());
    }
    for (Face f : b.mesh->faces()) {
      SurfacePoint p(f, Vector3{0.2, 0.5, 0.3});
      EXPECT_EQ(p.inSomeFace(), p);
      EXPECT_EQ(p.inFace(f), p);
      EXPECT_EQ(p.nearestVertex(), corners(f)[1]);
      EXPECT_EQ(SurfacePoint(f, Vector3{0.4, 0.2, 0.4}).nearestVertex(), corners(f)[0]); // first on ties
      EXPECT_EQ(SurfacePoint(f, Vector3{0.1, 0.2, 0.7}).nearestVertex(), corners(f)[2]);
    }
  }
}

TEST(SurfacePoint, ConversionToAnElementNotContainingThePointThrows) {
  Built b = build(icosphere(1), true);
  Vertex v = b.mesh->vertex(0);
  std::set<size_t> around;
  for (Face f : v.adjacentFaces()) around.insert(f.getIndex());
  Face away;
  for (Face f : b.mesh->faces())
    if (!around.count(f.getIndex())) away = f;
  std::string message = errorOf([&] { SurfacePoint(v).inFace(away); });
  EXPECT_NE(message.find("SurfacePoint::inFace"), std::string::npos) << message;
  EXPECT_NE(message.find("is not in face " + std::to_string(away)), std::string::npos) << message;
  Edge farEdge = away.halfedge().next().edge();
  EXPECT_THROW(SurfacePoint(v).inEdge(farEdge), std::logic_error);
  EXPECT_THROW(SurfacePoint(away, Vector3{0.2, 0.3, 0.5}).inEdge(farEdge), std::logic_error);
  EXPECT_THROW(SurfacePoint(away, Vector3{0.2, 0.3, 0.5}).inFace(*v.adjacentFaces().begin()), std::logic_error);
  Edge e = v.halfedge().edge();
  EXPECT_THROW(SurfacePoint(e, 0.5).inFace(away), std::logic_error);
  EXPECT_THROW(SurfacePoint(e, 0.5).inEdge(farEdge), std::logic_error);
}

TEST(SurfacePoint, ValidateRejectsMalformedPointsWithTheProblem) {
  Built b = build(icosphere(1), true);
  Vertex v = b.mesh->vertex(3);
  Edge e = b.mesh->edge(5);
  Face f = b.mesh->face(7);
  for (const SurfacePoint& good : {SurfacePoint(v), SurfacePoint(e, 0.), SurfacePoint(e, 1.), SurfacePoint(e, 1. + 5e-5),
                                   SurfacePoint(f, Vector3{0.2, 0.3, 0.5}), SurfacePoint(f, Vector3{1., 0., 0.}),
                                   SurfacePoint(f, Vector3{-5e-5, 0.5, 0.5})})
    EXPECT_NO_THROW(good.validate()) << good;

  auto expectRejected = [](const SurfacePoint& p, const std::string& problem) {
    std::string message = errorOf([&] { p.validate(); });
    EXPECT_NE(message.find("SurfacePoint::validate: " + std::to_string(p)), std::string::npos) << message;
    EXPECT_NE(message.find(problem), std::string::npos) << message;
    EXPECT_THROW(p.validate(), std::logic_error);
  };
  expectRejected(SurfacePoint(), "the vertex is null");
  expectRejected(SurfacePoint(Edge(), 0.5), "the edge is null");
  expectRejected(SurfacePoint(Face(), Vector3{0.2, 0.3, 0.5}), "the face is null");
  expectRejected(SurfacePoint(Vertex(b.mesh.get(), b.mesh->nVertices())), "out of range");
  expectRejected(SurfacePoint(e, 1.5), "tEdge = 1.500000 is outside [0, 1]");
  expectRejected(SurfacePoint(e, -0.1), "tEdge = -0.100000 is outside [0, 1]");
  expectRejected(SurfacePoint(e, std::nan("")), "tEdge is not finite");
  expectRejected(SurfacePoint(f, Vector3{0.5, -0.1, 0.6}), "barycentric coordinate 1 = -0.100000 is negative");
  expectRejected(SurfacePoint(f, Vector3{0.6, 0.6, 0.}), "sum to 1.200000 > 1");
  expectRejected(SurfacePoint(f, Vector3{0.5, std::nan(""), 0.5}), "not finite");
}

TEST(SurfacePoint, NonTriangularFacesAreRejectedByName) {
  Built b = build(cubeQuads(), true);
  Face f = b.mesh->face(2);
  SurfacePoint p(f, Vector3{0.2, 0.3, 0.5});
  std::string message = errorOf([&] { p.interpolate(b.geometry->inputVertexPositions); });
  EXPECT_EQ(message, "SurfacePoint::interpolate: face f_2 has degree 4; surface points need triangular faces");
  EXPECT_NE(errorOf([&] { p.validate(); }).find("the face has degree 4, not 3"), std::string::npos);
  EXPECT_NE(errorOf([&] { SurfacePoint(b.mesh->vertex(0)).inSomeFace(); }).find("has degree 4"), std::string::npos);
  EXPECT_NE(errorOf([&] { p.nearestVertex(); }).find("has degree 4"), std::string::npos);
}

TEST(SurfacePoint, PrintsInTheReferenceFormat) {
  Built b = build(icosphere(1), true);
  SurfacePoint pv(b.mesh->vertex(3));
  SurfacePoint pe(b.mesh->edge(12), 0.25);
  SurfacePoint pf(b.mesh->face(5), Vector3{0.2, 0.3, 0.5});
  EXPECT_EQ(std::to_string(pv), "[SurfacePoint: type=Vertex, vertex= v_3]");
  EXPECT_EQ(std::to_string(pe), "[SurfacePoint: type=Edge, edge= e_12 tEdge= 0.25]");
  EXPECT_EQ(std::to_string(pf), "[SurfacePoint: type=Face, face= f_5 faceCoords= <0.2, 0.3, 0.5>]");
  std::ostringstream out;
  out << pe;
  EXPECT_EQ(out.str(), std::to_string(pe));
}

TEST(SurfacePoint, ComparisonsLookAtTypeElementAndParameter) {
  Built b = build(icosphere(1), true);
  Vertex v = b.mesh->vertex(0);
  Edge e = b.mesh->edge(0);
  Face f = b.mesh->face(0);
  EXPECT_EQ(SurfacePoint(v), SurfacePoint(v));
  EXPECT_NE(SurfacePoint(v), SurfacePoint(b.mesh->vertex(1)));
  EXPECT_EQ(SurfacePoint(e, 0.3), SurfacePoint(e, 0.3));
  EXPECT_NE(SurfacePoint(e, 0.3), SurfacePoint(e, 0.30000000000000004));
  EXPECT_EQ(SurfacePoint(f, Vector3{0.2, 0.3, 0.5}), SurfacePoint(f, Vector3{0.2, 0.3, 0.5}));
  EXPECT_NE(SurfacePoint(f, Vector3{0.2, 0.3, 0.5}), SurfacePoint(f, Vector3{0.3, 0.2, 0.5}));
  // The same place as different kinds of point is not equal (no conversion is implied).
  EXPECT_NE(SurfacePoint(v), SurfacePoint(v).inSomeFace());
  EXPECT_NE(SurfacePoint(e, 0.), SurfacePoint(e.firstVertex()));
  EXPECT_TRUE(onSameElement(SurfacePoint(e, 0.3), SurfacePoint(e, 0.7)));
  EXPECT_FALSE(onSameElement(SurfacePoint(e, 0.3), SurfacePoint(b.mesh->edge(1), 0.3)));
  EXPECT_FALSE(onSameElement(SurfacePoint(v), SurfacePoint(v).inSomeFace()));
  EXPECT_TRUE(onSameElement(SurfacePoint(f, Vector3{1., 0., 0.}), SurfacePoint(f, Vector3{0., 1., 0.})));
}

TEST(SurfacePoint, AdjacencyAndSharedElementsMatchABruteForceSearch) {
  // Every pair of vertex, edge and face points, against the definitions: adjacent iff some face
  // contains both; the shared edge of two vertices joins them, of an edge and a vertex is the edge
  // when the vertex is one of its ends. On the grid, boundary edges of the same loop that are not
  // sides of one face are not adjacent.
  for (const auto& [testMesh, manifold] : triangleMeshes()) {
    Built b = build(testMesh, manifold);
    SurfaceMesh& mesh = *b.mesh;
    std::vector<SurfacePoint> points;
    for (Vertex v : mesh.vertices()) points.emplace_back(v);
    for (Edge e : mesh.edges()) points.emplace_back(e, 0.4);
    for (Face f : mesh.faces()) points.emplace_back(f, Vector3{0.2, 0.3, 0.5});
    // The closure of each face, as sets of vertex, edge and face indices.
    struct Closure {
      std::set<size_t> vertices, edges;
      size_t face;
    };
    std::vector<Closure> closures;
    for (Face f : mesh.faces()) {
      Closure c{{}, {}, f.getIndex()};
      for (Halfedge h : f.adjacentHalfedges()) {
        c.vertices.insert(h.vertex().getIndex());
        c.edges.insert(h.edge().getIndex());
      }
      closures.push_back(c);
    }
    auto contains = [](const Closure& c, const SurfacePoint& p) {
      switch (p.type) {
      case SurfacePointType::Vertex:
        return c.vertices.count(p.vertex.getIndex()) > 0;
      case SurfacePointType::Edge:
        return c.edges.count(p.edge.getIndex()) > 0;
      case SurfacePointType::Face:
        return c.face == p.face.getIndex();
      }
      return false;
    };
    size_t adjacentPairs = 0;
    for (const SurfacePoint& pA : points) {
      for (const SurfacePoint& pB : points) {
        bool expected = false;
        for (const Closure& c : closures) expected = expected || (contains(c, pA) && contains(c, pB));
        ASSERT_EQ(checkAdjacent(pA, pB), expected) << pA << " " << pB;
        Face shared = sharedFace(pA, pB);
        if (expected) {
          adjacentPairs++;
          ASSERT_NE(shared, Face());
          EXPECT_TRUE(contains(closures[shared.getIndex()], pA) && contains(closures[shared.getIndex()], pB));
        } else {
          EXPECT_EQ(shared, Face());
        }

        Edge expectedEdge;
        using T = SurfacePointType;
        if (pA.type == T::Edge && pB.type == T::Edge && pA.edge == pB.edge) expectedEdge = pA.edge;
        for (Edge e : mesh.edges()) {
          auto ends = [&](Vertex v) { return e.firstVertex() == v || e.secondVertex() == v; };
          if (pA.type == T::Vertex && pB.type == T::Vertex && pA.vertex != pB.vertex && ends(pA.vertex) &&
              ends(pB.vertex))
            expectedEdge = e;
          if (pA.type == T::Vertex && pB.type == T::Edge && pB.edge == e && ends(pA.vertex)) expectedEdge = e;
          if (pA.type == T::Edge && pB.type == T::Vertex && pA.edge == e && ends(pB.vertex)) expectedEdge = e;
        }
        EXPECT_EQ(sharedEdge(pA, pB), expectedEdge) << pA << " " << pB;
      }
    }
    EXPECT_GT(adjacentPairs, points.size()); // not only each point with itself
  }
}
