#pragma once
// Helpers shared by the intrinsic-geometry tests (tests/intrinsic_*_test.cpp): intrinsic
// geometries built from generated surfaces, sums over elements, and small complex-number checks.

#include "test_support.h"

#include "geometrycentral/surface/edge_length_geometry.h"
#include "geometrycentral/surface/manifold_surface_mesh.h"
#include "geometrycentral/surface/surface_mesh.h"
#include "geometrycentral/utilities/vector2.h"

#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace meshq_test {

using geometrycentral::PI;
using geometrycentral::Vector2;
using geometrycentral::surface::EdgeData;
using geometrycentral::surface::EdgeLengthGeometry;

// ℓ_e = |p_tip − p_tail| of e.halfedge(), computed here so the intrinsic tests do not depend on
// the embedded overrides. `positions` is indexed by raw vertex index (a vector or VertexData).
template <typename Positions>
EdgeData<double> edgeLengthsOf(SurfaceMesh& mesh, const Positions& positions) {
  EdgeData<double> lengths(mesh);
  for (geometrycentral::surface::Edge e : mesh.edges()) {
    geometrycentral::surface::Halfedge h = e.halfedge();
    lengths[e] = (positions[h.tipVertex().getIndex()] - positions[h.tailVertex().getIndex()]).norm();
  }
  return lengths;
}

// A mesh (general or manifold) with the intrinsic geometry of a generated surface.
template <typename MeshT>
struct IntrinsicSurface {
  std::unique_ptr<MeshT> mesh;
  std::unique_ptr<EdgeLengthGeometry> geometry;
};

inline IntrinsicSurface<SurfaceMesh> intrinsicGeneral(const TestMesh& m) {
  IntrinsicSurface<SurfaceMesh> s;
  s.mesh.reset(new SurfaceMesh(m.polygons));
  s.geometry.reset(new EdgeLengthGeometry(*s.mesh, edgeLengthsOf(*s.mesh, m.positions)));
  return s;
}

inline IntrinsicSurface<ManifoldSurfaceMesh> intrinsicManifold(const TestMesh& m) {
  IntrinsicSurface<ManifoldSurfaceMesh> s;
  s.mesh.reset(new ManifoldSurfaceMesh(m.polygons));
  s.geometry.reset(new EdgeLengthGeometry(*s.mesh, edgeLengthsOf(*s.mesh, m.positions)));
  return s;
}

// V − E + F (boundary loops not counted as faces), defined on both mesh kinds.
inline int openEulerCharacteristic(const SurfaceMesh& mesh) {
  return int(mesh.nVertices()) - int(mesh.nEdges()) + int(mesh.nFaces());
}

// The angle of a unit complex number, in (−π, π].
inline double rotationAngle(const Vector2& z) { return std::atan2(z.y, z.x); }

// θ reduced to (−π, π].
inline double wrapAngle(double theta) { return std::remainder(theta, 2. * PI); }

// |a − b| as complex numbers.
inline double distance(const Vector2& a, const Vector2& b) { return (a - b).norm(); }

} // namespace meshq_test
