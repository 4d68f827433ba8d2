#include "render_field.h"

#include "cli_errors.h"
#include "text_format.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <map>

namespace meshq {
namespace cli {

namespace {

using namespace geometrycentral::surface;

// Per quantity: whether it is integrated over an area (vertex: dual cell, face: the face), and its
// length dimension k (values scale as L^k when the mesh is scaled by L). Kept here, keyed by name,
// because only the renderer uses it.
struct Dimension {
  bool integrated;
  int lengthPower;
};
const std::map<std::string, Dimension>& dimensions() {
  static const std::map<std::string, Dimension> table = {
      {"vertexGaussianCurvatures", {true, 0}},  // an angle defect
      {"faceGaussianCurvatures", {true, 0}},    // an angle
      {"vertexMeanCurvatures", {true, 1}},      // angle × length
      {"vertexMinPrincipalCurvatures", {false, -1}},
      {"vertexMaxPrincipalCurvatures", {false, -1}},
      {"edgeDihedralAngles", {false, 0}},
      {"cornerAngles", {false, 0}},
      {"cornerScaledAngles", {false, 0}},
      {"vertexAngleSums", {false, 0}},
      {"halfedgeCotanWeights", {false, 0}},
      {"edgeCotanWeights", {false, 0}},
      {"edgeLengths", {false, 1}},
      {"faceAreas", {false, 2}},
      {"vertexDualAreas", {false, 2}},
  };
  return table;
}

// Averages per-element values onto vertices or faces: `touches(i, add)` calls add(target) for
// every target element that element i touches. Targets touched by nothing are NaN.
template <typename Touches>
std::vector<double> averageOnto(const std::vector<double>& values, size_t nTargets, Touches touches) {
  std::vector<double> sum(nTargets, 0.);
  std::vector<size_t> count(nTargets, 0);
  for (size_t i = 0; i < values.size(); i++) {
    touches(i, [&](size_t target) {
      sum[target] += values[i];
      count[target]++;
    });
  }
  for (size_t t = 0; t < nTargets; t++) sum[t] = count[t] > 0 ? sum[t] / double(count[t]) : std::nan("");
  return sum;
}

const char* targetName(AverageTarget target) { return target == AverageTarget::Vertices ? "vertices" : "faces"; }

} // namespace

bool isIntegratedQuantity(const std::string& name) {
  auto found = dimensions().find(name);
  return found != dimensions().end() && found->second.integrated;
}

void checkRenderable(const QuantityInfo& q, AreaMode mode, bool averageToGiven) {
  bool scalar = q.valueType == ValueType::Real || q.valueType == ValueType::Index;
  bool onElements = q.element == ElementKind::Vertex || q.element == ElementKind::Face ||
                    q.element == ElementKind::Edge || q.element == ElementKind::Halfedge ||
                    q.element == ElementKind::Corner;
  if (!scalar || !onElements) {
    throw UsageError("render colours by a number per vertex, face, edge, halfedge or corner, but " + q.name + " is " +
                     describeQuantityKind(q));
  }
  bool onVerticesOrFaces = q.element == ElementKind::Vertex || q.element == ElementKind::Face;
  if (mode == AreaMode::PerArea && !onVerticesOrFaces) {
    throw UsageError("--per-area divides a per-vertex quantity by the dual areas or a per-face one by the face "
                     "areas; " +
                     q.name + " is " + describeQuantityKind(q));
  }
  if (mode == AreaMode::Integrated && !isIntegratedQuantity(q.name)) {
    std::string names;
    for (const auto& entry : dimensions()) {
      if (entry.second.integrated) names += (names.empty() ? "" : ", ") + entry.first;
    }
    throw UsageError("--integrated keeps integrated quantities (" + names + ") as they are; " + q.name +
                     " is not one of them");
  }
  if (averageToGiven && onVerticesOrFaces) {
    throw UsageError("--average-to applies to edge, halfedge and corner quantities; " + q.name + " is already " +
                     describeQuantityKind(q));
  }
}

RenderField computeRenderField(const QuantityInfo& quantity, SurfaceInput& input, AreaMode mode, AverageTarget target,
                               const std::function<QuantityValues(const QuantityInfo&)>& compute) {
  SurfaceMesh& mesh = *input.mesh;
  RenderField field;
  field.title = quantity.name;
  std::vector<double> values = compute(quantity).values;
  switch (quantity.element) {
  case ElementKind::Vertex:
  case ElementKind::Face:
    field.perVertex = quantity.element == ElementKind::Vertex;
    field.origin = field.perVertex ? "per vertex, interpolated" : "per face, flat";
    break;
  case ElementKind::Edge: {
    field.perVertex = target == AverageTarget::Vertices;
    std::vector<std::array<size_t, 2>> ends;
    std::vector<std::vector<size_t>> faces(mesh.nEdges());
    EdgeData<size_t> edgeIndex = mesh.getEdgeIndices();
    VertexData<size_t> vertexIndex = mesh.getVertexIndices();
    FaceData<size_t> faceIndex = mesh.getFaceIndices();
    for (Edge e : mesh.edges()) ends.push_back({vertexIndex[e.firstVertex()], vertexIndex[e.secondVertex()]});
    for (Face f : mesh.faces()) {
      for (Halfedge h : f.adjacentHalfedges()) faces[edgeIndex[h.edge()]].push_back(faceIndex[f]);
    }
    values = field.perVertex ? averageOnto(values, mesh.nVertices(),
                                           [&](size_t e, auto add) {
                                             add(ends[e][0]);
                                             add(ends[e][1]);
                                           })
                             : averageOnto(values, mesh.nFaces(), [&](size_t e, auto add) {
                                 for (size_t f : faces[e]) add(f);
                               });
    field.origin = std::string("edge values averaged to ") + targetName(target);
    break;
  }
  case ElementKind::Halfedge:
  case ElementKind::Corner: {
    // Halfedge quantities cover every halfedge, corner quantities the interior ones, both in
    // iteration order; a corner is its interior halfedge.
    field.perVertex = target == AverageTarget::Vertices;
    VertexData<size_t> vertexIndex = mesh.getVertexIndices();
    FaceData<size_t> faceIndex = mesh.getFaceIndices();
    std::vector<size_t> touched; // per element: its vertex or face, SIZE_MAX for none
    for (Halfedge h : mesh.halfedges()) {
      if (!h.isInterior()) {
        if (quantity.element == ElementKind::Halfedge) touched.push_back(SIZE_MAX);
        continue;
      }
      touched.push_back(field.perVertex ? vertexIndex[h.vertex()] : faceIndex[h.face()]);
    }
    values = averageOnto(values, field.perVertex ? mesh.nVertices() : mesh.nFaces(), [&](size_t i, auto add) {
      if (touched[i] != SIZE_MAX) add(touched[i]);
    });
    field.origin = std::string(quantity.element == ElementKind::Halfedge ? "halfedge" : "corner") +
                   " values averaged to " + targetName(target) +
                   (quantity.element == ElementKind::Halfedge ? " (interior halfedges, at their tail)" : "");
    break;
  }
  default:
    throw UsageError(quantity.name + " cannot be drawn"); // excluded by checkRenderable
  }

  auto dimension = dimensions().find(quantity.name);
  bool known = dimension != dimensions().end();
  int lengthPower = known ? dimension->second.lengthPower : 0;
  bool divide = mode == AreaMode::PerArea || (mode == AreaMode::Default && known && dimension->second.integrated &&
                                              (quantity.element == ElementKind::Vertex ||
                                               quantity.element == ElementKind::Face));
  if (divide) {
    const std::string areaName = field.perVertex ? "vertexDualAreas" : "faceAreas";
    std::vector<double> areas = compute(findQuantity(areaName)).values;
    for (size_t i = 0; i < values.size(); i++) values[i] /= areas[i];
    field.title += " / " + areaName;
    field.areaNote = "per unit area (divided by " + areaName + ")";
    lengthPower -= 2;
  } else if (known && dimension->second.integrated) {
    field.areaNote = field.perVertex ? "integrated over the dual cells (--integrated)"
                                     : "integrated over the faces (--integrated)";
  }

  if (known) {
    double totalArea = 0.;
    for (double a : compute(findQuantity("faceAreas")).values) totalArea += a;
    const double lengthScale = std::sqrt(totalArea);
    field.naturalScale = std::pow(lengthScale, double(lengthPower));
    double largest = 0.;
    bool anyFinite = false;
    for (double v : values) {
      if (!std::isfinite(v)) continue;
      anyFinite = true;
      largest = std::max(largest, std::fabs(v));
    }
    if (anyFinite && std::isfinite(field.naturalScale) && largest <= 1e-8 * field.naturalScale) {
      field.noiseBound = largest;
    }
  }
  field.values = std::move(values);
  return field;
}

} // namespace cli
} // namespace meshq
