// MeshData: defaults, indexing, dense conversion, reinterpretation, arithmetic, lifetime.

#include "test_support.h"

#include <gtest/gtest.h>

using namespace geometrycentral;
using namespace geometrycentral::surface;
using namespace meshq_test;

TEST(MeshData, DefaultsAndIndexing) {
  ManifoldSurfaceMesh mesh(planarGrid(2, 2).polygons);
  VertexData<double> detached;
  EXPECT_EQ(detached.size(), 0u);
  EXPECT_EQ(detached.getMesh(), nullptr);
  VertexData<double> zeros(mesh);
  EXPECT_EQ(zeros.size(), mesh.nVerticesCapacity());
  for (Vertex v : mesh.vertices()) EXPECT_EQ(zeros[v], 0.);
  VertexData<Vector3> filled(mesh, Vector3{1., 2., 3.});
  EXPECT_EQ(filled[mesh.vertex(4)], (Vector3{1., 2., 3.}));
  filled[size_t(4)] = Vector3::zero(); // raw slot = element on a compressed mesh
  EXPECT_EQ(filled[mesh.vertex(4)], Vector3::zero());
  // Corner data on a mesh with boundary spans the halfedge buffer, exterior slots included.
  CornerData<int> corners(mesh, 7);
  EXPECT_EQ(corners.size(), mesh.nHalfedges());
  EXPECT_EQ(corners.toVector().size(), Eigen::Index(mesh.nCorners()));
  corners.fill(3);
  for (Corner c : mesh.corners()) EXPECT_EQ(corners[c], 3);
  corners.setDefault(9);
  EXPECT_EQ(corners.getDefault(), 9);
  EXPECT_EQ(corners[mesh.corner(0)], 3); // existing values untouched
  corners.clear();
  EXPECT_EQ(corners.size(), 0u);
  EXPECT_EQ(corners.getMesh(), nullptr);
}

TEST(MeshData, DenseVectorsAndIndexers) {
  ManifoldSurfaceMesh mesh(planarGrid(2, 2).polygons);
  VertexData<double> x(mesh);
  for (Vertex v : mesh.vertices()) x[v] = 10. + v.getIndex();
  Eigen::VectorXd dense = x.toVector();
  ASSERT_EQ(dense.size(), 9);
  EXPECT_EQ(dense[5], 15.);
  VertexData<double> y(mesh, dense);
  EXPECT_EQ(y[mesh.vertex(8)], 18.);
  EXPECT_THROW(y.fromVector(Eigen::VectorXd::Zero(3)), std::runtime_error);
  // Indexed by interior vertices only: the single interior vertex of a 2×2 grid is 4.
  VertexData<size_t> interior = mesh.getInteriorVertexIndices();
  Eigen::VectorXd inner = x.toVector(interior);
  ASSERT_EQ(inner.size(), 1);
  EXPECT_EQ(inner[0], 14.);
  Eigen::VectorXd replacement(1);
  replacement << -1.;
  x.fromVector(replacement, interior);
  EXPECT_EQ(x[mesh.vertex(4)], -1.);
  EXPECT_EQ(x[mesh.vertex(3)], 13.);
}

TEST(MeshData, ReinterpretAndCopies) {
  ManifoldSurfaceMesh mesh(icosphere(1).polygons);
  std::unique_ptr<ManifoldSurfaceMesh> other = mesh.copy();
  EdgeData<double> len(mesh, 2.5);
  len[mesh.edge(7)] = 1.;
  EdgeData<double> moved = len.reinterpretTo(*other);
  EXPECT_EQ(moved.getMesh(), other.get());
  EXPECT_EQ(moved[other->edge(7)], 1.);
  EdgeData<double> copy = len;
  copy[mesh.edge(7)] = 5.;
  EXPECT_EQ(len[mesh.edge(7)], 1.); // deep copy
}

TEST(MeshData, Arithmetic) {
  ManifoldSurfaceMesh mesh(tetrahedron().polygons);
  FaceData<double> a(mesh, 2.), b(mesh, 3.);
  FaceData<double> c = a * b + 1.;
  EXPECT_EQ(c[mesh.face(0)], 7.);
  FaceData<double> d = 2. * a - b / 3.;
  EXPECT_EQ(d[mesh.face(1)], 3.);
  FaceData<Vector3> v(mesh, Vector3{1., 0., 0.});
  FaceData<Vector3> scaled = a * v; // double × Vector3 gives Vector3
  EXPECT_EQ(scaled[mesh.face(2)], (Vector3{2., 0., 0.}));
  FaceData<int> i(mesh, 6);
  EXPECT_EQ((i % 4)[mesh.face(0)], 2);
  EXPECT_EQ((i << 1)[mesh.face(0)], 12);
  FaceData<bool> t(mesh, true);
  EXPECT_FALSE((!t)[mesh.face(0)]);
  EXPECT_TRUE((t && t)[mesh.face(0)]);
  a += b;
  EXPECT_EQ(a[mesh.face(3)], 5.);
  ManifoldSurfaceMesh other(tetrahedron().polygons);
  FaceData<double> foreign(other, 1.);
  EXPECT_THROW(a + foreign, std::runtime_error);
  EXPECT_EQ((-b)[mesh.face(0)], -3.);
}

TEST(MeshData, DetachesWhenTheMeshDies) {
  VertexData<double> survivor;
  {
    ManifoldSurfaceMesh mesh(tetrahedron().polygons);
    survivor = VertexData<double>(mesh, 1.);
    EXPECT_EQ(survivor.size(), 4u);
  }
  EXPECT_EQ(survivor.size(), 0u);
  EXPECT_EQ(survivor.getMesh(), nullptr);
}
