#pragma once
// Small helpers shared by the extrinsic/embedded quantity tests.

#include "test_support.h"

#include "geometrycentral/surface/edge_length_geometry.h"
#include "geometrycentral/surface/vertex_position_geometry.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <vector>

namespace meshq_test {

// The same surface with every face listed the other way round (normals flipped).
inline TestMesh reversedOrientation(TestMesh m) {
  for (auto& polygon : m.polygons) std::reverse(polygon.begin(), polygon.end());
  return m;
}

// The surface moved by a rigid motion x -> R x + t (R a rotation about (1, 2, 3)) and scaled by s.
inline TestMesh transformed(TestMesh m, double scale, const Vector3& translation) {
  for (Vector3& p : m.positions) p = scale * p.rotateAround(Vector3{1., 2., 3.}, 0.7) + translation;
  return m;
}

// Both kinds of mesh for the same surface, as (mesh, geometry) with the mesh held as a SurfaceMesh.
struct MeshAndGeometry {
  std::unique_ptr<geometrycentral::surface::SurfaceMesh> mesh;
  std::unique_ptr<VertexPositionGeometry> geometry;
};
inline MeshAndGeometry build(const TestMesh& m, bool manifold) {
  MeshAndGeometry out;
  if (manifold) {
    auto made = makeManifold(m);
    out.mesh = std::move(std::get<0>(made));
    out.geometry = std::move(std::get<1>(made));
  } else {
    auto made = makeGeneral(m);
    out.mesh = std::move(std::get<0>(made));
    out.geometry = std::move(std::get<1>(made));
  }
  return out;
}

// An EdgeLengthGeometry with the lengths the position geometry computes.
inline std::unique_ptr<geometrycentral::surface::EdgeLengthGeometry> edgeLengthTwin(VertexPositionGeometry& geometry) {
  geometry.requireEdgeLengths();
  auto twin = std::unique_ptr<geometrycentral::surface::EdgeLengthGeometry>(
      new geometrycentral::surface::EdgeLengthGeometry(geometry.mesh, geometry.edgeLengths));
  geometry.unrequireEdgeLengths();
  return twin;
}

// log2 of the ratio of successive errors: the observed convergence order when the mesh size halves.
inline double observedOrder(double coarseError, double fineError) { return std::log2(coarseError / fineError); }

} // namespace meshq_test
