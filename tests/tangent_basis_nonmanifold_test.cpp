// vertexTangentBasis at vertices without an intrinsic frame (non-manifold or inconsistently
// oriented vertices of general meshes): the normal's buildTangentBasis(), orthonormal, orthogonal
// to the normal and right-handed; vertices with a frame keep the manifold rule; and what is built
// from the basis (the polygon vertex connection Laplacian) becomes finite there.

#include "geometrycentral/surface/meshio.h"

#include "polygon_test_support.h"
#include "reference_dump.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

using namespace geometrycentral;
using namespace geometrycentral::surface;

namespace meshq_test {
namespace {

struct Loaded {
  std::unique_ptr<SurfaceMesh> mesh;
  std::unique_ptr<VertexPositionGeometry> geometry;
};

Loaded general(const TestMesh& m) {
  Loaded l;
  std::tie(l.mesh, l.geometry) = makeGeneral(m);
  return l;
}

// Vertex v has an intrinsic frame iff its halfedge vectors are defined.
bool hasFrame(VertexPositionGeometry& g, Vertex v) {
  g.requireHalfedgeVectorsInVertex();
  return g.halfedgeVectorsInVertex[v.halfedge()].isDefined();
}

// Orthonormal, X and Y orthogonal to N, X × Y = N.
void expectFrameOf(const std::array<Vector3, 2>& b, const Vector3& n, const std::string& where) {
  const double tol = 1e-14;
  EXPECT_NEAR(norm(b[0]), 1., tol) << where;
  EXPECT_NEAR(norm(b[1]), 1., tol) << where;
  EXPECT_NEAR(dot(b[0], b[1]), 0., tol) << where;
  EXPECT_NEAR(dot(b[0], n), 0., tol) << where;
  EXPECT_NEAR(dot(b[1], n), 0., tol) << where;
  EXPECT_NEAR(norm(cross(b[0], b[1]) - n), 0., tol) << where;
}

// The pieces glued at one vertex 0 of the plane z = 0: three separate triangles (three fans).
TestMesh planarTripleBowtie() {
  TestMesh m;
  m.positions = {{0, 0, 0}};
  for (int k = 0; k < 3; k++) {
    double a = 2. * M_PI * k / 3., b = a + 0.7;
    m.positions.push_back({std::cos(a), std::sin(a), 0.});
    m.positions.push_back({std::cos(b), std::sin(b), 0.});
    m.polygons.push_back({0, size_t(1 + 2 * k), size_t(2 + 2 * k)});
  }
  return m;
}

// Disjoint union of meshes, in order (indices of later pieces shifted).
TestMesh disjointUnion(const std::vector<TestMesh>& pieces) {
  TestMesh out;
  for (const TestMesh& p : pieces) {
    size_t offset = out.positions.size();
    out.positions.insert(out.positions.end(), p.positions.begin(), p.positions.end());
    for (std::vector<size_t> poly : p.polygons) {
      for (size_t& i : poly) i += offset;
      out.polygons.push_back(poly);
    }
  }
  return out;
}

std::vector<TestMesh> nonManifoldMeshes() {
  return {bowtie(), planarTripleBowtie(), nonManifoldFan(3), nonManifoldFan(5), hourglass(), flippedFaceTet(),
          mobiusStrip(12, 3)};
}

} // namespace

TEST(TangentBasisNonManifold, FramelessVerticesGetTheNormalsBasis) {
  for (const TestMesh& m : nonManifoldMeshes()) {
    Loaded l = general(m);
    VertexPositionGeometry& g = *l.geometry;
    g.requireVertexTangentBasis();
    g.requireVertexNormals();
    size_t frameless = 0;
    for (Vertex v : l.mesh->vertices()) {
      const Vector3& n = g.vertexNormals[v];
      const std::array<Vector3, 2>& b = g.vertexTangentBasis[v];
      if (!n.isFinite()) { // no face with a normal: nothing to build a basis from
        EXPECT_FALSE(b[0].isDefined() || b[1].isDefined()) << v;
        continue;
      }
      expectFrameOf(b, n, std::to_string(v));
      if (hasFrame(g, v)) continue;
      frameless++;
      // Bit for bit the reference's construction from the normal.
      const std::array<Vector3, 2> expected = n.buildTangentBasis();
      EXPECT_EQ(b[0], expected[0]) << v;
      EXPECT_EQ(b[1], expected[1]) << v;
    }
    EXPECT_GT(frameless, 0u); // each mesh has such vertices
  }
}

TEST(TangentBasisNonManifold, VerticesWithAFrameAreUnchanged) {
  // A vertex's basis depends only on its own star: next to non-manifold pieces, the vertices of a
  // manifold piece get the same bits as the piece alone, which equal the manifold mesh's to rounding.
  const TestMesh sphere = icosphere(2), disk = planarGrid(3, 3);
  Loaded alone = general(disjointUnion({sphere, disk}));
  Loaded mixed = general(disjointUnion({sphere, disk, bowtie(), nonManifoldFan(4), flippedFaceTet()}));
  auto [manifoldMesh, manifoldGeometry] = makeManifold(disjointUnion({sphere, disk}));
  alone.geometry->requireVertexTangentBasis();
  mixed.geometry->requireVertexTangentBasis();
  manifoldGeometry->requireVertexTangentBasis();
  for (Vertex v : alone.mesh->vertices()) {
    ASSERT_TRUE(hasFrame(*alone.geometry, v));
    const size_t i = v.getIndex();
    EXPECT_EQ(mixed.geometry->vertexTangentBasis[i][0], alone.geometry->vertexTangentBasis[i][0]) << v;
    EXPECT_EQ(mixed.geometry->vertexTangentBasis[i][1], alone.geometry->vertexTangentBasis[i][1]) << v;
    // Closed sphere: the same frame as on the manifold mesh (v.halfedge() is the same there).
    if (i < sphere.positions.size()) {
      for (int k : {0, 1})
        EXPECT_NEAR(norm(alone.geometry->vertexTangentBasis[i][k] - manifoldGeometry->vertexTangentBasis[i][k]), 0.,
                    1e-12)
            << v;
    }
  }
}

TEST(TangentBasisNonManifold, RealNonManifoldMeshesAndTheReferenceFrames) {
  MESHQ_REQUIRE_SHARED_MESHES();
  for (const std::string name : {"fan3.obj", "hourglass_ico.obj", "triple_vierbein.obj", "cow.obj"}) {
    Loaded l;
    std::tie(l.mesh, l.geometry) = readSurfaceMesh(sharedMeshPath(name));
    VertexPositionGeometry& g = *l.geometry;
    g.requireVertexTangentBasis();
    g.requireVertexNormals();
    size_t frameless = 0, compared = 0;
    // The reference uses N.buildTangentBasis() at every vertex of a general mesh; where meshq has no
    // frame its basis is the same, wherever the two normals agree (not where Σ θ n_f cancels to
    // rounding, as at hourglass_ico's apex).
    std::string dumpPath = referenceDumpPath(name, "general", "full");
    ReferenceDump dump;
    bool haveDump = std::ifstream(dumpPath).good();
    if (haveDump) dump = loadReferenceDump(dumpPath);
    for (Vertex v : l.mesh->vertices()) {
      const Vector3& n = g.vertexNormals[v];
      ASSERT_TRUE(n.isFinite()) << name << " " << v;
      expectFrameOf(g.vertexTangentBasis[v], n, name + " " + std::to_string(v));
      if (hasFrame(g, v)) continue;
      frameless++;
      if (!haveDump) continue;
      const std::vector<double>& refNormal = dump.quantities.at("vertexNormals").values.at(v.getIndex());
      const std::vector<double>& refBasis = dump.quantities.at("vertexTangentBasis").values.at(v.getIndex());
      if (norm(n - Vector3{refNormal[0], refNormal[1], refNormal[2]}) > 1e-10) continue;
      compared++;
      const std::array<Vector3, 2>& b = g.vertexTangentBasis[v];
      EXPECT_NEAR(norm(b[0] - Vector3{refBasis[0], refBasis[1], refBasis[2]}), 0., 1e-8) << name << " " << v;
      EXPECT_NEAR(norm(b[1] - Vector3{refBasis[3], refBasis[4], refBasis[5]}), 0., 1e-8) << name << " " << v;
    }
    std::cout << name << ": " << frameless << " vertices without a frame, " << compared
              << " compared with the reference\n";
    EXPECT_GT(frameless, 0u) << name; // cow has one non-manifold vertex
    // hourglass_ico's only such vertex is the apex, whose normal is rounding noise.
    if (name == "fan3.obj" || name == "triple_vierbein.obj") EXPECT_EQ(compared, frameless) << name;
  }
}

TEST(TangentBasisNonManifold, PolygonConnectionLaplacianBecomesFiniteAndKeepsItsProperties) {
  for (const TestMesh& m : nonManifoldMeshes()) {
    Loaded l = general(m);
    VertexPositionGeometry& g = *l.geometry;
    g.requireVertexNormals();
    bool normalsFinite = true;
    for (Vertex v : l.mesh->vertices()) normalsFinite = normalsFinite && g.vertexNormals[v].isFinite();
    if (!normalsFinite) continue; // checked by the test above
    g.requirePolygonVertexConnectionLaplacian();
    const ComplexSparse& L = g.polygonVertexConnectionLaplacian;
    EXPECT_TRUE(dense(L).allFinite());
    EXPECT_LT(relativeDifference(ComplexSparse(L.adjoint()), L), 1e-15);
    Eigen::VectorXd spectrum = hermitianEigenvalues(L);
    EXPECT_GT(spectrum.minCoeff(), -1e-12 * spectrum.maxCoeff());
  }
  // Planar meshes: every frame, the normal's ones included, lies in the plane, so a constant
  // field is parallel and in the kernel at every vertex, the shared ones too.
  for (const TestMesh& m : {bowtie(), planarTripleBowtie()}) {
    Loaded l = general(m);
    VertexPositionGeometry& g = *l.geometry;
    g.requirePolygonVertexConnectionLaplacian();
    g.requireVertexTangentBasis();
    const ComplexSparse& L = g.polygonVertexConnectionLaplacian;
    const Vector3 w{0.6, -0.8, 0.};
    Eigen::VectorXcd x(l.mesh->nVertices());
    for (Vertex v : l.mesh->vertices())
      x[v.getIndex()] = Complex(dot(w, g.vertexTangentBasis[v][0]), dot(w, g.vertexTangentBasis[v][1]));
    EXPECT_LT((L * x).cwiseAbs().maxCoeff(), 1e-12 * maxAbsEntry(L));
    Eigen::VectorXcd y = x;
    y[0] *= Complex(0., 1.); // turning the field at the shared vertex leaves the kernel
    EXPECT_GT((L * y).cwiseAbs().maxCoeff(), 1e-3 * maxAbsEntry(L));
  }
}

} // namespace meshq_test
