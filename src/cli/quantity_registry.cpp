#include "quantity_registry.h"

#include "cli_errors.h"
#include "name_suggestion.h"

#include "geometrycentral/surface/tufted_laplacian.h"
#include "geometrycentral/utilities/utilities.h"

#include <algorithm>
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
QuantityInfo entry(const char* name, const char* group, bool trianglesOnly, const char* definition,
                   void (RequireClass::*require)(), void (RequireClass::*unrequire)(), Member Class::*member) {
  const Member* tag = nullptr;
  return QuantityInfo{name,
                      group,
                      elementKindOfMember(tag),
                      valueTypeOfMember(tag),
                      trianglesOnly,
                      definition,
                      [require, unrequire, member](Geometry& geometry) {
                        (geometry.*require)();
                        QuantityValues values = copyOut(geometry.*member);
                        (geometry.*unrequire)();
                        return values;
                      }};
}

// The sections of the quantity reference, in order (MESHQ_QUANTITY_GROUPS).
enum class Group {
#define MESHQ_GROUP_ENUM(Group, title) Group,
  MESHQ_QUANTITY_GROUPS(MESHQ_GROUP_ENUM)
#undef MESHQ_GROUP_ENUM
};
const char* const kGroupTitles[] = {
#define MESHQ_GROUP_TITLE(Group, title) title,
    MESHQ_QUANTITY_GROUPS(MESHQ_GROUP_TITLE)
#undef MESHQ_GROUP_TITLE
};

// The require / unrequire pair of each kind of row of meshq/quantity_list.h.
#define MESHQ_REQUIRE_Cached(Name) &Geometry::require##Name, &Geometry::unrequire##Name
#define MESHQ_REQUIRE_Abstract(Name) &Geometry::require##Name, &Geometry::unrequire##Name
#define MESHQ_REQUIRE_DECOperators(Name) &Geometry::requireDECOperators, &Geometry::unrequireDECOperators
#define MESHQ_REQUIRE_PolygonDECOperators(Name)                                                                        \
  &Geometry::requirePolygonDECOperators, &Geometry::unrequirePolygonDECOperators
#define MESHQ_REGISTRY_ENTRY(Kind, Type, name, Name, Group_, Domain, definition)                                      \
  {Group::Group_, entry(#name, kGroupTitles[int(Group::Group_)], MESHQ_TRIANGLES_ONLY_##Domain, definition,     \
                        MESHQ_REQUIRE_##Kind(Name), &Geometry::name)},

// ---- The robust operators: L and M come from one buildTuftedLaplacian call, so the pair is kept
// for the other matrix (same geometry and factor) until that one is asked for too.
struct TuftedPair {
  const Geometry* geometry = nullptr;
  uint64_t tick = 0;
  double factor = 0.;
  bool haveL = false, haveM = false;
  Eigen::SparseMatrix<double> L, M;
};

QuantityValues tuftedMatrix(Geometry& geometry, bool wantL) {
  static TuftedPair cache;
  const double factor = quantityParameters().mollifyFactor;
  const bool same = cache.geometry == &geometry && cache.tick == geometry.mesh.modificationTick() &&
                    cache.factor == factor && (wantL ? cache.haveL : cache.haveM);
  if (!same) {
    std::tie(cache.L, cache.M) = buildTuftedLaplacian(geometry.mesh, geometry, factor);
    cache.geometry = &geometry;
    cache.tick = geometry.mesh.modificationTick();
    cache.factor = factor;
    cache.haveL = cache.haveM = true;
  }
  QuantityValues out;
  out.realMatrix = std::move(wantL ? cache.L : cache.M);
  (wantL ? cache.haveL : cache.haveM) = false;
  if (!cache.haveL && !cache.haveM) cache = TuftedPair();
  return out;
}

std::vector<QuantityInfo> robustOperatorEntries() {
  const char* group = "Robust operators";
  return {
      QuantityInfo{"tuftedLaplacian", group, ElementKind::Matrix, ValueType::RealMatrix, false,
                   "Sharp & Crane's tufted Laplacian: ½ × the cotan Laplacian of the intrinsic Delaunay tufted cover "
                   "(mollified by --mollify-factor × mean ℓ); PSD, L_ij ≤ 0, any mesh",
                   [](Geometry& geometry) { return tuftedMatrix(geometry, true); }},
      QuantityInfo{"tuftedLumpedMassMatrix", group, ElementKind::Matrix, ValueType::RealMatrix, false,
                   "½ × the lumped mass (A_f/3 per corner) of the intrinsic Delaunay tufted cover; diagonal, "
                   "positive, Σ M_ii = total area",
                   [](Geometry& geometry) { return tuftedMatrix(geometry, false); }},
  };
}

// Every row of meshq/quantity_list.h, ordered by the sections of the quantity reference (within a
// section, in the list's order).
std::vector<QuantityInfo> buildRegistry() {
  std::vector<std::pair<Group, QuantityInfo>> rows = {MESHQ_QUANTITIES(MESHQ_REGISTRY_ENTRY)};
  std::stable_sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<QuantityInfo> registry;
  for (auto& row : rows) registry.push_back(std::move(row.second));
  for (QuantityInfo& robust : robustOperatorEntries()) registry.push_back(std::move(robust));
  return registry;
}

#undef MESHQ_REQUIRE_Cached
#undef MESHQ_REQUIRE_Abstract
#undef MESHQ_REQUIRE_DECOperators
#undef MESHQ_REQUIRE_PolygonDECOperators
#undef MESHQ_REGISTRY_ENTRY

} // namespace

QuantityParameters& quantityParameters() {
  static QuantityParameters parameters;
  return parameters;
}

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
