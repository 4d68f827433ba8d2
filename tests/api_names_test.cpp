// Names spelled as geometry-central spells them, used the way code written against it uses them:
// the index sizes, nCornersCapacity(), cross3 and BaseGeometryInterface::reinterpretTo.

#include "geometrycentral/surface/edge_length_geometry.h"
#include "geometrycentral/surface/intrinsic_geometry_interface.h"
#include "geometrycentral/surface/manifold_surface_mesh.h"
#include "geometrycentral/surface/vertex_position_geometry.h"
#include "geometrycentral/utilities/vector2.h"

#include "test_support.h"

#include <gtest/gtest.h>

#include <memory>

using namespace geometrycentral;
using namespace geometrycentral::surface;
using namespace meshq_test;

namespace {

// Reference-style code: a dense table over raw indices, sized by the index size, filled by
// iterating the live elements.
template <typename E, typename Range>
std::vector<int> markByRawIndex(size_t indexSize, Range range) {
  std::vector<int> seen(indexSize, 0);
  for (E e : range) seen.at(e.getIndex())++;
  return seen;
}

void expectIndexSizes(SurfaceMesh& mesh) {
  // Each index size bounds the raw indices of the live elements, and on a freshly built
  // (compressed) mesh every index below it is in use exactly once.
  EXPECT_EQ(mesh.vertexIndexSize(), mesh.nVertices());
  EXPECT_EQ(mesh.halfedgeIndexSize(), mesh.nHalfedges());
  EXPECT_EQ(mesh.edgeIndexSize(), mesh.nEdges());
  EXPECT_EQ(mesh.faceIndexSize(), mesh.nFaces());
  EXPECT_EQ(mesh.boundaryLoopIndexSize(), mesh.nBoundaryLoops());
  // Corners are indexed like their halfedges: the size covers the exterior halfedges too.
  EXPECT_EQ(mesh.cornerIndexSize(), mesh.halfedgeIndexSize());
  EXPECT_GE(mesh.cornerIndexSize(), mesh.nCorners());
  for (int n : markByRawIndex<Vertex>(mesh.vertexIndexSize(), mesh.vertices())) EXPECT_EQ(n, 1);
  for (int n : markByRawIndex<Halfedge>(mesh.halfedgeIndexSize(), mesh.halfedges())) EXPECT_EQ(n, 1);
  for (int n : markByRawIndex<Edge>(mesh.edgeIndexSize(), mesh.edges())) EXPECT_EQ(n, 1);
  for (int n : markByRawIndex<Face>(mesh.faceIndexSize(), mesh.faces())) EXPECT_EQ(n, 1);
  for (int n : markByRawIndex<BoundaryLoop>(mesh.boundaryLoopIndexSize(), mesh.boundaryLoops())) EXPECT_EQ(n, 1);
  std::vector<int> corners = markByRawIndex<Corner>(mesh.cornerIndexSize(), mesh.corners());
  size_t used = 0;
  for (int n : corners) {
    EXPECT_LE(n, 1);
    used += n;
  }
  EXPECT_EQ(used, mesh.nCorners());
  // Capacities: corners share the halfedge buffers; MeshData is allocated to the capacity.
  EXPECT_EQ(mesh.nCornersCapacity(), mesh.nHalfedgesCapacity());
  EXPECT_EQ(CornerData<double>(mesh).size(), mesh.nCornersCapacity());
  EXPECT_EQ(VertexData<double>(mesh).size(), mesh.nVerticesCapacity());
}

// An intrinsic geometry that is neither realization (constant lengths).
class UnitLengthGeometry : public IntrinsicGeometryInterface {
public:
  explicit UnitLengthGeometry(SurfaceMesh& surface) : IntrinsicGeometryInterface(surface) {}

protected:
  void computeEdgeLengths() override { edgeLengths = EdgeData<double>(mesh, 1.); }
};

} // namespace

TEST(ApiNames, IndexSizesAndCornerCapacity) {
  for (const TestMesh& m : {icosphere(1), planarGrid(3, 2), annulus(0.5, 1., 8, 2), cubeQuads()}) {
    auto [manifoldMesh, manifoldGeometry] = makeManifold(m);
    expectIndexSizes(*manifoldMesh);
    auto [generalMesh, generalGeometry] = makeGeneral(m);
    expectIndexSizes(*generalMesh);
  }
  // Boundary loops exist only on manifold meshes: the annulus has two.
  auto [mesh, geometry] = makeManifold(annulus(0.5, 1., 8, 2));
  EXPECT_EQ(mesh->boundaryLoopIndexSize(), 2u);
  EXPECT_GT(mesh->cornerIndexSize(), mesh->nCorners()); // exterior halfedges have no corner
}

TEST(ApiNames, Cross3IsTheCrossProductOfPlaneVectors) {
  const Vector2 u{1.5, -2.}, v{0.25, 3.};
  const Vector3 c = cross3(u, v);
  EXPECT_EQ(c, (Vector3{0., 0., cross(u, v)}));
  EXPECT_EQ(c, cross(Vector3{u.x, u.y, 0.}, Vector3{v.x, v.y, 0.}));
  EXPECT_EQ(cross3(Vector2{1., 0.}, Vector2{0., 1.}), (Vector3{0., 0., 1.})); // right-handed
  EXPECT_EQ(cross3(u, u), Vector3::zero());
}

TEST(ApiNames, ReinterpretToThroughTheBaseKeepsTheRealizationAndItsInput) {
  auto [mesh, geometry] = makeGeneral(icosphere(1));
  std::unique_ptr<SurfaceMesh> other = mesh->copy();

  BaseGeometryInterface& base = *geometry;
  std::unique_ptr<BaseGeometryInterface> moved = base.reinterpretTo(*other);
  EXPECT_EQ(&moved->mesh, other.get());
  auto* positions = dynamic_cast<VertexPositionGeometry*>(moved.get());
  ASSERT_NE(positions, nullptr);
  for (Vertex v : other->vertices())
    EXPECT_EQ(positions->inputVertexPositions[v], geometry->inputVertexPositions[mesh->vertex(v.getIndex())]);

  geometry->requireEdgeLengths();
  EdgeLengthGeometry lengths(*mesh, geometry->edgeLengths);
  std::unique_ptr<BaseGeometryInterface> movedLengths = static_cast<BaseGeometryInterface&>(lengths).reinterpretTo(*other);
  auto* intrinsic = dynamic_cast<EdgeLengthGeometry*>(movedLengths.get());
  ASSERT_NE(intrinsic, nullptr);
  intrinsic->requireFaceAreas();
  geometry->requireFaceAreas();
  for (Face f : other->faces()) EXPECT_DOUBLE_EQ(intrinsic->faceAreas[f], geometry->faceAreas[mesh->face(f.getIndex())]);

  // Another mesh of different size, and a geometry with no input to carry over.
  std::unique_ptr<SurfaceMesh> smaller;
  std::unique_ptr<VertexPositionGeometry> smallerGeometry;
  std::tie(smaller, smallerGeometry) = makeGeneral(tetrahedron());
  EXPECT_NE(errorOf([&] { base.reinterpretTo(*smaller); }).find("the target mesh has 4 vertices"), std::string::npos);
  EXPECT_THROW(base.reinterpretTo(*smaller), std::invalid_argument);
  EXPECT_THROW(lengths.reinterpretTo(*smaller), std::invalid_argument);
  UnitLengthGeometry unit(*mesh);
  EXPECT_NE(errorOf([&] { static_cast<BaseGeometryInterface&>(unit).reinterpretTo(*other); })
                .find("neither a VertexPositionGeometry nor an EdgeLengthGeometry"),
            std::string::npos);
}
