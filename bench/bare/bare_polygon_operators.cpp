// The polygon-mesh operators (docs/QUANTITIES.md) on triangle meshes: per-face 3×3 matrices in fixed-size
// arrays (first pass), then direct compressed-column assembly (second pass).
#include "bare/bare_csc_assembly.h"
#include "bare/bare_kernels.h"
#include "bare/bare_math.h"

#include <array>
#include <vector>

namespace bench {
namespace {

using Mat3 = std::array<std::array<double, 3>, 3>;
const double polygonLambda = 1.0; // de Goes et al.'s stabilisation weight, as in meshq

// The face's corners relative to corner 0 (every operator is translation invariant).
std::array<V3, 3> relativeCorners(const BareMesh& m, int f) {
  const double* p = m.position.data();
  V3 origin = load3(p, m.faceVertex[3 * f]);
  return {V3{0., 0., 0.}, load3(p, m.faceVertex[3 * f + 1]) - origin, load3(p, m.faceVertex[3 * f + 2]) - origin};
}

// Corner index (0, 1, 2) of interior halfedge h in its face.
int cornerSlot(const BareMesh& m, int h) {
  const int* fh = &m.faceHalfedge[3 * m.face[h]];
  return h == fh[0] ? 0 : h == fh[1] ? 1 : 2;
}

// ---- Bunge et al.: the fan around the virtual vertex, which for a triangle is the centroid
// (weights 1/3), restricted by P = [I; wᵀ]: S = F_cc + w F_cx + F_xc wᵀ + w F_xx wᵀ.
Mat3 prolongate(const double fan[4][4]) {
  const double w = 1. / 3.;
  Mat3 S{};
  for (int a = 0; a < 3; a++)
    for (int b = 0; b < 3; b++) S[a][b] = fan[a][b] + w * fan[a][3] + w * fan[3][b] + w * w * fan[3][3];
  return S;
}

// Fan cotan stiffness (½cot per fan edge, fan triangles of doubled area ≤ 1e-7 skipped).
Mat3 fanStiffness(const std::array<V3, 3>& q) {
  V3 x = (1. / 3.) * (q[0] + q[1] + q[2]);
  double fan[4][4] = {};
  for (int i = 0; i < 3; i++) {
    int j = (i + 1) % 3;
    V3 pos[3] = {q[i], q[j], x};
    int node[3] = {i, j, 3};
    double doubleArea = norm(cross(q[j] - q[i], x - q[i]));
    if (doubleArea <= 1e-7) continue;
    for (int o = 0; o < 3; o++) {
      int a = (o + 1) % 3, b = (o + 2) % 3;
      double weight = dot(pos[a] - pos[o], pos[b] - pos[o]) / (2. * doubleArea);
      fan[node[a]][node[a]] += weight;
      fan[node[b]][node[b]] += weight;
      fan[node[a]][node[b]] -= weight;
      fan[node[b]][node[a]] -= weight;
    }
  }
  return prolongate(fan);
}

// Fan P1 mass (A/6 on the diagonal, A/12 off it, per fan triangle).
Mat3 fanMass(const std::array<V3, 3>& q) {
  V3 x = (1. / 3.) * (q[0] + q[1] + q[2]);
  double fan[4][4] = {};
  for (int i = 0; i < 3; i++) {
    int j = (i + 1) % 3;
    int node[3] = {i, j, 3};
    double area = 0.5 * norm(cross(q[j] - q[i], x - q[i]));
    for (int a = 0; a < 3; a++)
      for (int b = 0; b < 3; b++) fan[node[a]][node[b]] += (a == b ? area / 6. : area / 12.);
  }
  return prolongate(fan);
}

// ---- de Goes et al. on a triangle with sides e_i = q_{i+1} − q_i and midpoints b_i:
// U_i = (1/A) n × (b_i − c), V_i = e_i − n(n·e_i), P = I − V U, M = A UᵀU + λ PᵀP.
Mat3 innerProduct(const std::array<V3, 3>& q, V3 n, double area) {
  V3 c = (1. / 3.) * (q[0] + q[1] + q[2]);
  V3 U[3], V[3];
  for (int i = 0; i < 3; i++) {
    V3 e = q[(i + 1) % 3] - q[i], b = 0.5 * (q[i] + q[(i + 1) % 3]);
    U[i] = (1. / area) * cross(n, b - c);
    V[i] = e - dot(n, e) * n;
  }
  Mat3 P{}, M{};
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) P[i][j] = (i == j ? 1. : 0.) - dot(V[i], U[j]);
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      double pp = P[0][i] * P[0][j] + P[1][i] * P[1][j] + P[2][i] * P[2][j];
      M[i][j] = area * dot(U[i], U[j]) + polygonLambda * pp;
    }
  return M;
}

// L = Dᵀ M D with (D u)_i = u_{i+1} − u_i.
Mat3 localLaplacian(const Mat3& M) {
  // (M D)(i, j) = M(i, j−1) − M(i, j); L(i, j) = (M D)(i−1, j) − (M D)(i, j).
  Mat3 MD{}, L{};
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) MD[i][j] = M[i][(j + 2) % 3] - M[i][j];
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) L[i][j] = MD[(i + 2) % 3][j] - MD[i][j];
  return L;
}

// G column j = (1/A) n × ½(e_j + e_{j−1}).
std::array<V3, 3> gradient(const std::array<V3, 3>& q, V3 n, double area) {
  std::array<V3, 3> G;
  for (int j = 0; j < 3; j++) {
    V3 e = q[(j + 1) % 3] - q[j], ePrevious = q[j] - q[(j + 2) % 3];
    G[j] = (1. / area) * cross(n, 0.5 * (e + ePrevious));
  }
  return G;
}

// Each face's G.
std::vector<std::array<V3, 3>> faceGradients(const BareMesh& m, const BareInputs& in) {
  const double* normal = input(in, "faceNormals");
  const double* area = input(in, "faceAreas");
  std::vector<std::array<V3, 3>> G(m.nFaces);
  for (int f = 0; f < m.nFaces; f++) G[f] = gradient(relativeCorners(m, f), load3(normal, f), area[f]);
  return G;
}

// Σ_f B_f scattered on the vertex + neighbours pattern: entry (u, v) sums B_f(slot u, slot v) over
// the (at most two) faces of edge uv, the diagonal over the faces of v.
BareCsc<double> assembleFaceBlocks(const BareMesh& m, const std::vector<Mat3>& blocks) {
  auto block = [&](int h, int rowHalfedge, int columnHalfedge) {
    return blocks[m.face[h]][cornerSlot(m, rowHalfedge)][cornerSlot(m, columnHalfedge)];
  };
  return assembleVertexNeighbourMatrix<double>(
      m,
      [&](int h) { // h = v → u: u is the corner after v in face(h), before it in face(twin h)
        int t = BareMesh::twin(h);
        double sum = m.isInterior(h) ? block(h, m.next[h], h) : 0.;
        return sum + (m.isInterior(t) ? block(t, t, m.next[t]) : 0.);
      },
      [&](int h) { return m.isInterior(h) ? block(h, h, h) : 0.; });
}

template <typename LocalMatrix>
std::vector<Mat3> perFace(const BareMesh& m, LocalMatrix local) {
  std::vector<Mat3> blocks(m.nFaces);
  for (int f = 0; f < m.nFaces; f++) blocks[f] = local(f, relativeCorners(m, f));
  return blocks;
}

} // namespace

BareValue bareSimplePolygonLaplacian(const BareMesh& m, const BareInputs&) {
  return BareValue{{}, false, {assembleFaceBlocks(m, perFace(m, [](int, const auto& q) { return fanStiffness(q); }))}};
}

BareValue bareSimplePolygonVertexGalerkinMassMatrix(const BareMesh& m, const BareInputs&) {
  return BareValue{{}, false, {assembleFaceBlocks(m, perFace(m, [](int, const auto& q) { return fanMass(q); }))}};
}

// diag of the row sums of each face's prolongated fan mass.
BareValue bareSimplePolygonVertexLumpedMassMatrix(const BareMesh& m, const BareInputs&) {
  std::vector<double> lumped(m.nVertices, 0.);
  for (int f = 0; f < m.nFaces; f++) {
    Mat3 M = fanMass(relativeCorners(m, f));
    for (int i = 0; i < 3; i++) lumped[m.faceVertex[3 * f + i]] += M[i][0] + M[i][1] + M[i][2];
  }
  return BareValue{{}, false, {assembleDiagonal<double>(m.nVertices, [&](int v) { return lumped[v]; })}};
}

BareValue barePolygonLaplacian(const BareMesh& m, const BareInputs& in) {
  const double* normal = input(in, "faceNormals");
  const double* area = input(in, "faceAreas");
  return BareValue{{}, false, {assembleFaceBlocks(m, perFace(m, [&](int f, const auto& q) {
                                 return localLaplacian(innerProduct(q, load3(normal, f), area[f]));
                               }))}};
}

// 3F×V: rows 3f..3f+2 of column v hold G_f's column for v's corner, for each face f of v.
BareValue barePolygonGradientMatrix(const BareMesh& m, const BareInputs& in) {
  const std::vector<std::array<V3, 3>> G = faceGradients(m, in);
  return BareValue{{}, false, {assembleColumns<double>(
                                 3 * m.nFaces, m.nVertices,
                                 [&](int v) {
                                   int n = 0;
                                   forEachOutgoing(m, v, [&](int h) { n += 3 * m.isInterior(h); });
                                   return n;
                                 },
                                 [&](int v, auto emit) {
                                   forEachOutgoing(m, v, [&](int h) {
                                     if (!m.isInterior(h)) return;
                                     V3 g = G[m.face[h]][cornerSlot(m, h)];
                                     int row = 3 * m.face[h];
                                     emit(row, g.x);
                                     emit(row + 1, g.y);
                                     emit(row + 2, g.z);
                                   });
                                 })}};
}

// V×3F: column 3f+k holds A_f G_f(k, i) at the face's vertex rows.
BareValue barePolygonDivergenceMatrix(const BareMesh& m, const BareInputs& in) {
  const double* area = input(in, "faceAreas");
  const std::vector<std::array<V3, 3>> G = faceGradients(m, in);
  return BareValue{{}, false, {assembleColumns<double>(
                                 m.nVertices, 3 * m.nFaces, [](int) { return 3; },
                                 [&](int column, auto emit) {
                                   int f = column / 3, k = column % 3;
                                   for (int i = 0; i < 3; i++) {
                                     V3 g = G[f][i];
                                     emit(m.faceVertex[3 * f + i], area[f] * (k == 0 ? g.x : k == 1 ? g.y : g.z));
                                   }
                                 })}};
}

// diag(Σ_{f ∋ v} A_f / 3).
BareValue barePolygonVertexLumpedMassMatrix(const BareMesh& m, const BareInputs& in) {
  const double* area = input(in, "faceAreas");
  std::vector<double> lumped(m.nVertices, 0.);
  for (int c = 0; c < 3 * m.nFaces; c++) lumped[m.faceVertex[c]] += area[c / 3] / 3.;
  return BareValue{{}, false, {assembleDiagonal<double>(m.nVertices, [&](int v) { return lumped[v]; })}};
}

// D0 (H×V): −1 at the tail, +1 at the tip of each interior halfedge; D1 (F×H): +1 at (face(h), h);
// H0 = lumped areas and inverse; H1 (H×H) = each face's M at its halfedges; H2 = diag(1/A), inverse.
BareValue barePolygonDECOperators(const BareMesh& m, const BareInputs& in) {
  const double* normal = input(in, "faceNormals");
  const double* area = input(in, "faceAreas");
  std::vector<double> lumped(m.nVertices, 0.);
  for (int c = 0; c < 3 * m.nFaces; c++) lumped[m.faceVertex[c]] += area[c / 3] / 3.;
  std::vector<Mat3> M = perFace(m, [&](int f, const auto& q) { return innerProduct(q, load3(normal, f), area[f]); });

  BareValue out;
  out.real.push_back(assembleColumns<double>(
      m.nHalfedges, m.nVertices,
      [&](int v) {
        int n = 0;
        forEachOutgoing(m, v, [&](int h) { n += m.isInterior(h) + m.isInterior(BareMesh::twin(h)); });
        return n;
      },
      [&](int v, auto emit) {
        forEachOutgoing(m, v, [&](int h) {
          if (m.isInterior(h)) emit(h, -1.);
          if (m.isInterior(BareMesh::twin(h))) emit(BareMesh::twin(h), 1.);
        });
      }));
  out.real.push_back(assembleColumns<double>(
      m.nFaces, m.nHalfedges, [&](int h) { return static_cast<int>(m.isInterior(h)); },
      [&](int h, auto emit) { emit(m.face[h], 1.); }));
  out.real.push_back(assembleDiagonal<double>(m.nVertices, [&](int v) { return lumped[v]; }));
  out.real.push_back(assembleDiagonal<double>(m.nVertices, [&](int v) { return 1. / lumped[v]; }));
  out.real.push_back(assembleColumns<double>(
      m.nHalfedges, m.nHalfedges, [&](int h) { return m.isInterior(h) ? 3 : 0; },
      [&](int h, auto emit) {
        int f = m.face[h], j = cornerSlot(m, h);
        for (int i = 0; i < 3; i++) emit(m.faceHalfedge[3 * f + i], M[f][i][j]);
      }));
  out.real.push_back(assembleDiagonal<double>(m.nFaces, [&](int f) { return 1. / area[f]; }));
  out.real.push_back(assembleDiagonal<double>(m.nFaces, [&](int f) { return area[f]; }));
  return out;
}

} // namespace bench
