// The storage layer under mutation (src/mesh/mesh_storage.cpp), driven directly: a test mesh that
// appends disjoint triangles through the element-allocation primitives and deletes them again.
// Checks that containers follow growth and compress(), that buffers grow geometrically, that
// compress() is stable, and that a geometry on a mesh with dead elements gives the values of a
// fresh geometry on the compressed mesh, bit for bit.

#include "geometrycentral/surface/edge_length_geometry.h"
#include "geometrycentral/surface/manifold_surface_mesh.h"
#include "geometrycentral/surface/vertex_position_geometry.h"

#include "test_support.h"

#include <gtest/gtest.h>

#include <cstring>
#include <random>

using namespace geometrycentral;
using namespace geometrycentral::surface;

namespace {

// A manifold mesh that can append a new triangle component and delete one, through the protected
// storage primitives (the same ones the mesh's own mutations use).
class GrowingMesh : public ManifoldSurfaceMesh {
public:
  using ManifoldSurfaceMesh::ManifoldSurfaceMesh;

  // Triangle (v0, v1, v2) on three new vertices, with its boundary loop; returns the face.
  Face appendTriangle() {
    Vertex v[3];
    Halfedge h[3];
    for (Vertex& x : v) x = getNewVertex();
    for (Halfedge& x : h) x = getNewEdgeTriple(true); // h interior, h + 1 exterior
    Face f = getNewFace();
    BoundaryLoop bl = getNewBoundaryLoop(); // may move the loops: take slots afterwards
    const size_t loopSlot = boundaryLoopIndToFaceInd(bl.getIndex());
    for (int i = 0; i < 3; i++) {
      const size_t in = h[i].getIndex(), ex = in + 1, prevEx = h[(i + 2) % 3].getIndex() + 1;
      heVertexArr[in] = v[i].getIndex();
      heVertexArr[ex] = v[(i + 1) % 3].getIndex();
      heNextArr[in] = h[(i + 1) % 3].getIndex();
      heNextArr[ex] = prevEx; // exterior: v_{i+1} -> v_i, then v_i -> v_{i-1}
      heFaceArr[in] = f.getIndex();
      heFaceArr[ex] = loopSlot;
      vHalfedgeArr[v[i].getIndex()] = in;
    }
    fHalfedgeArr[f.getIndex()] = h[0].getIndex();
    fHalfedgeArr[loopSlot] = h[0].getIndex() + 1;
    return f;
  }

  // Deletes a face appended by appendTriangle (its own component) with everything in it.
  void deleteTriangle(Face f) {
    std::vector<Edge> edges;
    std::vector<Vertex> verts;
    for (Halfedge h : f.adjacentHalfedges()) {
      edges.push_back(h.edge());
      verts.push_back(h.vertex());
    }
    BoundaryLoop bl = f.halfedge().twin().face().asBoundaryLoop();
    deleteElement(bl);
    deleteElement(f);
    for (Edge e : edges) deleteEdgeTriple(e);
    for (Vertex v : verts) deleteElement(v);
  }
};

std::unique_ptr<GrowingMesh> growingIcosphere() {
  return std::unique_ptr<GrowingMesh>(new GrowingMesh(meshq_test::icosphere(1).polygons));
}

// Every live element's container slot holds the label assigned to that element.
template <typename E, typename Range>
void expectLabels(const MeshData<E, size_t>& labels, Range range, const std::vector<size_t>& expectedInOrder,
                  const char* what) {
  std::vector<size_t> got;
  for (E e : range) got.push_back(labels[e]);
  EXPECT_EQ(got, expectedInOrder) << what;
}

} // namespace

TEST(MeshStorage, ContainersFollowGrowthAndCompress) {
  std::unique_ptr<GrowingMesh> mesh = growingIcosphere();
  const size_t nV0 = mesh->nVertices(), nE0 = mesh->nEdges(), nF0 = mesh->nFaces();
  const int chi0 = mesh->eulerCharacteristic();

  // Each element's container slot holds a label: 1000 + its raw index at creation.
  VertexData<size_t> vLabel(*mesh, 7);
  EdgeData<size_t> eLabel(*mesh, 7);
  FaceData<size_t> fLabel(*mesh, 7);
  HalfedgeData<size_t> hLabel(*mesh, 7);
  CornerData<size_t> cLabel(*mesh, 7);
  auto label = [&]() {
    for (Vertex v : mesh->vertices()) vLabel[v] = 1000 + v.getIndex();
    for (Edge e : mesh->edges()) eLabel[e] = 1000 + e.getIndex();
    for (Face f : mesh->faces()) fLabel[f] = 1000 + f.getIndex();
    for (Halfedge h : mesh->halfedges()) hLabel[h] = 1000 + h.getIndex();
    for (Corner c : mesh->corners()) cLabel[c] = 1000 + c.getIndex();
  };
  label();

  size_t vertexGrowths = 0;
  mesh->vertexExpandCallbackList.push_back([&](size_t) { vertexGrowths++; });
  std::vector<Face> appended;
  const int nAppend = 300;
  for (int k = 0; k < nAppend; k++) {
    appended.push_back(mesh->appendTriangle());
    mesh->validateConnectivity();
    // New slots hold the default; every container covers its element capacity.
    Face f = appended.back();
    EXPECT_EQ(fLabel[f], 7u);
    EXPECT_EQ(vLabel[f.halfedge().vertex()], 7u);
    EXPECT_EQ(hLabel[f.halfedge().twin()], 7u);
    EXPECT_GE(vLabel.size(), mesh->nVerticesCapacity());
    EXPECT_GE(hLabel.size(), mesh->nHalfedgesCapacity());
    EXPECT_GE(eLabel.size(), mesh->nEdgesCapacity());
    EXPECT_GE(fLabel.size(), mesh->nFacesCapacity());
  }
  EXPECT_FALSE(mesh->isCompressed());
  EXPECT_EQ(mesh->nVertices(), nV0 + 3 * nAppend);
  EXPECT_EQ(mesh->nEdges(), nE0 + 3 * nAppend);
  EXPECT_EQ(mesh->nFaces(), nF0 + nAppend);
  EXPECT_EQ(mesh->nBoundaryLoops(), size_t(nAppend));
  EXPECT_EQ(mesh->eulerCharacteristic(), chi0 + 2 * nAppend); // each disk adds V − E + F + B = 2
  EXPECT_EQ(mesh->nConnectedComponents(), size_t(1 + nAppend));
  // Geometric growth: 900 new vertices on 42 need about log_{5/4}(942/42) ≈ 14 growths, not 900.
  EXPECT_LE(vertexGrowths, 16u);
  EXPECT_GE(vertexGrowths, 5u);

  // Delete every other appended triangle: dead slots, skipped by iteration.
  label();
  for (int k = 0; k < nAppend; k += 2) mesh->deleteTriangle(appended[k]);
  mesh->validateConnectivity();
  EXPECT_EQ(mesh->nFaces(), nF0 + nAppend / 2);
  EXPECT_EQ(mesh->nBoundaryLoops(), size_t(nAppend / 2));

  // The labels of the live elements in iteration order, before compress; compress() keeps the
  // order, so after it the same sequence must appear at dense indices 0, 1, ...
  auto labelsInOrder = [](const auto& data, auto range) {
    std::vector<size_t> out;
    for (auto e : range) out.push_back(data[e]);
    return out;
  };
  const std::vector<size_t> vOrder = labelsInOrder(vLabel, mesh->vertices());
  const std::vector<size_t> eOrder = labelsInOrder(eLabel, mesh->edges());
  const std::vector<size_t> fOrder = labelsInOrder(fLabel, mesh->faces());
  const std::vector<size_t> hOrder = labelsInOrder(hLabel, mesh->halfedges());
  const std::vector<size_t> cOrder = labelsInOrder(cLabel, mesh->corners());
  mesh->compress();
  EXPECT_TRUE(mesh->isCompressed());
  mesh->validateConnectivity();
  EXPECT_EQ(mesh->nVerticesCapacity(), mesh->nVertices());
  EXPECT_EQ(mesh->nHalfedgesCapacity(), mesh->nHalfedges());
  EXPECT_EQ(vLabel.size(), mesh->nVertices());
  EXPECT_EQ(fLabel.size(), mesh->nFaces());
  expectLabels(vLabel, mesh->vertices(), vOrder, "vertices");
  expectLabels(eLabel, mesh->edges(), eOrder, "edges");
  expectLabels(fLabel, mesh->faces(), fOrder, "faces");
  expectLabels(hLabel, mesh->halfedges(), hOrder, "halfedges");
  expectLabels(cLabel, mesh->corners(), cOrder, "corners");
  for (size_t i = 0; i < mesh->nVertices(); i++) EXPECT_EQ(mesh->vertex(i).getIndex(), i);
  EXPECT_EQ(mesh->eulerCharacteristic(), chi0 + nAppend); // half of the disks remain
}

TEST(MeshStorage, BoundaryLoopDataFollowsCompress) {
  std::unique_ptr<GrowingMesh> mesh = growingIcosphere();
  std::vector<Face> appended;
  for (int k = 0; k < 40; k++) appended.push_back(mesh->appendTriangle());
  BoundaryLoopData<size_t> loopOfFace(*mesh, 0);
  for (size_t k = 0; k < appended.size(); k++) loopOfFace[appended[k].halfedge().twin().face().asBoundaryLoop()] = k;
  FaceData<size_t> triangleNumber(*mesh, INVALID_IND);
  for (size_t k = 0; k < appended.size(); k++) triangleNumber[appended[k]] = k;
  for (size_t k = 1; k < appended.size(); k += 3) mesh->deleteTriangle(appended[k]);
  std::vector<size_t> expected;
  for (BoundaryLoop bl : mesh->boundaryLoops()) expected.push_back(loopOfFace[bl]);
  mesh->compress();
  mesh->validateConnectivity();
  std::vector<size_t> got;
  for (BoundaryLoop bl : mesh->boundaryLoops()) got.push_back(loopOfFace[bl]);
  EXPECT_EQ(got, expected);
  // Each loop still carries the number of the triangle it surrounds.
  size_t nChecked = 0;
  for (Face f : mesh->faces()) {
    if (triangleNumber[f] == INVALID_IND) continue; // the icosphere's own faces
    EXPECT_EQ(loopOfFace[f.halfedge().twin().face().asBoundaryLoop()], triangleNumber[f]);
    nChecked++;
  }
  EXPECT_EQ(nChecked, appended.size() - 13);
}

namespace {

// Positions for the whole mesh: the icosphere's, and a small random triangle for each appended one.
VertexData<Vector3> positionsFor(SurfaceMesh& mesh, const std::vector<Vector3>& sphere, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1., 1.);
  VertexData<Vector3> p(mesh);
  for (Vertex v : mesh.vertices()) {
    p[v] = v.getIndex() < sphere.size() ? sphere[v.getIndex()] : Vector3{3 + u(rng), u(rng), u(rng)};
  }
  return p;
}

template <typename E, typename T>
void expectSameAtDenseIndices(const MeshData<E, T>& edited, const MeshData<E, T>& fresh, const char* what) {
  const auto a = edited.toVector(), b = fresh.toVector();
  ASSERT_EQ(a.size(), b.size()) << what;
  EXPECT_EQ(std::memcmp(a.data(), b.data(), sizeof(T) * size_t(a.size())), 0) << what << " differs";
}

void expectSameMatrix(const Eigen::SparseMatrix<double>& a, const Eigen::SparseMatrix<double>& b, const char* what) {
  ASSERT_EQ(a.rows(), b.rows()) << what;
  ASSERT_EQ(a.nonZeros(), b.nonZeros()) << what;
  EXPECT_EQ(Eigen::MatrixXd(a - b).cwiseAbs().maxCoeff(), 0.) << what;
}

} // namespace

TEST(MeshStorage, GeometryOnEditedMeshEqualsFreshGeometryOnCompressedMesh) {
  const meshq_test::TestMesh sphere = meshq_test::icosphere(2);
  GrowingMesh mesh(sphere.polygons);
  std::vector<Face> appended;
  for (int k = 0; k < 30; k++) appended.push_back(mesh.appendTriangle());
  const Vertex deadVertex = appended[0].halfedge().vertex();
  for (int k = 0; k < 30; k += 3) mesh.deleteTriangle(appended[k]);
  ASSERT_FALSE(mesh.isCompressed());
  VertexPositionGeometry geometry(mesh, positionsFor(mesh, sphere.positions, 5));

  // The reference: a compressed copy with a fresh geometry, positions carried in iteration order.
  std::unique_ptr<SurfaceMesh> fresh = mesh.copy();
  VertexData<Vector3> positions = geometry.inputVertexPositions;
  std::vector<Vector3> inOrder;
  for (Vertex v : mesh.vertices()) inOrder.push_back(positions[v]);
  fresh->compress();
  VertexData<Vector3> freshPositions(*fresh);
  for (size_t i = 0; i < inOrder.size(); i++) freshPositions[i] = inOrder[i];
  VertexPositionGeometry freshGeometry(*fresh, freshPositions);

  for (VertexPositionGeometry* g : {&geometry, &freshGeometry}) {
    g->requireVertexGaussianCurvatures();
    g->requireCornerAngles();
    g->requireHalfedgeVectorsInVertex();
    g->requireFaceNormals();
    g->requireCotanLaplacian();
    g->requireDECOperators();
    g->requireVertexIndices();
  }
  ASSERT_FALSE(mesh.isCompressed()); // the geometry computed on its own compressed copy
  expectSameAtDenseIndices(geometry.vertexGaussianCurvatures, freshGeometry.vertexGaussianCurvatures, "K");
  expectSameAtDenseIndices(geometry.cornerAngles, freshGeometry.cornerAngles, "corner angles");
  expectSameAtDenseIndices(geometry.halfedgeVectorsInVertex, freshGeometry.halfedgeVectorsInVertex, "vectors");
  expectSameAtDenseIndices(geometry.faceNormals, freshGeometry.faceNormals, "face normals");
  expectSameAtDenseIndices(geometry.vertexIndices, freshGeometry.vertexIndices, "vertex indices");
  expectSameMatrix(geometry.cotanLaplacian, freshGeometry.cotanLaplacian, "cotan Laplacian");
  expectSameMatrix(geometry.d0, freshGeometry.d0, "d0");
  expectSameMatrix(geometry.hodge1, freshGeometry.hodge1, "hodge1");
  // Dead slots hold the container default.
  EXPECT_EQ(geometry.vertexGaussianCurvatures[deadVertex], 0.);

  // After compress() and refreshQuantities() the geometry computes in place, same values.
  mesh.compress();
  geometry.refreshQuantities();
  expectSameAtDenseIndices(geometry.vertexGaussianCurvatures, freshGeometry.vertexGaussianCurvatures, "K");
  expectSameAtDenseIndices(geometry.halfedgeVectorsInVertex, freshGeometry.halfedgeVectorsInVertex, "vectors");
  expectSameMatrix(geometry.cotanLaplacian, freshGeometry.cotanLaplacian, "cotan Laplacian");
  EXPECT_EQ(geometry.vertexGaussianCurvatures.size(), mesh.nVertices());
}

TEST(MeshStorage, EdgeLengthGeometryOnEditedMesh) {
  const meshq_test::TestMesh sphere = meshq_test::icosphere(1);
  GrowingMesh mesh(sphere.polygons);
  VertexPositionGeometry positions(mesh, positionsFor(mesh, sphere.positions, 1));
  positions.requireEdgeLengths();
  EdgeData<double> lengths = positions.edgeLengths;
  std::vector<Face> appended;
  for (int k = 0; k < 4; k++) appended.push_back(mesh.appendTriangle());
  for (Face f : appended) {
    for (Edge e : f.adjacentEdges()) lengths[e] = 1.; // equilateral
  }
  mesh.deleteTriangle(appended[1]);
  EdgeLengthGeometry intrinsic(mesh, lengths);
  intrinsic.requireFaceAreas();
  intrinsic.requireCotanLaplacian();
  for (size_t k : {0, 2, 3}) EXPECT_DOUBLE_EQ(intrinsic.faceAreas[appended[k]], std::sqrt(3.) / 4);
  EXPECT_EQ(size_t(intrinsic.cotanLaplacian.rows()), mesh.nVertices());
  // Rows sum to zero (Laplacian of constants), also on the appended components.
  Eigen::VectorXd ones = Eigen::VectorXd::Ones(intrinsic.cotanLaplacian.cols());
  EXPECT_LT((intrinsic.cotanLaplacian * ones).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(MeshStorage, SubclassOfARealizationAsksForCompress) {
  const meshq_test::TestMesh sphere = meshq_test::icosphere(1);
  GrowingMesh mesh(sphere.polygons);
  struct Derived : VertexPositionGeometry {
    using VertexPositionGeometry::VertexPositionGeometry;
  };
  Derived geometry(mesh, positionsFor(mesh, sphere.positions, 2));
  mesh.deleteTriangle(mesh.appendTriangle());
  std::string message = meshq_test::errorOf([&] { geometry.requireFaceAreas(); });
  EXPECT_NE(message.find("compress()"), std::string::npos) << message;
  mesh.compress();
  geometry.requireFaceAreas();
  EXPECT_EQ(geometry.faceAreas.size(), mesh.nFaces());
}
