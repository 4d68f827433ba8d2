#pragma once
// Internal: the readers' output, a polygon soup in one flat (CSR) layout. readSurfaceMesh and its
// variants build meshes from it directly (mesh/polygon_source.h); SimplePolygonMesh's readers
// convert it to the nested lists of the public API.
//
// Face f has the vertices corners[faceStart[f] .. faceStart[f + 1]) and, when the file has UVs
// (OBJ only), the UVs cornerUVs[faceStart[f] .. faceStart[f + 1]).
// Index widths: vertex indices are uint32_t. PLY's own index types are 32-bit, and half-width
// corners halve the memory the readers write and the cleaning and mesh construction read (18 MB
// instead of 36 MB for 1.5M triangles); the readers reject files with more than 2^32 vertices.
// faceStart is size_t, so the corner count is not limited.

#include "geometrycentral/surface/simple_polygon_mesh.h"

#include "mesh/polygon_source.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace geometrycentral {
namespace surface {
namespace io {

// Vertex indices 0 .. kMaxFlatVertices - 1 fit in the corners' uint32_t.
constexpr size_t kMaxFlatVertices = size_t(UINT32_MAX) + 1;

struct FlatSoup {
  std::vector<Vector3> positions;
  std::vector<size_t> faceStart{0}; // nFaces + 1
  std::vector<uint32_t> corners;
  std::vector<Vector2> cornerUVs; // empty, or one per corner

  size_t nVertices() const { return positions.size(); }
  size_t nFaces() const { return faceStart.size() - 1; }
  // Closes the face whose corners were appended since the last call.
  void endFace() { faceStart.push_back(corners.size()); }
  void clear() { *this = FlatSoup(); }
  FlatPolygons polygons() const { return {faceStart.data(), corners.data(), nFaces()}; }
};

// Throws unless `nVertices` fits the corners' index type; `source` names the file.
void checkFlatVertexCount(size_t nVertices, const std::string& source);

// Moves `soup` into `out` (positions, polygons, and paramCoordinates when there are UVs).
void toSimplePolygonMesh(FlatSoup&& soup, SimplePolygonMesh& out);

// readSurfaceMesh's cleaning, with SimplePolygonMesh's semantics (the same helpers below).
void stripUnusedVertices(FlatSoup& soup);
void mergeIdenticalVertices(FlatSoup& soup);

// Shared with SimplePolygonMesh. Both replace `positions` and return old -> new vertex index.
// Keeps the vertices flagged in `used`, in order; the others map to INVALID_IND.
std::vector<size_t> compactUsedVertices(std::vector<Vector3>& positions, const std::vector<char>& used);
// Merges exactly equal positions (first occurrence kept, numbered in order of first occurrence);
// positions with a NaN coordinate equal nothing.
std::vector<size_t> mergeEqualPositions(std::vector<Vector3>& positions);

} // namespace io
} // namespace surface
} // namespace geometrycentral
