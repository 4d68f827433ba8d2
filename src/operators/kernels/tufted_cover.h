#pragma once
// The tufted cover of a triangle soup as plain arrays, and its cotan Laplacian and lumped mass
// (Sharp & Crane, "A Laplacian for Nonmanifold Triangle Meshes", SGP 2020, §4). The public
// functions are in include/geometrycentral/surface/tufted_laplacian.h.
//
// Input: T triangles with their corner vertices, and the edges of the input ("original edges",
// mesh edges and polygon diagonals alike), each with its sides (3t + k: side k of triangle t runs
// corner k -> corner k + 1) in gluing order and its reference direction u -> v.
//
// Cover: triangle t has a front sheet (its sides as given) and a back sheet (reversed: back side
// k runs corner k + 1 -> corner k). Around an original edge with sides s_0, ..., s_{m−1}, the sheet
// of s_i running v -> u is glued to the sheet of s_{i+1 mod m} running u -> v: every cover edge
// has exactly two halfedges, running opposite ways, so the cover is closed, oriented and
// edge-manifold (an edge of one face glues the face's two sheets; of two faces, front to back
// across the edge, as an oriented double of the surface). Cover edge k (= start of the original
// edge's sides + i) has halfedges 2k (the v -> u sheet of s_i) and 2k + 1, so twin(h) = h ^ 1.

#include "geometrycentral/utilities/vector3.h"
#include "utilities/fresh_buffer.h"

#include <Eigen/SparseCore>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace geometrycentral {
namespace surface {

struct TriangleSoupEdges {
  size_t nVertices = 0, nTriangles = 0, nEdges = 0;
  FreshBuffer<uint32_t> corners;   // 3T vertex indices
  FreshBuffer<uint32_t> sideStart; // E + 1: the sides of original edge e are sides[sideStart[e] ..]
  FreshBuffer<uint32_t> sides;     // 3T side codes 3t + k
  FreshBuffer<uint32_t> edgeTail;  // E: u, the reference direction's tail
  FreshBuffer<double> edgeLengths; // E
};

struct TuftedCoverArrays {
  size_t nHalfedges = 0, nEdges = 0; // 6T, 3T
  FreshBuffer<uint32_t> next, tail;  // per halfedge
  FreshBuffer<double> lengths;       // per cover edge
};

// The angle used to order the faces around an edge: the direction of the face's third vertex q
// seen from the edge's tail p, in the plane orthogonal to the edge, atan2(⟨b_y, û⟩, ⟨b_x, û⟩) with
// û = unit(q − p) and (b_x, b_y) = buildTangentBasis() of the edge vector. NaN (q = p, or a
// zero-length edge) becomes −4, below every atan2 value, so the order is a strict weak order.
inline double tuftedGluingAngle(const Vector3& tail, const std::array<Vector3, 2>& basis, const Vector3& opposite) {
  const Vector3 out = unit(opposite - tail);
  const double angle = std::atan2(dot(basis[1], out), dot(basis[0], out));
  return std::isnan(angle) ? -4. : angle;
}

// Reorders items by decreasing angle with std::sort (not stable: ties keep the order std::sort
// gives, which is the reference's for the same input order).
template <typename T>
void sortByDecreasingGluingAngle(std::vector<T>& items, const std::vector<double>& angles) {
  std::vector<size_t> order(items.size());
  for (size_t i = 0; i < order.size(); i++) order[i] = i;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return angles[a] > angles[b]; });
  std::vector<T> sorted;
  sorted.reserve(items.size());
  for (size_t i : order) sorted.push_back(items[i]);
  items.swap(sorted);
}

// Sorts the sides of every original edge with three or more sides into the gluing order, from
// the vertex positions (edges of one or two sides need no order).
void sortSidesAroundEdges(TriangleSoupEdges& soup, const Vector3* positions);

// ℓ_e += ε for every original edge, ε = max(0, max over triangle corners of (ℓ_C − ℓ_A − ℓ_B + δ))
// with δ = relativeFactor × the mean original edge length (intrinsic_mollification.h).
void mollifySoupLengths(TriangleSoupEdges& soup, double relativeFactor);

TuftedCoverArrays buildTuftedCoverArrays(const TriangleSoupEdges& soup);

// L = scale × the cotan Laplacian, M = scale × the lumped mass (A_f / 3 to each corner) of a
// closed triangulation with implicit twins (halfedges 2k, 2k + 1 on edge k): per edge
// w_k = ½(cot α + cot β) from the lengths (Kahan's area), L_ii += w, L_jj += w, L_ij = L_ji −= w.
// Deterministic: the weights are computed edge by edge and summed per column in row order; the
// masses are summed face by face in halfedge order.
void assembleClosedTriangulationOperators(const uint32_t* next, const uint32_t* tail, const double* lengths,
                                          size_t nEdges, size_t nVertices, double scale, Eigen::SparseMatrix<double>& L,
                                          Eigen::SparseMatrix<double>& M);

} // namespace surface
} // namespace geometrycentral
