#pragma once
// SimplePolygonMesh: a plain polygon soup (vertex positions + index lists), the form every mesh file
// is read into before a SurfaceMesh is built, plus the cleaning utilities that operate on it.
//
// Conventions:
//   - polygons[f] lists 0-based indices into vertexCoordinates, counter-clockwise seen from outside.
//   - paramCoordinates is either empty or shaped exactly like polygons (one UV per face corner).
//   - Readers keep the file's vertex and face order and never merge, drop or reorder anything;
//     malformed input throws std::runtime_error naming the file ("<stream>" for streams), the
//     line (text formats) or byte offset (binary formats), and what is wrong. See docs/IO.md.
//   - File types are "obj", "ply", "off" and "stl" (lower case). With an empty type the lower-cased
//     text after the last '.' of the file name is used.

#include "geometrycentral/utilities/utilities.h"
#include "geometrycentral/utilities/vector2.h"
#include "geometrycentral/utilities/vector3.h"

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

namespace geometrycentral {
namespace surface {

class SimplePolygonMesh {
public:
  SimplePolygonMesh();
  // Reads a mesh file; `type` as in readMeshFromFile().
  SimplePolygonMesh(std::string meshFilename, std::string type = "");
  // Reads a whole mesh from a stream; `type` is required.
  SimplePolygonMesh(std::istream& in, std::string type);
  SimplePolygonMesh(const std::vector<std::vector<size_t>>& polygons_, const std::vector<Vector3>& vertexCoordinates_);
  SimplePolygonMesh(const std::vector<std::vector<size_t>>& polygons_, const std::vector<Vector3>& vertexCoordinates_,
                    const std::vector<std::vector<Vector2>>& paramCoordinates_);

  // == Mesh data
  std::vector<std::vector<size_t>> polygons;
  std::vector<Vector3> vertexCoordinates;
  std::vector<std::vector<Vector2>> paramCoordinates; // optional per-corner UVs, shaped like polygons

  // == Accessors
  inline size_t nFaces() const { return polygons.size(); }
  inline size_t nVertices() const { return vertexCoordinates.size(); }
  inline bool hasParameterization() const { return !paramCoordinates.empty(); }

  // == Mutators
  // Merges vertices with bitwise-identical positions (exact equality; the first occurrence is kept
  // and vertex order is otherwise preserved). Used for STL, which stores 3 fresh corners per triangle.
  void mergeIdenticalVertices();

  // Removes vertices no polygon references, keeping the order of the rest. Returns the map
  // old index -> new index, with INVALID_IND for removed vertices. Throws on an out-of-range index.
  std::vector<size_t> stripUnusedVertices();

  // Removes faces that list some vertex more than once.
  void stripFacesWithDuplicateVertices();

  // Removes faces with < 3 vertices, an out-of-range index, or a repeated vertex.
  void stripInvalidFaces();

  // Keeps one face per vertex *set* (the first in file order); the result is ordered
  // lexicographically by sorted vertex set, so faces are re-ordered.
  void stripDuplicateFaces();

  // Fan-triangulates every polygon into (p0, p_{i-1}, p_i), i = 2..d-1; throws on degree < 3.
  // UVs, if present, are triangulated the same way (the reference leaves them stale).
  void triangulate();

  // Flips faces so that, within each patch connected through sides shared by exactly two faces,
  // all faces agree. Each patch is grown breadth-first from its lowest-index face, which keeps its
  // orientation. With outwardOrient, each patch is then flipped as a whole if its signed volume
  // (about the patch centroid) is negative; this is deterministic, works for any polygon degree,
  // and is exact for closed patches (the reference votes with random rays on triangles).
  void consistentlyOrientFaces(bool outwardOrient = true);

  // Empties all arrays.
  void clear();

  // === Input & output (formats and strictness: docs/IO.md)
  void readMeshFromFile(std::istream& in, std::string type);
  void readMeshFromFile(std::string filename, std::string type = "");
  // Also reports the type that was used (detected from the extension when `type` is empty).
  void readMeshFromFile(std::string filename, std::string type, std::string& detectedType);

  // Writes obj, ply (binary little-endian, double coordinates), off or stl (binary, float32).
  // Text formats print every double with %.17g, so reading the file back gives the same bits.
  void writeMesh(std::ostream& out, std::string type);
  void writeMesh(std::string filename, std::string type = "");
};

// Concatenates meshes (indices offset accordingly). UVs are kept only if every mesh has them.
std::unique_ptr<SimplePolygonMesh> unionMeshes(const std::vector<SimplePolygonMesh>& meshes);

} // namespace surface
} // namespace geometrycentral
