// RichSurfaceMeshData (geometrycentral/surface/rich_surface_mesh_data.h). PLY parsing
// and writing are io::readPlyData / io::writePlyData (ply_format.cpp); this file maps mesh
// elements onto PLY elements and rebuilds meshes from their stored connectivity.
//
// Connectivity encoding (geometry-central's): the raw arrays heNext, heVertex, heFace (per
// halfedge slot), vHalfedge, fHalfedge (faces, then boundary-loop slots) and, on general meshes,
// heSibling, heEdge, heOrient and eHalfedge, each as uint with INVALID_IND as 4294967295.
// Reading rebuilds the mesh through the public constructors — a ManifoldSurfaceMesh from its
// faces (walked from f.halfedge() along next()) and their gluing (twin = h ^ 1), so Δ-complexes
// keep their multiple edges; a SurfaceMesh from its faces — and then requires every stored array
// to equal the rebuilt one. Construction numbers elements deterministically (faces in order,
// sides from f.halfedge()), so every compressed mesh comes back identical; anything else is
// reported instead of being silently renumbered.

#include "geometrycentral/surface/rich_surface_mesh_data.h"

#include "io/mesh_formats.h"
#include "io/text_scanner.h"

#include <algorithm>
#include <fstream>
#include <limits>

namespace geometrycentral {
namespace surface {

// ---------------------------------------------------------------- RichSurfaceMeshData: files

RichSurfaceMeshData::RichSurfaceMeshData(SurfaceMesh& mesh_, std::string filename)
    : plyData(filename), mesh(&mesh_) {}

RichSurfaceMeshData::RichSurfaceMeshData(SurfaceMesh& mesh_, std::istream& in) : plyData(in), mesh(&mesh_) {}

RichSurfaceMeshData::RichSurfaceMeshData(SurfaceMesh& mesh_) : mesh(&mesh_) {}

RichSurfaceMeshData::RichSurfaceMeshData(PlyData data, const std::string& source) : plyData(std::move(data)) {
  loadMeshFromFile(source);
}

namespace {

template <typename MeshT>
std::tuple<std::unique_ptr<MeshT>, std::unique_ptr<RichSurfaceMeshData>>
handOut(std::unique_ptr<SurfaceMesh> mesh, std::unique_ptr<RichSurfaceMeshData> data, const std::string& source) {
  if constexpr (std::is_same<MeshT, ManifoldSurfaceMesh>::value) {
    if (!mesh->usesImplicitTwin()) {
      throw std::runtime_error(source + ": cannot read a ManifoldSurfaceMesh: the file stores a general SurfaceMesh "
                                        "(its halfedges have gc_internal_heSiblingArr); use readMeshAndData");
    }
    std::unique_ptr<ManifoldSurfaceMesh> manifold(static_cast<ManifoldSurfaceMesh*>(mesh.release()));
    return std::make_tuple(std::move(manifold), std::move(data));
  } else {
    return std::make_tuple(std::move(mesh), std::move(data));
  }
}

} // namespace

std::tuple<std::unique_ptr<SurfaceMesh>, std::unique_ptr<RichSurfaceMeshData>>
RichSurfaceMeshData::readMeshAndData(std::string filename) {
  std::unique_ptr<RichSurfaceMeshData> data(new RichSurfaceMeshData(PlyData(filename), filename));
  std::unique_ptr<SurfaceMesh> mesh = std::move(data->ownedMesh);
  return handOut<SurfaceMesh>(std::move(mesh), std::move(data), filename);
}

std::tuple<std::unique_ptr<SurfaceMesh>, std::unique_ptr<RichSurfaceMeshData>>
RichSurfaceMeshData::readMeshAndData(std::istream& in) {
  std::unique_ptr<RichSurfaceMeshData> data(new RichSurfaceMeshData(PlyData(in), "<stream>"));
  std::unique_ptr<SurfaceMesh> mesh = std::move(data->ownedMesh);
  return handOut<SurfaceMesh>(std::move(mesh), std::move(data), "<stream>");
}

std::tuple<std::unique_ptr<ManifoldSurfaceMesh>, std::unique_ptr<RichSurfaceMeshData>>
RichSurfaceMeshData::readManifoldMeshAndData(std::string filename) {
  std::unique_ptr<RichSurfaceMeshData> data(new RichSurfaceMeshData(PlyData(filename), filename));
  std::unique_ptr<SurfaceMesh> mesh = std::move(data->ownedMesh);
  return handOut<ManifoldSurfaceMesh>(std::move(mesh), std::move(data), filename);
}

std::tuple<std::unique_ptr<ManifoldSurfaceMesh>, std::unique_ptr<RichSurfaceMeshData>>
RichSurfaceMeshData::readManifoldMeshAndData(std::istream& in) {
  std::unique_ptr<RichSurfaceMeshData> data(new RichSurfaceMeshData(PlyData(in), "<stream>"));
  std::unique_ptr<SurfaceMesh> mesh = std::move(data->ownedMesh);
  return handOut<ManifoldSurfaceMesh>(std::move(mesh), std::move(data), "<stream>");
}

void RichSurfaceMeshData::write(std::string filename) { plyData.write(filename, outputFormat); }
void RichSurfaceMeshData::write(std::ostream& out) { plyData.write(out, outputFormat); }

// ---------------------------------------------------------------- elements

PlyElement& RichSurfaceMeshData::elementForWrite(const char* name, size_t count) {
  if (!plyData.hasElement(name)) return plyData.addElement(name, count);
  PlyElement& e = plyData.getElement(name);
  if (e.count != count) {
    throw std::runtime_error(std::string("RichSurfaceMeshData: the file's element '") + name + "' has " +
                             io::countOf(e.count, "record", "records") + ", the mesh " + std::to_string(count));
  }
  return e;
}

const PlyElement& RichSurfaceMeshData::elementForRead(const char* name, const char* kind,
                                                      const std::string& propertyName, size_t count) const {
  const std::string what = std::string("RichSurfaceMeshData: no property '") + propertyName + "' on the " + kind;
  if (!plyData.hasElement(name)) {
    throw std::runtime_error(what + ": the file has no element '" + name + "' (its elements: " +
                             io::joinNames(plyData.getElementNames()) + ")");
  }
  const PlyElement& e = plyData.getElement(name);
  if (!e.hasProperty(propertyName)) {
    throw std::runtime_error(what + ": element '" + name + "' has properties " + io::joinNames(e.getPropertyNames()));
  }
  if (e.count != count) {
    throw std::runtime_error(std::string("RichSurfaceMeshData: property '") + propertyName + "' on the " + kind +
                             ": element '" + name + "' has " + io::countOf(e.count, "record", "records") +
                             " but the mesh has " + std::to_string(count) + " " + kind);
  }
  return e;
}

// ---------------------------------------------------------------- connectivity

namespace {

const char* const kVertexElement = "gc_internal_vertex";
const char* const kHalfedgeElement = "gc_internal_halfedge";
const char* const kEdgeElement = "gc_internal_edge";
const char* const kFaceElement = "gc_internal_face";
const char* const kBoundaryLoopElement = "gc_internal_bl";
constexpr uint32_t kInvalid32 = std::numeric_limits<uint32_t>::max();

// A raw index array as uint32 (INVALID_IND -> 4294967295); indices that do not fit throw.
std::vector<uint32_t> toIndex32(const size_t* begin, size_t count) {
  std::vector<uint32_t> out(count);
  for (size_t i = 0; i < count; i++) {
    if (begin[i] == INVALID_IND) {
      out[i] = kInvalid32;
    } else if (begin[i] >= kInvalid32) {
      throw std::runtime_error("RichSurfaceMeshData::addMeshConnectivity: the mesh is too large for PLY's 32-bit "
                               "indices");
    } else {
      out[i] = uint32_t(begin[i]);
    }
  }
  return out;
}

} // namespace

void RichSurfaceMeshData::addMeshConnectivity() {
  // The raw arrays are written as they are, so dead slots would be written too: meshq writes the
  // connectivity of compressed meshes (properties are written in iteration order either way).
  if (!mesh->isCompressed()) {
    throw std::logic_error("RichSurfaceMeshData::addMeshConnectivity: the mesh has dead elements; call mesh.compress() "
                           "first");
  }
  const size_t nH = mesh->halfedgeIndexSize(), nV = mesh->vertexIndexSize(), nF = mesh->faceIndexSize();
  const size_t nE = mesh->edgeIndexSize(), nBL = mesh->boundaryLoopIndexSize();

  // Plain face list, so that any PLY reader sees the mesh.
  std::vector<std::vector<size_t>> faces = mesh->getFaceVertexList();
  std::vector<std::vector<uint32_t>> faces32(faces.size());
  for (size_t f = 0; f < faces.size(); f++) faces32[f] = toIndex32(faces[f].data(), faces[f].size());
  elementForWrite("face", mesh->nFaces()).addListProperty<uint32_t>("vertex_indices", faces32);

  // Elements and properties in geometry-central's order, so both write the same bytes.
  // (All are created before any is referenced: adding an element moves the others.)
  elementForWrite(kVertexElement, nV);
  elementForWrite(kHalfedgeElement, nH);
  elementForWrite(kEdgeElement, nE);
  elementForWrite(kFaceElement, nF);
  elementForWrite(kBoundaryLoopElement, nBL);
  PlyElement& vertices = plyData.getElement(kVertexElement);
  PlyElement& he = plyData.getElement(kHalfedgeElement);
  PlyElement& edges = plyData.getElement(kEdgeElement);
  PlyElement& faceSlots = plyData.getElement(kFaceElement);
  PlyElement& loops = plyData.getElement(kBoundaryLoopElement);
  he.addProperty("gc_internal_heNextArr", toIndex32(mesh->rawHalfedgeNext().data(), nH));
  he.addProperty("gc_internal_heFaceArr", toIndex32(mesh->rawHalfedgeFace().data(), nH));
  he.addProperty("gc_internal_heVertexArr", toIndex32(mesh->rawHalfedgeVertex().data(), nH));
  if (!mesh->usesImplicitTwin()) {
    he.addProperty("gc_internal_heSiblingArr", toIndex32(mesh->rawHalfedgeSibling().data(), nH));
    he.addProperty("gc_internal_heEdgeArr", toIndex32(mesh->rawHalfedgeEdge().data(), nH));
    std::vector<char> orientation(nH);
    for (size_t h = 0; h < nH; h++) orientation[h] = char(mesh->halfedge(h).orientation());
    he.addProperty("gc_internal_heOrientArr", orientation);
  }
  vertices.addProperty("gc_internal_vHalfedgeArr", toIndex32(mesh->rawVertexHalfedge().data(), nV));
  if (!mesh->usesImplicitTwin()) {
    edges.addProperty("gc_internal_eHalfedgeArr", toIndex32(mesh->rawEdgeHalfedge().data(), nE));
  }
  const std::vector<size_t>& fHalfedge = mesh->rawFaceHalfedge();
  faceSlots.addProperty("gc_internal_fHalfedgeArr", toIndex32(fHalfedge.data(), nF));
  loops.addProperty("gc_internal_blHalfedgeArr", toIndex32(fHalfedge.data() + fHalfedge.size() - nBL, nBL));
}

namespace {

// The stored connectivity of a file, read and checked entry by entry.
struct StoredConnectivity {
  const std::string& source;
  const PlyData& ply;

  [[noreturn]] void fail(const std::string& what) const { throw std::runtime_error(source + ": " + what); }

  // A uint array (uint8/16 accepted too), 4294967295 -> INVALID_IND; each entry must be INVALID_IND
  // or below `bound` (SIZE_MAX: no bound).
  std::vector<size_t> indices(const char* element, const char* property, size_t bound) const {
    std::vector<uint32_t> raw;
    try {
      if (!ply.hasElement(element)) fail(std::string("the mesh connectivity has no element '") + element + "'");
      raw = ply.getElement(element).getProperty<uint32_t>(property);
    } catch (const std::runtime_error& e) {
      fail(std::string("cannot read the mesh connectivity: ") + e.what());
    }
    std::vector<size_t> out(raw.size());
    for (size_t i = 0; i < raw.size(); i++) {
      out[i] = raw[i] == kInvalid32 ? INVALID_IND : size_t(raw[i]);
      if (out[i] != INVALID_IND && out[i] >= bound) {
        fail(std::string(property) + "[" + std::to_string(i) + "] = " + std::to_string(out[i]) +
             " is out of range (" + std::to_string(bound) + " slots)");
      }
      if (out[i] == INVALID_IND) {
        fail(std::string(property) + "[" + std::to_string(i) + "] marks a deleted element: meshq reads compressed "
                                                               "meshes only (compress the mesh before writing it)");
      }
    }
    return out;
  }

  // Requires the stored array to equal the rebuilt mesh's.
  void expectEqual(const char* property, const std::vector<size_t>& stored, const size_t* rebuilt,
                   size_t rebuiltSize) const {
    if (stored.size() != rebuiltSize) {
      fail(std::string(property) + " has " + io::countOf(stored.size(), "entry", "entries") +
           ", the mesh rebuilt from the stored faces " + std::to_string(rebuiltSize));
    }
    for (size_t i = 0; i < stored.size(); i++) {
      if (stored[i] != rebuilt[i]) {
        fail(std::string(property) + "[" + std::to_string(i) + "] is " + std::to_string(stored[i]) +
             " in the file but " + std::to_string(rebuilt[i]) +
             " in the mesh rebuilt from the stored faces (meshq reads meshes numbered as a freshly built mesh "
             "is; this file's numbering differs)");
      }
    }
  }
};

} // namespace

void RichSurfaceMeshData::loadMeshFromFile(const std::string& source) {
  StoredConnectivity stored{source, plyData};
  if (!plyData.hasElement(kHalfedgeElement)) {
    stored.fail("the file holds no mesh connectivity (no element gc_internal_halfedge); write it with "
                "addMeshConnectivity()");
  }
  const size_t nH = plyData.getElement(kHalfedgeElement).count;
  const size_t nV = plyData.hasElement(kVertexElement) ? plyData.getElement(kVertexElement).count : 0;
  const size_t nF = plyData.hasElement(kFaceElement) ? plyData.getElement(kFaceElement).count : 0;
  const size_t nBL = plyData.hasElement(kBoundaryLoopElement) ? plyData.getElement(kBoundaryLoopElement).count : 0;
  const size_t nSlots = nF + nBL; // face slots: faces, then boundary loops

  const std::vector<size_t> heNext = stored.indices(kHalfedgeElement, "gc_internal_heNextArr", nH);
  const std::vector<size_t> heVertex = stored.indices(kHalfedgeElement, "gc_internal_heVertexArr", nV);
  const std::vector<size_t> heFace = stored.indices(kHalfedgeElement, "gc_internal_heFaceArr", nSlots);
  const std::vector<size_t> vHalfedge = stored.indices(kVertexElement, "gc_internal_vHalfedgeArr", nH);
  const std::vector<size_t> fHalfedge = stored.indices(kFaceElement, "gc_internal_fHalfedgeArr", nH);
  const std::vector<size_t> blHalfedge = stored.indices(kBoundaryLoopElement, "gc_internal_blHalfedgeArr", nH);
  const bool implicitTwin = !plyData.getElement(kHalfedgeElement).hasProperty("gc_internal_heSiblingArr");
  if (implicitTwin && nH % 2 != 0) stored.fail("an implicit-twin mesh with an odd number of halfedges");

  // Faces: walk next() from f.halfedge(); every halfedge met must belong to f and be met once.
  std::vector<std::vector<size_t>> polygons(nF);
  std::vector<size_t> sideFace(nH, INVALID_IND), sideIndex(nH, INVALID_IND);
  for (size_t f = 0; f < nF; f++) {
    size_t h = fHalfedge[f];
    do {
      if (heFace[h] != f || sideFace[h] != INVALID_IND) {
        stored.fail("the next() cycle of face " + std::to_string(f) + " reaches halfedge " + std::to_string(h) +
                    (heFace[h] != f ? ", whose face is " + std::to_string(heFace[h])
                                    : ", which is already in a face"));
      }
      sideFace[h] = f;
      sideIndex[h] = polygons[f].size();
      polygons[f].push_back(heVertex[h]);
      h = heNext[h];
    } while (h != fHalfedge[f]);
  }

  std::unique_ptr<SurfaceMesh> rebuilt;
  try {
    if (implicitTwin) {
      // Side s of face f is glued to the face side holding its twin h ^ 1 (none: boundary).
      std::vector<std::vector<std::tuple<size_t, size_t>>> twins(nF);
      for (size_t f = 0; f < nF; f++) twins[f].resize(polygons[f].size(), {INVALID_IND, INVALID_IND});
      for (size_t h = 0; h < nH; h++) {
        if (sideFace[h] == INVALID_IND) continue;
        twins[sideFace[h]][sideIndex[h]] = {sideFace[h ^ 1], sideIndex[h ^ 1]};
      }
      rebuilt.reset(new ManifoldSurfaceMesh(polygons, twins));
    } else {
      rebuilt.reset(new SurfaceMesh(polygons));
    }
  } catch (const std::runtime_error& e) {
    stored.fail(std::string("the stored connectivity is not a valid mesh: ") + e.what());
  }
  if (rebuilt->nVertices() != nV) {
    stored.fail("the stored faces use " + io::countOf(rebuilt->nVertices(), "vertex", "vertices") + ", the file has " +
                std::to_string(nV) + " (meshq meshes have no isolated vertices)");
  }

  SurfaceMesh& m = *rebuilt;
  stored.expectEqual("gc_internal_heNextArr", heNext, m.rawHalfedgeNext().data(), m.rawHalfedgeNext().size());
  stored.expectEqual("gc_internal_heVertexArr", heVertex, m.rawHalfedgeVertex().data(), m.rawHalfedgeVertex().size());
  stored.expectEqual("gc_internal_heFaceArr", heFace, m.rawHalfedgeFace().data(), m.rawHalfedgeFace().size());
  stored.expectEqual("gc_internal_vHalfedgeArr", vHalfedge, m.rawVertexHalfedge().data(),
                     m.rawVertexHalfedge().size());
  const std::vector<size_t>& rawF = m.rawFaceHalfedge();
  stored.expectEqual("gc_internal_fHalfedgeArr", fHalfedge, rawF.data(), m.faceIndexSize());
  stored.expectEqual("gc_internal_blHalfedgeArr", blHalfedge, rawF.data() + rawF.size() - m.boundaryLoopIndexSize(),
                     m.boundaryLoopIndexSize());
  if (!implicitTwin) {
    const size_t nE = plyData.hasElement(kEdgeElement) ? plyData.getElement(kEdgeElement).count : 0;
    stored.expectEqual("gc_internal_heSiblingArr", stored.indices(kHalfedgeElement, "gc_internal_heSiblingArr", nH),
                       m.rawHalfedgeSibling().data(), m.rawHalfedgeSibling().size());
    stored.expectEqual("gc_internal_heEdgeArr", stored.indices(kHalfedgeElement, "gc_internal_heEdgeArr", nE),
                       m.rawHalfedgeEdge().data(), m.rawHalfedgeEdge().size());
    stored.expectEqual("gc_internal_eHalfedgeArr", stored.indices(kEdgeElement, "gc_internal_eHalfedgeArr", nH),
                       m.rawEdgeHalfedge().data(), m.edgeIndexSize());
    std::vector<char> orientation;
    try {
      orientation = plyData.getElement(kHalfedgeElement).getProperty<char>("gc_internal_heOrientArr");
    } catch (const std::runtime_error& e) {
      stored.fail(std::string("cannot read the mesh connectivity: ") + e.what());
    }
    std::vector<size_t> storedOrientation(orientation.begin(), orientation.end());
    std::vector<size_t> rebuiltOrientation(m.halfedgeIndexSize());
    for (size_t h = 0; h < rebuiltOrientation.size(); h++) rebuiltOrientation[h] = m.halfedge(h).orientation();
    stored.expectEqual("gc_internal_heOrientArr", storedOrientation, rebuiltOrientation.data(),
                       rebuiltOrientation.size());
  }
  mesh = rebuilt.get();
  ownedMesh = std::move(rebuilt);
}

// ---------------------------------------------------------------- geometry and colours

void RichSurfaceMeshData::addGeometry(EmbeddedGeometryInterface& geometry) {
  geometry.requireVertexPositions();
  VertexData<double> x(*mesh), y(*mesh), z(*mesh);
  for (Vertex v : mesh->vertices()) {
    const Vector3 p = geometry.vertexPositions[v];
    x[v] = p.x;
    y[v] = p.y;
    z[v] = p.z;
  }
  geometry.unrequireVertexPositions();
  addVertexProperty("x", x);
  addVertexProperty("y", y);
  addVertexProperty("z", z);
}

std::unique_ptr<VertexPositionGeometry> RichSurfaceMeshData::getGeometry() {
  VertexData<double> x = getVertexProperty<double>("x");
  VertexData<double> y = getVertexProperty<double>("y");
  VertexData<double> z = getVertexProperty<double>("z");
  VertexData<Vector3> positions(*mesh);
  for (Vertex v : mesh->vertices()) positions[v] = Vector3{x[v], y[v], z[v]};
  return std::unique_ptr<VertexPositionGeometry>(new VertexPositionGeometry(*mesh, positions));
}

void RichSurfaceMeshData::addIntrinsicGeometry(IntrinsicGeometryInterface& geometry) {
  geometry.requireEdgeLengths();
  EdgeData<double> lengths = geometry.edgeLengths;
  geometry.unrequireEdgeLengths();
  addEdgeProperty("intrinsic_edge_lengths", lengths);
}

std::unique_ptr<EdgeLengthGeometry> RichSurfaceMeshData::getIntrinsicGeometry() {
  EdgeData<double> lengths = getEdgeProperty<double>("intrinsic_edge_lengths");
  return std::unique_ptr<EdgeLengthGeometry>(new EdgeLengthGeometry(*mesh, lengths));
}

VertexData<Vector3> RichSurfaceMeshData::getVertexColors() {
  const char* const channels[3] = {"red", "green", "blue"};
  bool asUChar = plyData.hasElement("vertex"), asReal = asUChar;
  if (asUChar) {
    const PlyElement& e = plyData.getElement("vertex");
    for (const char* c : channels) {
      const bool present = e.hasProperty(c) && !e.getPropertyRecord(c).isList;
      asUChar = asUChar && present && e.getPropertyRecord(c).type == PlyScalarType::UInt8;
      asReal = asReal && present && plyTypeReadsAs(e.getPropertyRecord(c).type, PlyScalarType::Float64);
    }
  }
  if (!asUChar && !asReal) {
    throw std::runtime_error("RichSurfaceMeshData: no vertex colors: they need vertex properties red, green and blue, "
                             "all uchar (0-255) or all float / double");
  }
  VertexData<Vector3> color(*mesh);
  for (int k = 0; k < 3; k++) {
    if (asUChar) {
      VertexData<unsigned char> channel = getVertexProperty<unsigned char>(channels[k]);
      for (Vertex v : mesh->vertices()) color[v][k] = channel[v] / 255.;
    } else {
      VertexData<double> channel = getVertexProperty<double>(channels[k]);
      for (Vertex v : mesh->vertices()) color[v][k] = channel[v];
    }
  }
  return color;
}

} // namespace surface
} // namespace geometrycentral
