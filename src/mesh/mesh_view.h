#pragma once
// MeshView: plain pointers into a mesh's connectivity arrays, so quantity kernels are loops over
// contiguous memory with no handle objects. Only for compressed meshes (raw indices dense, buffers
// exactly the counts); the geometry computes on a compressed copy of an edited mesh.

#include "geometrycentral/surface/surface_mesh.h"

#include <cstddef>
#include <stdexcept>

namespace geometrycentral {
namespace surface {

struct MeshView {
  size_t nVertices, nHalfedges, nEdges, nFaces;
  size_t nBoundaryLoops; // manifold meshes: loop b starts at fHalfedge[nFaces + b]
  const size_t* heNext;
  const size_t* heVertex;
  const size_t* heFace;
  const size_t* heEdge;    // general meshes only
  const size_t* heSibling; // general meshes only
  const size_t* vHalfedge;
  const size_t* fHalfedge;
  const size_t* eHalfedge; // general meshes only
  bool implicitTwin;
  // Every face is a triangle: Σ face degrees = 3F, since every degree is at least 3. Lets kernels
  // skip the per-face degree walk (a dependent random load) on triangle meshes.
  bool allTriangles;

  explicit MeshView(const SurfaceMesh& mesh)
      : nVertices(mesh.nVerticesCapacity()), nHalfedges(mesh.nHalfedgesCapacity()), nEdges(mesh.nEdgesCapacity()),
        nFaces(mesh.nFacesCapacity()), nBoundaryLoops(mesh.nBoundaryLoopsCapacity()), heNext(mesh.rawHalfedgeNext().data()), heVertex(mesh.rawHalfedgeVertex().data()),
        heFace(mesh.rawHalfedgeFace().data()), heEdge(mesh.rawHalfedgeEdge().data()),
        heSibling(mesh.rawHalfedgeSibling().data()), vHalfedge(mesh.rawVertexHalfedge().data()),
        fHalfedge(mesh.rawFaceHalfedge().data()), eHalfedge(mesh.rawEdgeHalfedge().data()),
        implicitTwin(mesh.usesImplicitTwin()), allTriangles(mesh.nInteriorHalfedges() == 3 * mesh.nFaces()) {
    if (!mesh.isCompressed()) throw std::logic_error("MeshView: the mesh has dead elements (call compress() first)");
  }

  size_t tail(size_t h) const { return heVertex[h]; }
  size_t faceDegree(size_t f) const {
    if (allTriangles) return 3;
    size_t degree = 0, h = fHalfedge[f];
    do {
      degree++;
      h = heNext[h];
    } while (h != fHalfedge[f]);
    return degree;
  }
  // On a manifold mesh the twin's tail (h ^ 1 sits beside h in memory) saves a dependent load.
  size_t tip(size_t h) const { return implicitTwin ? heVertex[h ^ 1] : heVertex[heNext[h]]; }
  size_t edge(size_t h) const { return implicitTwin ? h >> 1 : heEdge[h]; }
  size_t twin(size_t h) const { return implicitTwin ? h ^ 1 : heSibling[h]; }
  size_t edgeHalfedge(size_t e) const { return implicitTwin ? 2 * e : eHalfedge[e]; }
  bool isInterior(size_t h) const { return !implicitTwin || heFace[h] < nFaces; }
  // On a general mesh a boundary halfedge is its own sibling; on a manifold mesh its twin is exterior.
  bool edgeIsBoundary(size_t e) const {
    size_t h = edgeHalfedge(e);
    return implicitTwin ? !isInterior(h ^ 1) : heSibling[h] == h;
  }
};

// Calls body(h) for every exterior halfedge of a manifold mesh, loop by loop (a general mesh has
// none: every halfedge there has a face).
template <typename BodyF>
void forEachExteriorHalfedge(const MeshView& m, BodyF body) {
  if (!m.implicitTwin) return;
  for (size_t b = 0; b < m.nBoundaryLoops; b++) {
    const size_t first = m.fHalfedge[m.nFaces + b];
    size_t h = first;
    do {
      body(h);
      h = m.heNext[h];
    } while (h != first);
  }
}

} // namespace surface
} // namespace geometrycentral
