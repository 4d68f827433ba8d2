#pragma once
// forEachTriangle: a parallel loop over the faces of a triangle mesh that hands each face its three
// halfedges and vertices, gathered a block of faces at a time.
//
// Walking f.halfedge() -> next() -> next() and then each halfedge's vertex is a chain of dependent
// loads into 36 MB arrays on a 1.5M-face mesh; a kernel that walks it face by face waits for each
// load in turn. Gathering a block first is a loop of loads only, independent from face to face, which
// the processor overlaps; the kernel then runs over the block with its indices at hand.

#include "mesh/mesh_view.h"
#include "utilities/parallel_for.h"

#include <algorithm>
#include <cstddef>

namespace geometrycentral {
namespace surface {

// Face f's sides from f.halfedge() (halfedge[i] runs from vertex[i] to vertex[(i + 1) % 3]).
struct TriangleCorners {
  size_t halfedge[3];
  size_t vertex[3];
};

// Faces are gathered and handed out in blocks of kTriangleBlock consecutive faces.
constexpr size_t kTriangleBlock = 256;

// corners[i - first] = face i's, for first <= i < last.
inline void gatherTriangles(const MeshView& m, size_t first, size_t last, TriangleCorners* corners) {
  for (size_t f = first; f < last; f++) {
    TriangleCorners& c = corners[f - first];
    c.halfedge[0] = m.fHalfedge[f];
    c.halfedge[1] = m.heNext[c.halfedge[0]];
    c.halfedge[2] = m.heNext[c.halfedge[1]];
    c.vertex[0] = m.tail(c.halfedge[0]);
    c.vertex[1] = m.tail(c.halfedge[1]);
    c.vertex[2] = m.tip(c.halfedge[1]); // beside vertex[1] in memory on a manifold mesh
  }
}

// Calls blockBody(first, count, corners) once per block of faces [first, first + count),
// corners[i] being face first + i's; m must have only triangles (m.allTriangles).
template <typename BlockBodyF>
void forEachTriangleBlock(const MeshView& m, BlockBodyF blockBody) {
  const size_t nBlocks = (m.nFaces + kTriangleBlock - 1) / kTriangleBlock;
  MESHQ_PARALLEL_FOR_BLOCKS(m.nFaces, kTriangleBlock)
  for (size_t b = 0; b < nBlocks; b++) {
    const size_t begin = b * kTriangleBlock, end = std::min(m.nFaces, begin + kTriangleBlock);
    TriangleCorners block[kTriangleBlock];
    gatherTriangles(m, begin, end, block);
    blockBody(begin, end - begin, static_cast<const TriangleCorners*>(block));
  }
}

// The same, serially and in face order: for scatters whose sums must not depend on the thread count.
template <typename BodyF>
void forEachTriangleInOrder(const MeshView& m, BodyF body) {
  TriangleCorners block[kTriangleBlock];
  for (size_t begin = 0; begin < m.nFaces; begin += kTriangleBlock) {
    const size_t end = std::min(m.nFaces, begin + kTriangleBlock);
    gatherTriangles(m, begin, end, block);
    for (size_t f = begin; f < end; f++) body(f, static_cast<const TriangleCorners&>(block[f - begin]));
  }
}

// Calls body(f, corners) once per face; m must have only triangles (m.allTriangles).
template <typename BodyF>
void forEachTriangle(const MeshView& m, BodyF body) {
  forEachTriangleBlock(m, [&](size_t first, size_t count, const TriangleCorners* block) {
    for (size_t i = 0; i < count; i++) body(first + i, block[i]);
  });
}

} // namespace surface
} // namespace geometrycentral
