#include "surface_report.h"

#include "quantity_registry.h"
#include "statistics.h"
#include "text_format.h"

#include "geometrycentral/utilities/utilities.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

namespace meshq {
namespace cli {

namespace {

using namespace geometrycentral;
using namespace geometrycentral::surface;

// A registry quantity evaluated as a timed step, or the reason it could not be.
struct Evaluation {
  bool ok = false;
  QuantityValues values;
  std::string error;
};

// Evaluates each quantity the report needs once, in the order first asked for.
class ReportQuantities {
public:
  ReportQuantities(SurfaceInput& input_, StepTimer& timer_) : input(input_), timer(timer_) {}

  const Evaluation& get(const std::string& name) {
    auto found = cache.find(name);
    if (found != cache.end()) return found->second;
    Evaluation& result = cache[name];
    const QuantityInfo& quantity = findQuantity(name);
    try {
      result.values = timer.run(name, [&]() { return quantity.evaluate(*input.geometry); });
      result.ok = true;
    } catch (const std::exception& e) {
      result.error = singleLine(e.what());
    }
    return result;
  }

private:
  SurfaceInput& input;
  StepTimer& timer;
  std::map<std::string, Evaluation> cache;
};

const char* plural(size_t n, const char* one, const char* many) { return n == 1 ? one : many; }

std::string faceDegreeDescription(SurfaceMesh& mesh) {
  if (mesh.nFaces() == 0) return "no faces";
  size_t lowest = SIZE_MAX, highest = 0;
  for (Face f : mesh.faces()) {
    lowest = std::min(lowest, f.degree());
    highest = std::max(highest, f.degree());
  }
  if (lowest == 3 && highest == 3) return "all triangles";
  if (lowest == highest) return formatted("all of degree %zu", lowest);
  return formatted("degrees %zu to %zu", lowest, highest);
}

// Number of boundary loops. A ManifoldSurfaceMesh stores them; on a general mesh, count the
// connected pieces of the graph of boundary edges (the definition the library's genus uses).
size_t boundaryLoopCount(SurfaceMesh& mesh) {
  if (mesh.usesImplicitTwin()) return mesh.nBoundaryLoops();
  std::vector<size_t> parent(mesh.nVertices());
  std::iota(parent.begin(), parent.end(), size_t(0));
  auto root = [&](size_t v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  std::vector<bool> onBoundaryEdge(mesh.nVertices(), false);
  for (Edge e : mesh.edges()) {
    if (!e.isBoundary()) continue;
    size_t a = e.firstVertex().getIndex(), b = e.secondVertex().getIndex();
    onBoundaryEdge[a] = onBoundaryEdge[b] = true;
    parent[root(a)] = root(b);
  }
  size_t pieces = 0;
  for (size_t v = 0; v < parent.size(); v++) {
    if (onBoundaryEdge[v] && root(v) == v) pieces++;
  }
  return pieces;
}

void printGaussBonnet(SurfaceMesh& mesh, ReportQuantities& quantities, std::ostream& out) {
  const Evaluation& gaussian = quantities.get("vertexGaussianCurvatures");
  if (!gaussian.ok) {
    out << "  Gauss-Bonnet unavailable: " << gaussian.error << "\n";
    return;
  }
  double totalCurvature = 0.;
  for (double k : gaussian.values.values) totalCurvature += k;
  if (!mesh.hasBoundary()) {
    double expected = 2. * PI * mesh.eulerCharacteristic();
    out << formatted("  Gauss-Bonnet sum K_v = %.15g   2 pi chi = %.15g   difference %.2e\n", totalCurvature, expected,
                     std::fabs(totalCurvature - expected));
  } else {
    // With boundary, K_v = 0 at boundary vertices and the boundary's geodesic curvature
    // Σ (π − Θ_v) completes the sum: Σ_interior K_v + Σ_boundary (π − Θ_v) = 2π (V − E + F).
    const Evaluation& angleSums = quantities.get("vertexAngleSums");
    if (!angleSums.ok) {
      out << "  Gauss-Bonnet unavailable: " << angleSums.error << "\n";
      return;
    }
    VertexData<bool> onBoundary = mesh.getVertexBoundaryStatus();
    double geodesicCurvature = 0.;
    size_t i = 0;
    for (Vertex v : mesh.vertices()) {
      if (onBoundary[v]) geodesicCurvature += PI - angleSums.values.values[i];
      i++;
    }
    double chiOpen = double(mesh.nVertices()) - double(mesh.nEdges()) + double(mesh.nFaces());
    double expected = 2. * PI * chiOpen;
    double total = totalCurvature + geodesicCurvature;
    out << formatted("  Gauss-Bonnet sum K_v + sum_boundary (pi - angle sum) = %.15g   2 pi (V - E + F) = %.15g   "
                     "difference %.2e\n",
                     total, expected, std::fabs(total - expected));
  }
  // The identity is exact on manifold meshes whose faces have angle sums (d − 2)π: triangles, and
  // planar convex polygons.
  if (!mesh.isManifold()) {
    out << "               (not expected to hold on a non-manifold mesh)\n";
  } else if (!mesh.isTriangular()) {
    out << "               (exact for triangles and planar polygons only)\n";
  }
}

// Integrated per-vertex values divided by the dual areas: pointwise values.
std::vector<double> perUnitArea(const std::vector<double>& integrated, const std::vector<double>& dualAreas) {
  std::vector<double> pointwise(integrated.size());
  for (size_t i = 0; i < integrated.size(); i++) pointwise[i] = integrated[i] / dualAreas[i];
  return pointwise;
}

struct CurvatureRow {
  const char* label;
  const char* quantity;
  bool integrated; // divide by vertexDualAreas to get pointwise values
  std::pair<double, double> ExactTorusValues::*exactRange;
};

void printCurvatures(ReportQuantities& quantities, const ExactTorusValues* exact, StepTimer& timer, std::ostream& out) {
  const CurvatureRow rows[] = {
      {"Gaussian K = K_v / A*_v", "vertexGaussianCurvatures", true, &ExactTorusValues::gaussianCurvature},
      {"mean H = H_v / A*_v", "vertexMeanCurvatures", true, &ExactTorusValues::meanCurvature},
      {"min principal kappa_min", "vertexMinPrincipalCurvatures", false, &ExactTorusValues::minPrincipalCurvature},
      {"max principal kappa_max", "vertexMaxPrincipalCurvatures", false, &ExactTorusValues::maxPrincipalCurvature},
  };
  out << formatted("  %-32s %12s %12s %12s%s\n", "curvature (pointwise, per vertex)", "min", "median", "max",
                   exact ? "   [exact range]" : "");
  for (const CurvatureRow& row : rows) {
    const Evaluation& values = quantities.get(row.quantity);
    const Evaluation& dualAreas = row.integrated ? quantities.get("vertexDualAreas") : values;
    if (!values.ok || !dualAreas.ok) {
      out << formatted("    %-30s unavailable: %s\n", row.label, (!values.ok ? values : dualAreas).error.c_str());
      continue;
    }
    Summary s = timer.run(std::string("statistics of ") + row.quantity, [&]() {
      return summarize(row.integrated ? perUnitArea(values.values.values, dualAreas.values.values)
                                      : values.values.values);
    });
    if (s.finiteCount == 0) {
      out << formatted("    %-30s no finite values\n", row.label);
      continue;
    }
    out << formatted("    %-30s %12.6g %12.6g %12.6g", row.label, s.min, s.median, s.max);
    if (exact) out << formatted("   [%.6g, %.6g]", (exact->*row.exactRange).first, (exact->*row.exactRange).second);
    size_t nonFinite = s.nanCount + s.infCount;
    if (nonFinite > 0) {
      out << formatted("   (%zu non-finite %s left out)", nonFinite, plural(nonFinite, "value", "values"));
    }
    out << "\n";
  }
}

} // namespace

void printSurfaceReport(SurfaceInput& input, const ExactTorusValues* exact, StepTimer& timer, std::ostream& out) {
  SurfaceMesh& mesh = *input.mesh;
  out << "meshq " << MESHQ_VERSION << " surface report\n";
  out << "  surface      " << input.description
      << (input.manifoldReader ? " (ManifoldSurfaceMesh)" : " (general SurfaceMesh)") << "\n";
  out << "  elements     " << counted(mesh.nVertices(), "vertex", "vertices") << ", "
      << counted(mesh.nEdges(), "edge", "edges") << ", " << counted(mesh.nFaces(), "face", "faces") << " ("
      << faceDegreeDescription(mesh) << "), " << counted(mesh.nHalfedges(), "halfedge", "halfedges") << ", "
      << counted(mesh.nCorners(), "corner", "corners") << "\n";

  struct Topology {
    int chi, genus;
    size_t components, loops;
    bool manifold, oriented;
  };
  Topology topology = timer.run("topology", [&]() {
    return Topology{mesh.eulerCharacteristic(), mesh.genus(), mesh.nConnectedComponents(), boundaryLoopCount(mesh),
                    mesh.isManifold(), mesh.isOriented()};
  });
  out << formatted("  topology     chi = %d, genus %d, %zu %s, %zu boundary %s; %s, %s\n", topology.chi, topology.genus,
                   topology.components, plural(topology.components, "component", "components"), topology.loops,
                   plural(topology.loops, "loop", "loops"), topology.manifold ? "manifold" : "non-manifold",
                   topology.oriented ? "oriented" : "not oriented");
  if (!topology.manifold) {
    // The genus formula (2C − B − (V − E + F)) / 2 assumes a surface: at a non-manifold edge or
    // vertex it counts the sheets that meet there as handles or holes, and may be negative.
    out << "               (genus and chi are only counts here: a non-manifold mesh is not a surface, so it has "
           "no genus)\n";
  }

  ReportQuantities quantities(input, timer);
  const Evaluation& areas = quantities.get("faceAreas");
  if (areas.ok) {
    double total = 0.;
    for (double a : areas.values.values) total += a;
    out << formatted("  area         %.10g", total);
    if (exact) {
      out << formatted("   [exact 4 pi^2 R r = %.10g, relative error %.2e]", exact->area,
                       std::fabs(total - exact->area) / exact->area);
    }
    out << "\n";
  } else {
    out << "  area         unavailable: " << areas.error << "\n";
  }

  printGaussBonnet(mesh, quantities, out);
  if (areas.ok) {
    // A face of zero area (coincident or collinear vertices) has no defined angles: the library
    // gives its corners conventional angles whose sum need not be π, so Σ K_v is off by that.
    size_t degenerate = 0;
    for (double a : areas.values.values) degenerate += a == 0.;
    if (degenerate > 0) {
      out << formatted("               (%zu %s of zero area: %s corner angles are undefined, so the sum need not "
                       "match)\n",
                       degenerate, plural(degenerate, "face", "faces"), plural(degenerate, "its", "their"));
    }
  }
  printCurvatures(quantities, exact, timer, out);

  out << "  timings\n";
  double total = 0.;
  for (const auto& step : timer.steps()) {
    out << formatted("    %-44s %10s\n", step.first.c_str(), formatDuration(step.second).c_str());
    total += step.second;
  }
  out << formatted("    %-44s %10s\n", "total", formatDuration(total).c_str());
}

} // namespace cli
} // namespace meshq
