#pragma once
// A small CPU rasterizer: perspective camera fitted to the surface, z-buffered triangles,
// perspective-correct barycentric coordinates per sample. It produces fragments (which triangle
// covers each sample, where, and how far from a polygon side); colouring is done elsewhere.

#include "geometrycentral/utilities/vector3.h"

#include <array>
#include <string>
#include <cstdint>
#include <vector>

namespace meshq {
namespace cli {

using geometrycentral::Vector3;

// Polygons split into fans (p0, p_{i−1}, p_i), remembering their polygon and which triangle sides
// are polygon sides (so fan diagonals are not drawn as mesh edges).
struct TriangleSoup {
  std::vector<Vector3> positions;
  std::vector<std::array<uint32_t, 3>> triangles;
  std::vector<uint32_t> polygon;     // the face each triangle came from
  std::vector<uint8_t> polygonSides; // bit i set: the side opposite corner i is a polygon side
};
TriangleSoup fanTriangulate(const std::vector<std::vector<size_t>>& polygons, const std::vector<Vector3>& positions);

// Where the camera looks from: azimuth around the up axis (0 = from the front, positive towards
// the right) and elevation above the horizon, in degrees (elevation is kept within ±89°), the
// coordinate axis that points up in the picture: 0 = +x, 1 = +y, 2 = +z (−1: not chosen yet, see
// chooseUpAxis), and the front, the horizontal direction the camera sits on at azimuth 0:
// 0 = +x, 1 = +y, 2 = +z, kDefaultFront = the up axis's default (y up: +z, z up: −y, x up: −z),
// kChooseFront = not chosen yet (see chooseFrontAxis).
constexpr int kDefaultFront = -1, kChooseFront = -2;
struct ViewDirection {
  double azimuthDegrees = 25.;
  double elevationDegrees = 20.;
  int upAxis = 1;
  int frontAxis = kDefaultFront;
};

// Looks at the bounding sphere of the points from the given direction with a 30° field of view,
// then scales and centres the projected bounding box into the viewport (sample coordinates, y
// down), leaving `margin` (a fraction) on each side.
struct Camera {
  Vector3 eye, right, up, forward; // orthonormal; forward is the viewing direction
  double scale, ndcCentreX, ndcCentreY, screenCentreX, screenCentreY;

  // Screen position (x right, y down) and view depth of p.
  Vector3 project(const Vector3& p) const;
};
// The up axis for a mesh whose user did not choose one: +z when the bounding box is tallest along z
// and at least 1.25 times as tall as along y (scans and CAD models are often z-up), else +y (the
// OBJ convention). `reason` says which rule decided, for the report.
int chooseUpAxis(const std::vector<Vector3>& positions, std::string& reason);
// The front for a mesh whose user set neither it nor the view: the default of the up axis, unless
// the bounding box is more than 1.25 times as long along that default as along the other
// horizontal axis — the camera would see the mesh end-on (a cow from behind) — then +(the other
// axis), so the picture shows the long side. `reason` says which, for the report.
int chooseFrontAxis(const std::vector<Vector3>& positions, int upAxis, std::string& reason);
// "+z", "-y", …: the front the view uses, for the report.
std::string frontName(const ViewDirection& view);

Camera fitCamera(const std::vector<Vector3>& positions, const ViewDirection& view, double viewportX,
                 double viewportY, double viewportWidth, double viewportHeight, double margin);

struct Fragment {
  int32_t triangle = -1; // −1: nothing covers the sample
  float b1 = 0.f, b2 = 0.f; // barycentric weights of the triangle's corners 1 and 2 (corner 0: 1 − b1 − b2)
  float inverseDepth = 0.f; // 1 / view depth (larger is nearer)
  float sideDistance = 1e30f; // distance in samples to the nearest polygon side
};

struct Fragments {
  int width, height;
  std::vector<Fragment> samples; // row-major, top row first
  // Per triangle: cos of the angle between its normal (p1 − p0) × (p2 − p0) and the direction
  // towards the camera; negative when the triangle faces away.
  std::vector<float> facing;
};

Fragments rasterize(const TriangleSoup& soup, const Camera& camera, int width, int height);

} // namespace cli
} // namespace meshq
