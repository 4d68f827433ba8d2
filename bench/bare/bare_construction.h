#pragma once
// The bare baseline for ManifoldSurfaceMesh construction: halfedge arrays in meshq's numbering
// (docs/CONVENTIONS.md, Meshes) built from a flat polygon list with plain int arrays.

#include "bare/bare_mesh.h"
#include "plain_mesh_files.h"

namespace bench {

// Fills nVertices/nHalfedges/nEdges/nFaces, next, vertex, face (-1 exterior), vertexHalfedge.
// Omits what the library also does: input validation (degenerate sides, non-manifold edges and
// vertices, orientation) and boundary-loop records (exterior halfedges are linked, not numbered
// into loops).
BareMesh bareConstructManifold(const PlainSoup& soup);

} // namespace bench
