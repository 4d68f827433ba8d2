// The tufted cover as arrays and the operators of a closed triangulation (see tufted_cover.h).

#include "operators/kernels/tufted_cover.h"

#include "geometry/kernels/triangle_from_lengths.h"
#include "operators/coupling_pattern.h"
#include "operators/diagonal_matrices.h"
#include "utilities/parallel_for.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace geometrycentral {
namespace surface {

void sortSidesAroundEdges(TriangleSoupEdges& soup, const Vector3* positions) {
  const size_t nEdges = soup.nEdges;
  std::vector<uint32_t> items;
  std::vector<double> angles;
  for (size_t e = 0; e < nEdges; e++) {
    const uint32_t first = soup.sideStart[e], last = soup.sideStart[e + 1];
    if (last - first < 3) continue;
    // The tip of the reference direction: the other end of the first side.
    const uint32_t s0 = soup.sides[first], t0 = s0 / 3, k0 = s0 % 3;
    const uint32_t a0 = soup.corners[3 * t0 + k0], b0 = soup.corners[3 * t0 + (k0 + 1) % 3];
    const uint32_t u = soup.edgeTail[e], v = a0 == u ? b0 : a0;
    const Vector3 pTail = positions[u];
    const std::array<Vector3, 2> basis = (positions[v] - pTail).buildTangentBasis();
    items.assign(soup.sides.get() + first, soup.sides.get() + last);
    angles.clear();
    for (uint32_t s : items) {
      const uint32_t t = s / 3, k = s % 3;
      angles.push_back(tuftedGluingAngle(pTail, basis, positions[soup.corners[3 * t + (k + 2) % 3]]));
    }
    sortByDecreasingGluingAngle(items, angles);
    std::copy(items.begin(), items.end(), soup.sides.get() + first);
  }
}

void mollifySoupLengths(TriangleSoupEdges& soup, double relativeFactor) {
  const size_t nEdges = soup.nEdges, nTriangles = soup.nTriangles;
  if (nEdges == 0) return;
  double sum = 0.;
  for (size_t e = 0; e < nEdges; e++) sum += soup.edgeLengths[e]; // in edge order, as the reference
  const double delta = sum / static_cast<double>(nEdges) * relativeFactor;
  // Side k of triangle t lies on the edge whose side list holds 3t + k.
  FreshBuffer<uint32_t> sideEdge = allocateFresh<uint32_t>(3 * nTriangles);
  for (size_t e = 0; e < nEdges; e++) {
    for (uint32_t i = soup.sideStart[e]; i < soup.sideStart[e + 1]; i++)
      sideEdge[soup.sides[i]] = static_cast<uint32_t>(e);
  }
  double eps = 0.;
  for (size_t t = 0; t < nTriangles; t++) {
    const double l0 = soup.edgeLengths[sideEdge[3 * t]], l1 = soup.edgeLengths[sideEdge[3 * t + 1]],
                 l2 = soup.edgeLengths[sideEdge[3 * t + 2]];
    eps = std::fmax(eps, l2 - l0 - l1 + delta);
    eps = std::fmax(eps, l0 - l1 - l2 + delta);
    eps = std::fmax(eps, l1 - l2 - l0 + delta);
  }
  for (size_t e = 0; e < nEdges; e++) soup.edgeLengths[e] += eps;
}

TuftedCoverArrays buildTuftedCoverArrays(const TriangleSoupEdges& soup) {
  const size_t nEdges = soup.nEdges, nTriangles = soup.nTriangles;
  TuftedCoverArrays cover;
  cover.nHalfedges = 6 * nTriangles;
  cover.nEdges = 3 * nTriangles;
  cover.lengths = allocateFresh<double>(cover.nEdges);
  // sheetHalfedge[6t + k] (front side k) and [6t + 3 + k] (back side k): the cover halfedge.
  FreshBuffer<uint32_t> sheetHalfedge = allocateFresh<uint32_t>(6 * nTriangles);
  MESHQ_PARALLEL_FOR(nEdges)
  for (size_t e = 0; e < nEdges; e++) {
    const uint32_t first = soup.sideStart[e], m = soup.sideStart[e + 1] - first, u = soup.edgeTail[e];
    // The sheet of side s running u -> v (towardsV) or v -> u.
    auto sheet = [&](uint32_t s, bool towardsV) {
      const uint32_t t = s / 3, k = s % 3;
      const bool frontLeavesU = soup.corners[3 * t + k] == u;
      return 6 * t + (frontLeavesU == towardsV ? k : 3 + k);
    };
    for (uint32_t i = 0; i < m; i++) {
      const uint32_t k = first + i;
      sheetHalfedge[sheet(soup.sides[first + i], false)] = 2 * k;
      sheetHalfedge[sheet(soup.sides[first + (i + 1) % m], true)] = 2 * k + 1;
      cover.lengths[k] = soup.edgeLengths[e];
    }
  }
  cover.next = allocateFresh<uint32_t>(cover.nHalfedges);
  cover.tail = allocateFresh<uint32_t>(cover.nHalfedges);
  MESHQ_PARALLEL_FOR(nTriangles)
  for (size_t t = 0; t < nTriangles; t++) {
    const uint32_t* h = &sheetHalfedge[6 * t];
    const uint32_t* c = &soup.corners[3 * t];
    for (int k = 0; k < 3; k++) {
      cover.next[h[k]] = h[(k + 1) % 3]; // front: corner k -> k + 1, then side k + 1
      cover.tail[h[k]] = c[k];
      cover.next[h[3 + k]] = h[3 + (k + 2) % 3]; // back: corner k + 1 -> k, then back side k − 1
      cover.tail[h[3 + k]] = c[(k + 1) % 3];
    }
  }
  return cover;
}

void assembleClosedTriangulationOperators(const uint32_t* next, const uint32_t* tail, const double* lengths,
                                          size_t nEdges, size_t nVertices, double scale, Eigen::SparseMatrix<double>& L,
                                          Eigen::SparseMatrix<double>& M) {
  const size_t nHalfedges = 2 * nEdges;
  // ½ cot of the corner opposite h, in h's triangle.
  auto halfCotan = [&](uint32_t h) {
    const uint32_t n = next[h], nn = next[n];
    const double lij = lengths[h >> 1], ljk = lengths[n >> 1], lki = lengths[nn >> 1];
    return halfCotanFromLengths(lij, ljk, lki, triangleAreaFromLengths(lij, ljk, lki));
  };
  FreshBuffer<double> weights = allocateFresh<double>(nEdges);
  MESHQ_PARALLEL_FOR(nEdges)
  for (size_t k = 0; k < nEdges; k++) {
    weights[k] = scale * (halfCotan(static_cast<uint32_t>(2 * k)) + halfCotan(static_cast<uint32_t>(2 * k + 1)));
  }
  auto ends = [&](size_t k) { return std::make_pair(size_t(tail[2 * k]), size_t(tail[2 * k + 1])); };
  auto contribution = [&](size_t k, int) { return CouplingContribution<double>{weights[k], -weights[k]}; };
  assembleCoupledMatrix<double>(nVertices, nEdges, ends, contribution, L);
  weights.reset();

  // Lumped mass, face by face (each face once, from its smallest halfedge), in halfedge order.
  std::vector<double> mass(nVertices, 0.);
  for (size_t h = 0; h < nHalfedges; h++) {
    const uint32_t n = next[h], nn = next[n];
    if (n < h || nn < h) continue;
    const double third = triangleAreaFromLengths(lengths[h >> 1], lengths[n >> 1], lengths[nn >> 1]) / 3.;
    mass[tail[h]] += third;
    mass[tail[n]] += third;
    mass[tail[nn]] += third;
  }
  diagonalMatrixFrom(
      nVertices, [&](size_t v) { return scale * mass[v]; }, M);
}

} // namespace surface
} // namespace geometrycentral
