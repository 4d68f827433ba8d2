#include "quantity_registry.h"

#include "cli_errors.h"
#include "name_suggestion.h"

#include "geometrycentral/utilities/utilities.h"

#include <array>
#include <cmath>
#include <limits>

namespace meshq {
namespace cli {

namespace {

using namespace geometrycentral;
using namespace geometrycentral::surface;
using Geometry = VertexPositionGeometry;

// ---- Element kind of each MeshData element type.
template <typename E>
constexpr ElementKind elementKindOf();
template <>
constexpr ElementKind elementKindOf<Vertex>() { return ElementKind::Vertex; }
template <>
constexpr ElementKind elementKindOf<Halfedge>() { return ElementKind::Halfedge; }
template <>
constexpr ElementKind elementKindOf<Corner>() { return ElementKind::Corner; }
template <>
constexpr ElementKind elementKindOf<Edge>() { return ElementKind::Edge; }
template <>
constexpr ElementKind elementKindOf<Face>() { return ElementKind::Face; }
template <>
constexpr ElementKind elementKindOf<BoundaryLoop>() { return ElementKind::BoundaryLoop; }

// ---- One value flattened to doubles, and its ValueType.
ValueType valueTypeOf(double) { return ValueType::Real; }
ValueType valueTypeOf(size_t) { return ValueType::Index; }
ValueType valueTypeOf(Vector2) { return ValueType::Vector2; }
ValueType valueTypeOf(Vector3) { return ValueType::Vector3; }
ValueType valueTypeOf(std::array<Vector3, 2>) { return ValueType::TangentBasis; }
ValueType valueTypeOf(Eigen::SparseMatrix<double>) { return ValueType::RealMatrix; }
ValueType valueTypeOf(Eigen::SparseMatrix<std::complex<double>>) { return ValueType::ComplexMatrix; }

void appendValue(double v, std::vector<double>& out) { out.push_back(v); }
void appendValue(size_t v, std::vector<double>& out) {
  out.push_back(v == INVALID_IND ? std::numeric_limits<double>::quiet_NaN() : double(v));
}
void appendValue(const Vector2& v, std::vector<double>& out) { out.insert(out.end(), {v.x, v.y}); }
void appendValue(const Vector3& v, std::vector<double>& out) { out.insert(out.end(), {v.x, v.y, v.z}); }
void appendValue(const std::array<Vector3, 2>& b, std::vector<double>& out) {
  appendValue(b[0], out);
  appendValue(b[1], out);
}

// ---- The container of a computed member, copied into QuantityValues.
template <typename E, typename T>
QuantityValues copyOut(const MeshData<E, T>& data) {
  QuantityValues out;
  auto dense = data.toVector(); // live elements in dense order (no exterior corners)
  out.nElements = size_t(dense.size());
  out.nComponents = componentSuffixes(valueTypeOf(T())).size();
  out.values.reserve(out.nElements * out.nComponents);
  for (Eigen::Index i = 0; i < dense.size(); i++) appendValue(dense[i], out.values);
  return out;
}
QuantityValues copyOut(double scalar) {
  QuantityValues out;
  out.nElements = 1;
  out.nComponents = 1;
  out.values = {scalar};
  return out;
}
QuantityValues copyOut(const Eigen::SparseMatrix<double>& matrix) {
  QuantityValues out;
  out.realMatrix = matrix;
  return out;
}
QuantityValues copyOut(const Eigen::SparseMatrix<std::complex<double>>& matrix) {
  QuantityValues out;
  out.complexMatrix = matrix;
  return out;
}

template <typename E, typename T>
ElementKind elementKindOfMember(const MeshData<E, T>*) { return elementKindOf<E>(); }
ElementKind elementKindOfMember(const double*) { return ElementKind::Scalar; }
template <typename S>
ElementKind elementKindOfMember(const Eigen::SparseMatrix<S>*) { return ElementKind::Matrix; }

template <typename E, typename T>
ValueType valueTypeOfMember(const MeshData<E, T>*) { return valueTypeOf(T()); }
template <typename M>
ValueType valueTypeOfMember(const M*) { return valueTypeOf(M()); }

// An entry for the member `member`, made available by `require` and released by `unrequire` (a
// quantity's own require, or the group require of the DEC operators).
template <typename Class, typename RequireClass, typename Member>
QuantityInfo entry(const char* name, const char* group, const char* definition, void (RequireClass::*require)(),
                   void (RequireClass::*unrequire)(), Member Class::*member) {
  const Member* tag = nullptr;
  return QuantityInfo{name,
                      group,
                      elementKindOfMember(tag),
                      valueTypeOfMember(tag),
                      definition,
                      [require, unrequire, member](Geometry& geometry) {
                        (geometry.*require)();
                        QuantityValues values = copyOut(geometry.*member);
                        (geometry.*unrequire)();
                        return values;
                      }};
}

// A quantity with its own require##Name() / unrequire##Name().
#define MESHQ_QUANTITY(name, Name, group, definition)                                                                 \
  entry(#name, group, definition, &Geometry::require##Name, &Geometry::unrequire##Name, &Geometry::name)
// One member of the DEC group (requireDECOperators) or the polygon DEC group.
#define MESHQ_GROUPED_QUANTITY(name, Group, group, definition)                                                        \
  entry(#name, group, definition, &Geometry::require##Group, &Geometry::unrequire##Group, &Geometry::name)

const char* const kIndices = "Indices";
const char* const kLengths = "Lengths, areas, angles";
const char* const kCurvature = "Curvature";
const char* const kTangent = "Tangent spaces and transport";
const char* const kOperators = "Operators";
const char* const kDec = "DEC operators";
const char* const kExtrinsic = "Extrinsic";
const char* const kEmbedded = "Embedded";
const char* const kPolygon = "Polygon mesh operators";
const char* const kPolygonDec = "Polygon DEC operators";

std::vector<QuantityInfo> buildRegistry() {
  return {
      // §7.1
      MESHQ_QUANTITY(vertexIndices, VertexIndices, kIndices, "dense 0-based vertex numbering"),
      MESHQ_QUANTITY(interiorVertexIndices, InteriorVertexIndices, kIndices,
                     "dense numbering of interior vertices; boundary vertices have none (NaN)"),
      MESHQ_QUANTITY(halfedgeIndices, HalfedgeIndices, kIndices, "dense 0-based halfedge numbering"),
      MESHQ_QUANTITY(cornerIndices, CornerIndices, kIndices, "dense 0-based corner numbering"),
      MESHQ_QUANTITY(edgeIndices, EdgeIndices, kIndices, "dense 0-based edge numbering"),
      MESHQ_QUANTITY(faceIndices, FaceIndices, kIndices, "dense 0-based face numbering"),
      MESHQ_QUANTITY(boundaryLoopIndices, BoundaryLoopIndices, kIndices,
                     "dense 0-based boundary loop numbering (none on general meshes)"),
      // §7.2
      MESHQ_QUANTITY(edgeLengths, EdgeLengths, kLengths, "length |p_tip - p_tail| of each edge"),
      MESHQ_QUANTITY(faceAreas, FaceAreas, kLengths, "face area, half the norm of the vector area (any polygon)"),
      MESHQ_QUANTITY(vertexDualAreas, VertexDualAreas, kLengths, "one third of the area of each incident face"),
      MESHQ_QUANTITY(cornerAngles, CornerAngles, kLengths, "interior angle at each corner, in [0, pi]"),
      MESHQ_QUANTITY(vertexAngleSums, VertexAngleSums, kLengths, "sum of the corner angles around each vertex"),
      MESHQ_QUANTITY(cornerScaledAngles, CornerScaledAngles, kLengths,
                     "corner angles rescaled to sum to 2pi at interior vertices, pi at boundary vertices"),
      MESHQ_QUANTITY(halfedgeCotanWeights, HalfedgeCotanWeights, kLengths,
                     "1/2 cot of the angle opposite the halfedge; 0 on exterior halfedges (triangles)"),
      MESHQ_QUANTITY(edgeCotanWeights, EdgeCotanWeights, kLengths,
                     "sum of the halfedge cotan weights of the edge (triangles)"),
      MESHQ_QUANTITY(shapeLengthScale, ShapeLengthScale, kLengths, "square root of the total area"),
      MESHQ_QUANTITY(meshLengthScale, MeshLengthScale, kLengths, "mean edge length"),
      // §7.3
      MESHQ_QUANTITY(vertexGaussianCurvatures, VertexGaussianCurvatures, kCurvature,
                     "integrated Gaussian curvature, angle defect 2pi - angle sum; 0 at boundary vertices"),
      MESHQ_QUANTITY(faceGaussianCurvatures, FaceGaussianCurvatures, kCurvature,
                     "integrated Gaussian curvature of a face, -pi + sum of its scaled angles (triangles)"),
      MESHQ_QUANTITY(vertexMeanCurvatures, VertexMeanCurvatures, kCurvature,
                     "integrated mean curvature, 1/4 sum of dihedral angle x edge length; > 0 on convex shapes"),
      MESHQ_QUANTITY(vertexMinPrincipalCurvatures, VertexMinPrincipalCurvatures, kCurvature,
                     "pointwise minimum principal curvature H - sqrt(max(0, H^2 - K)), H, K per dual area"),
      MESHQ_QUANTITY(vertexMaxPrincipalCurvatures, VertexMaxPrincipalCurvatures, kCurvature,
                     "pointwise maximum principal curvature H + sqrt(max(0, H^2 - K)), H, K per dual area"),
      // §7.4
      MESHQ_QUANTITY(halfedgeVectorsInFace, HalfedgeVectorsInFace, kTangent,
                     "each halfedge in its face's frame (x along f.halfedge()); NaN on exterior halfedges"),
      MESHQ_QUANTITY(transportVectorsAcrossHalfedge, TransportVectorsAcrossHalfedge, kTangent,
                     "unit rotation from h.face()'s frame to h.twin().face()'s; NaN on boundary edges"),
      MESHQ_QUANTITY(halfedgeVectorsInVertex, HalfedgeVectorsInVertex, kTangent,
                     "each halfedge in its tail vertex's polar frame (scaled angles from v.halfedge())"),
      MESHQ_QUANTITY(transportVectorsAlongHalfedge, TransportVectorsAlongHalfedge, kTangent,
                     "unit rotation from h.vertex()'s frame to h.twin().vertex()'s"),
      // §7.5
      MESHQ_QUANTITY(cotanLaplacian, CotanLaplacian, kOperators,
                     "VxV cotan Laplacian, positive semidefinite, rows sum to 0 (triangles)"),
      MESHQ_QUANTITY(vertexLumpedMassMatrix, VertexLumpedMassMatrix, kOperators, "VxV diagonal of vertex dual areas"),
      MESHQ_QUANTITY(vertexGalerkinMassMatrix, VertexGalerkinMassMatrix, kOperators,
                     "VxV P1 mass matrix, A/6 diagonal and A/12 off-diagonal per triangle"),
      MESHQ_QUANTITY(vertexConnectionLaplacian, VertexConnectionLaplacian, kOperators,
                     "VxV complex Hermitian Laplacian on vertex tangent vectors"),
      MESHQ_QUANTITY(faceGalerkinMassMatrix, FaceGalerkinMassMatrix, kOperators, "FxF diagonal of face areas"),
      MESHQ_QUANTITY(faceConnectionLaplacian, FaceConnectionLaplacian, kOperators,
                     "FxF complex Laplacian on face tangent vectors, unit weights"),
      MESHQ_QUANTITY(crouzeixRaviartLaplacian, CrouzeixRaviartLaplacian, kOperators,
                     "ExE Laplacian of the Crouzeix-Raviart (edge midpoint) elements (triangles)"),
      MESHQ_QUANTITY(crouzeixRaviartMassMatrix, CrouzeixRaviartMassMatrix, kOperators,
                     "ExE diagonal, one third of the area of each face at the edge"),
      MESHQ_QUANTITY(crouzeixRaviartConnectionLaplacian, CrouzeixRaviartConnectionLaplacian, kOperators,
                     "ExE complex Hermitian Crouzeix-Raviart Laplacian on edge tangent vectors"),
      MESHQ_GROUPED_QUANTITY(hodge0, DECOperators, kDec, "VxV diagonal Hodge star on 0-forms, vertex dual areas"),
      MESHQ_GROUPED_QUANTITY(hodge0Inverse, DECOperators, kDec, "VxV inverse of hodge0"),
      MESHQ_GROUPED_QUANTITY(hodge1, DECOperators, kDec, "ExE diagonal Hodge star on 1-forms, edge cotan weights"),
      MESHQ_GROUPED_QUANTITY(hodge1Inverse, DECOperators, kDec, "ExE inverse of hodge1 (inf where a weight is 0)"),
      MESHQ_GROUPED_QUANTITY(hodge2, DECOperators, kDec, "FxF diagonal Hodge star on 2-forms, 1 / face area"),
      MESHQ_GROUPED_QUANTITY(hodge2Inverse, DECOperators, kDec, "FxF inverse of hodge2, face areas"),
      MESHQ_GROUPED_QUANTITY(d0, DECOperators, kDec, "ExV exterior derivative: +1 at the tip, -1 at the tail"),
      MESHQ_GROUPED_QUANTITY(d1, DECOperators, kDec, "FxE exterior derivative: +-1 by the side's orientation"),
      // §7.6
      MESHQ_QUANTITY(edgeDihedralAngles, EdgeDihedralAngles, kExtrinsic,
                     "signed angle between the face normals, > 0 on convex edges; 0 on boundary edges"),
      MESHQ_QUANTITY(vertexPrincipalCurvatureDirections, VertexPrincipalCurvatureDirections, kExtrinsic,
                     "2-symmetric principal direction field in vertex frames (manifold meshes)"),
      MESHQ_QUANTITY(facePrincipalCurvatureDirections, FacePrincipalCurvatureDirections, kExtrinsic,
                     "2-symmetric principal direction field in face frames (triangles)"),
      // §7.7
      MESHQ_QUANTITY(vertexPositions, VertexPositions, kEmbedded, "the input vertex positions"),
      MESHQ_QUANTITY(faceNormals, FaceNormals, kEmbedded, "unit face normal"),
      MESHQ_QUANTITY(vertexNormals, VertexNormals, kEmbedded, "unit corner-angle-weighted average of face normals"),
      MESHQ_QUANTITY(faceTangentBasis, FaceTangentBasis, kEmbedded,
                     "orthonormal face frame (X, Y) in 3D, X along f.halfedge(), X x Y = normal"),
      MESHQ_QUANTITY(vertexTangentBasis, VertexTangentBasis, kEmbedded,
                     "orthonormal vertex frame (X, Y) in 3D, X ~ v.halfedge() projected, X x Y = normal"),
      MESHQ_QUANTITY(vertexDualMeanCurvatureNormals, VertexDualMeanCurvatureNormals, kEmbedded,
                     "integrated mean curvature normal 1/2 L p, ~ H A* n, outward on convex shapes"),
      // §8
      MESHQ_QUANTITY(simplePolygonLaplacian, SimplePolygonLaplacian, kPolygon,
                     "VxV polygon Laplacian of Bunge et al. 2020 (virtual-vertex refinement)"),
      MESHQ_QUANTITY(simplePolygonVertexGalerkinMassMatrix, SimplePolygonVertexGalerkinMassMatrix, kPolygon,
                     "VxV Galerkin mass matrix of Bunge et al. 2020"),
      MESHQ_QUANTITY(simplePolygonVertexLumpedMassMatrix, SimplePolygonVertexLumpedMassMatrix, kPolygon,
                     "VxV diagonal lumped mass of Bunge et al. 2020 (Galerkin row sums)"),
      MESHQ_QUANTITY(polygonLaplacian, PolygonLaplacian, kPolygon,
                     "VxV polygon Laplacian of de Goes et al. 2020, positive semidefinite"),
      MESHQ_QUANTITY(polygonGradientMatrix, PolygonGradientMatrix, kPolygon,
                     "3FxV per-face gradient of de Goes et al. 2020"),
      MESHQ_QUANTITY(polygonDivergenceMatrix, PolygonDivergenceMatrix, kPolygon,
                     "Vx3F divergence of de Goes et al. 2020, area-weighted transpose of the gradient"),
      MESHQ_QUANTITY(polygonVertexLumpedMassMatrix, PolygonVertexLumpedMassMatrix, kPolygon,
                     "VxV diagonal, sum over incident faces of area / degree"),
      MESHQ_QUANTITY(polygonVertexConnectionLaplacian, PolygonVertexConnectionLaplacian, kPolygon,
                     "VxV complex Hermitian connection Laplacian of de Goes et al. 2020"),
      MESHQ_GROUPED_QUANTITY(polygonD0, PolygonDECOperators, kPolygonDec,
                             "HxV: -1 at the tail, +1 at the tip of each interior halfedge"),
      MESHQ_GROUPED_QUANTITY(polygonD1, PolygonDECOperators, kPolygonDec, "FxH: +1 for every side of a face"),
      MESHQ_GROUPED_QUANTITY(polygonHodge0, PolygonDECOperators, kPolygonDec,
                             "VxV polygon lumped mass (polygonVertexLumpedMassMatrix)"),
      MESHQ_GROUPED_QUANTITY(polygonHodge0Inverse, PolygonDECOperators, kPolygonDec, "VxV inverse of polygonHodge0"),
      MESHQ_GROUPED_QUANTITY(polygonHodge1, PolygonDECOperators, kPolygonDec,
                             "HxH assembled per-face inner products of de Goes et al. 2020"),
      MESHQ_GROUPED_QUANTITY(polygonHodge2, PolygonDECOperators, kPolygonDec, "FxF diagonal, 1 / face area"),
      MESHQ_GROUPED_QUANTITY(polygonHodge2Inverse, PolygonDECOperators, kPolygonDec, "FxF diagonal of face areas"),
  };
}

#undef MESHQ_QUANTITY
#undef MESHQ_GROUPED_QUANTITY

} // namespace

const std::vector<QuantityInfo>& quantityRegistry() {
  static const std::vector<QuantityInfo> registry = buildRegistry();
  return registry;
}

const QuantityInfo& findQuantity(const std::string& name) {
  std::vector<std::string> names;
  for (const QuantityInfo& q : quantityRegistry()) {
    if (q.name == name) return q;
    names.push_back(q.name);
  }
  std::string message = "unknown quantity '" + name + "'";
  std::string suggestion = closestName(name, names);
  if (!suggestion.empty()) message += " (did you mean " + suggestion + "?)";
  throw UsageError(message + "; `meshq list` shows every quantity");
}

std::string describeQuantityKind(const QuantityInfo& quantity) {
  if (quantity.element == ElementKind::Matrix) return std::string("a ") + valueTypeName(quantity.valueType) + " matrix";
  if (quantity.element == ElementKind::Scalar) return "a single number";
  std::string type = quantity.valueType == ValueType::Real ? "" : std::string(" ") + valueTypeName(quantity.valueType);
  return std::string("a per-") + elementName(quantity.element) + type + " quantity";
}

} // namespace cli
} // namespace meshq
