#pragma once
// The polygons mesh construction reads, behind one accessor so that SurfaceMesh and
// ManifoldSurfaceMesh have a single construction algorithm for every input layout:
//   size()       number of faces
//   degree(f)    number of corners of face f
//   corners(f)   pointer to its vertex indices, in order (size_t or uint32_t)
// detail::NestedPolygons wraps the public std::vector<std::vector<size_t>> without copying it;
// FlatPolygons is the readers' CSR soup (io/flat_soup.h), corners of face f at
// corners[faceStart[f] .. faceStart[f + 1]).

#include <cstddef>
#include <cstdint>
#include <vector>

namespace geometrycentral {
namespace surface {

// Declared in surface_mesh.h, so that the mesh classes can take it.
struct FlatPolygons {
  const size_t* faceStart; // nFaces + 1 offsets, faceStart[0] == 0
  const uint32_t* cornerIndices;
  size_t nFaces;

  size_t size() const { return nFaces; }
  size_t degree(size_t f) const { return faceStart[f + 1] - faceStart[f]; }
  const uint32_t* corners(size_t f) const { return cornerIndices + faceStart[f]; }
};

namespace detail {

struct NestedPolygons {
  const std::vector<std::vector<size_t>>& lists;

  size_t size() const { return lists.size(); }
  size_t degree(size_t f) const { return lists[f].size(); }
  const size_t* corners(size_t f) const { return lists[f].data(); }
};

// used[v] = 1 for the vertices v < nVertices that some polygon references, 0 for the others (the
// polygons reference no vertex beyond). Defined in polygon_source.cpp, like validatePolygons.
template <typename Polygons>
std::vector<char> referencedVertices(const Polygons& polygons, size_t nVertices);

// Checks the polygons as every mesh constructor requires and returns the vertex count (max index
// + 1): each face has at least 3 vertices and none twice, and every vertex below the maximum is
// referenced. Throws std::runtime_error naming the first offending face or vertex, whatever the
// thread count. Defined in polygon_source.cpp for NestedPolygons and FlatPolygons.
template <typename Polygons>
size_t validatePolygons(const Polygons& polygons);

} // namespace detail
} // namespace surface
} // namespace geometrycentral
