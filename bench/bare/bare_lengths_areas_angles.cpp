// Edge lengths, face areas, dual areas, corner angles and cotan weights from positions.
#include "bare/bare_kernels.h"
#include "bare/bare_math.h"

#include <algorithm>

namespace bench {

// ℓ_e = |p_tip − p_tail| of halfedge 2e.
BareValue bareEdgeLengths(const BareMesh& m, const BareInputs&) {
  BareValue out;
  out.dense.resize(m.nEdges);
  const double* p = m.position.data();
  for (int e = 0; e < m.nEdges; e++) out.dense[e] = norm(load3(p, m.vertex[2 * e + 1]) - load3(p, m.vertex[2 * e]));
  return out;
}

// A_f = ½ |(p1 − p0) × (p2 − p0)|.
BareValue bareFaceAreas(const BareMesh& m, const BareInputs&) {
  BareValue out;
  out.dense.resize(m.nFaces);
  const double* p = m.position.data();
  const int* fv = m.faceVertex.data();
  for (int f = 0; f < m.nFaces; f++) {
    V3 p0 = load3(p, fv[3 * f]), p1 = load3(p, fv[3 * f + 1]), p2 = load3(p, fv[3 * f + 2]);
    out.dense[f] = 0.5 * norm(cross(p1 - p0, p2 - p0));
  }
  return out;
}

// A*_v = Σ_{f ∋ v} A_f / 3, scattered face by face.
BareValue bareVertexDualAreas(const BareMesh& m, const BareInputs& in) {
  BareValue out;
  out.dense.assign(m.nVertices, 0.);
  const double* area = input(in, "faceAreas");
  for (int f = 0; f < m.nFaces; f++) {
    for (int k = 0; k < 3; k++) out.dense[m.faceVertex[3 * f + k]] += area[f] / 3.;
  }
  return out;
}

// θ at corner b between the unit sides towards a (previous) and c (next): acos(clamp(û·v̂)).
BareValue bareCornerAngles(const BareMesh& m, const BareInputs&) {
  BareValue out;
  out.cornerLayout = true;
  out.dense.assign(m.nHalfedges, 0.);
  const double* p = m.position.data();
  for (int f = 0; f < m.nFaces; f++) {
    const int* fv = &m.faceVertex[3 * f];
    V3 q[3] = {load3(p, fv[0]), load3(p, fv[1]), load3(p, fv[2])};
    for (int k = 0; k < 3; k++) {
      V3 b = q[k], c = q[(k + 1) % 3], a = q[(k + 2) % 3];
      double cosine = dot(unit(c - b), unit(a - b));
      out.dense[m.faceHalfedge[3 * f + k]] = std::acos(std::clamp(cosine, -1., 1.));
    }
  }
  return out;
}

// Θ_v = Σ θ over v's corners.
BareValue bareVertexAngleSums(const BareMesh& m, const BareInputs& in) {
  BareValue out;
  out.dense.assign(m.nVertices, 0.);
  const double* angle = input(in, "cornerAngles");
  for (int c = 0; c < 3 * m.nFaces; c++) out.dense[m.faceVertex[c]] += angle[m.faceHalfedge[c]];
  return out;
}

// θ̃ = θ · 2π/Θ_v inside, θ · π/Θ_v at boundary vertices.
BareValue bareCornerScaledAngles(const BareMesh& m, const BareInputs& in) {
  BareValue out;
  out.cornerLayout = true;
  out.dense.assign(m.nHalfedges, 0.);
  const double* angle = input(in, "cornerAngles");
  const double* angleSum = input(in, "vertexAngleSums");
  for (int c = 0; c < 3 * m.nFaces; c++) {
    int h = m.faceHalfedge[c], v = m.faceVertex[c];
    double target = m.vertexOnBoundary[v] ? M_PI : 2. * M_PI;
    out.dense[h] = angle[h] * target / angleSum[v];
  }
  return out;
}

namespace {

// Calls side(h, w_h) for each side h = (i → j) of face f with its ½cot of the angle at the
// opposite vertex k: w = ½ (p_i − p_k)·(p_j − p_k) / |(p_i − p_k) × (p_j − p_k)|.
template <typename Side>
void forEachHalfCotan(const BareMesh& m, int f, Side side) {
  const double* p = m.position.data();
  const int* fv = &m.faceVertex[3 * f];
  V3 q[3] = {load3(p, fv[0]), load3(p, fv[1]), load3(p, fv[2])};
  for (int k = 0; k < 3; k++) {
    V3 pi = q[k], pj = q[(k + 1) % 3], pk = q[(k + 2) % 3];
    V3 u = pi - pk, v = pj - pk;
    side(m.faceHalfedge[3 * f + k], 0.5 * dot(u, v) / norm(cross(u, v)));
  }
}

} // namespace

BareValue bareHalfedgeCotanWeights(const BareMesh& m, const BareInputs&) {
  BareValue out;
  out.dense.assign(m.nHalfedges, 0.); // 0 on exterior halfedges
  for (int f = 0; f < m.nFaces; f++) forEachHalfCotan(m, f, [&](int h, double w) { out.dense[h] = w; });
  return out;
}

// w_e = Σ w_h over the edge's interior halfedges.
BareValue bareEdgeCotanWeights(const BareMesh& m, const BareInputs&) {
  BareValue out;
  out.dense.assign(m.nEdges, 0.);
  for (int f = 0; f < m.nFaces; f++) forEachHalfCotan(m, f, [&](int h, double w) { out.dense[BareMesh::edge(h)] += w; });
  return out;
}

// √(Σ A_f).
BareValue bareShapeLengthScale(const BareMesh& m, const BareInputs& in) {
  const double* area = input(in, "faceAreas");
  double total = 0.;
  for (int f = 0; f < m.nFaces; f++) total += area[f];
  return BareValue{{std::sqrt(total)}};
}

// Σ ℓ_e / E.
BareValue bareMeshLengthScale(const BareMesh& m, const BareInputs& in) {
  const double* length = input(in, "edgeLengths");
  double total = 0.;
  for (int e = 0; e < m.nEdges; e++) total += length[e];
  return BareValue{{total / m.nEdges}};
}

} // namespace bench
