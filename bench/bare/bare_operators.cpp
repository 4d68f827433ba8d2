// The intrinsic sparse operators (docs/QUANTITIES.md, Operators), assembled straight into compressed columns.
#include "bare/bare_csc_assembly.h"
#include "bare/bare_kernels.h"
#include "bare/bare_math.h"

#include <complex>
#include <vector>

namespace bench {
namespace {

using Complex = std::complex<double>;

Complex toComplex(C2 z) { return {z.re, z.im}; }

} // namespace

// L_ii = Σ w_e, L_ij = −w_e.
BareValue bareCotanLaplacian(const BareMesh& m, const BareInputs& in) {
  const double* w = input(in, "edgeCotanWeights");
  auto weight = [&](int h) { return w[BareMesh::edge(h)]; };
  return BareValue{{}, false, {assembleVertexNeighbourMatrix<double>(m, [&](int h) { return -weight(h); }, weight)}};
}

BareValue bareVertexLumpedMassMatrix(const BareMesh& m, const BareInputs& in) {
  const double* dualArea = input(in, "vertexDualAreas");
  return BareValue{{}, false, {assembleDiagonal<double>(m.nVertices, [&](int v) { return dualArea[v]; })}};
}

// Per triangle A/6 on the diagonal and A/12 off it.
BareValue bareVertexGalerkinMassMatrix(const BareMesh& m, const BareInputs& in) {
  const double* area = input(in, "faceAreas");
  auto faceArea = [&](int h) { return m.isInterior(h) ? area[m.face[h]] : 0.; };
  return BareValue{{},
                   false,
                   {assembleVertexNeighbourMatrix<double>(
                       m, [&](int h) { return (faceArea(h) + faceArea(BareMesh::twin(h))) / 12.; },
                       [&](int h) { return faceArea(h) / 6.; })}};
}

// For every halfedge h = (i → j): L_ii += w_e, L_ij += −w_e T_along[twin(h)]; in column j that is
// the entry −w_e T_along[h] for each h leaving j.
BareValue bareVertexConnectionLaplacian(const BareMesh& m, const BareInputs& in) {
  const double* w = input(in, "edgeCotanWeights");
  const double* along = input(in, "transportVectorsAlongHalfedge");
  BareValue out;
  out.complex.push_back(assembleVertexNeighbourMatrix<Complex>(
      m, [&](int h) { return toComplex(-w[BareMesh::edge(h)] * load2(along, h)); },
      [&](int h) { return Complex(w[BareMesh::edge(h)], 0.); }));
  return out;
}

BareValue bareFaceGalerkinMassMatrix(const BareMesh& m, const BareInputs& in) {
  const double* area = input(in, "faceAreas");
  return BareValue{{}, false, {assembleDiagonal<double>(m.nFaces, [&](int f) { return area[f]; })}};
}

// Column g: −T_across[h] at row face(twin h) for each side h of g with an interior twin, and the
// number of such sides on the diagonal.
BareValue bareFaceConnectionLaplacian(const BareMesh& m, const BareInputs& in) {
  const double* across = input(in, "transportVectorsAcrossHalfedge");
  auto interiorNeighbours = [&](int g) {
    int n = 0;
    for (int k = 0; k < 3; k++) n += m.isInterior(BareMesh::twin(m.faceHalfedge[3 * g + k]));
    return n;
  };
  BareValue out;
  out.complex.push_back(assembleColumns<Complex>(
      m.nFaces, m.nFaces, [&](int g) { return 1 + interiorNeighbours(g); },
      [&](int g, auto emit) {
        for (int k = 0; k < 3; k++) {
          int h = m.faceHalfedge[3 * g + k], t = BareMesh::twin(h);
          if (m.isInterior(t)) emit(m.face[t], toComplex(-load2(across, h)));
        }
        emit(g, Complex(interiorNeighbours(g), 0.));
      }));
  return out;
}

// Per side h (opposite corner k) with a = edge(next h), b = edge(next next h) and w = 2 cot θ_k:
// L_aa += w, L_bb += w, L_ab = L_ba −= w. Column a collects, for each of its faces (sides g, n1,
// n2), −w(n2) at row edge(n1) and −w(n1) at row edge(n2).
BareValue bareCrouzeixRaviartLaplacian(const BareMesh& m, const BareInputs& in) {
  const double* halfCotan = input(in, "halfedgeCotanWeights");
  return BareValue{{},
                   false,
                   {assembleEdgeNeighbourMatrix<double>(
                       m, [&](int, int, int other) { return -4. * halfCotan[other]; },
                       [&](int, int n1, int n2) { return 4. * (halfCotan[n1] + halfCotan[n2]); })}};
}

// diag(Σ_{f ∋ e} A_f / 3).
BareValue bareCrouzeixRaviartMassMatrix(const BareMesh& m, const BareInputs& in) {
  const double* area = input(in, "faceAreas");
  return BareValue{{}, false, {assembleDiagonal<double>(m.nEdges, [&](int e) {
                     double sum = 0.;
                     for (int h : {2 * e, 2 * e + 1}) sum += m.isInterior(h) ? area[m.face[h]] / 3. : 0.;
                     return sum;
                   })}};
}

// The connection version: side h carries c_h = w ρ s with ρ = −cos θ + i sin θ, θ the angle
// between edges a and b (cos θ = (ℓ_a² + ℓ_b² − ℓ_h²)/(2ℓ_aℓ_b), sin θ = 2A/(ℓ_aℓ_b)) and s = ±1 by
// whether next(h) and next(next(h)) have the same orientation. L_ab += −c_h, L_ba += −conj(c_h):
// in column a, row edge(n1) gets −conj(c_{n2}) and row edge(n2) gets −c_{n1}.
BareValue bareCrouzeixRaviartConnectionLaplacian(const BareMesh& m, const BareInputs& in) {
  const double* halfCotan = input(in, "halfedgeCotanWeights");
  const double* area = input(in, "faceAreas");
  const double* length = input(in, "edgeLengths");
  std::vector<Complex> side(m.nHalfedges);
  for (int f = 0; f < m.nFaces; f++) {
    for (int k = 0; k < 3; k++) {
      int h = m.faceHalfedge[3 * f + k], a = m.next[h], b = m.next[a];
      double lh = length[BareMesh::edge(h)], la = length[BareMesh::edge(a)], lb = length[BareMesh::edge(b)];
      double cosine = (lb * lb + la * la - lh * lh) / (2. * la * lb), sine = 2. * area[f] / (la * lb);
      double sign = (a % 2 == b % 2) ? 1. : -1.;
      side[h] = 4. * halfCotan[h] * sign * Complex(-cosine, sine);
    }
  }
  BareValue out;
  out.complex.push_back(assembleEdgeNeighbourMatrix<Complex>(
      m,
      [&](int g, int row, int other) { return row == m.next[g] ? -std::conj(side[other]) : -side[other]; },
      [&](int, int n1, int n2) { return Complex(4. * (halfCotan[n1] + halfCotan[n2]), 0.); }));
  return out;
}

// hodge0 = diag(A*), hodge1 = diag(w_e), hodge2 = diag(1/A_f) and their reciprocals; d0 (E×V):
// −1 at the tail, +1 at the tip of 2e; d1 (F×E): +1 where the side is 2e, −1 where it is 2e+1.
BareValue bareDECOperators(const BareMesh& m, const BareInputs& in) {
  const double* dualArea = input(in, "vertexDualAreas");
  const double* w = input(in, "edgeCotanWeights");
  const double* area = input(in, "faceAreas");
  BareValue out;
  out.real.push_back(assembleDiagonal<double>(m.nVertices, [&](int v) { return dualArea[v]; }));
  out.real.push_back(assembleDiagonal<double>(m.nVertices, [&](int v) { return 1. / dualArea[v]; }));
  out.real.push_back(assembleDiagonal<double>(m.nEdges, [&](int e) { return w[e]; }));
  out.real.push_back(assembleDiagonal<double>(m.nEdges, [&](int e) { return 1. / w[e]; }));
  out.real.push_back(assembleDiagonal<double>(m.nFaces, [&](int f) { return 1. / area[f]; }));
  out.real.push_back(assembleDiagonal<double>(m.nFaces, [&](int f) { return area[f]; }));
  out.real.push_back(assembleColumns<double>(
      m.nEdges, m.nVertices,
      [&](int v) {
        int n = 0;
        forEachOutgoing(m, v, [&](int) { n++; });
        return n;
      },
      [&](int v, auto emit) { forEachOutgoing(m, v, [&](int h) { emit(BareMesh::edge(h), h % 2 == 0 ? -1. : 1.); }); }));
  out.real.push_back(assembleColumns<double>(
      m.nFaces, m.nEdges, [&](int e) { return m.isInterior(2 * e) + m.isInterior(2 * e + 1); },
      [&](int e, auto emit) {
        if (m.isInterior(2 * e)) emit(m.face[2 * e], 1.);
        if (m.isInterior(2 * e + 1)) emit(m.face[2 * e + 1], -1.);
      }));
  return out;
}

} // namespace bench
