#include "rasterizer.h"

#include "text_format.h"

#include "geometrycentral/utilities/utilities.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace meshq {
namespace cli {

using geometrycentral::cross;
using geometrycentral::dot;

TriangleSoup fanTriangulate(const std::vector<std::vector<size_t>>& polygons, const std::vector<Vector3>& positions) {
  TriangleSoup soup;
  soup.positions = positions;
  for (size_t f = 0; f < polygons.size(); f++) {
    const std::vector<size_t>& p = polygons[f];
    for (size_t i = 2; i < p.size(); i++) {
      soup.triangles.push_back({uint32_t(p[0]), uint32_t(p[i - 1]), uint32_t(p[i])});
      soup.polygon.push_back(uint32_t(f));
      // Corner 0 faces the side p_{i−1}p_i (always a polygon side); corner 1 faces p_i p_0 (a side
      // only for the last triangle); corner 2 faces p_0 p_{i−1} (only for the first).
      uint8_t sides = 1;
      if (i + 1 == p.size()) sides |= 2;
      if (i == 2) sides |= 4;
      soup.polygonSides.push_back(sides);
    }
  }
  return soup;
}

Vector3 Camera::project(const Vector3& p) const {
  Vector3 q = p - eye;
  double depth = dot(q, forward);
  double ndcX = dot(q, right) / depth, ndcY = dot(q, up) / depth;
  return Vector3{screenCentreX + scale * (ndcX - ndcCentreX), screenCentreY - scale * (ndcY - ndcCentreY), depth};
}

namespace {

// The unit vector from the scene towards the eye. With up axis U, a right axis R and a front axis F
// such that R × U = F (y up: R = x, F = z; z up: R = x, F = −y; x up: R = y, F = −z):
// cos(el) sin(az) R + sin(el) U + cos(el) cos(az) F.
Vector3 towardsEyeDirection(const ViewDirection& view, Vector3& upAxis) {
  const Vector3 axes[3] = {{1., 0., 0.}, {0., 1., 0.}, {0., 0., 1.}};
  upAxis = axes[view.upAxis];
  Vector3 right = view.upAxis == 0 ? axes[1] : axes[0];
  Vector3 front = cross(right, upAxis);
  if (view.frontAxis >= 0) { // a given horizontal front F: the right axis R = U × F, so R × U = F
    front = axes[view.frontAxis];
    right = cross(upAxis, front);
  }
  const double degree = geometrycentral::PI / 180.;
  double azimuth = view.azimuthDegrees * degree;
  double elevation = std::max(-89., std::min(89., view.elevationDegrees)) * degree;
  return right * (std::cos(elevation) * std::sin(azimuth)) + upAxis * std::sin(elevation) +
         front * (std::cos(elevation) * std::cos(azimuth));
}

} // namespace

namespace {

// The bounding box's extents along x, y and z (zeros for no points).
std::array<double, 3> boxExtents(const std::vector<Vector3>& positions) {
  double low[3] = {0., 0., 0.}, high[3] = {0., 0., 0.};
  for (size_t i = 0; i < positions.size(); i++) {
    const double p[3] = {positions[i].x, positions[i].y, positions[i].z};
    for (int k = 0; k < 3; k++) {
      low[k] = i == 0 ? p[k] : std::min(low[k], p[k]);
      high[k] = i == 0 ? p[k] : std::max(high[k], p[k]);
    }
  }
  return {high[0] - low[0], high[1] - low[1], high[2] - low[2]};
}

// The axis of the up axis's default front (its sign is in frontName).
int defaultFrontAxis(int upAxis) { return upAxis == 2 ? 1 : 2; }

} // namespace

int chooseFrontAxis(const std::vector<Vector3>& positions, int upAxis, std::string& reason) {
  const std::array<double, 3> extent = boxExtents(positions);
  const int front = defaultFrontAxis(upAxis), other = 3 - upAxis - front;
  if (extent[front] > 1.25 * extent[other]) {
    reason = formatted("chosen: the bounding box is longest along %c, so the camera faces its long side", 'x' + front);
    return other;
  }
  reason = "chosen: the default, the mesh is not much longer front to back than across";
  return kDefaultFront;
}

std::string frontName(const ViewDirection& view) {
  if (view.frontAxis >= 0) return std::string("+") + char('x' + view.frontAxis);
  return std::string(view.upAxis == 1 ? "+" : "-") + char('x' + defaultFrontAxis(view.upAxis));
}

int chooseUpAxis(const std::vector<Vector3>& positions, std::string& reason) {
  const std::array<double, 3> extent = boxExtents(positions);
  const double x = extent[0], y = extent[1], z = extent[2];
  if (z >= x && z >= 1.25 * y) {
    reason = "chosen: the bounding box is tallest along z";
    return 2;
  }
  reason = "chosen: the default, the bounding box is not tallest along z";
  return 1;
}

Camera fitCamera(const std::vector<Vector3>& positions, const ViewDirection& view, double viewportX,
                 double viewportY, double viewportWidth, double viewportHeight, double margin) {
  Vector3 low{0., 0., 0.}, high{0., 0., 0.};
  if (!positions.empty()) low = high = positions.front();
  for (const Vector3& p : positions) {
    low = Vector3{std::min(low.x, p.x), std::min(low.y, p.y), std::min(low.z, p.z)};
    high = Vector3{std::max(high.x, p.x), std::max(high.y, p.y), std::max(high.z, p.z)};
  }
  Vector3 centre = (low + high) / 2.;
  double radius = 0.;
  for (const Vector3& p : positions) radius = std::max(radius, (p - centre).norm());
  if (!(radius > 0.)) radius = 1.;

  const double halfFieldOfView = 15. * geometrycentral::PI / 180.;
  Camera camera;
  Vector3 upAxis;
  Vector3 towardsEye = towardsEyeDirection(view, upAxis);
  camera.eye = centre + towardsEye * (radius / std::sin(halfFieldOfView));
  camera.forward = -towardsEye;
  camera.right = cross(camera.forward, upAxis).normalize();
  camera.up = cross(camera.right, camera.forward);

  // Projected bounding box, then the scale that fits it.
  double minX = std::numeric_limits<double>::infinity(), maxX = -minX, minY = minX, maxY = -minX;
  for (const Vector3& p : positions) {
    Vector3 q = p - camera.eye;
    double depth = dot(q, camera.forward);
    double x = dot(q, camera.right) / depth, y = dot(q, camera.up) / depth;
    minX = std::min(minX, x);
    maxX = std::max(maxX, x);
    minY = std::min(minY, y);
    maxY = std::max(maxY, y);
  }
  if (positions.empty()) minX = maxX = minY = maxY = 0.;
  double spanX = std::max(maxX - minX, 1e-12), spanY = std::max(maxY - minY, 1e-12);
  camera.scale = (1. - 2. * margin) * std::min(viewportWidth / spanX, viewportHeight / spanY);
  camera.ndcCentreX = (minX + maxX) / 2.;
  camera.ndcCentreY = (minY + maxY) / 2.;
  camera.screenCentreX = viewportX + viewportWidth / 2.;
  camera.screenCentreY = viewportY + viewportHeight / 2.;
  return camera;
}

Fragments rasterize(const TriangleSoup& soup, const Camera& camera, int width, int height) {
  Fragments out;
  out.width = width;
  out.height = height;
  out.samples.assign(size_t(width) * height, Fragment{});
  out.facing.resize(soup.triangles.size());

  std::vector<Vector3> screen(soup.positions.size());
  for (size_t v = 0; v < soup.positions.size(); v++) screen[v] = camera.project(soup.positions[v]);

  for (size_t t = 0; t < soup.triangles.size(); t++) {
    const std::array<uint32_t, 3>& tri = soup.triangles[t];
    const Vector3 &p0 = soup.positions[tri[0]], &p1 = soup.positions[tri[1]], &p2 = soup.positions[tri[2]];
    Vector3 normal = cross(p1 - p0, p2 - p0);
    double normalLength = normal.norm();
    out.facing[t] = normalLength > 0. ? float(-dot(normal, camera.forward) / normalLength) : 0.f;

    const Vector3 &s0 = screen[tri[0]], &s1 = screen[tri[1]], &s2 = screen[tri[2]];
    if (!(s0.z > 0. && s1.z > 0. && s2.z > 0.)) continue; // behind the eye, or NaN positions
    double area2 = (s1.x - s0.x) * (s2.y - s0.y) - (s2.x - s0.x) * (s1.y - s0.y);
    if (!(std::fabs(area2) > 1e-12)) continue; // seen edge-on
    // Lengths of the sides opposite each corner, for distances to the sides.
    const double sideLength[3] = {std::hypot(s2.x - s1.x, s2.y - s1.y), std::hypot(s0.x - s2.x, s0.y - s2.y),
                                  std::hypot(s1.x - s0.x, s1.y - s0.y)};
    // The sample rectangle covering the triangle, clipped in floating point before any conversion.
    int xBegin = int(std::max(0., std::floor(std::min({s0.x, s1.x, s2.x}))));
    int xEnd = int(std::min(double(width - 1), std::ceil(std::max({s0.x, s1.x, s2.x}))));
    int yBegin = int(std::max(0., std::floor(std::min({s0.y, s1.y, s2.y}))));
    int yEnd = int(std::min(double(height - 1), std::ceil(std::max({s0.y, s1.y, s2.y}))));
    for (int y = yBegin; y <= yEnd; y++) {
      const double py = y + 0.5;
      // The row's span: each w_i is affine in px along the row, a_i + b_i px, and must be >= 0.
      // Only samples a pixel either side of the solved span are tested (the test below decides), so
      // the work is the covered samples plus a constant per row, not the bounding box — a long fan
      // triangle of a many-sided polygon covers a thin sliver of a large box.
      double spanLow = -std::numeric_limits<double>::infinity(), spanHigh = -spanLow;
      auto within = [&](double a, double b) {
        if (b > 0.) {
          spanLow = std::max(spanLow, -a / b);
        } else if (b < 0.) {
          spanHigh = std::min(spanHigh, -a / b);
        } else if (a < 0.) {
          spanHigh = -std::numeric_limits<double>::infinity();
        }
      };
      const double a0 = ((s2.x - s1.x) * (py - s1.y) + s1.x * (s2.y - s1.y)) / area2, b0 = -(s2.y - s1.y) / area2;
      const double a1 = ((s0.x - s2.x) * (py - s2.y) + s2.x * (s0.y - s2.y)) / area2, b1 = -(s0.y - s2.y) / area2;
      within(a0, b0);
      within(a1, b1);
      within(1. - a0 - a1, -b0 - b1);
      const double rowBegin = std::max(double(xBegin), std::floor(spanLow - 0.5) - 1.);
      const double rowEnd = std::min(double(xEnd), std::ceil(spanHigh - 0.5) + 1.);
      if (!(rowBegin <= rowEnd)) continue;
      for (int x = int(rowBegin); x <= int(rowEnd); x++) {
        double px = x + 0.5;
        // Screen-space barycentrics: the sub-triangle areas opposite each corner over the whole.
        double w0 = ((s2.x - s1.x) * (py - s1.y) - (px - s1.x) * (s2.y - s1.y)) / area2;
        double w1 = ((s0.x - s2.x) * (py - s2.y) - (px - s2.x) * (s0.y - s2.y)) / area2;
        double w2 = 1. - w0 - w1;
        if (w0 < 0. || w1 < 0. || w2 < 0.) continue;
        // 1/depth is affine in screen space; the surface barycentrics are (w_i / z_i) / Σ w_j / z_j.
        double inverseDepth = w0 / s0.z + w1 / s1.z + w2 / s2.z;
        Fragment& fragment = out.samples[size_t(y) * width + x];
        if (inverseDepth <= fragment.inverseDepth) continue;
        fragment.triangle = int32_t(t);
        fragment.inverseDepth = float(inverseDepth);
        fragment.b1 = float((w1 / s1.z) / inverseDepth);
        fragment.b2 = float((w2 / s2.z) / inverseDepth);
        // Distance to side i = w_i × (twice the area) / |side i|.
        const double w[3] = {w0, w1, w2};
        double nearest = 1e30;
        for (int i = 0; i < 3; i++) {
          if (soup.polygonSides[t] & (1 << i)) nearest = std::min(nearest, w[i] * std::fabs(area2) / sideLength[i]);
        }
        fragment.sideDistance = float(nearest);
      }
    }
  }
  return out;
}

} // namespace cli
} // namespace meshq
