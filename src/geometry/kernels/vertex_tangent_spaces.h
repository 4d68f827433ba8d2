#pragma once
// Vertex tangent spaces from edge lengths and scaled angles, and the rotations that carry vectors
// along edges between them. Vector2 values are read as complex numbers.
//
// The frame at v is polar: the outgoing halfedge v.halfedge() has angle 0, and each step
// counter-clockwise to the next outgoing halfedge (across the corner of the current one) adds
// that corner's scaled angle θ̃, so a full turn is 2π (π from one boundary edge to the other).
//
// Which vertices get a frame:
// - ManifoldSurfaceMesh: every vertex. A boundary vertex's v.halfedge() leaves along the
//   boundary, so the walk runs from it to the exterior outgoing halfedge, which gets angle ≈ π.
// - General SurfaceMesh (the reference throws here): every vertex whose corners form one fan,
//   closed or open, crossing only edges with exactly two halfedges of opposite directions. An
//   interior vertex is walked as on a manifold mesh. At a boundary vertex v.halfedge() may sit
//   mid-fan: the walk runs counter-clockwise from it to one boundary edge (angles increasing)
//   and clockwise from it to the other (angles decreasing, by the scaled angle of each corner
//   entered). Other vertices (non-manifold, or inconsistently oriented faces) keep NaN.
// Faces may be polygons: the next outgoing halfedge is twin(prev(h)).

#include "mesh/mesh_view.h"
#include "geometrycentral/utilities/vector2.h"

namespace geometrycentral {
namespace surface {

// halfedgeVector[h] = ℓ_e(h) · e^{iφ_h}, φ_h the polar angle of h in its tail's frame. Halfedges
// of vertices without a frame are left as the caller filled them (NaN).
void halfedgeVectorsInVertexFromScaledAngles(const MeshView& m, const double* edgeLength, const double* scaledAngle,
                                             Vector2* halfedgeVector);

// transport[h] = the unit rotation taking vectors in the frame of h's tail to the frame of its
// tip. For a = e.halfedge() and b = twin(a): r = unit(−V_b / V_a), transport[a] = r and
// transport[b] = r⁻¹ = r̄. On a general mesh a boundary edge has only a, and the direction of e at
// the tip is one corner counter-clockwise past next(a): V_b is replaced by V_next(a)·e^{iθ̃}.
// Siblings beyond the first (non-manifold edges) are left as the caller filled them (NaN).
void transportAlongHalfedgesFromVertexVectors(const MeshView& m, const Vector2* halfedgeVector,
                                              const double* scaledAngle, Vector2* transport);

} // namespace surface
} // namespace geometrycentral
