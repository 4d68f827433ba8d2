#pragma once
// RichSurfaceMeshData: a PLY file holding named per-element properties of a mesh (vertex, halfedge,
// corner, edge, face and boundary-loop data) and, optionally, the mesh's raw connectivity, so that
// meshes the plain readers cannot rebuild from a face list (Δ-complexes with several edges between
// two vertices, non-manifold meshes) round-trip exactly. Files are interchangeable with
// geometry-central's: the same element and property names and the same connectivity encoding.
//
// File layout (element names; each property is a PLY property of that element):
//   vertex, halfedge, corner, edge, face, boundaryloop: one record per live element, in iteration
//     order (halfedges include the exterior halfedges of a manifold mesh with boundary; corners are
//     the interior halfedges). addGeometry() writes vertex x, y, z; addIntrinsicGeometry() writes
//     edge intrinsic_edge_lengths; addMeshConnectivity() writes face vertex_indices (list uchar uint,
//     uint counts above degree 255) and the raw arrays below.
//   gc_internal_halfedge: gc_internal_heNextArr, gc_internal_heFaceArr, gc_internal_heVertexArr and,
//     for a general (non implicit-twin) mesh, gc_internal_heSiblingArr, gc_internal_heEdgeArr (uint)
//     and gc_internal_heOrientArr (char, 0 or 1); gc_internal_vertex: gc_internal_vHalfedgeArr;
//     gc_internal_edge: gc_internal_eHalfedgeArr (general meshes only; a manifold mesh writes the
//     element with no property); gc_internal_face: gc_internal_fHalfedgeArr; gc_internal_bl:
//     gc_internal_blHalfedgeArr (the back of the face-halfedge array). All are uint, one record per
//     raw slot, with INVALID_IND written as 4294967295.
//
// Differences from geometry-central (docs/CONVENTIONS.md, "Deliberate differences"):
//   - `plyData` is meshq's own PlyData (below), not happly::PLYData, and `outputFormat` is a
//     PlyDataFormat; meshq reads and writes PLY with its own strict reader and writer.
//   - Reading a mesh rebuilds it from its faces (and twins); the file's connectivity arrays must
//     then equal the rebuilt mesh's, which holds for every compressed mesh (every mesh meshq or
//     geometry-central builds from polygons, with or without twins). A file whose arrays differ —
//     dead elements of a mutated, uncompressed geometry-central mesh, or a numbering meshq's
//     construction does not produce — is rejected with a message naming the first differing entry.
//   - Property types are checked when read: the requested type must be the stored type or hold it
//     exactly (as happly's promotion: double from float, int32 from int16 or int8, uint32 from uint16
//     or uint8, ...); a mismatch, an unknown element or property, or a record count that differs
//     from the element count throws std::runtime_error naming the element kind and the property.
//   - Besides the eight PLY scalar types, properties may be std::vector<scalar> (PLY list
//     properties), e.g. VertexData<std::vector<int>>; geometry-central stores scalars only.
// Like the reference, no operation is valid once the mesh has been modified after the data object
// was created.

#include "geometrycentral/surface/edge_length_geometry.h"
#include "geometrycentral/surface/ply_data.h"
#include "geometrycentral/surface/manifold_surface_mesh.h"
#include "geometrycentral/surface/surface_mesh.h"
#include "geometrycentral/surface/vertex_position_geometry.h"

#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <memory>
#include <stdexcept>
#include <string>
#include <tuple>
#include <type_traits>
#include <vector>

namespace geometrycentral {
namespace surface {

// ================================================================ RichSurfaceMeshData

class RichSurfaceMeshData {
public:
  // Reads a file (stream) whose records map onto the elements of `mesh` in iteration order. To read
  // the mesh stored in the file too, use readMeshAndData().
  RichSurfaceMeshData(SurfaceMesh& mesh, std::string filename);
  RichSurfaceMeshData(SurfaceMesh& mesh, std::istream& in);
  // An empty file for `mesh`; add connectivity, geometry and properties, then write().
  RichSurfaceMeshData(SurfaceMesh& mesh);

  // Read the mesh stored by addMeshConnectivity() and the data. The mesh is a ManifoldSurfaceMesh
  // when the file stores implicit twins (no gc_internal_heSiblingArr), a general SurfaceMesh
  // otherwise; readManifoldMeshAndData throws for the latter. Throws std::runtime_error naming the
  // file for a file without connectivity, malformed arrays, or arrays meshq cannot rebuild.
  static std::tuple<std::unique_ptr<SurfaceMesh>, std::unique_ptr<RichSurfaceMeshData>>
  readMeshAndData(std::string filename);
  static std::tuple<std::unique_ptr<SurfaceMesh>, std::unique_ptr<RichSurfaceMeshData>>
  readMeshAndData(std::istream& in);
  static std::tuple<std::unique_ptr<ManifoldSurfaceMesh>, std::unique_ptr<RichSurfaceMeshData>>
  readManifoldMeshAndData(std::string filename);
  static std::tuple<std::unique_ptr<ManifoldSurfaceMesh>, std::unique_ptr<RichSurfaceMeshData>>
  readManifoldMeshAndData(std::istream& in);

  // The file's contents.
  PlyData plyData;
  // Binary (little-endian) by default.
  PlyDataFormat outputFormat = PlyDataFormat::Binary;

  void write(std::string filename);
  void write(std::ostream& out);

  // ---- Properties. T is a PLY scalar type (see PlyTypeOf) or a std::vector of one (a list
  // property). get throws std::runtime_error naming the property and the element kind when the
  // element or property is missing, its type does not read as T, or its record count differs from
  // the mesh's element count; add replaces a property of the same name and creates the element
  // when needed (throwing if an existing element's count differs from the mesh's).
  template <typename E, typename T>
  MeshData<E, T> getElementProperty(std::string propertyName);
  template <typename E, typename T>
  void addElementProperty(std::string propertyName, const MeshData<E, T>& data);

  template <class T>
  VertexData<T> getVertexProperty(std::string propertyName) { return getElementProperty<Vertex, T>(propertyName); }
  template <class T>
  HalfedgeData<T> getHalfedgeProperty(std::string propertyName) {
    return getElementProperty<Halfedge, T>(propertyName);
  }
  template <class T>
  CornerData<T> getCornerProperty(std::string propertyName) { return getElementProperty<Corner, T>(propertyName); }
  template <class T>
  EdgeData<T> getEdgeProperty(std::string propertyName) { return getElementProperty<Edge, T>(propertyName); }
  template <class T>
  FaceData<T> getFaceProperty(std::string propertyName) { return getElementProperty<Face, T>(propertyName); }
  template <class T>
  BoundaryLoopData<T> getBoundaryLoopProperty(std::string propertyName) {
    return getElementProperty<BoundaryLoop, T>(propertyName);
  }

  template <class T>
  void addVertexProperty(std::string propertyName, const VertexData<T>& data) {
    addElementProperty<Vertex, T>(propertyName, data);
  }
  template <class T>
  void addHalfedgeProperty(std::string propertyName, const HalfedgeData<T>& data) {
    addElementProperty<Halfedge, T>(propertyName, data);
  }
  template <class T>
  void addCornerProperty(std::string propertyName, const CornerData<T>& data) {
    addElementProperty<Corner, T>(propertyName, data);
  }
  template <class T>
  void addEdgeProperty(std::string propertyName, const EdgeData<T>& data) {
    addElementProperty<Edge, T>(propertyName, data);
  }
  template <class T>
  void addFaceProperty(std::string propertyName, const FaceData<T>& data) {
    addElementProperty<Face, T>(propertyName, data);
  }
  template <class T>
  void addBoundaryLoopProperty(std::string propertyName, const BoundaryLoopData<T>& data) {
    addElementProperty<BoundaryLoop, T>(propertyName, data);
  }

  // ---- Convenience.
  // Face vertex_indices and the raw connectivity arrays (layout above). The mesh must be compressed
  // (std::logic_error otherwise: call mesh.compress() after editing it).
  void addMeshConnectivity();
  // Vertex x, y, z (double) from the geometry's vertex positions.
  void addGeometry(EmbeddedGeometryInterface& geometry);
  // A VertexPositionGeometry from vertex x, y, z (double or float).
  std::unique_ptr<VertexPositionGeometry> getGeometry();
  // Edge intrinsic_edge_lengths (double) from the geometry's edge lengths, and back.
  void addIntrinsicGeometry(IntrinsicGeometryInterface& geometry);
  std::unique_ptr<EdgeLengthGeometry> getIntrinsicGeometry();
  // Vertex red, green, blue: uchar values divided by 255, or float / double values as they are;
  // throws when neither is present.
  VertexData<Vector3> getVertexColors();

private:
  explicit RichSurfaceMeshData(PlyData data, const std::string& source); // reads the mesh too
  void loadMeshFromFile(const std::string& source);

  // Element-kind dispatch (rich_surface_mesh_data.cpp): the PLY name ("vertex", ...), the
  // readable name used in messages, and the live elements in iteration order.
  template <typename E>
  static const char* elementName();
  template <typename E>
  static const char* elementKindName();
  template <typename E>
  std::vector<E> liveElements() const;
  // The element `name` with one record per element of the mesh (created when missing).
  PlyElement& elementForWrite(const char* name, size_t count);
  const PlyElement& elementForRead(const char* name, const char* kind, const std::string& propertyName,
                                   size_t count) const;

  SurfaceMesh* mesh = nullptr;
  std::unique_ptr<SurfaceMesh> ownedMesh; // the mesh read by readMeshAndData, until it is handed out
};

} // namespace surface
} // namespace geometrycentral

#include "geometrycentral/surface/rich_surface_mesh_data.ipp"
