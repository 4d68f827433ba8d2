#pragma once
// The polygons mesh construction reads, behind one accessor so that SurfaceMesh and
// ManifoldSurfaceMesh have a single construction algorithm for every input layout:
//   size()       number of faces
//   degree(f)    number of corners of face f
//   corners(f)   pointer to its vertex indices, in order (size_t or uint32_t)
// detail::NestedPolygons wraps the public std::vector<std::vector<size_t>> without copying it;
// FlatPolygons is the readers' CSR soup (io/flat_soup.h), corners of face f at
// corners[faceStart[f] .. faceStart[f + 1]).

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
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

// Checks the polygons as every mesh constructor requires and returns the vertex count (max index
// + 1): each face has at least 3 vertices and none twice, and every vertex below the maximum is
// referenced. Throws std::runtime_error naming the first offending face or vertex.
template <typename Polygons>
size_t validatePolygons(const Polygons& polygons) {
  size_t nCornersTotal = 0;
  size_t maxIndex = 0;
  for (size_t f = 0; f < polygons.size(); f++) {
    const size_t degree = polygons.degree(f);
    const auto* poly = polygons.corners(f);
    if (degree < 3) {
      throw std::runtime_error("face " + std::to_string(f) + " has " + std::to_string(degree) +
                               " vertices; a face needs at least 3");
    }
    nCornersTotal += degree;
    for (size_t i = 0; i < degree; i++) maxIndex = std::max<size_t>(maxIndex, poly[i]);
    // A repeated vertex: small faces compare pairwise, large ones sort a copy.
    bool repeated = false;
    size_t repeatedVertex = 0;
    if (degree <= 16) {
      for (size_t i = 0; i < degree && !repeated; i++) {
        for (size_t j = i + 1; j < degree; j++) {
          if (poly[i] == poly[j]) {
            repeated = true;
            repeatedVertex = poly[i];
            break;
          }
        }
      }
    } else {
      std::vector<size_t> sorted(poly, poly + degree);
      std::sort(sorted.begin(), sorted.end());
      auto it = std::adjacent_find(sorted.begin(), sorted.end());
      if (it != sorted.end()) {
        repeated = true;
        repeatedVertex = *it;
      }
    }
    if (repeated) {
      throw std::runtime_error("face " + std::to_string(f) + " repeats vertex " + std::to_string(repeatedVertex) +
                               " (a degenerate face; SimplePolygonMesh::stripFacesWithDuplicateVertices removes such faces)");
    }
  }
  if (polygons.size() == 0) return 0;
  // Every vertex must be referenced, so no valid index exceeds the corner count; checking this
  // first keeps a huge index from allocating a huge vertex array.
  if (maxIndex >= nCornersTotal) {
    throw std::runtime_error("vertex index " + std::to_string(maxIndex) +
                             " is out of range: the faces reference at most " + std::to_string(nCornersTotal) +
                             " distinct vertices, so some vertex below it is unreferenced");
  }
  size_t nV = maxIndex + 1;
  std::vector<char> used(nV, 0);
  for (size_t f = 0; f < polygons.size(); f++) {
    const auto* poly = polygons.corners(f);
    for (size_t i = 0, degree = polygons.degree(f); i < degree; i++) used[poly[i]] = 1;
  }
  for (size_t v = 0; v < nV; v++) {
    if (!used[v]) {
      throw std::runtime_error("vertex " + std::to_string(v) +
                               " is not referenced by any face (SimplePolygonMesh::stripUnusedVertices removes such vertices)");
    }
  }
  return nV;
}

} // namespace detail
} // namespace surface
} // namespace geometrycentral
