// Results do not depend on the thread count: every quantity, operator, mesh construction and
// reader gives bitwise-identical output with 1 and 2 threads (geometrycentral::setNumThreads).

#include "geometrycentral/surface/meshio.h"
#include "geometrycentral/utilities/parallel.h"

#include "test_support.h"
#include "utilities/parallel_for.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <complex>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

using namespace geometrycentral;
using namespace geometrycentral::surface;

namespace {

// Restores the default thread count when a test ends.
struct DefaultThreadsAfterTest {
  ~DefaultThreadsAfterTest() { setNumThreads(0); }
};

// ---- Byte images of results, compared with ==.
using Bytes = std::vector<std::string>;

template <typename T>
std::string bytesOf(const T* data, size_t count) {
  return std::string(reinterpret_cast<const char*>(data), count * sizeof(T));
}
template <typename E, typename T>
Bytes bytesOf(const MeshData<E, T>& data) {
  return {bytesOf(data.raw().data(), static_cast<size_t>(data.raw().size()))};
}
template <typename T>
Bytes bytesOf(const Eigen::SparseMatrix<T>& input) {
  Eigen::SparseMatrix<T> A = input;
  A.makeCompressed();
  return {std::to_string(A.rows()) + "x" + std::to_string(A.cols()), bytesOf(A.outerIndexPtr(), A.cols() + 1),
          bytesOf(A.innerIndexPtr(), A.nonZeros()), bytesOf(A.valuePtr(), A.nonZeros())};
}
Bytes bytesOf(double x) { return {bytesOf(&x, 1)}; }
template <typename... Matrices>
Bytes bytesOfAll(const Matrices&... matrices) {
  Bytes out;
  for (const Bytes& b : {bytesOf(matrices)...}) out.insert(out.end(), b.begin(), b.end());
  return out;
}

struct Quantity {
  const char* name;
  std::function<void(VertexPositionGeometry&)> require;
  std::function<Bytes(VertexPositionGeometry&)> bytes;
};

#define QUANTITY(member, Member)                                                                                       \
  Quantity {                                                                                                           \
    #member, [](VertexPositionGeometry& g) { g.require##Member(); },                                                  \
        [](VertexPositionGeometry& g) { return bytesOf(g.member); }                                                   \
  }

// Every quantity and operator of the geometry classes, in declaration order.
const std::vector<Quantity>& allQuantities() {
  static const std::vector<Quantity> quantities{
      QUANTITY(vertexIndices, VertexIndices),
      QUANTITY(interiorVertexIndices, InteriorVertexIndices),
      QUANTITY(halfedgeIndices, HalfedgeIndices),
      QUANTITY(cornerIndices, CornerIndices),
      QUANTITY(edgeIndices, EdgeIndices),
      QUANTITY(faceIndices, FaceIndices),
      QUANTITY(boundaryLoopIndices, BoundaryLoopIndices),
      QUANTITY(edgeLengths, EdgeLengths),
      QUANTITY(faceAreas, FaceAreas),
      QUANTITY(vertexDualAreas, VertexDualAreas),
      QUANTITY(cornerAngles, CornerAngles),
      QUANTITY(vertexAngleSums, VertexAngleSums),
      QUANTITY(cornerScaledAngles, CornerScaledAngles),
      QUANTITY(halfedgeCotanWeights, HalfedgeCotanWeights),
      QUANTITY(edgeCotanWeights, EdgeCotanWeights),
      QUANTITY(shapeLengthScale, ShapeLengthScale),
      QUANTITY(meshLengthScale, MeshLengthScale),
      QUANTITY(vertexGaussianCurvatures, VertexGaussianCurvatures),
      QUANTITY(faceGaussianCurvatures, FaceGaussianCurvatures),
      QUANTITY(halfedgeVectorsInFace, HalfedgeVectorsInFace),
      QUANTITY(transportVectorsAcrossHalfedge, TransportVectorsAcrossHalfedge),
      QUANTITY(halfedgeVectorsInVertex, HalfedgeVectorsInVertex),
      QUANTITY(transportVectorsAlongHalfedge, TransportVectorsAlongHalfedge),
      QUANTITY(cotanLaplacian, CotanLaplacian),
      QUANTITY(vertexLumpedMassMatrix, VertexLumpedMassMatrix),
      QUANTITY(vertexGalerkinMassMatrix, VertexGalerkinMassMatrix),
      QUANTITY(vertexConnectionLaplacian, VertexConnectionLaplacian),
      QUANTITY(faceGalerkinMassMatrix, FaceGalerkinMassMatrix),
      QUANTITY(faceConnectionLaplacian, FaceConnectionLaplacian),
      QUANTITY(crouzeixRaviartLaplacian, CrouzeixRaviartLaplacian),
      QUANTITY(crouzeixRaviartMassMatrix, CrouzeixRaviartMassMatrix),
      QUANTITY(crouzeixRaviartConnectionLaplacian, CrouzeixRaviartConnectionLaplacian),
      Quantity{"DECOperators", [](VertexPositionGeometry& g) { g.requireDECOperators(); },
               [](VertexPositionGeometry& g) {
                 return bytesOfAll(g.hodge0, g.hodge0Inverse, g.hodge1, g.hodge1Inverse, g.hodge2, g.hodge2Inverse,
                                   g.d0, g.d1);
               }},
      QUANTITY(edgeDihedralAngles, EdgeDihedralAngles),
      QUANTITY(vertexMeanCurvatures, VertexMeanCurvatures),
      QUANTITY(vertexMinPrincipalCurvatures, VertexMinPrincipalCurvatures),
      QUANTITY(vertexMaxPrincipalCurvatures, VertexMaxPrincipalCurvatures),
      QUANTITY(vertexPrincipalCurvatureDirections, VertexPrincipalCurvatureDirections),
      QUANTITY(facePrincipalCurvatureDirections, FacePrincipalCurvatureDirections),
      QUANTITY(vertexPositions, VertexPositions),
      QUANTITY(faceNormals, FaceNormals),
      QUANTITY(vertexNormals, VertexNormals),
      QUANTITY(faceTangentBasis, FaceTangentBasis),
      QUANTITY(vertexTangentBasis, VertexTangentBasis),
      QUANTITY(vertexDualMeanCurvatureNormals, VertexDualMeanCurvatureNormals),
      QUANTITY(simplePolygonLaplacian, SimplePolygonLaplacian),
      QUANTITY(simplePolygonVertexGalerkinMassMatrix, SimplePolygonVertexGalerkinMassMatrix),
      QUANTITY(simplePolygonVertexLumpedMassMatrix, SimplePolygonVertexLumpedMassMatrix),
      QUANTITY(polygonLaplacian, PolygonLaplacian),
      QUANTITY(polygonGradientMatrix, PolygonGradientMatrix),
      QUANTITY(polygonDivergenceMatrix, PolygonDivergenceMatrix),
      QUANTITY(polygonVertexLumpedMassMatrix, PolygonVertexLumpedMassMatrix),
      QUANTITY(polygonVertexConnectionLaplacian, PolygonVertexConnectionLaplacian),
      Quantity{"polygonDECOperators", [](VertexPositionGeometry& g) { g.requirePolygonDECOperators(); },
               [](VertexPositionGeometry& g) {
                 return bytesOfAll(g.polygonD0, g.polygonD1, g.polygonHodge0, g.polygonHodge0Inverse, g.polygonHodge1,
                                   g.polygonHodge2, g.polygonHodge2Inverse);
               }},
  };
  return quantities;
}

#undef QUANTITY

// The quantity on a fresh geometry computed with the given thread count; an exception (a
// quantity that is not defined on this mesh) is part of the result.
Bytes computeWithThreads(int threads, SurfaceMesh& mesh, const VertexData<Vector3>& positions, const Quantity& q) {
  setNumThreads(threads);
  VertexPositionGeometry geometry(mesh, positions);
  try {
    q.require(geometry);
  } catch (const std::exception& e) {
    return {std::string("throws: ") + e.what()};
  }
  return q.bytes(geometry);
}

// Compares every quantity between 1 and 2 threads; returns how many were computed (not thrown).
int expectEveryQuantityIndependentOfThreads(SurfaceMesh& mesh, VertexPositionGeometry& input) {
  DefaultThreadsAfterTest restore;
  int computed = 0;
  for (const Quantity& q : allQuantities()) {
    Bytes serial = computeWithThreads(1, mesh, input.vertexPositions, q);
    Bytes parallel = computeWithThreads(2, mesh, input.vertexPositions, q);
    EXPECT_TRUE(serial == parallel) << q.name << " differs between 1 and 2 threads";
    computed += serial.front().rfind("throws: ", 0) != 0;
  }
  return computed;
}

// The connectivity arrays of a mesh, as bytes.
Bytes connectivityBytes(const SurfaceMesh& m) {
  return {bytesOf(m.rawHalfedgeNext().data(), m.rawHalfedgeNext().size()),
          bytesOf(m.rawHalfedgeVertex().data(), m.rawHalfedgeVertex().size()),
          bytesOf(m.rawHalfedgeFace().data(), m.rawHalfedgeFace().size()),
          bytesOf(m.rawHalfedgeEdge().data(), m.rawHalfedgeEdge().size()),
          bytesOf(m.rawHalfedgeSibling().data(), m.rawHalfedgeSibling().size()),
          bytesOf(m.rawVertexHalfedge().data(), m.rawVertexHalfedge().size()),
          bytesOf(m.rawFaceHalfedge().data(), m.rawFaceHalfedge().size()),
          bytesOf(m.rawEdgeHalfedge().data(), m.rawEdgeHalfedge().size())};
}

const int allQuantityCount = 54; // the entries of allQuantities()

} // namespace

TEST(ParallelThreads, SetAndGetNumThreads) {
  DefaultThreadsAfterTest restore;
  const int defaultThreads = getNumThreads();
  EXPECT_GE(defaultThreads, 1);
  setNumThreads(1);
  EXPECT_EQ(getNumThreads(), 1);
  setNumThreads(3);
  EXPECT_EQ(getNumThreads(), 3);
  setNumThreads(0);
  EXPECT_EQ(getNumThreads(), defaultThreads);
  setNumThreads(-4);
  EXPECT_EQ(getNumThreads(), defaultThreads);
}

// Every mesh below has more than kMinParallelIterations (20,000) vertices, faces and edges, so
// the kernels' parallel paths run (shorter loops are serial by design).
static_assert(kMinParallelIterations <= 20000, "grow the meshes below with the threshold");

TEST(ParallelDeterminism, EveryQuantityOnAClosedManifoldTriangleMesh) {
  ASSERT_EQ(allQuantities().size(), static_cast<size_t>(allQuantityCount));
  auto [mesh, geometry] = meshq_test::makeManifold(meshq_test::icosphere(6)); // 40,962 V, 81,920 F
  EXPECT_EQ(expectEveryQuantityIndependentOfThreads(*mesh, *geometry), allQuantityCount);
}

TEST(ParallelDeterminism, EveryQuantityOnAManifoldMeshWithBoundary) {
  auto [mesh, geometry] = meshq_test::makeManifold(meshq_test::annulus(0.5, 1.0, 320, 80));
  EXPECT_EQ(expectEveryQuantityIndependentOfThreads(*mesh, *geometry), allQuantityCount);
}

TEST(ParallelDeterminism, EveryQuantityOnAGeneralMesh) {
  auto [mesh, geometry] = meshq_test::makeGeneral(meshq_test::torus(2.0, 0.7, 240, 120));
  EXPECT_GT(expectEveryQuantityIndependentOfThreads(*mesh, *geometry), 40);
}

TEST(ParallelDeterminism, EveryQuantityOnAQuadMesh) {
  auto [mesh, geometry] = meshq_test::makeManifold(meshq_test::planarQuadGrid(150, 150));
  EXPECT_GT(expectEveryQuantityIndependentOfThreads(*mesh, *geometry), 20); // triangle-only ones throw
}

TEST(ParallelDeterminism, EveryQuantityOnANonManifoldMesh) {
  auto [mesh, geometry] = meshq_test::makeGeneral(meshq_test::nonManifoldFan(30000));
  EXPECT_GT(expectEveryQuantityIndependentOfThreads(*mesh, *geometry), 20);
}

TEST(ParallelDeterminism, MeshConstruction) {
  DefaultThreadsAfterTest restore;
  const std::vector<std::vector<size_t>> polygons = meshq_test::icosphere(5).polygons;
  setNumThreads(1);
  SurfaceMesh general1(polygons);
  ManifoldSurfaceMesh manifold1(polygons);
  setNumThreads(2);
  SurfaceMesh general2(polygons);
  ManifoldSurfaceMesh manifold2(polygons);
  EXPECT_TRUE(connectivityBytes(general1) == connectivityBytes(general2));
  EXPECT_TRUE(connectivityBytes(manifold1) == connectivityBytes(manifold2));
}

// A general mesh's vertex lists and orientations, beyond its connectivity arrays.
Bytes generalMeshBytes(SurfaceMesh& m) {
  Bytes out = connectivityBytes(m);
  std::vector<size_t> walks;
  for (Vertex v : m.vertices()) {
    for (Halfedge h : v.outgoingHalfedges()) walks.push_back(h.getIndex());
    walks.push_back(INVALID_IND);
    for (Halfedge h : v.incomingHalfedges()) walks.push_back(h.getIndex());
    walks.push_back(INVALID_IND);
  }
  std::vector<char> orientation;
  for (Halfedge h : m.halfedges()) orientation.push_back(h.orientation());
  out.push_back(bytesOf(walks.data(), walks.size()));
  out.push_back(bytesOf(orientation.data(), orientation.size()));
  return out;
}

// Quads and triangles, more than 20,000 vertices, with non-manifold edges (repeated faces) and
// inconsistently oriented faces, so every parallel step of general construction runs.
TEST(ParallelDeterminism, GeneralMeshConstructionWithNonManifoldEdges) {
  DefaultThreadsAfterTest restore;
  std::vector<std::vector<size_t>> polygons = meshq_test::torus(2.0, 0.7, 240, 120, false).polygons;
  const size_t nQuads = polygons.size();
  for (size_t f = 0; f < nQuads; f += 7) polygons.push_back({polygons[f][0], polygons[f][1], polygons[f][2]});
  for (size_t f = 0; f < nQuads; f += 11) polygons.push_back(polygons[f]);
  for (size_t f = 0; f < polygons.size(); f += 5) std::reverse(polygons[f].begin(), polygons[f].end());
  Bytes result[3];
  for (int threads : {1, 2, 3}) {
    setNumThreads(threads);
    SurfaceMesh mesh(polygons);
    result[threads - 1] = generalMeshBytes(mesh);
    if (threads == 1) mesh.validateConnectivity();
  }
  EXPECT_TRUE(result[0] == result[1]);
  EXPECT_TRUE(result[0] == result[2]);
}

TEST(ParallelDeterminism, Readers) {
  DefaultThreadsAfterTest restore;
  auto [mesh, geometry] = meshq_test::makeManifold(meshq_test::icosphere(5));
  for (std::string type : {"obj", "ply", "off", "stl"}) {
    std::string path = ::testing::TempDir() + "parallel_determinism." + type;
    writeSurfaceMesh(*mesh, *geometry, path);
    Bytes result[2];
    for (int threads : {1, 2}) {
      setNumThreads(threads);
      auto [readMesh, readGeometry] = readSurfaceMesh(path);
      result[threads - 1] = connectivityBytes(*readMesh);
      Bytes positions = bytesOf(readGeometry->vertexPositions);
      result[threads - 1].insert(result[threads - 1].end(), positions.begin(), positions.end());
    }
    EXPECT_TRUE(result[0] == result[1]) << type << " reader differs between 1 and 2 threads";
    std::remove(path.c_str());
  }
}

// Constructing a Mesh from the polygons fails with 1 and 2 threads alike, naming `problem`.
template <typename Mesh>
void expectSameErrorWithOneAndTwoThreads(const std::vector<std::vector<size_t>>& polygons, const char* problem) {
  std::string message[2];
  for (int threads : {1, 2}) {
    setNumThreads(threads);
    try {
      Mesh mesh(polygons);
      ADD_FAILURE() << problem << ": no error";
    } catch (const std::runtime_error& e) {
      message[threads - 1] = e.what();
    }
  }
  EXPECT_NE(message[0].find(problem), std::string::npos) << message[0];
  EXPECT_EQ(message[0], message[1]);
}

// Construction errors on meshes large enough for the parallel checks: the first problem in input
// order is reported, whatever the thread count.
TEST(ParallelDeterminism, ConstructionErrors) {
  DefaultThreadsAfterTest restore;
  const std::vector<std::vector<size_t>> sphere = meshq_test::icosphere(6).polygons; // 40,962 V
  std::vector<std::vector<size_t>> repeated = sphere, flipped = sphere, pinched = sphere;
  repeated.push_back(sphere[30000]);                                // 3 faces on each of its edges
  std::reverse(flipped[30000].begin(), flipped[30000].end());       // one face against the rest
  const size_t n = 40962;
  for (const std::vector<size_t>& face : sphere) {                  // a second sphere, touching at vertex 0
    std::vector<size_t> shifted;
    for (size_t v : face) shifted.push_back(v == 0 ? 0 : v + n - 1);
    pinched.push_back(shifted);
  }
  const std::pair<const std::vector<std::vector<size_t>>*, const char*> cases[] = {
      {&repeated, "non-manifold edge"}, {&flipped, "inconsistent face orientation"}, {&pinched, "non-manifold vertex 0 "}};
  for (const auto& [polygons, problem] : cases) expectSameErrorWithOneAndTwoThreads<ManifoldSurfaceMesh>(*polygons, problem);
}

// Invalid polygons in a list long enough for the parallel validation: the first problem is
// reported, whatever the thread count.
TEST(ParallelDeterminism, PolygonValidationErrors) {
  DefaultThreadsAfterTest restore;
  const std::vector<std::vector<size_t>> sphere = meshq_test::icosphere(6).polygons;
  std::vector<std::vector<size_t>> repeated = sphere, tooSmall = sphere, unreferenced = sphere;
  repeated[50000] = {1, 2, 1};
  repeated[70000] = {3, 4, 3};
  tooSmall[60000] = {5, 6};
  tooSmall[75000] = {5, 6};
  for (std::vector<size_t>& face : unreferenced) {
    for (size_t& v : face) v = v >= 30000 ? v + 1 : v;
  }
  const std::pair<const std::vector<std::vector<size_t>>*, const char*> cases[] = {
      {&repeated, "face 50000 repeats vertex 1"},
      {&tooSmall, "face 60000 has 2 vertices"},
      {&unreferenced, "vertex 30000 is not referenced"}};
  for (const auto& [polygons, problem] : cases) expectSameErrorWithOneAndTwoThreads<SurfaceMesh>(*polygons, problem);
}
