// The flat soup: conversion to SimplePolygonMesh and the vertex cleaning both share.

#include "io/flat_soup.h"

#include "io/text_scanner.h"
#include "mesh/fresh_arrays.h"
#include "utilities/parallel_for.h"

#include <algorithm>
#include <numeric>

namespace geometrycentral {
namespace surface {
namespace io {

void checkFlatVertexCount(size_t nVertices, const std::string& source) {
  if (nVertices > kMaxFlatVertices) {
    throwFileError(source, "the file has " + std::to_string(nVertices) + " vertices; meshq reads at most " +
                               std::to_string(kMaxFlatVertices) + " (32-bit vertex indices)");
  }
}

void toSimplePolygonMesh(FlatSoup&& soup, SimplePolygonMesh& out) {
  const size_t nF = soup.nFaces();
  const bool withUVs = !soup.cornerUVs.empty();
  out.clear();
  out.vertexCoordinates = std::move(soup.positions);
  fillFresh(out.polygons, nF);
  if (withUVs) fillFresh(out.paramCoordinates, nF);
  // One allocation per face, made by the thread that fills it (each face is written once).
  MESHQ_PARALLEL_FOR(nF)
  for (size_t f = 0; f < nF; f++) {
    const size_t first = soup.faceStart[f], last = soup.faceStart[f + 1];
    out.polygons[f].assign(soup.corners.begin() + first, soup.corners.begin() + last);
    if (withUVs) out.paramCoordinates[f].assign(soup.cornerUVs.begin() + first, soup.cornerUVs.begin() + last);
  }
  soup.clear();
}

std::vector<size_t> compactUsedVertices(std::vector<Vector3>& positions, const std::vector<char>& used) {
  std::vector<size_t> newIndex(positions.size(), INVALID_IND);
  size_t next = 0;
  for (size_t v = 0; v < positions.size(); v++) {
    if (!used[v]) continue;
    newIndex[v] = next;
    positions[next++] = positions[v];
  }
  positions.resize(next);
  return newIndex;
}

namespace {

// Lexicographic order on positions, for grouping identical ones.
bool positionLess(const Vector3& a, const Vector3& b) {
  if (a.x != b.x) return a.x < b.x;
  if (a.y != b.y) return a.y < b.y;
  return a.z < b.z;
}

// Replaces every corner c by newIndex[c].
void renumberCorners(FlatSoup& soup, const std::vector<size_t>& newIndex) {
  const size_t nC = soup.corners.size();
  uint32_t* corners = soup.corners.data();
  MESHQ_PARALLEL_FOR(nC)
  for (size_t c = 0; c < nC; c++) corners[c] = uint32_t(newIndex[corners[c]]);
}

} // namespace

std::vector<size_t> mergeEqualPositions(std::vector<Vector3>& positions) {
  // Sort the ids of vertices by position (ties by id), so each run of equal positions starts at its
  // first occurrence; then number the distinct positions in order of first occurrence.
  const size_t nV = positions.size();
  std::vector<size_t> representative(nV); // first occurrence of each vertex's position
  std::iota(representative.begin(), representative.end(), size_t(0));
  std::vector<size_t> order;
  order.reserve(nV);
  for (size_t v = 0; v < nV; v++) {
    const Vector3& p = positions[v];
    if (!std::isnan(p.x) && !std::isnan(p.y) && !std::isnan(p.z)) order.push_back(v);
  }
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    if (positionLess(positions[a], positions[b])) return true;
    if (positionLess(positions[b], positions[a])) return false;
    return a < b;
  });
  for (size_t i = 1; i < order.size(); i++) {
    if (positions[order[i]] == positions[order[i - 1]]) representative[order[i]] = representative[order[i - 1]];
  }
  std::vector<size_t> newIndex(nV, INVALID_IND);
  std::vector<Vector3> merged;
  for (size_t v = 0; v < nV; v++) {
    if (representative[v] == v) {
      newIndex[v] = merged.size();
      merged.push_back(positions[v]);
    }
  }
  for (size_t v = 0; v < nV; v++) newIndex[v] = newIndex[representative[v]];
  positions = std::move(merged);
  return newIndex;
}

void stripUnusedVertices(FlatSoup& soup) {
  const std::vector<char> used = detail::referencedVertices(soup.polygons(), soup.nVertices());
  if (std::find(used.begin(), used.end(), 0) == used.end()) return; // the usual case: nothing to drop
  renumberCorners(soup, compactUsedVertices(soup.positions, used));
}

void mergeIdenticalVertices(FlatSoup& soup) { renumberCorners(soup, mergeEqualPositions(soup.positions)); }

} // namespace io
} // namespace surface
} // namespace geometrycentral
