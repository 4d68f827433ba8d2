// SimplePolygonMesh: constructors, cleaning utilities, and file/stream IO entry points.

#include "geometrycentral/surface/simple_polygon_mesh.h"

#include "io/flat_soup.h"
#include "io/mesh_formats.h"
#include "io/text_scanner.h"

#include <algorithm>
#include <deque>
#include <numeric>

namespace geometrycentral {
namespace surface {

SimplePolygonMesh::SimplePolygonMesh() {}

SimplePolygonMesh::SimplePolygonMesh(std::string meshFilename, std::string type) {
  readMeshFromFile(meshFilename, type);
}

SimplePolygonMesh::SimplePolygonMesh(std::istream& in, std::string type) { readMeshFromFile(in, type); }

SimplePolygonMesh::SimplePolygonMesh(const std::vector<std::vector<size_t>>& polygons_,
                                     const std::vector<Vector3>& vertexCoordinates_)
    : polygons(polygons_), vertexCoordinates(vertexCoordinates_) {}

SimplePolygonMesh::SimplePolygonMesh(const std::vector<std::vector<size_t>>& polygons_,
                                     const std::vector<Vector3>& vertexCoordinates_,
                                     const std::vector<std::vector<Vector2>>& paramCoordinates_)
    : polygons(polygons_), vertexCoordinates(vertexCoordinates_), paramCoordinates(paramCoordinates_) {}

// ---------------------------------------------------------------- cleaning

namespace {

// Keeps the faces whose `keep` flag is set (and their UVs).
void keepFaces(SimplePolygonMesh& mesh, const std::vector<char>& keep) {
  size_t next = 0;
  const bool withUVs = mesh.hasParameterization();
  for (size_t f = 0; f < mesh.polygons.size(); f++) {
    if (!keep[f]) continue;
    if (next != f) {
      mesh.polygons[next] = std::move(mesh.polygons[f]);
      if (withUVs) mesh.paramCoordinates[next] = std::move(mesh.paramCoordinates[f]);
    }
    next++;
  }
  mesh.polygons.resize(next);
  if (withUVs) mesh.paramCoordinates.resize(next);
}

bool hasRepeatedVertex(const std::vector<size_t>& face) {
  if (face.size() < 16) {
    for (size_t i = 0; i < face.size(); i++) {
      for (size_t j = i + 1; j < face.size(); j++) {
        if (face[i] == face[j]) return true;
      }
    }
    return false;
  }
  std::vector<size_t> sorted(face);
  std::sort(sorted.begin(), sorted.end());
  return std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end();
}

void checkUVShape(const SimplePolygonMesh& mesh, const char* caller) {
  if (mesh.hasParameterization() && mesh.paramCoordinates.size() != mesh.polygons.size()) {
    throw std::runtime_error(std::string(caller) + ": paramCoordinates has " +
                             io::countOf(mesh.paramCoordinates.size(), "entry", "entries") + " but there " +
                             (mesh.polygons.size() == 1 ? "is " : "are ") +
                             io::countOf(mesh.polygons.size(), "polygon", "polygons"));
  }
}

} // namespace

void SimplePolygonMesh::mergeIdenticalVertices() {
  const size_t nV = vertexCoordinates.size();
  const std::vector<size_t> newIndex = io::mergeEqualPositions(vertexCoordinates);
  for (std::vector<size_t>& face : polygons) {
    for (size_t& v : face) {
      GC_SAFETY_ASSERT(v < nV, "polygon index " + std::to_string(v) + " >= number of vertices " + std::to_string(nV));
      v = newIndex[v];
    }
  }
}

std::vector<size_t> SimplePolygonMesh::stripUnusedVertices() {
  const size_t nV = vertexCoordinates.size();
  std::vector<char> used(nV, false);
  for (const std::vector<size_t>& face : polygons) {
    for (size_t v : face) {
      GC_SAFETY_ASSERT(v < nV, "polygon index " + std::to_string(v) + " >= number of vertices " + std::to_string(nV));
      used[v] = true;
    }
  }
  std::vector<size_t> newIndex = io::compactUsedVertices(vertexCoordinates, used);
  for (std::vector<size_t>& face : polygons) {
    for (size_t& v : face) v = newIndex[v];
  }
  return newIndex;
}

void SimplePolygonMesh::stripFacesWithDuplicateVertices() {
  checkUVShape(*this, "stripFacesWithDuplicateVertices");
  std::vector<char> keep(polygons.size());
  for (size_t f = 0; f < polygons.size(); f++) keep[f] = !hasRepeatedVertex(polygons[f]);
  keepFaces(*this, keep);
}

void SimplePolygonMesh::stripInvalidFaces() {
  checkUVShape(*this, "stripInvalidFaces");
  const size_t nV = vertexCoordinates.size();
  std::vector<char> keep(polygons.size());
  for (size_t f = 0; f < polygons.size(); f++) {
    const std::vector<size_t>& face = polygons[f];
    bool inRange = std::all_of(face.begin(), face.end(), [&](size_t v) { return v < nV; });
    keep[f] = face.size() >= 3 && inRange && !hasRepeatedVertex(face);
  }
  keepFaces(*this, keep);
}

void SimplePolygonMesh::stripDuplicateFaces() {
  checkUVShape(*this, "stripDuplicateFaces");
  std::vector<std::vector<size_t>> sortedSets(polygons.size());
  for (size_t f = 0; f < polygons.size(); f++) {
    sortedSets[f] = polygons[f];
    std::sort(sortedSets[f].begin(), sortedSets[f].end());
  }
  // Stable sort by vertex set keeps file order within a set, so the first occurrence comes first.
  std::vector<size_t> order(polygons.size());
  std::iota(order.begin(), order.end(), size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return sortedSets[a] < sortedSets[b]; });

  std::vector<std::vector<size_t>> newPolygons;
  std::vector<std::vector<Vector2>> newParams;
  for (size_t i = 0; i < order.size(); i++) {
    if (i > 0 && sortedSets[order[i]] == sortedSets[order[i - 1]]) continue;
    newPolygons.push_back(std::move(polygons[order[i]]));
    if (hasParameterization()) newParams.push_back(std::move(paramCoordinates[order[i]]));
  }
  polygons = std::move(newPolygons);
  paramCoordinates = std::move(newParams);
}

void SimplePolygonMesh::triangulate() {
  checkUVShape(*this, "triangulate");
  const bool withUVs = hasParameterization();
  std::vector<std::vector<size_t>> triangles;
  std::vector<std::vector<Vector2>> triangleUVs;
  for (size_t f = 0; f < polygons.size(); f++) {
    const std::vector<size_t>& poly = polygons[f];
    if (poly.size() < 3) {
      throw std::runtime_error("triangulate: polygon " + std::to_string(f) + " has degree " +
                               std::to_string(poly.size()) + " < 3");
    }
    for (size_t i = 2; i < poly.size(); i++) {
      triangles.push_back({poly[0], poly[i - 1], poly[i]});
      if (withUVs) {
        const std::vector<Vector2>& uv = paramCoordinates[f];
        triangleUVs.push_back({uv[0], uv[i - 1], uv[i]});
      }
    }
  }
  polygons = std::move(triangles);
  paramCoordinates = std::move(triangleUVs);
}

namespace {

// A face side (directed edge face[j] -> face[j+1]) keyed by its undirected vertex pair.
struct FaceSide {
  size_t lo, hi; // sorted endpoint indices
  size_t face;
  bool forward; // true if the side runs lo -> hi
};

// For every face, its neighbours across sides shared by exactly two faces, with whether crossing
// that side needs a flip relative to the face (true when both traverse it the same way).
std::vector<std::vector<std::pair<size_t, bool>>> manifoldNeighbours(const std::vector<std::vector<size_t>>& polygons) {
  std::vector<FaceSide> sides;
  for (size_t f = 0; f < polygons.size(); f++) {
    const std::vector<size_t>& face = polygons[f];
    for (size_t j = 0; j < face.size(); j++) {
      size_t a = face[j], b = face[(j + 1) % face.size()];
      sides.push_back(FaceSide{std::min(a, b), std::max(a, b), f, a < b});
    }
  }
  std::sort(sides.begin(), sides.end(), [](const FaceSide& s, const FaceSide& t) {
    if (s.lo != t.lo) return s.lo < t.lo;
    if (s.hi != t.hi) return s.hi < t.hi;
    return s.face < t.face;
  });
  std::vector<std::vector<std::pair<size_t, bool>>> neighbours(polygons.size());
  for (size_t i = 0; i < sides.size();) {
    size_t j = i;
    while (j < sides.size() && sides[j].lo == sides[i].lo && sides[j].hi == sides[i].hi) j++;
    if (j - i == 2 && sides[i].face != sides[i + 1].face) {
      bool sameWay = sides[i].forward == sides[i + 1].forward;
      neighbours[sides[i].face].push_back({sides[i + 1].face, sameWay});
      neighbours[sides[i + 1].face].push_back({sides[i].face, sameWay});
    }
    i = j;
  }
  return neighbours;
}

// Six times the signed volume enclosed by the faces (fan-triangulated), about their centroid.
double signedVolume(const SimplePolygonMesh& mesh, const std::vector<size_t>& faces) {
  Vector3 centroid{0., 0., 0.};
  size_t count = 0;
  for (size_t f : faces) {
    for (size_t v : mesh.polygons[f]) {
      centroid += mesh.vertexCoordinates[v];
      count++;
    }
  }
  if (count > 0) centroid /= double(count);
  double volume = 0.;
  for (size_t f : faces) {
    const std::vector<size_t>& face = mesh.polygons[f];
    Vector3 a = mesh.vertexCoordinates[face[0]] - centroid;
    for (size_t i = 2; i < face.size(); i++) {
      Vector3 b = mesh.vertexCoordinates[face[i - 1]] - centroid;
      Vector3 c = mesh.vertexCoordinates[face[i]] - centroid;
      volume += dot(a, cross(b, c));
    }
  }
  return volume;
}

void flipFace(SimplePolygonMesh& mesh, size_t f) {
  std::reverse(mesh.polygons[f].begin(), mesh.polygons[f].end());
  if (mesh.hasParameterization()) std::reverse(mesh.paramCoordinates[f].begin(), mesh.paramCoordinates[f].end());
}

} // namespace

void SimplePolygonMesh::consistentlyOrientFaces(bool outwardOrient) {
  checkUVShape(*this, "consistentlyOrientFaces");
  const size_t nV = vertexCoordinates.size();
  for (const std::vector<size_t>& face : polygons) {
    for (size_t v : face) {
      GC_SAFETY_ASSERT(v < nV, "polygon index " + std::to_string(v) + " >= number of vertices " + std::to_string(nV));
    }
  }
  const auto neighbours = manifoldNeighbours(polygons);
  std::vector<char> visited(polygons.size(), false);
  for (size_t start = 0; start < polygons.size(); start++) {
    if (visited[start]) continue;
    // Grow one patch breadth-first; each queued face carries whether it must be flipped.
    std::vector<size_t> patch;
    std::deque<std::pair<size_t, bool>> queue{{start, false}};
    visited[start] = true;
    while (!queue.empty()) {
      auto [f, flip] = queue.front();
      queue.pop_front();
      patch.push_back(f);
      if (flip) flipFace(*this, f);
      for (const auto& [g, sameWay] : neighbours[f]) {
        if (visited[g]) continue;
        visited[g] = true;
        // g must be flipped iff, after f's own flip, both still run the shared side the same way.
        queue.push_back({g, sameWay != flip});
      }
    }
    if (outwardOrient && signedVolume(*this, patch) < 0) {
      for (size_t f : patch) flipFace(*this, f);
    }
  }
}

void SimplePolygonMesh::clear() {
  polygons.clear();
  vertexCoordinates.clear();
  paramCoordinates.clear();
}

// ---------------------------------------------------------------- IO

void SimplePolygonMesh::readMeshFromFile(std::istream& in, std::string type) {
  io::checkMeshType(type, "<stream>");
  io::FileBuffer buffer = io::readWholeStream(in, type);
  io::parseFileBuffer(buffer, type, "<stream>", *this);
}

void SimplePolygonMesh::readMeshFromFile(std::string filename, std::string type) {
  std::string detected;
  readMeshFromFile(filename, type, detected);
}

void SimplePolygonMesh::readMeshFromFile(std::string filename, std::string type, std::string& detectedType) {
  if (type.empty()) {
    type = io::detectMeshType(filename);
  } else {
    io::checkMeshType(type, filename);
  }
  detectedType = type;
  io::FileBuffer buffer = io::readWholeFile(filename, type);
  io::parseFileBuffer(buffer, type, filename, *this);
}

void SimplePolygonMesh::writeMesh(std::ostream& out, std::string type) { io::writeMesh(*this, out, type); }

void SimplePolygonMesh::writeMesh(std::string filename, std::string type) {
  if (type.empty()) {
    type = io::detectMeshType(filename);
  } else {
    io::checkMeshType(type, filename);
  }
  std::ofstream out(filename, std::ios::binary);
  if (!out) throw std::runtime_error(filename + ": cannot open the file for writing");
  try {
    io::writeMesh(*this, out, type);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(filename + ": " + e.what());
  }
}

std::unique_ptr<SimplePolygonMesh> unionMeshes(const std::vector<SimplePolygonMesh>& meshes) {
  bool keepUVs = !meshes.empty();
  for (const SimplePolygonMesh& mesh : meshes) keepUVs = keepUVs && mesh.hasParameterization();
  std::unique_ptr<SimplePolygonMesh> result(new SimplePolygonMesh());
  for (const SimplePolygonMesh& mesh : meshes) {
    const size_t offset = result->vertexCoordinates.size();
    result->vertexCoordinates.insert(result->vertexCoordinates.end(), mesh.vertexCoordinates.begin(),
                                     mesh.vertexCoordinates.end());
    for (std::vector<size_t> face : mesh.polygons) {
      for (size_t& v : face) v += offset;
      result->polygons.push_back(std::move(face));
    }
    if (keepUVs) {
      result->paramCoordinates.insert(result->paramCoordinates.end(), mesh.paramCoordinates.begin(),
                                      mesh.paramCoordinates.end());
    }
  }
  return result;
}

} // namespace surface
} // namespace geometrycentral
