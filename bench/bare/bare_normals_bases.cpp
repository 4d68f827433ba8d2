// Face and vertex normals, tangent bases, and mean-curvature normals.
#include "bare/bare_kernels.h"
#include "bare/bare_math.h"

namespace bench {

// n_f = unit((p1 − p0) × (p2 − p0)).
BareValue bareFaceNormals(const BareMesh& m, const BareInputs&) {
  BareValue out;
  out.dense.resize(3 * m.nFaces);
  const double* p = m.position.data();
  const int* fv = m.faceVertex.data();
  for (int f = 0; f < m.nFaces; f++) {
    V3 p0 = load3(p, fv[3 * f]), p1 = load3(p, fv[3 * f + 1]), p2 = load3(p, fv[3 * f + 2]);
    store3(out.dense.data(), f, unit(cross(p1 - p0, p2 - p0)));
  }
  return out;
}

// N_v = unit(Σ over v's corners of θ_c n_f), scattered corner by corner.
BareValue bareVertexNormals(const BareMesh& m, const BareInputs& in) {
  BareValue out;
  out.dense.assign(3 * m.nVertices, 0.);
  const double* normal = input(in, "faceNormals");
  const double* angle = input(in, "cornerAngles");
  double* N = out.dense.data();
  for (int c = 0; c < 3 * m.nFaces; c++) {
    int v = m.faceVertex[c];
    store3(N, v, load3(N, v) + angle[m.faceHalfedge[c]] * load3(normal, c / 3));
  }
  for (int v = 0; v < m.nVertices; v++) store3(N, v, unit(load3(N, v)));
  return out;
}

// X = unit(projection of p1 − p0 onto the face plane), Y = n × X (a triangle's x-axis is its
// f.halfedge(), at angle 0 in the face frame).
BareValue bareFaceTangentBasis(const BareMesh& m, const BareInputs& in) {
  BareValue out;
  out.dense.resize(6 * m.nFaces);
  const double* p = m.position.data();
  const double* normal = input(in, "faceNormals");
  for (int f = 0; f < m.nFaces; f++) {
    V3 n = load3(normal, f);
    V3 d = load3(p, m.faceVertex[3 * f + 1]) - load3(p, m.faceVertex[3 * f]);
    V3 X = unit(d - dot(n, d) * n);
    store3(out.dense.data(), 2 * f, X);
    store3(out.dense.data(), 2 * f + 1, cross(n, X));
  }
  return out;
}

namespace {

// v rotated by θ about the unit axis a (right-hand rule), Rodrigues' formula on the part of v
// perpendicular to a; the parallel part alone if the perpendicular part vanishes.
V3 rotateAround(V3 v, V3 a, double theta) {
  V3 parallel = dot(v, a) * a, perpendicular = v - parallel;
  if (dot(perpendicular, perpendicular) == 0.) return parallel;
  return std::cos(theta) * perpendicular + std::sin(theta) * cross(a, perpendicular) + parallel;
}

} // namespace

// X = unit(Σ_{h out of v} rotateAround(proj_N(p_tip − p_tail), N, −arg V_h)), Y = N × X, with
// V = halfedgeVectorsInVertex; the sum is scattered over all halfedges (exterior ones too).
BareValue bareVertexTangentBasis(const BareMesh& m, const BareInputs& in) {
  BareValue out;
  out.dense.assign(6 * m.nVertices, 0.);
  const double* p = m.position.data();
  const double* normal = input(in, "vertexNormals");
  const double* inVertex = input(in, "halfedgeVectorsInVertex");
  double* basis = out.dense.data();
  for (int h = 0; h < m.nHalfedges; h++) {
    int v = m.vertex[h];
    V3 N = load3(normal, v);
    V3 d = load3(p, m.tip(h)) - load3(p, v);
    C2 z = load2(inVertex, h);
    V3 rotated = rotateAround(d - dot(N, d) * N, N, -std::atan2(z.im, z.re));
    store3(basis, 2 * v, load3(basis, 2 * v) + rotated);
  }
  for (int v = 0; v < m.nVertices; v++) {
    V3 N = load3(normal, v), X = unit(load3(basis, 2 * v));
    store3(basis, 2 * v, X);
    store3(basis, 2 * v + 1, cross(N, X));
  }
  return out;
}

// ½ L P: for each edge (i, j), w_e (p_i − p_j)/2 at i and w_e (p_j − p_i)/2 at j.
BareValue bareVertexDualMeanCurvatureNormals(const BareMesh& m, const BareInputs& in) {
  BareValue out;
  out.dense.assign(3 * m.nVertices, 0.);
  const double* p = m.position.data();
  const double* weight = input(in, "edgeCotanWeights");
  double* H = out.dense.data();
  for (int e = 0; e < m.nEdges; e++) {
    int i = m.vertex[2 * e], j = m.vertex[2 * e + 1];
    V3 d = (0.5 * weight[e]) * (load3(p, i) - load3(p, j));
    store3(H, i, load3(H, i) + d);
    store3(H, j, load3(H, j) - d);
  }
  return out;
}

} // namespace bench
