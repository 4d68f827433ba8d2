// meshio: files <-> SurfaceMesh + VertexPositionGeometry. Meshes without UVs are built from the
// readers' flat soup, the others (and every writer) go through SimplePolygonMesh.

#include "geometrycentral/surface/meshio.h"

#include "geometrycentral/surface/surface_mesh_factories.h"

#include "io/mesh_formats.h"

namespace geometrycentral {
namespace surface {

namespace {

// Parses a file (type detected when empty) and prepares it for mesh construction.
SimplePolygonMesh loadSoup(const std::string& filename, std::string type) {
  SimplePolygonMesh soup;
  std::string detected;
  soup.readMeshFromFile(filename, type, detected);
  soup.stripUnusedVertices();
  if (detected == "stl") soup.mergeIdenticalVertices();
  return soup;
}

// The same for the meshes without UVs, through the flat soup (io/flat_soup.h): the same cleaning,
// without the per-face lists.
io::FlatSoup loadFlatSoup(const io::FileBuffer& buffer, const std::string& type, const std::string& source) {
  io::FlatSoup soup;
  io::parseFileBuffer(buffer, type, source, soup);
  io::stripUnusedVertices(soup);
  if (type == "stl") io::mergeIdenticalVertices(soup);
  return soup;
}

io::FlatSoup loadFlatSoup(const std::string& filename, std::string type) {
  if (type.empty()) {
    type = io::detectMeshType(filename);
  } else {
    io::checkMeshType(type, filename);
  }
  return loadFlatSoup(io::readWholeFile(filename, type), type, filename);
}

io::FlatSoup loadFlatSoup(std::istream& in, const std::string& type) {
  io::checkMeshType(type, "<stream>");
  return loadFlatSoup(io::readWholeStream(in, type), type, "<stream>");
}

// Runs a mesh construction, prefixing any error with the file it came from.
template <typename Build>
auto buildNamed(const std::string& source, Build build) -> decltype(build()) {
  try {
    return build();
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(source + ": " + e.what());
  }
}

// The mesh (SurfaceMesh or ManifoldSurfaceMesh) and its geometry from a cleaned flat soup, which
// is consumed. Cleaning leaves no unreferenced vertex, so the positions match the mesh's vertices.
template <typename MeshT>
std::tuple<std::unique_ptr<MeshT>, std::unique_ptr<VertexPositionGeometry>> buildFromFlatSoup(io::FlatSoup soup,
                                                                                              const std::string& source) {
  std::unique_ptr<MeshT> mesh = buildNamed(source, [&] { return std::unique_ptr<MeshT>(new MeshT(soup.polygons())); });
  std::vector<size_t>().swap(soup.faceStart);
  std::vector<uint32_t>().swap(soup.corners);
  std::unique_ptr<VertexPositionGeometry> geometry(new VertexPositionGeometry(*mesh));
  Vector3* positions = geometry->inputVertexPositions.raw().data();
  std::copy(soup.positions.begin(), soup.positions.begin() + mesh->nVertices(), positions);
  return std::make_tuple(std::move(mesh), std::move(geometry));
}

// The mesh as a soup: vertices in dense index order, corners from f.halfedge().
SimplePolygonMesh toSoup(SurfaceMesh& mesh, EmbeddedGeometryInterface& geometry, CornerData<Vector2>* texCoords) {
  SimplePolygonMesh soup;
  VertexData<size_t> index = mesh.getVertexIndices();
  geometry.requireVertexPositions();
  soup.vertexCoordinates.resize(mesh.nVertices());
  for (Vertex v : mesh.vertices()) soup.vertexCoordinates[index[v]] = geometry.vertexPositions[v];
  geometry.unrequireVertexPositions();
  soup.polygons.reserve(mesh.nFaces());
  if (texCoords) soup.paramCoordinates.reserve(mesh.nFaces());
  for (Face f : mesh.faces()) {
    std::vector<size_t> face;
    std::vector<Vector2> uvs;
    for (Halfedge h : f.adjacentHalfedges()) {
      face.push_back(index[h.vertex()]);
      if (texCoords) uvs.push_back((*texCoords)[h.corner()]);
    }
    soup.polygons.push_back(std::move(face));
    if (texCoords) soup.paramCoordinates.push_back(std::move(uvs));
  }
  return soup;
}

} // namespace

std::tuple<std::unique_ptr<SurfaceMesh>, std::unique_ptr<VertexPositionGeometry>> readSurfaceMesh(std::string filename,
                                                                                                  std::string type) {
  return buildFromFlatSoup<SurfaceMesh>(loadFlatSoup(filename, type), filename);
}

std::tuple<std::unique_ptr<SurfaceMesh>, std::unique_ptr<VertexPositionGeometry>> readSurfaceMesh(std::istream& in,
                                                                                                  std::string type) {
  return buildFromFlatSoup<SurfaceMesh>(loadFlatSoup(in, type), "<stream>");
}

std::tuple<std::unique_ptr<ManifoldSurfaceMesh>, std::unique_ptr<VertexPositionGeometry>>
readManifoldSurfaceMesh(std::string filename, std::string type) {
  return buildFromFlatSoup<ManifoldSurfaceMesh>(loadFlatSoup(filename, type), filename);
}

std::tuple<std::unique_ptr<ManifoldSurfaceMesh>, std::unique_ptr<VertexPositionGeometry>>
readManifoldSurfaceMesh(std::istream& in, std::string type) {
  return buildFromFlatSoup<ManifoldSurfaceMesh>(loadFlatSoup(in, type), "<stream>");
}

std::tuple<std::unique_ptr<ManifoldSurfaceMesh>, std::unique_ptr<VertexPositionGeometry>,
           std::unique_ptr<CornerData<Vector2>>>
readParameterizedManifoldSurfaceMesh(std::string filename, std::string type) {
  SimplePolygonMesh soup = loadSoup(filename, type);
  return buildNamed(filename, [&] {
    return makeParameterizedManifoldSurfaceMeshAndGeometry(soup.polygons, soup.vertexCoordinates,
                                                           soup.paramCoordinates);
  });
}

std::tuple<std::unique_ptr<SurfaceMesh>, std::unique_ptr<VertexPositionGeometry>, std::unique_ptr<CornerData<Vector2>>>
readParameterizedSurfaceMesh(std::string filename, std::string type) {
  SimplePolygonMesh soup = loadSoup(filename, type);
  return buildNamed(filename, [&] {
    return makeParameterizedSurfaceMeshAndGeometry(soup.polygons, soup.vertexCoordinates, soup.paramCoordinates);
  });
}

std::tuple<std::unique_ptr<ManifoldSurfaceMesh>, std::unique_ptr<VertexPositionGeometry>>
loadMesh(std::string filename, std::string type) {
  return readManifoldSurfaceMesh(filename, type);
}

void writeSurfaceMesh(SurfaceMesh& mesh, EmbeddedGeometryInterface& geometry, std::string filename,
                      std::string type) {
  SimplePolygonMesh soup = toSoup(mesh, geometry, nullptr);
  soup.writeMesh(filename, type);
}

void writeSurfaceMesh(SurfaceMesh& mesh, EmbeddedGeometryInterface& geometry, CornerData<Vector2>& texCoords,
                      std::string filename, std::string type) {
  SimplePolygonMesh soup = toSoup(mesh, geometry, &texCoords);
  soup.writeMesh(filename, type);
}

void writeSurfaceMesh(SurfaceMesh& mesh, EmbeddedGeometryInterface& geometry, std::ostream& out, std::string type) {
  SimplePolygonMesh soup = toSoup(mesh, geometry, nullptr);
  soup.writeMesh(out, type);
}

void writeSurfaceMesh(SurfaceMesh& mesh, EmbeddedGeometryInterface& geometry, CornerData<Vector2>& texCoords,
                      std::ostream& out, std::string type) {
  SimplePolygonMesh soup = toSoup(mesh, geometry, &texCoords);
  soup.writeMesh(out, type);
}

CornerData<Vector2> packToParam(SurfaceMesh& mesh, VertexData<double>& vals) {
  CornerData<Vector2> result(mesh);
  for (Corner c : mesh.corners()) result[c] = Vector2{vals[c.vertex()], 0.};
  return result;
}

CornerData<Vector2> packToParam(SurfaceMesh& mesh, VertexData<double>& valsX, VertexData<double>& valsY) {
  CornerData<Vector2> result(mesh);
  for (Corner c : mesh.corners()) result[c] = Vector2{valsX[c.vertex()], valsY[c.vertex()]};
  return result;
}

// ---------------------------------------------------------------- WavefrontOBJ (legacy)

namespace {

// io::writeObj on the mesh's soup, with the texture coordinates as its UVs and the normals per
// corner in the same order (face by face from f.halfedge()).
bool writeLegacyObj(const std::string& filename, EmbeddedGeometryInterface& geometry, CornerData<Vector2>* texcoords,
                    CornerData<Vector3>* normals) {
  std::ofstream file(filename, std::ios::binary);
  if (!file) return false;
  SurfaceMesh& mesh = geometry.mesh;
  SimplePolygonMesh soup = toSoup(mesh, geometry, texcoords);
  std::vector<Vector3> cornerNormals;
  if (normals) {
    cornerNormals.reserve(mesh.nCorners());
    for (Face f : mesh.faces()) {
      for (Halfedge h : f.adjacentHalfedges()) cornerNormals.push_back((*normals)[h.corner()]);
    }
  }
  try {
    io::writeObj(soup, file, cornerNormals);
  } catch (const std::runtime_error&) {
    return false;
  }
  return true;
}

} // namespace

bool WavefrontOBJ::write(std::string filename, EmbeddedGeometryInterface& geometry) {
  return writeLegacyObj(filename, geometry, nullptr, nullptr);
}
bool WavefrontOBJ::write(std::string filename, EmbeddedGeometryInterface& geometry, CornerData<Vector2>& texcoords) {
  return writeLegacyObj(filename, geometry, &texcoords, nullptr);
}
bool WavefrontOBJ::write(std::string filename, EmbeddedGeometryInterface& geometry, CornerData<Vector3>& normals) {
  return writeLegacyObj(filename, geometry, nullptr, &normals);
}
bool WavefrontOBJ::write(std::string filename, EmbeddedGeometryInterface& geometry, CornerData<Vector2>& texcoords,
                         CornerData<Vector3>& normals) {
  return writeLegacyObj(filename, geometry, &texcoords, &normals);
}

// ---------------------------------------------------------------- Polyscope

std::array<std::pair<std::vector<size_t>, size_t>, 5> polyscopePermutations(SurfaceMesh& mesh) {
  std::array<std::pair<std::vector<size_t>, size_t>, 5> result;
  auto& [vertexOrder, vertexCapacity] = result[0];
  vertexCapacity = mesh.nVerticesCapacity();
  for (Vertex v : mesh.vertices()) vertexOrder.push_back(v.getIndex());

  auto& [faceOrder, faceCapacity] = result[1];
  faceCapacity = mesh.nFacesCapacity();
  for (Face f : mesh.faces()) faceOrder.push_back(f.getIndex());

  auto& [edgeOrder, edgeCapacity] = result[2];
  edgeCapacity = mesh.nEdgesCapacity();
  EdgeData<char> seen(mesh, false);
  for (Face f : mesh.faces()) {
    for (Halfedge h : f.adjacentHalfedges()) {
      if (seen[h.edge()]) continue;
      seen[h.edge()] = true;
      edgeOrder.push_back(h.edge().getIndex());
    }
  }

  auto& [halfedgeOrder, halfedgeCapacity] = result[3];
  auto& [cornerOrder, cornerCapacity] = result[4];
  halfedgeCapacity = cornerCapacity = mesh.nHalfedgesCapacity();
  for (Face f : mesh.faces()) {
    for (Halfedge h : f.adjacentHalfedges()) {
      halfedgeOrder.push_back(h.getIndex());
      cornerOrder.push_back(h.corner().getIndex());
    }
  }
  return result;
}

EdgeData<char> polyscopeEdgeOrientations(SurfaceMesh& mesh) {
  EdgeData<char> result(mesh);
  VertexData<size_t> index = mesh.getVertexIndices();
  for (Edge e : mesh.edges()) result[e] = index[e.halfedge().vertex()] < index[e.halfedge().next().vertex()];
  return result;
}

} // namespace surface
} // namespace geometrycentral
