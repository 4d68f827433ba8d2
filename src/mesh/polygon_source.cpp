// Validation of the polygons every mesh constructor takes (polygon_source.h).

#include "mesh/polygon_source.h"

#include "utilities/parallel_for.h"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

namespace geometrycentral {
namespace surface {
namespace detail {

namespace {

// A vertex that occurs twice in the polygon, if any: small polygons compare pairwise, large ones
// sort a copy.
template <typename Index>
bool findRepeatedVertex(const Index* poly, size_t degree, size_t& repeatedVertex) {
  if (degree <= 16) {
    for (size_t i = 0; i < degree; i++) {
      for (size_t j = i + 1; j < degree; j++) {
        if (poly[i] == poly[j]) {
          repeatedVertex = poly[i];
          return true;
        }
      }
    }
    return false;
  }
  std::vector<size_t> sorted(poly, poly + degree);
  std::sort(sorted.begin(), sorted.end());
  auto it = std::adjacent_find(sorted.begin(), sorted.end());
  if (it == sorted.end()) return false;
  repeatedVertex = *it;
  return true;
}

// Throws if face f is not a polygon a mesh accepts: at least 3 vertices, none twice.
template <typename Index>
void checkPolygon(size_t f, const Index* poly, size_t degree) {
  if (degree < 3) {
    throw std::runtime_error("face " + std::to_string(f) + " has " + std::to_string(degree) +
                             " vertices; a face needs at least 3");
  }
  size_t repeatedVertex = 0;
  if (findRepeatedVertex(poly, degree, repeatedVertex)) {
    throw std::runtime_error("face " + std::to_string(f) + " repeats vertex " + std::to_string(repeatedVertex) +
                             " (a degenerate face; SimplePolygonMesh::stripFacesWithDuplicateVertices removes such faces)");
  }
}

} // namespace

template <typename Polygons>
std::vector<char> referencedVertices(const Polygons& polygons, size_t nVertices) {
  std::vector<char> used(nVertices, 0);
  const size_t nF = polygons.size();
  MESHQ_PARALLEL_FOR(nF)
  for (size_t f = 0; f < nF; f++) {
    const auto* poly = polygons.corners(f);
    for (size_t i = 0, degree = polygons.degree(f); i < degree; i++) {
#pragma omp atomic write
      used[poly[i]] = 1;
    }
  }
  return used;
}

// The checks run in parallel and only find the first problem, which is then diagnosed.
template <typename Polygons>
size_t validatePolygons(const Polygons& polygons) {
  const size_t nF = polygons.size();
  constexpr size_t kNone = std::numeric_limits<size_t>::max();
  size_t nCornersTotal = 0, maxIndex = 0, firstBadFace = kNone;
#pragma omp parallel for schedule(dynamic, kParallelChunk) reduction(+ : nCornersTotal) \
    reduction(max : maxIndex) reduction(min : firstBadFace) if (nF >= kMinParallelIterations)
  for (size_t f = 0; f < nF; f++) {
    const size_t degree = polygons.degree(f);
    const auto* poly = polygons.corners(f);
    size_t repeatedVertex;
    if (degree < 3 || findRepeatedVertex(poly, degree, repeatedVertex)) firstBadFace = std::min(firstBadFace, f);
    nCornersTotal += degree;
    for (size_t i = 0; i < degree; i++) maxIndex = std::max<size_t>(maxIndex, poly[i]);
  }
  if (firstBadFace != kNone) checkPolygon(firstBadFace, polygons.corners(firstBadFace), polygons.degree(firstBadFace));
  if (nF == 0) return 0;
  // Every vertex must be referenced, so no valid index exceeds the corner count; checking this
  // first keeps a huge index from allocating a huge vertex array.
  if (maxIndex >= nCornersTotal) {
    throw std::runtime_error("vertex index " + std::to_string(maxIndex) +
                             " is out of range: the faces reference at most " + std::to_string(nCornersTotal) +
                             " distinct vertices, so some vertex below it is unreferenced");
  }
  const size_t nV = maxIndex + 1;
  const std::vector<char> used = referencedVertices(polygons, nV);
  size_t firstUnused = kNone;
#pragma omp parallel for schedule(dynamic, kParallelChunk) reduction(min : firstUnused) \
    if (nV >= kMinParallelIterations)
  for (size_t v = 0; v < nV; v++) {
    if (!used[v]) firstUnused = std::min(firstUnused, v);
  }
  if (firstUnused != kNone) {
    throw std::runtime_error("vertex " + std::to_string(firstUnused) +
                             " is not referenced by any face (SimplePolygonMesh::stripUnusedVertices removes such vertices)");
  }
  return nV;
}

template std::vector<char> referencedVertices(const NestedPolygons&, size_t);
template std::vector<char> referencedVertices(const FlatPolygons&, size_t);
template size_t validatePolygons(const NestedPolygons&);
template size_t validatePolygons(const FlatPolygons&);

} // namespace detail
} // namespace surface
} // namespace geometrycentral
