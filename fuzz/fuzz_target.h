#pragma once
// Shared body of the libFuzzer targets: parse the input; on success check the invariants every
// reader promises (indices in range, polygons of degree >= 3, finite positions), that the flat soup
// of readSurfaceMesh agrees and stays in range through cleaning, and, for formats that can hold the
// result exactly, that write -> read gives the same mesh. Any violation traps.

#include "geometrycentral/surface/simple_polygon_mesh.h"

#include "io/mesh_formats.h"

#include <cmath>
#include <cstdint>
#include <sstream>
#include <stdexcept>

namespace meshq_fuzz {

using geometrycentral::surface::SimplePolygonMesh;
namespace io = geometrycentral::surface::io;

inline void require(bool condition) {
  if (!condition) __builtin_trap();
}

inline void checkInvariants(const SimplePolygonMesh& m) {
  require(m.nVertices() > 0);
  for (const auto& p : m.vertexCoordinates) require(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
  for (const auto& face : m.polygons) {
    require(face.size() >= 3);
    for (size_t v : face) require(v < m.nVertices());
  }
  if (m.hasParameterization()) {
    require(m.paramCoordinates.size() == m.nFaces());
    for (size_t f = 0; f < m.nFaces(); f++) require(m.paramCoordinates[f].size() == m.polygons[f].size());
  }
}

inline void checkRoundTrip(const SimplePolygonMesh& m, const std::string& type) {
  std::ostringstream out;
  io::writeMesh(m, out, type);
  std::string text = out.str();
  SimplePolygonMesh back;
  io::readMesh(text.data(), text.size(), type, "<roundtrip>", back);
  require(back.polygons == m.polygons);
  require(back.nVertices() == m.nVertices());
  for (size_t v = 0; v < m.nVertices(); v++) require(back.vertexCoordinates[v] == m.vertexCoordinates[v]);
}

// The readSurfaceMesh path: the flat soup holds the same mesh, and its cleaning keeps indices in
// range (mesh construction is not linked into the fuzzers).
inline void checkFlatPath(const uint8_t* data, size_t size, const std::string& type, const SimplePolygonMesh& m) {
  io::FlatSoup soup;
  io::readMesh(reinterpret_cast<const char*>(data), size, type, "<fuzz>", soup);
  require(soup.nVertices() == m.nVertices() && soup.nFaces() == m.nFaces());
  for (size_t f = 0; f < m.nFaces(); f++) {
    const std::vector<size_t>& face = m.polygons[f];
    require(soup.faceStart[f + 1] - soup.faceStart[f] == face.size());
    for (size_t i = 0; i < face.size(); i++) require(soup.corners[soup.faceStart[f] + i] == face[i]);
  }
  io::stripUnusedVertices(soup);
  if (type == "stl") io::mergeIdenticalVertices(soup);
  for (uint32_t v : soup.corners) require(v < soup.nVertices());
}

// Runs one input through the reader for `type`.
inline int fuzzOne(const uint8_t* data, size_t size, const std::string& type, bool roundTrip) {
  SimplePolygonMesh mesh;
  try {
    io::readMesh(reinterpret_cast<const char*>(data), size, type, "<fuzz>", mesh);
  } catch (const std::runtime_error&) {
    return 0; // rejected with a message: fine
  }
  checkInvariants(mesh);
  checkFlatPath(data, size, type, mesh);
  if (roundTrip) checkRoundTrip(mesh, type);
  return 0;
}

} // namespace meshq_fuzz
