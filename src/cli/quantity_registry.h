#pragma once
// The quantities the command-line tool knows: every row of meshq/quantity_list.h, under its
// geometry-central member name. `list`, `compute`, `render` and the surface report all go through
// it; nothing else in src/cli names a geometry member.

#include "quantity_types.h"

#include "geometrycentral/surface/vertex_position_geometry.h"

#include <functional>
#include <string>
#include <vector>

namespace meshq {
namespace cli {

struct QuantityInfo {
  std::string name;  // the member name, e.g. "vertexGaussianCurvatures"
  std::string group; // section of the quantity reference, e.g. "Curvature"
  ElementKind element;
  ValueType valueType;
  bool trianglesOnly;     // throws on meshes with a non-triangular face
  std::string definition; // one line
  // Requires the quantity on the geometry, copies it out, and releases the requirement. Throws
  // what the library throws (e.g. a triangle-only quantity on a polygon mesh).
  std::function<QuantityValues(geometrycentral::surface::VertexPositionGeometry&)> evaluate;
};

// Every quantity, in the order of the quantity reference (MESHQ_QUANTITY_GROUPS), followed by the
// robust operators (section "Robust operators"): tuftedLaplacian and tuftedLumpedMassMatrix, the
// two matrices of buildTuftedLaplacian (geometrycentral/surface/tufted_laplacian.h), which are free
// functions with a parameter rather than geometry members.
const std::vector<QuantityInfo>& quantityRegistry();

// Parameters of the quantities that take one; `meshq compute` sets them from its options.
struct QuantityParameters {
  double mollifyFactor = 1e-5; // --mollify-factor: buildTuftedLaplacian's relativeMollificationFactor
};
QuantityParameters& quantityParameters();

// The quantity called `name`; throws UsageError naming it (and the closest known name) if none is.
const QuantityInfo& findQuantity(const std::string& name);

// For messages: "a per-face quantity", "a per-vertex Vector3 quantity", "a real sparse matrix",
// "a single number".
std::string describeQuantityKind(const QuantityInfo& quantity);

} // namespace cli
} // namespace meshq
