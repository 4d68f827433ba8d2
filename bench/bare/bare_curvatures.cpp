// Angle-defect, dihedral-angle and principal curvatures, and principal directions.
#include "bare/bare_kernels.h"
#include "bare/bare_math.h"

#include <algorithm>

namespace bench {

// K_v = 2π − Θ_v inside, 0 at boundary vertices.
BareValue bareVertexGaussianCurvatures(const BareMesh& m, const BareInputs& in) {
  BareValue out;
  out.dense.resize(m.nVertices);
  const double* angleSum = input(in, "vertexAngleSums");
  for (int v = 0; v < m.nVertices; v++) out.dense[v] = m.vertexOnBoundary[v] ? 0. : 2. * M_PI - angleSum[v];
  return out;
}

// K_f = −π + Σ of the face's scaled angles.
BareValue bareFaceGaussianCurvatures(const BareMesh& m, const BareInputs& in) {
  BareValue out;
  out.dense.resize(m.nFaces);
  const double* scaled = input(in, "cornerScaledAngles");
  const int* fh = m.faceHalfedge.data();
  for (int f = 0; f < m.nFaces; f++) out.dense[f] = -M_PI + scaled[fh[3 * f]] + scaled[fh[3 * f + 1]] + scaled[fh[3 * f + 2]];
  return out;
}

// β_e = atan2(t·(N1×N2), N1·N2) with N1, N2 the normals of the faces of 2e and 2e+1 and t the
// unit direction of 2e; 0 on boundary edges.
BareValue bareEdgeDihedralAngles(const BareMesh& m, const BareInputs& in) {
  BareValue out;
  out.dense.resize(m.nEdges);
  const double* p = m.position.data();
  const double* normal = input(in, "faceNormals");
  for (int e = 0; e < m.nEdges; e++) {
    int a = 2 * e, b = 2 * e + 1;
    if (!m.isInterior(a) || !m.isInterior(b)) {
      out.dense[e] = 0.;
      continue;
    }
    V3 n1 = load3(normal, m.face[a]), n2 = load3(normal, m.face[b]);
    V3 t = unit(load3(p, m.vertex[b]) - load3(p, m.vertex[a]));
    out.dense[e] = std::atan2(dot(t, cross(n1, n2)), dot(n1, n2));
  }
  return out;
}

// H_v = ¼ Σ_{edges at v} β_e ℓ_e, scattered edge by edge.
BareValue bareVertexMeanCurvatures(const BareMesh& m, const BareInputs& in) {
  BareValue out;
  out.dense.assign(m.nVertices, 0.);
  const double* length = input(in, "edgeLengths");
  const double* dihedral = input(in, "edgeDihedralAngles");
  for (int e = 0; e < m.nEdges; e++) {
    double term = 0.25 * dihedral[e] * length[e];
    out.dense[m.vertex[2 * e]] += term;
    out.dense[m.vertex[2 * e + 1]] += term;
  }
  return out;
}

namespace {

// κ = H ∓ √max(0, H² − K) with the pointwise H = H_v/A*, K = K_v/A*.
BareValue principalCurvatures(const BareMesh& m, const BareInputs& in, double sign) {
  BareValue out;
  out.dense.resize(m.nVertices);
  const double* gauss = input(in, "vertexGaussianCurvatures");
  const double* mean = input(in, "vertexMeanCurvatures");
  const double* dualArea = input(in, "vertexDualAreas");
  for (int v = 0; v < m.nVertices; v++) {
    double H = mean[v] / dualArea[v], K = gauss[v] / dualArea[v];
    out.dense[v] = H + sign * std::sqrt(std::max(0., H * H - K));
  }
  return out;
}

} // namespace

BareValue bareVertexMinPrincipalCurvatures(const BareMesh& m, const BareInputs& in) {
  return principalCurvatures(m, in, -1.);
}
BareValue bareVertexMaxPrincipalCurvatures(const BareMesh& m, const BareInputs& in) {
  return principalCurvatures(m, in, +1.);
}

// D_v = −¼ Σ_{h out of v} β_e V_h² / ℓ_e, V = halfedgeVectorsInVertex, scattered over halfedges.
BareValue bareVertexPrincipalCurvatureDirections(const BareMesh& m, const BareInputs& in) {
  BareValue out;
  out.dense.assign(2 * m.nVertices, 0.);
  const double* length = input(in, "edgeLengths");
  const double* dihedral = input(in, "edgeDihedralAngles");
  const double* inVertex = input(in, "halfedgeVectorsInVertex");
  for (int h = 0; h < m.nHalfedges; h++) {
    int e = BareMesh::edge(h), v = m.vertex[h];
    C2 z = load2(inVertex, h);
    C2 term = (-0.25 * dihedral[e] / length[e]) * (z * z);
    out.dense[2 * v] += term.re;
    out.dense[2 * v + 1] += term.im;
  }
  return out;
}

// −¼ Σ_{h ∈ f} β_e F_h² / ℓ_e, F = halfedgeVectorsInFace.
BareValue bareFacePrincipalCurvatureDirections(const BareMesh& m, const BareInputs& in) {
  BareValue out;
  out.dense.resize(2 * m.nFaces);
  const double* length = input(in, "edgeLengths");
  const double* dihedral = input(in, "edgeDihedralAngles");
  const double* inFace = input(in, "halfedgeVectorsInFace");
  for (int f = 0; f < m.nFaces; f++) {
    C2 sum{0., 0.};
    for (int k = 0; k < 3; k++) {
      int h = m.faceHalfedge[3 * f + k], e = BareMesh::edge(h);
      C2 z = load2(inFace, h);
      C2 term = (-0.25 * dihedral[e] / length[e]) * (z * z);
      sum = {sum.re + term.re, sum.im + term.im};
    }
    store2(out.dense.data(), f, sum);
  }
  return out;
}

} // namespace bench
