// Halfedge vectors in face and vertex frames, and the transports between frames.
#include "bare/bare_kernels.h"
#include "bare/bare_math.h"

#include <algorithm>
#include <limits>

namespace bench {

// Sides AB = f.halfedge(), BC, CA laid out with A = 0, B = (ℓ_AB, 0), C = (w, h), h = 2A_f/ℓ_AB,
// w = ±√max(0, ℓ_CA² − h²) (negative when the angle at A is obtuse, ℓ_BC² > ℓ_AB² + ℓ_CA²).
// AB ↦ B, BC ↦ C − B, CA ↦ −C; exterior halfedges NaN.
BareValue bareHalfedgeVectorsInFace(const BareMesh& m, const BareInputs& in) {
  BareValue out;
  out.dense.assign(2 * m.nHalfedges, std::numeric_limits<double>::quiet_NaN());
  const double* length = input(in, "edgeLengths");
  const double* area = input(in, "faceAreas");
  for (int f = 0; f < m.nFaces; f++) {
    const int* fh = &m.faceHalfedge[3 * f];
    double lAB = length[BareMesh::edge(fh[0])], lBC = length[BareMesh::edge(fh[1])], lCA = length[BareMesh::edge(fh[2])];
    double height = 2. * area[f] / lAB;
    double width = std::sqrt(std::max(0., lCA * lCA - height * height));
    if (lBC * lBC > lAB * lAB + lCA * lCA) width = -width;
    C2 B{lAB, 0.}, C{width, height};
    store2(out.dense.data(), fh[0], B);
    store2(out.dense.data(), fh[1], C2{C.re - B.re, C.im - B.im});
    store2(out.dense.data(), fh[2], -C);
  }
  return out;
}

namespace {

// For each edge with vectors z_a (a = 2e) and z_b (b = 2e+1) in their own frames:
// r = unit(−z_b / z_a), T[a] = r, T[b] = r⁻¹; NaN on both halfedges where skip(e).
template <typename Skip>
BareValue transportFrom(const BareMesh& m, const double* vectors, Skip skip) {
  BareValue out;
  out.dense.resize(2 * m.nHalfedges);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int e = 0; e < m.nEdges; e++) {
    int a = 2 * e, b = 2 * e + 1;
    if (skip(e)) {
      store2(out.dense.data(), a, C2{nan, nan});
      store2(out.dense.data(), b, C2{nan, nan});
      continue;
    }
    C2 r = unit(-(load2(vectors, b) / load2(vectors, a)));
    store2(out.dense.data(), a, r);
    store2(out.dense.data(), b, inverse(r));
  }
  return out;
}

} // namespace

BareValue bareTransportVectorsAcrossHalfedge(const BareMesh& m, const BareInputs& in) {
  return transportFrom(m, input(in, "halfedgeVectorsInFace"),
                       [&](int e) { return !m.isInterior(2 * e) || !m.isInterior(2 * e + 1); });
}

// Per vertex, from h = v.halfedge() with φ = 0: V[h] = ℓ e^{iφ}; φ += θ̃(h); stop after an
// exterior halfedge; h ← twin(next(next(h))) (counter-clockwise), until back at the start.
BareValue bareHalfedgeVectorsInVertex(const BareMesh& m, const BareInputs& in) {
  BareValue out;
  out.dense.resize(2 * m.nHalfedges);
  const double* length = input(in, "edgeLengths");
  const double* scaled = input(in, "cornerScaledAngles");
  for (int v = 0; v < m.nVertices; v++) {
    int start = m.vertexHalfedge[v], h = start;
    double phi = 0.;
    do {
      double l = length[BareMesh::edge(h)];
      store2(out.dense.data(), h, C2{l * std::cos(phi), l * std::sin(phi)});
      if (!m.isInterior(h)) break;
      phi += scaled[h];
      h = BareMesh::twin(m.next[m.next[h]]);
    } while (h != start);
  }
  return out;
}

BareValue bareTransportVectorsAlongHalfedge(const BareMesh& m, const BareInputs& in) {
  return transportFrom(m, input(in, "halfedgeVectorsInVertex"), [](int) { return false; });
}

} // namespace bench
