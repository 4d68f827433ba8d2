#pragma once
// Face areas, corner angles and cotan weights of a triangle mesh from its edge lengths alone
// (the intrinsic definitions; VertexPositionGeometry overrides them from positions). Arrays are
// indexed by raw element index; corners share the halfedge numbering. Callers check that faces
// are triangles.

#include "mesh/mesh_view.h"

namespace geometrycentral {
namespace surface {

// faceArea[f] = the area of triangle f from its three side lengths.
void faceAreasFromLengths(const MeshView& m, const double* edgeLength, double* faceArea);

// cornerAngle[c] = the angle at corner c (interior halfedges only; exterior slots untouched).
void cornerAnglesFromLengths(const MeshView& m, const double* edgeLength, double* cornerAngle);

// halfedgeCotan[h] = ½ cot of the angle opposite h in its face; 0 on exterior halfedges.
void halfedgeCotanWeightsFromLengths(const MeshView& m, const double* edgeLength, const double* faceArea,
                                     double* halfedgeCotan);

// edgeCotan[e] = Σ ½ cot over the interior halfedges of e, walked from e.halfedge() by sibling
// (one term on a boundary edge, three or more on a non-manifold edge).
void edgeCotanWeightsFromLengths(const MeshView& m, const double* edgeLength, const double* faceArea,
                                 double* edgeCotan);

} // namespace surface
} // namespace geometrycentral
