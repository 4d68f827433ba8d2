#pragma once
// What `meshq render` colours: a quantity turned into one number per vertex (interpolated across
// faces) or per face (flat).
//   - Edge, halfedge and corner numbers are averaged to the vertices (or, on request, the faces)
//     they touch: an edge to its two endpoints / the faces it borders; a halfedge or corner to its
//     tail vertex / its face (exterior halfedges are left out).
//   - Integrated quantities (angle defects, integrated mean curvature) measure the triangle size as
//     much as the curvature, so by default they are divided by the area they integrate over — a
//     vertex quantity by vertexDualAreas, a face quantity by faceAreas — giving pointwise values
//     that two meshes can share one scale for. --integrated keeps the integrated values;
//     --per-area divides any per-vertex or per-face quantity the same way.
//   - Rounding noise: when every |value| is below 1e-8 × the quantity's natural scale (L^k for a
//     quantity of length dimension k, L = shapeLengthScale = √(total area)), the values are zero up
//     to rounding (a flat mesh's curvatures) and are reported as such instead of spread over the
//     whole colour map. Only quantities whose dimension is known here are tested.

#include "surface_input.h"

#include <functional>
#include <string>
#include <vector>

namespace meshq {
namespace cli {

enum class AreaMode { Default, PerArea, Integrated };
enum class AverageTarget { Vertices, Faces };

struct RenderField {
  std::vector<double> values; // dense vertex or face order
  bool perVertex = true;
  std::string title;      // the quantity and what was done to it, e.g. "vertexGaussianCurvatures / vertexDualAreas"
  std::string origin;     // e.g. "per vertex", "edge values averaged to vertices"
  std::string areaNote;   // "", "per unit area (divided by vertexDualAreas)", "integrated over dual cells"
  double noiseBound = -1.; // ≥ 0: the values are rounding noise, all |v| ≤ noiseBound
  double naturalScale = -1.; // 1e-8 × this is the noise threshold, when known
};

// True for the quantities that are integrated over an area (divided by default).
bool isIntegratedQuantity(const std::string& name);

// Throws UsageError if the quantity cannot be drawn (not a number per element) or an option would
// be ignored: --per-area on an edge, halfedge or corner quantity, --integrated on a quantity that
// is not integrated, --average-to (`averageToGiven`) on a vertex or face quantity.
void checkRenderable(const QuantityInfo& quantity, AreaMode mode, bool averageToGiven);

// Computes the field (the quantity, and the areas or scale it needs) on the surface.
RenderField computeRenderField(const QuantityInfo& quantity, SurfaceInput& input, AreaMode mode, AverageTarget target,
                               const std::function<QuantityValues(const QuantityInfo&)>& compute);

} // namespace cli
} // namespace meshq
