#pragma once
// Mesh input/output: read a file into a mesh plus its vertex-position geometry, and write them back.
//
// Conventions:
//   - type is "obj", "ply", "off" or "stl" (lower case); an empty type is detected from the
//     lower-cased extension of the file name. Stream forms require the type.
//   - Reading: parse into a SimplePolygonMesh (strict; errors name the file and line or byte
//     offset), drop vertices no face uses (stripUnusedVertices, keeping the order of the rest),
//     merge identical positions for STL only, then build the mesh. Errors from building the mesh
//     (e.g. a non-manifold file given to a manifold reader) are re-thrown with the file name first.
//   - UVs come only from OBJ files; the other formats give zero UVs.
//   - Writing: vertices in dense index order, faces in order, each face's corners starting at
//     f.halfedge(). Every format is writable (the reference writes only OBJ): PLY is binary
//     little-endian with double coordinates, STL is binary (float32) and fan-triangulated, OBJ and
//     OFF print %.17g. Texture coordinates are written to OBJ only.

#include "geometrycentral/surface/manifold_surface_mesh.h"
#include "geometrycentral/surface/simple_polygon_mesh.h"
#include "geometrycentral/surface/surface_mesh.h"
#include "geometrycentral/surface/vertex_position_geometry.h"

#include <array>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace geometrycentral {
namespace surface {

// A general surface mesh, manifold or not.
std::tuple<std::unique_ptr<SurfaceMesh>, std::unique_ptr<VertexPositionGeometry>>
readSurfaceMesh(std::string filename, std::string type = "");
std::tuple<std::unique_ptr<SurfaceMesh>, std::unique_ptr<VertexPositionGeometry>> readSurfaceMesh(std::istream& in,
                                                                                                  std::string type);

// A manifold, oriented surface mesh; throws if the file's mesh is not.
std::tuple<std::unique_ptr<ManifoldSurfaceMesh>, std::unique_ptr<VertexPositionGeometry>>
readManifoldSurfaceMesh(std::string filename, std::string type = "");
std::tuple<std::unique_ptr<ManifoldSurfaceMesh>, std::unique_ptr<VertexPositionGeometry>>
readManifoldSurfaceMesh(std::istream& in, std::string type);

// The same plus per-corner UVs (discontinuous across seams as in the file).
std::tuple<std::unique_ptr<ManifoldSurfaceMesh>, std::unique_ptr<VertexPositionGeometry>,
           std::unique_ptr<CornerData<Vector2>>>
readParameterizedManifoldSurfaceMesh(std::string filename, std::string type = "");
std::tuple<std::unique_ptr<SurfaceMesh>, std::unique_ptr<VertexPositionGeometry>, std::unique_ptr<CornerData<Vector2>>>
readParameterizedSurfaceMesh(std::string filename, std::string type = "");

// Legacy: same as readManifoldSurfaceMesh.
std::tuple<std::unique_ptr<ManifoldSurfaceMesh>, std::unique_ptr<VertexPositionGeometry>>
loadMesh(std::string filename, std::string type = "");

// Writes the mesh with the geometry's vertex positions (and optionally corner UVs).
void writeSurfaceMesh(SurfaceMesh& mesh, EmbeddedGeometryInterface& geometry, std::string filename,
                      std::string type = "");
void writeSurfaceMesh(SurfaceMesh& mesh, EmbeddedGeometryInterface& geometry, CornerData<Vector2>& texCoords,
                      std::string filename, std::string type = "");
void writeSurfaceMesh(SurfaceMesh& mesh, EmbeddedGeometryInterface& geometry, std::ostream& out, std::string type);
void writeSurfaceMesh(SurfaceMesh& mesh, EmbeddedGeometryInterface& geometry, CornerData<Vector2>& texCoords,
                      std::ostream& out, std::string type);

// Per-corner UVs (vals[v], 0) or (valsX[v], valsY[v]) of each corner's vertex v.
CornerData<Vector2> packToParam(SurfaceMesh& mesh, VertexData<double>& vals);
CornerData<Vector2> packToParam(SurfaceMesh& mesh, VertexData<double>& valsX, VertexData<double>& valsY);

// Legacy OBJ writer: vertices, optional per-corner texture coordinates and normals. Returns false
// if the file cannot be written.
class WavefrontOBJ {
public:
  static bool write(std::string filename, EmbeddedGeometryInterface& geometry);
  static bool write(std::string filename, EmbeddedGeometryInterface& geometry, CornerData<Vector2>& texcoords);
  static bool write(std::string filename, EmbeddedGeometryInterface& geometry, CornerData<Vector3>& normals);
  static bool write(std::string filename, EmbeddedGeometryInterface& geometry, CornerData<Vector2>& texcoords,
                    CornerData<Vector3>& normals);
};

// Polyscope integration. For vertices, faces, edges, (interior) halfedges and corners: the
// element indices in Polyscope's order (vertices and faces in iteration order; edges by first
// appearance walking faces in order; halfedges and corners face by face from f.halfedge()), and
// the index capacity of that element type.
std::array<std::pair<std::vector<size_t>, size_t>, 5> polyscopePermutations(SurfaceMesh& mesh);
// Per edge: 1 if e.halfedge() points from the lower to the higher dense vertex index.
EdgeData<char> polyscopeEdgeOrientations(SurfaceMesh& mesh);

} // namespace surface
} // namespace geometrycentral
