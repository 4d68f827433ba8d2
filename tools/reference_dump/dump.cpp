// Reference dumper: loads a mesh with geometry-central and writes every quantity as text.
// Usage: gcdump <mesh file> <general|manifold> <full|summary> <output file>
#include "geometrycentral/surface/edge_length_geometry.h"
#include "geometrycentral/surface/manifold_surface_mesh.h"
#include "geometrycentral/surface/meshio.h"
#include "geometrycentral/surface/surface_mesh.h"
#include "geometrycentral/surface/vertex_position_geometry.h"

#include <array>
#include <cmath>
#include <complex>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#ifndef GC_COMMIT
#define GC_COMMIT "unknown"
#endif

using namespace geometrycentral;
using namespace geometrycentral::surface;
using Basis = std::array<Vector3, 2>;

static FILE* out = nullptr;
static bool fullMode = true;

static std::string num(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.17g", x);
  return buf;
}

static std::string cleanMsg(const std::string& s) {
  std::string r;
  for (char c : s) r += (c == '\n' || c == '\r') ? ' ' : c;
  return r;
}

// ---- value extraction
static void put(std::vector<double>& v, double x) { v.push_back(x); }
static void put(std::vector<double>& v, Vector2 x) { v.push_back(x.x); v.push_back(x.y); }
static void put(std::vector<double>& v, Vector3 x) { v.push_back(x.x); v.push_back(x.y); v.push_back(x.z); }
static void put(std::vector<double>& v, std::complex<double> x) { v.push_back(x.real()); v.push_back(x.imag()); }
static void put(std::vector<double>& v, const std::array<Vector3, 2>& x) { put(v, x[0]); put(v, x[1]); }
template <class T> static int ncompOf();
template <> int ncompOf<double>() { return 1; }
template <> int ncompOf<Vector2>() { return 2; }
template <> int ncompOf<Vector3>() { return 3; }
template <> int ncompOf<std::array<Vector3, 2>>() { return 6; }

// ---- per-element table
struct Table {
  std::string name, etype;
  int ncomp = 1;
  std::vector<size_t> raw;
  std::vector<double> vals;     // n*ncomp (rows that threw are filled with NaN)
  std::vector<char> threw;      // per row
  std::string firstThrow;
};

static void writeTable(const Table& t) {
  size_t n = t.raw.size();
  size_t nThrow = 0;
  for (char c : t.threw) nThrow += c;
  if (n > 0 && nThrow == n) {
    std::fprintf(out, "quantity %s throws %s\n", t.name.c_str(), t.firstThrow.c_str());
    return;
  }
  if (fullMode) {
    std::fprintf(out, "quantity %s %s %zu %d\n", t.name.c_str(), t.etype.c_str(), n, t.ncomp);
    for (size_t i = 0; i < n; i++) {
      std::string line = std::to_string(t.raw[i]);
      if (t.threw[i]) {
        line += " throws";
      } else {
        for (int k = 0; k < t.ncomp; k++) line += " " + num(t.vals[i * t.ncomp + k]);
      }
      std::fprintf(out, "%s\n", line.c_str());
    }
    if (nThrow > 0) std::fprintf(out, "note %s element_throw_message %s\n", t.name.c_str(), t.firstThrow.c_str());
  } else {
    double sum = 0, sumAbs = 0, sumW = 0, mn = INFINITY, mx = -INFINITY;
    size_t nNaN = 0, nInf = 0, nFin = 0;
    for (size_t i = 0; i < n; i++) {
      if (t.threw[i]) continue;
      for (int k = 0; k < t.ncomp; k++) {
        double x = t.vals[i * t.ncomp + k];
        if (std::isnan(x)) { nNaN++; continue; }
        if (std::isinf(x)) { nInf++; continue; }
        nFin++;
        sum += x;
        sumAbs += std::fabs(x);
        sumW += double(i + 1) * double(k + 1) * x;
        mn = std::min(mn, x);
        mx = std::max(mx, x);
      }
    }
    if (nFin == 0) mn = mx = NAN;
    std::fprintf(out, "summary %s %zu %d %s %s %s %s %s %zu %zu %zu\n", t.name.c_str(), n, t.ncomp, num(sum).c_str(),
                 num(sumAbs).c_str(), num(sumW).c_str(), num(mn).c_str(), num(mx).c_str(), nNaN, nInf, nThrow);
  }
}

// Build a table by evaluating fn(element) -> value (value type T). Per-element throws are caught.
template <class T, class Range, class Fn>
static void elementTable(const std::string& name, const std::string& etype, Range range, Fn fn) {
  Table t;
  t.name = name;
  t.etype = etype;
  t.ncomp = ncompOf<T>();
  for (auto e : range) {
    t.raw.push_back(e.getIndex());
    std::vector<double> v;
    bool bad = false;
    try {
      T val = fn(e);
      put(v, val);
    } catch (std::exception& ex) {
      bad = true;
      if (t.firstThrow.empty()) t.firstThrow = cleanMsg(ex.what());
    } catch (...) {
      bad = true;
      if (t.firstThrow.empty()) t.firstThrow = "unknown exception";
    }
    if (bad) v.assign(t.ncomp, NAN);
    t.threw.push_back(bad);
    t.vals.insert(t.vals.end(), v.begin(), v.end());
  }
  writeTable(t);
}

template <class MAT>
static void writeMatrix(const std::string& name, const MAT& m0, bool isComplex) {
  MAT m = m0;
  m.makeCompressed();
  if (fullMode) {
    std::fprintf(out, "matrix %s %ld %ld %ld %s\n", name.c_str(), (long)m.rows(), (long)m.cols(), (long)m.nonZeros(),
                 isComplex ? "complex" : "real");
  }
  double sum = 0, sumAbs = 0, sumW = 0, mn = INFINITY, mx = -INFINITY;
  size_t nNaN = 0, nInf = 0, nFin = 0;
  for (int k = 0; k < m.outerSize(); ++k) {
    for (typename MAT::InnerIterator it(m, k); it; ++it) {
      std::vector<double> v;
      put(v, it.value());
      if (fullMode) {
        std::string line = std::to_string(it.row()) + " " + std::to_string(it.col());
        for (double x : v) line += " " + num(x);
        std::fprintf(out, "%s\n", line.c_str());
      } else {
        for (size_t c = 0; c < v.size(); c++) {
          double x = v[c];
          if (std::isnan(x)) { nNaN++; continue; }
          if (std::isinf(x)) { nInf++; continue; }
          nFin++;
          sum += x;
          sumAbs += std::fabs(x);
          sumW += double(it.row() + 1) * double(it.col() + 1) * double(c + 1) * x;
          mn = std::min(mn, x);
          mx = std::max(mx, x);
        }
      }
    }
  }
  if (!fullMode) {
    if (nFin == 0) mn = mx = NAN;
    std::fprintf(out, "summary_matrix %s %ld %ld %ld %s %s %s %s %s %s %zu %zu\n", name.c_str(), (long)m.rows(),
                 (long)m.cols(), (long)m.nonZeros(), isComplex ? "complex" : "real", num(sum).c_str(),
                 num(sumAbs).c_str(), num(sumW).c_str(), num(mn).c_str(), num(mx).c_str(), nNaN, nInf);
  }
}

static void writeThrow(const std::string& kind, const std::string& name, const std::string& msg) {
  std::fprintf(out, "%s %s throws %s\n", kind.c_str(), name.c_str(), cleanMsg(msg).c_str());
}

// Run `body` guarded; on exception, record it.
static void guarded(const std::string& kind, const std::string& name, const std::function<void()>& body) {
  try {
    body();
  } catch (std::exception& ex) {
    writeThrow(kind, name, ex.what());
  } catch (...) {
    writeThrow(kind, name, "unknown exception");
  }
  std::fflush(out);
}

// ---------------------------------------------------------------------------
static SurfaceMesh* gMesh = nullptr;

using GeomFactory = std::function<std::unique_ptr<IntrinsicGeometryInterface>()>;

// Cached quantity dumps. `req` calls require on a fresh geometry, `emit` writes its value.
template <class GEOM>
static void cached(const std::function<std::unique_ptr<GEOM>()>& make, const std::string& name,
                   const std::function<void(GEOM&)>& req, const std::function<void(GEOM&, const std::string&)>& emit) {
  std::unique_ptr<GEOM> g;
  try {
    g = make();
    req(*g);
  } catch (std::exception& ex) {
    writeThrow("quantity", name, ex.what());
    std::fflush(out);
    return;
  } catch (...) {
    writeThrow("quantity", name, "unknown exception");
    std::fflush(out);
    return;
  }
  guarded("quantity", name, [&]() { emit(*g, name); });
}

#define ROWS_V gMesh->vertices()
#define ROWS_H gMesh->halfedges()
#define ROWS_C gMesh->corners()
#define ROWS_E gMesh->edges()
#define ROWS_F gMesh->faces()

template <class GEOM>
static void intrinsicQuantities(const std::string& p, const std::function<std::unique_ptr<GEOM>()>& mk) {
  SurfaceMesh& mesh = *gMesh;
  (void)mesh;

#define QDAT(REQ, MEMBER, T, ROWS, ET)                                                                                 \
  cached<GEOM>(                                                                                                        \
      mk, p + #MEMBER, [](GEOM& g) { g.REQ(); },                                                                       \
      [](GEOM& g, const std::string& nm) {                                                                             \
        auto rows = ROWS;                                                                                              \
        using EL = decltype(*rows.begin());                                                                            \
        elementTable<T>(nm, ET, rows, [&](EL e) -> T { return g.MEMBER[e]; });                                         \
      })
#define QMAT(REQ, MEMBER, CPLX)                                                                                        \
  cached<GEOM>(                                                                                                        \
      mk, p + #MEMBER, [](GEOM& g) { g.REQ(); },                                                                       \
      [](GEOM& g, const std::string& nm) { writeMatrix(nm, g.MEMBER, CPLX); })
#define QSCAL(REQ, MEMBER)                                                                                             \
  cached<GEOM>(                                                                                                        \
      mk, p + #MEMBER, [](GEOM& g) { g.REQ(); },                                                                       \
      [](GEOM& g, const std::string& nm) { std::fprintf(out, "scalar %s %s\n", nm.c_str(), num(g.MEMBER).c_str()); })

  QDAT(requireEdgeLengths, edgeLengths, double, ROWS_E, "edge");
  QDAT(requireFaceAreas, faceAreas, double, ROWS_F, "face");
  QDAT(requireVertexDualAreas, vertexDualAreas, double, ROWS_V, "vertex");
  QDAT(requireCornerAngles, cornerAngles, double, ROWS_C, "corner");
  QDAT(requireVertexAngleSums, vertexAngleSums, double, ROWS_V, "vertex");
  QDAT(requireCornerScaledAngles, cornerScaledAngles, double, ROWS_C, "corner");
  QDAT(requireHalfedgeCotanWeights, halfedgeCotanWeights, double, ROWS_H, "halfedge");
  QDAT(requireEdgeCotanWeights, edgeCotanWeights, double, ROWS_E, "edge");
  QDAT(requireVertexGaussianCurvatures, vertexGaussianCurvatures, double, ROWS_V, "vertex");
  QDAT(requireFaceGaussianCurvatures, faceGaussianCurvatures, double, ROWS_F, "face");
  QDAT(requireHalfedgeVectorsInFace, halfedgeVectorsInFace, Vector2, ROWS_H, "halfedge");
  QDAT(requireTransportVectorsAcrossHalfedge, transportVectorsAcrossHalfedge, Vector2, ROWS_H, "halfedge");
  QDAT(requireHalfedgeVectorsInVertex, halfedgeVectorsInVertex, Vector2, ROWS_H, "halfedge");
  QDAT(requireTransportVectorsAlongHalfedge, transportVectorsAlongHalfedge, Vector2, ROWS_H, "halfedge");
  QSCAL(requireShapeLengthScale, shapeLengthScale);
  QSCAL(requireMeshLengthScale, meshLengthScale);
  QMAT(requireCotanLaplacian, cotanLaplacian, false);
  QMAT(requireVertexLumpedMassMatrix, vertexLumpedMassMatrix, false);
  QMAT(requireVertexGalerkinMassMatrix, vertexGalerkinMassMatrix, false);
  QMAT(requireVertexConnectionLaplacian, vertexConnectionLaplacian, true);
  QMAT(requireFaceGalerkinMassMatrix, faceGalerkinMassMatrix, false);
  QMAT(requireFaceConnectionLaplacian, faceConnectionLaplacian, true);
  QMAT(requireCrouzeixRaviartLaplacian, crouzeixRaviartLaplacian, false);
  QMAT(requireCrouzeixRaviartMassMatrix, crouzeixRaviartMassMatrix, false);
  QMAT(requireCrouzeixRaviartConnectionLaplacian, crouzeixRaviartConnectionLaplacian, true);
  QMAT(requireDECOperators, hodge0, false);
  QMAT(requireDECOperators, hodge0Inverse, false);
  QMAT(requireDECOperators, hodge1, false);
  QMAT(requireDECOperators, hodge1Inverse, false);
  QMAT(requireDECOperators, hodge2, false);
  QMAT(requireDECOperators, hodge2Inverse, false);
  QMAT(requireDECOperators, d0, false);
  QMAT(requireDECOperators, d1, false);
}

static void extrinsicEmbeddedQuantities(const std::function<std::unique_ptr<VertexPositionGeometry>()>& mk) {
  using GEOM = VertexPositionGeometry;
  const std::string p = "";
  QDAT(requireEdgeDihedralAngles, edgeDihedralAngles, double, ROWS_E, "edge");
  QDAT(requireVertexMeanCurvatures, vertexMeanCurvatures, double, ROWS_V, "vertex");
  QDAT(requireVertexMinPrincipalCurvatures, vertexMinPrincipalCurvatures, double, ROWS_V, "vertex");
  QDAT(requireVertexMaxPrincipalCurvatures, vertexMaxPrincipalCurvatures, double, ROWS_V, "vertex");
  QDAT(requireVertexPrincipalCurvatureDirections, vertexPrincipalCurvatureDirections, Vector2, ROWS_V, "vertex");
  QDAT(requireFacePrincipalCurvatureDirections, facePrincipalCurvatureDirections, Vector2, ROWS_F, "face");
  QDAT(requireFaceNormals, faceNormals, Vector3, ROWS_F, "face");
  QDAT(requireVertexNormals, vertexNormals, Vector3, ROWS_V, "vertex");
  QDAT(requireFaceTangentBasis, faceTangentBasis, Basis, ROWS_F, "face");
  QDAT(requireVertexTangentBasis, vertexTangentBasis, Basis, ROWS_V, "vertex");
  QDAT(requireVertexDualMeanCurvatureNormals, vertexDualMeanCurvatureNormals, Vector3, ROWS_V, "vertex");
  QMAT(requireSimplePolygonLaplacian, simplePolygonLaplacian, false);
  QMAT(requireSimplePolygonVertexGalerkinMassMatrix, simplePolygonVertexGalerkinMassMatrix, false);
  QMAT(requireSimplePolygonVertexLumpedMassMatrix, simplePolygonVertexLumpedMassMatrix, false);
  QMAT(requirePolygonLaplacian, polygonLaplacian, false);
  QMAT(requirePolygonGradientMatrix, polygonGradientMatrix, false);
  QMAT(requirePolygonDivergenceMatrix, polygonDivergenceMatrix, false);
  QMAT(requirePolygonVertexLumpedMassMatrix, polygonVertexLumpedMassMatrix, false);
  QMAT(requirePolygonVertexConnectionLaplacian, polygonVertexConnectionLaplacian, true);
  QMAT(requirePolygonDECOperators, polygonD0, false);
  QMAT(requirePolygonDECOperators, polygonD1, false);
  QMAT(requirePolygonDECOperators, polygonHodge0, false);
  QMAT(requirePolygonDECOperators, polygonHodge0Inverse, false);
  QMAT(requirePolygonDECOperators, polygonHodge1, false);
  QMAT(requirePolygonDECOperators, polygonHodge2, false);
  QMAT(requirePolygonDECOperators, polygonHodge2Inverse, false);
}

// ---------------------------------------------------------------------------
static void header(SurfaceMesh& mesh, ManifoldSurfaceMesh* mm) {
  auto kv = [&](const char* k, const std::function<std::string()>& f) {
    try {
      std::string v = f();
      std::fprintf(out, "%s %s\n", k, v.c_str());
    } catch (std::exception& ex) {
      std::fprintf(out, "%s throws %s\n", k, cleanMsg(ex.what()).c_str());
    }
  };
  auto S = [](size_t x) { return std::to_string(x); };
  auto B = [](bool b) { return std::string(b ? "1" : "0"); };
  kv("nVertices", [&] { return S(mesh.nVertices()); });
  kv("nHalfedges", [&] { return S(mesh.nHalfedges()); });
  kv("nInteriorHalfedges", [&] { return S(mesh.nInteriorHalfedges()); });
  kv("nExteriorHalfedges", [&] { return S(mesh.nExteriorHalfedges()); });
  kv("nCorners", [&] { return S(mesh.nCorners()); });
  kv("nEdges", [&] { return S(mesh.nEdges()); });
  kv("nFaces", [&] { return S(mesh.nFaces()); });
  kv("nBoundaryLoops", [&] { return S(mesh.nBoundaryLoops()); });
  kv("eulerCharacteristic", [&] { return mm ? std::to_string(mm->eulerCharacteristic()) : std::string("na"); });
  kv("genus", [&] { return mm ? std::to_string(mm->genus()) : std::string("na"); });
  kv("nConnectedComponents", [&] { return S(mesh.nConnectedComponents()); });
  kv("hasBoundary", [&] { return B(mesh.hasBoundary()); });
  kv("isTriangular", [&] { return B(mesh.isTriangular()); });
  kv("isManifold", [&] { return B(mesh.isManifold()); });
  kv("isEdgeManifold", [&] { return B(mesh.isEdgeManifold()); });
  kv("isOriented", [&] { return B(mesh.isOriented()); });
  kv("nHalfedgesCapacity", [&] { return S(mesh.nHalfedgesCapacity()); });
  kv("nEdgesCapacity", [&] { return S(mesh.nEdgesCapacity()); });
  kv("nFacesCapacity", [&] { return S(mesh.nFacesCapacity()); });
  kv("nVerticesCapacity", [&] { return S(mesh.nVerticesCapacity()); });
  kv("nCornersCapacity", [&] { return S(mesh.nCornersCapacity()); });
  kv("nBoundaryLoopsCapacity", [&] { return S(mesh.nBoundaryLoopsCapacity()); });
  kv("usesImplicitTwin", [&] { return B(mesh.usesImplicitTwin()); });
}

static void connectivity(SurfaceMesh& mesh) {
  // raw per-element records
  Table th, tv, te, tf, tb, tvf, tef;
  th.name = "conn.halfedge"; th.etype = "halfedge"; th.ncomp = 8;
  tv.name = "conn.vertex"; tv.etype = "vertex"; tv.ncomp = 1;
  te.name = "conn.edge"; te.etype = "edge"; te.ncomp = 1;
  tf.name = "conn.face"; tf.etype = "face"; tf.ncomp = 1;
  tb.name = "conn.boundaryLoop"; tb.etype = "boundaryLoop"; tb.ncomp = 1;
  tvf.name = "conn.vertexFlags"; tvf.etype = "vertex"; tvf.ncomp = 5;
  tef.name = "conn.edgeFlags"; tef.etype = "edge"; tef.ncomp = 3;
  auto add = [](Table& t, size_t raw, std::vector<double> v) {
    t.raw.push_back(raw);
    t.threw.push_back(0);
    t.vals.insert(t.vals.end(), v.begin(), v.end());
  };
  // note: on a general SurfaceMesh, Halfedge::isDead() is false for unused capacity slots past the fill
  // (they hold 0, not INVALID_IND), so enumerate through the mesh's halfedges() range instead.
  for (Halfedge h : mesh.halfedges()) {
    size_t i = h.getIndex();
    add(th, i,
        {(double)h.next().getIndex(), (double)h.twin().getIndex(), (double)h.sibling().getIndex(),
         (double)h.vertex().getIndex(), (double)h.edge().getIndex(), (double)h.face().getIndex(),
         (double)h.orientation(), (double)h.isInterior()});
    if (fullMode)
      std::fprintf(out, "h %zu %zu %zu %zu %zu %zu %zu %d %d\n", i, h.next().getIndex(), h.twin().getIndex(),
                   h.sibling().getIndex(), h.vertex().getIndex(), h.edge().getIndex(), h.face().getIndex(),
                   (int)h.orientation(), (int)h.isInterior());
  }
  for (Vertex v : mesh.vertices()) {
    add(tv, v.getIndex(), {(double)v.halfedge().getIndex()});
    if (fullMode) std::fprintf(out, "v %zu %zu\n", v.getIndex(), v.halfedge().getIndex());
  }
  for (Edge e : mesh.edges()) {
    add(te, e.getIndex(), {(double)e.halfedge().getIndex()});
    if (fullMode) std::fprintf(out, "e %zu %zu\n", e.getIndex(), e.halfedge().getIndex());
  }
  for (Face f : mesh.faces()) {
    add(tf, f.getIndex(), {(double)f.halfedge().getIndex()});
    if (fullMode) std::fprintf(out, "f %zu %zu\n", f.getIndex(), f.halfedge().getIndex());
  }
  for (BoundaryLoop bl : mesh.boundaryLoops()) {
    add(tb, bl.getIndex(), {(double)bl.halfedge().getIndex()});
    if (fullMode) std::fprintf(out, "bl %zu %zu\n", bl.getIndex(), bl.halfedge().getIndex());
  }
  for (Vertex v : mesh.vertices()) {
    if (fullMode) {
      std::string line = "vout " + std::to_string(v.getIndex());
      for (Halfedge h : v.outgoingHalfedges()) line += " " + std::to_string(h.getIndex());
      std::fprintf(out, "%s\n", line.c_str());
    }
  }
  for (Vertex v : mesh.vertices()) {
    add(tvf, v.getIndex(),
        {(double)v.isManifold(), (double)v.isManifoldAndOriented(), (double)v.isBoundary(), (double)v.degree(),
         (double)v.faceDegree()});
    if (fullMode)
      std::fprintf(out, "vflags %zu %d %d %d %zu %zu\n", v.getIndex(), (int)v.isManifold(),
                   (int)v.isManifoldAndOriented(), (int)v.isBoundary(), v.degree(), v.faceDegree());
  }
  for (Edge e : mesh.edges()) {
    add(tef, e.getIndex(), {(double)e.isManifold(), (double)e.isOriented(), (double)e.isBoundary()});
    if (fullMode)
      std::fprintf(out, "eflags %zu %d %d %d\n", e.getIndex(), (int)e.isManifold(), (int)e.isOriented(),
                   (int)e.isBoundary());
  }
  if (!fullMode) {
    for (Table* t : {&th, &tv, &te, &tf, &tb, &tvf, &tef}) writeTable(*t);
    // outgoing-halfedge walk summary: per vertex, components (count, sum of (pos+1)*index)
    Table to;
    to.name = "conn.vertexOutgoing"; to.etype = "vertex"; to.ncomp = 2;
    for (Vertex v : mesh.vertices()) {
      double cnt = 0, w = 0;
      for (Halfedge h : v.outgoingHalfedges()) { cnt += 1; w += cnt * (double)h.getIndex(); }
      add(to, v.getIndex(), {cnt, w});
    }
    writeTable(to);
  }
  std::fflush(out);
}

static void immediates(VertexPositionGeometry& geo) {
  SurfaceMesh& mesh = *gMesh;
  VertexPositionGeometry* g = &geo;
  elementTable<double>("imm.edgeLength", "edge", mesh.edges(), [&](Edge e) { return g->edgeLength(e); });
  elementTable<double>("imm.faceArea", "face", mesh.faces(), [&](Face f) { return g->faceArea(f); });
  elementTable<double>("imm.vertexDualArea", "vertex", mesh.vertices(), [&](Vertex v) { return g->vertexDualArea(v); });
  elementTable<double>("imm.cornerAngle", "corner", mesh.corners(), [&](Corner c) { return g->cornerAngle(c); });
  elementTable<double>("imm.halfedgeCotanWeight", "halfedge", mesh.halfedges(),
                       [&](Halfedge h) { return g->halfedgeCotanWeight(h); });
  elementTable<double>("imm.edgeCotanWeight", "edge", mesh.edges(), [&](Edge e) { return g->edgeCotanWeight(e); });
  elementTable<Vector3>("imm.faceNormal", "face", mesh.faces(), [&](Face f) { return g->faceNormal(f); });
  elementTable<Vector3>("imm.halfedgeVector", "halfedge", mesh.halfedges(),
                        [&](Halfedge h) { return g->halfedgeVector(h); });
  elementTable<double>("imm.edgeDihedralAngle", "edge", mesh.edges(),
                       [&](Edge e) { return g->edgeDihedralAngle(e); });
  elementTable<double>("imm.vertexMeanCurvature", "vertex", mesh.vertices(),
                       [&](Vertex v) { return g->vertexMeanCurvature(v); });
  elementTable<double>("imm.vertexGaussianCurvature", "vertex", mesh.vertices(),
                       [&](Vertex v) { return g->vertexGaussianCurvature(v); });
  elementTable<double>("imm.vertexMinPrincipalCurvature", "vertex", mesh.vertices(),
                       [&](Vertex v) { return g->vertexMinPrincipalCurvature(v); });
  elementTable<double>("imm.vertexMaxPrincipalCurvature", "vertex", mesh.vertices(),
                       [&](Vertex v) { return g->vertexMaxPrincipalCurvature(v); });
  elementTable<Vector3>("imm.vertexDualMeanCurvatureNormal", "vertex", mesh.vertices(),
                        [&](Vertex v) { return g->vertexDualMeanCurvatureNormal(v); });
  std::fflush(out);
}

static void elgImmediates(EdgeLengthGeometry& geo) {
  SurfaceMesh& mesh = *gMesh;
  EdgeLengthGeometry* g = &geo;
  elementTable<double>("elg.imm.faceArea", "face", mesh.faces(), [&](Face f) { return g->faceArea(f); });
  elementTable<double>("elg.imm.vertexDualArea", "vertex", mesh.vertices(),
                       [&](Vertex v) { return g->vertexDualArea(v); });
  elementTable<double>("elg.imm.cornerAngle", "corner", mesh.corners(), [&](Corner c) { return g->cornerAngle(c); });
  elementTable<double>("elg.imm.halfedgeCotanWeight", "halfedge", mesh.halfedges(),
                       [&](Halfedge h) { return g->halfedgeCotanWeight(h); });
  elementTable<double>("elg.imm.edgeCotanWeight", "edge", mesh.edges(), [&](Edge e) { return g->edgeCotanWeight(e); });
  elementTable<double>("elg.imm.vertexGaussianCurvature", "vertex", mesh.vertices(),
                       [&](Vertex v) { return g->vertexGaussianCurvature(v); });
  elementTable<double>("elg.imm.faceCircumradius", "face", mesh.faces(),
                       [&](Face f) { return g->faceCircumradius(f); });
  std::fflush(out);
}

int main(int argc, char** argv) {
  if (argc < 5) {
    std::fprintf(stderr, "usage: %s <mesh> <general|manifold> <full|summary> <out> [type]\n", argv[0]);
    return 2;
  }
  std::string path = argv[1], mode = argv[2], dumpMode = argv[3], outPath = argv[4];
  std::string type = argc > 5 ? argv[5] : "";
  fullMode = (dumpMode == "full");
  out = std::fopen(outPath.c_str(), "w");
  if (!out) {
    std::perror("open output");
    return 1;
  }
  std::string base = path.substr(path.find_last_of('/') == std::string::npos ? 0 : path.find_last_of('/') + 1);
  std::fprintf(out, "mesh %s\n", base.c_str());
  std::fprintf(out, "mode %s\n", mode.c_str());
  std::fprintf(out, "gc_commit %s\n", GC_COMMIT);
  std::fprintf(out, "dump %s\n", fullMode ? "full" : "summary");

  std::unique_ptr<SurfaceMesh> mesh;
  ManifoldSurfaceMesh* mm = nullptr;
  std::unique_ptr<VertexPositionGeometry> geom;
  try {
    if (mode == "manifold") {
      std::unique_ptr<ManifoldSurfaceMesh> m;
      std::tie(m, geom) = readManifoldSurfaceMesh(path, type);
      mm = m.get();
      mesh = std::move(m);
    } else {
      std::tie(mesh, geom) = readSurfaceMesh(path, type);
    }
  } catch (std::exception& ex) {
    std::fprintf(out, "load throws %s\n", cleanMsg(ex.what()).c_str());
    std::fprintf(out, "end\n");
    std::fclose(out);
    return 0;
  }
  gMesh = mesh.get();

  header(*mesh, mm);
  connectivity(*mesh);

  // positions, copied so that every quantity gets a fresh geometry
  VertexData<Vector3> positions = geom->inputVertexPositions;
  elementTable<Vector3>("vertexPositions", "vertex", mesh->vertices(), [&](Vertex v) { return positions[v]; });

  std::function<std::unique_ptr<VertexPositionGeometry>()> mkV = [&]() {
    return std::unique_ptr<VertexPositionGeometry>(new VertexPositionGeometry(*gMesh, positions));
  };
  intrinsicQuantities<VertexPositionGeometry>("", mkV);
  extrinsicEmbeddedQuantities(mkV);
  guarded("quantity", "imm", [&]() {
    auto g = mkV();
    immediates(*g);
  });

  // EdgeLengthGeometry from the positions' edge lengths
  EdgeData<double> lengths;
  bool haveLengths = false;
  try {
    auto g = mkV();
    g->requireEdgeLengths();
    lengths = g->edgeLengths;
    haveLengths = true;
  } catch (std::exception& ex) {
    writeThrow("quantity", "elg", ex.what());
  }
  if (haveLengths) {
    std::function<std::unique_ptr<EdgeLengthGeometry>()> mkE = [&]() {
      return std::unique_ptr<EdgeLengthGeometry>(new EdgeLengthGeometry(*gMesh, lengths));
    };
    intrinsicQuantities<EdgeLengthGeometry>("elg.", mkE);
    guarded("quantity", "elg.imm", [&]() {
      auto g = mkE();
      elgImmediates(*g);
    });
  }
  std::fprintf(out, "end\n");
  std::fclose(out);
  return 0;
}
