// Every cached quantity of a VertexPositionGeometry on meshes with non-triangular faces: those whose
// definition extends to polygons (docs/QUANTITIES.md) must compute finite values; the others
// must throw a std::runtime_error naming the quantity and the first non-triangular face.

#include "polygon_test_support.h"

#include <gtest/gtest.h>

#include <functional>
#include <string>

using namespace geometrycentral;
using namespace geometrycentral::surface;

namespace meshq_test {
namespace {

bool finite(double x) { return std::isfinite(x); }
bool finite(size_t) { return true; }
bool finite(const Vector2& v) { return std::isfinite(v.x) && std::isfinite(v.y); }
bool finite(const Vector3& v) { return v.isFinite(); }
bool finite(const std::array<Vector3, 2>& b) { return b[0].isFinite() && b[1].isFinite(); }
template <typename E, typename T>
bool finite(const MeshData<E, T>& data) {
  if (data.size() == 0) return false; // not computed
  for (size_t i = 0; i < data.size(); i++) {
    if (!finite(data[i])) return false;
  }
  return true;
}
template <typename S>
bool finite(const Eigen::SparseMatrix<S>& m) {
  if (m.rows() == 0) return false;
  for (Eigen::Index k = 0; k < m.nonZeros(); k++) {
    if (!std::isfinite(std::abs(m.valuePtr()[k]))) return false;
  }
  return true;
}

enum class OnPolygons { Works, Throws };

struct Quantity {
  std::string name;
  std::function<void(VertexPositionGeometry&)> require;
  std::function<bool(VertexPositionGeometry&)> isFinite;
  OnPolygons expected;
};

#define MESHQ_QUANTITY(member, Name, expected)                                                                         \
  Quantity {                                                                                                           \
    #member, [](VertexPositionGeometry& g) { g.require##Name(); },                                                     \
        [](VertexPositionGeometry& g) { return finite(g.member); }, OnPolygons::expected                              \
  }
#define MESHQ_GROUP(label, Group, firstMember, expected)                                                              \
  Quantity {                                                                                                           \
    label, [](VertexPositionGeometry& g) { g.require##Group(); },                                                      \
        [](VertexPositionGeometry& g) { return finite(g.firstMember); }, OnPolygons::expected                         \
  }

// In declaration order (docs/QUANTITIES.md).
std::vector<Quantity> everyQuantity() {
  return {
      MESHQ_QUANTITY(vertexIndices, VertexIndices, Works),
      MESHQ_QUANTITY(interiorVertexIndices, InteriorVertexIndices, Works),
      MESHQ_QUANTITY(halfedgeIndices, HalfedgeIndices, Works),
      MESHQ_QUANTITY(cornerIndices, CornerIndices, Works),
      MESHQ_QUANTITY(edgeIndices, EdgeIndices, Works),
      MESHQ_QUANTITY(faceIndices, FaceIndices, Works),
      MESHQ_QUANTITY(edgeLengths, EdgeLengths, Works),
      MESHQ_QUANTITY(faceAreas, FaceAreas, Works),
      MESHQ_QUANTITY(vertexDualAreas, VertexDualAreas, Works),
      MESHQ_QUANTITY(cornerAngles, CornerAngles, Works),
      MESHQ_QUANTITY(vertexAngleSums, VertexAngleSums, Works),
      MESHQ_QUANTITY(cornerScaledAngles, CornerScaledAngles, Works),
      MESHQ_QUANTITY(halfedgeCotanWeights, HalfedgeCotanWeights, Throws),
      MESHQ_QUANTITY(edgeCotanWeights, EdgeCotanWeights, Throws),
      MESHQ_QUANTITY(shapeLengthScale, ShapeLengthScale, Works),
      MESHQ_QUANTITY(meshLengthScale, MeshLengthScale, Works),
      MESHQ_QUANTITY(vertexGaussianCurvatures, VertexGaussianCurvatures, Works),
      MESHQ_QUANTITY(faceGaussianCurvatures, FaceGaussianCurvatures, Throws),
      MESHQ_QUANTITY(halfedgeVectorsInFace, HalfedgeVectorsInFace, Throws),
      MESHQ_QUANTITY(transportVectorsAcrossHalfedge, TransportVectorsAcrossHalfedge, Throws),
      MESHQ_QUANTITY(halfedgeVectorsInVertex, HalfedgeVectorsInVertex, Works),
      MESHQ_QUANTITY(transportVectorsAlongHalfedge, TransportVectorsAlongHalfedge, Works),
      MESHQ_QUANTITY(cotanLaplacian, CotanLaplacian, Throws),
      MESHQ_QUANTITY(vertexLumpedMassMatrix, VertexLumpedMassMatrix, Works),
      MESHQ_QUANTITY(vertexGalerkinMassMatrix, VertexGalerkinMassMatrix, Throws),
      MESHQ_QUANTITY(vertexConnectionLaplacian, VertexConnectionLaplacian, Throws),
      MESHQ_QUANTITY(faceGalerkinMassMatrix, FaceGalerkinMassMatrix, Works),
      MESHQ_QUANTITY(faceConnectionLaplacian, FaceConnectionLaplacian, Throws),
      MESHQ_QUANTITY(crouzeixRaviartLaplacian, CrouzeixRaviartLaplacian, Throws),
      MESHQ_QUANTITY(crouzeixRaviartMassMatrix, CrouzeixRaviartMassMatrix, Works),
      MESHQ_QUANTITY(crouzeixRaviartConnectionLaplacian, CrouzeixRaviartConnectionLaplacian, Throws),
      MESHQ_GROUP("DECOperators", DECOperators, hodge1, Throws),
      MESHQ_QUANTITY(edgeDihedralAngles, EdgeDihedralAngles, Works),
      MESHQ_QUANTITY(vertexMeanCurvatures, VertexMeanCurvatures, Works),
      MESHQ_QUANTITY(vertexMinPrincipalCurvatures, VertexMinPrincipalCurvatures, Works),
      MESHQ_QUANTITY(vertexMaxPrincipalCurvatures, VertexMaxPrincipalCurvatures, Works),
      MESHQ_QUANTITY(vertexPrincipalCurvatureDirections, VertexPrincipalCurvatureDirections, Works),
      MESHQ_QUANTITY(facePrincipalCurvatureDirections, FacePrincipalCurvatureDirections, Throws),
      MESHQ_QUANTITY(vertexPositions, VertexPositions, Works),
      MESHQ_QUANTITY(faceNormals, FaceNormals, Works),
      MESHQ_QUANTITY(vertexNormals, VertexNormals, Works),
      // The reference throws on the polygons of a manifold mesh (its frame goes through
      // halfedgeVectorsInFace); meshq's frame (X along f.halfedge(), projected) takes any polygon.
      MESHQ_QUANTITY(faceTangentBasis, FaceTangentBasis, Works),
      MESHQ_QUANTITY(vertexTangentBasis, VertexTangentBasis, Works),
      MESHQ_QUANTITY(vertexDualMeanCurvatureNormals, VertexDualMeanCurvatureNormals, Throws),
      MESHQ_QUANTITY(simplePolygonLaplacian, SimplePolygonLaplacian, Works),
      MESHQ_QUANTITY(simplePolygonVertexGalerkinMassMatrix, SimplePolygonVertexGalerkinMassMatrix, Works),
      MESHQ_QUANTITY(simplePolygonVertexLumpedMassMatrix, SimplePolygonVertexLumpedMassMatrix, Works),
      MESHQ_QUANTITY(polygonLaplacian, PolygonLaplacian, Works),
      MESHQ_QUANTITY(polygonGradientMatrix, PolygonGradientMatrix, Works),
      MESHQ_QUANTITY(polygonDivergenceMatrix, PolygonDivergenceMatrix, Works),
      MESHQ_QUANTITY(polygonVertexLumpedMassMatrix, PolygonVertexLumpedMassMatrix, Works),
      MESHQ_QUANTITY(polygonVertexConnectionLaplacian, PolygonVertexConnectionLaplacian, Works),
      MESHQ_GROUP("PolygonDECOperators", PolygonDECOperators, polygonHodge1, Works),
  };
}

#undef MESHQ_QUANTITY
#undef MESHQ_GROUP

// Each quantity in a fresh geometry, so that one quantity's failure cannot hide another's.
template <typename MakeF>
void walkEveryQuantity(const TestMesh& m, MakeF make) {
  size_t firstPolygon = 0;
  while (m.polygons[firstPolygon].size() == 3) firstPolygon++;
  const std::string faceClause = "face " + std::to_string(firstPolygon) + " has degree " +
                                 std::to_string(m.polygons[firstPolygon].size());

  for (const Quantity& q : everyQuantity()) {
    auto made = make(m);
    VertexPositionGeometry& g = *std::get<1>(made);
    std::string thrown;
    try {
      q.require(g);
    } catch (const std::runtime_error& e) {
      thrown = e.what();
    }
    if (thrown.empty()) {
      EXPECT_NE(q.expected, OnPolygons::Throws) << q.name << " computes on polygons, where it should throw";
      EXPECT_TRUE(q.isFinite(g)) << q.name << " has non-finite values";
    } else {
      EXPECT_NE(q.expected, OnPolygons::Works) << q.name << " throws on polygons: " << thrown;
      EXPECT_NE(thrown.find(q.name), std::string::npos) << q.name << ": the message does not name it: " << thrown;
      EXPECT_NE(thrown.find("faces must be triangular"), std::string::npos) << q.name << ": " << thrown;
      EXPECT_NE(thrown.find(faceClause), std::string::npos) << q.name << ": does not name " << faceClause << ": " << thrown;
    }
  }
}

// Closed meshes (no boundary, so no NaN is expected anywhere): quads only, and a mix of triangles,
// quads and pentagons whose first face is a triangle.
std::vector<TestMesh> closedPolygonMeshes() { return {cubeQuads(), torus(3., 1., 8, 5, false), gableHouse()}; }

TEST(PolygonQuantityWalk, GeneralMeshes) {
  for (const TestMesh& m : closedPolygonMeshes()) walkEveryQuantity(m, [](const TestMesh& t) { return makeGeneral(t); });
}

TEST(PolygonQuantityWalk, ManifoldMeshes) {
  for (const TestMesh& m : closedPolygonMeshes()) walkEveryQuantity(m, [](const TestMesh& t) { return makeManifold(t); });
}

} // namespace
} // namespace meshq_test
