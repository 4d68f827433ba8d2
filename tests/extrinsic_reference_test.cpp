// The extrinsic and embedded quantities and VertexPositionGeometry's immediates against the
// geometry-central dumps in tests/data/reference, on every real mesh in both mesh modes: values to
// a relative 1e-8 (full dumps) or matching statistics (summary dumps), NaN where the reference has
// NaN, and a throw wherever the reference throws. The deliberate differences of docs/CONVENTIONS.md and
// docs/CONVENTIONS.md are checked the meshq way instead.

#include "extrinsic_test_helpers.h"
#include "reference_compare.h"
#include "reference_dump.h"

#include "geometrycentral/surface/meshio.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <string>

using namespace geometrycentral;
using namespace geometrycentral::surface;
using namespace meshq_test;

namespace {

const std::vector<std::string> kMeshes = {
    "tet.obj",      "cat_head.obj",   "dodecahedron_poly.obj", "platonic_shelf.obj", "moebius.obj",
    "hourglass_ico.obj", "triple_vierbein.obj", "fan3.obj", "stl_box_ascii.stl", "stl_box_binary.stl",
    "bob_small.ply", "sphere_small.ply", "cow.obj",       "fandisk.obj",         "fox.ply",
    "homer.obj",    "lego.ply",       "rocker-arm.obj",        "spot.obj",           "stanford-bunny.obj",
    "teapot.obj"};

bool fileExists(const std::string& path) { return std::ifstream(path).good(); }

// One quantity computed by meshq: a row of components per element in iteration order (an empty
// row where a per-element call threw), or the message if the whole quantity threw.
struct Computed {
  bool threw = false;
  std::string message;
  std::vector<std::vector<double>> rows;
};

template <typename Range, typename Fn>
Computed perElement(Range range, Fn value) {
  Computed out;
  for (auto element : range) {
    try {
      out.rows.push_back(components(value(element)));
    } catch (const std::runtime_error&) {
      out.rows.push_back({});
    }
  }
  return out;
}

// A cached quantity: require it, then read it element by element.
template <typename Range, typename Data>
Computed cached(const std::function<void()>& require, Range range, const Data& data) {
  Computed out;
  try {
    require();
  } catch (const std::runtime_error& e) {
    out.threw = true;
    out.message = e.what();
    return out;
  }
  return perElement(range, [&](typename Data::key_type e) { return data[e]; });
}

// The reference's text after "GC_SAFETY_ASSERT FAILURE from <file>:<line> - ".
std::string referenceMessage(const std::string& message) {
  size_t dash = message.find(" - ");
  return dash == std::string::npos ? message : message.substr(dash + 3);
}

bool rowThrew(const std::vector<double>& row, size_t nComponents) {
  return row.size() != nComponents || (row.size() == 1 && std::isnan(row[0]));
}

// keep(denseIndex) selects the elements compared (full dumps only; a summary is compared whole).
using ElementFilter = std::function<bool(size_t)>;

// Values agree when |a − b| ≤ 1e-8 · max(|b|, the largest |value| of the quantity, floor); the
// floor is the size of the terms a sum cancels down from (e.g. the dihedral terms of a mean
// curvature that is 0 up to rounding), so rounding noise is judged against what produced it.
// slack (if given) adds an absolute tolerance per element, for values whose conditioning is
// worse than their size suggests.
void expectFullMatch(const ReferenceQuantity& ref, const Computed& mine, const ElementFilter& keep, double floor,
                     const std::vector<double>* slack) {
  ASSERT_EQ(mine.rows.size(), ref.values.size());
  double scale = floor;
  for (const auto& row : ref.values) {
    for (double x : row) {
      if (std::isfinite(x)) scale = std::max(scale, std::fabs(x));
    }
  }
  size_t nBad = 0;
  for (size_t i = 0; i < ref.values.size(); i++) {
    if (keep && !keep(i)) continue;
    const auto& theirs = ref.values[i];
    const auto& ours = mine.rows[i];
    if (rowThrew(theirs, ref.nComponents)) {
      EXPECT_TRUE(ours.empty()) << "element " << i << ": the reference throws here";
      continue;
    }
    ASSERT_EQ(ours.size(), theirs.size()) << "element " << i << " threw in meshq";
    for (size_t k = 0; k < ours.size(); k++) {
      bool agree = valuesAgree(ours[k], theirs[k], 1e-8, scale) ||
                   (slack && std::fabs(ours[k] - theirs[k]) <= 1e-8 * std::max(std::fabs(theirs[k]), scale) + (*slack)[i]);
      if (!agree && nBad++ < 5) {
        ADD_FAILURE() << "element " << i << " component " << k << ": meshq " << ours[k] << ", reference "
                      << theirs[k] << " (scale " << scale << ")";
      }
    }
  }
  EXPECT_EQ(nBad, 0u);
}

// summary fields: n ncomp sum sumAbs sumIndexWeighted min max nNaN nInf nThrow (finite values only
// in the sums and extremes, weights (i+1)(k+1)).
void expectSummaryMatch(const ReferenceSummary& ref, const Computed& mine, size_t nComponents, double floor,
                        const std::vector<double>* slack) {
  double sum = 0., sumAbs = 0., weighted = 0., weightedAbs = 0., lo = INFINITY, hi = -INFINITY;
  double slackSum = 0., slackWeighted = 0., slackMax = 0.;
  if (slack) {
    for (size_t i = 0; i < slack->size(); i++) {
      slackSum += (*slack)[i];
      slackWeighted += double(i + 1) * (*slack)[i];
      slackMax = std::max(slackMax, (*slack)[i]);
    }
  }
  size_t nNaN = 0, nInf = 0, nThrow = 0;
  for (size_t i = 0; i < mine.rows.size(); i++) {
    if (mine.rows[i].empty()) {
      nThrow++;
      continue;
    }
    for (size_t k = 0; k < mine.rows[i].size(); k++) {
      double x = mine.rows[i][k];
      if (std::isnan(x)) nNaN++;
      else if (std::isinf(x)) nInf++;
      else {
        double w = double(i + 1) * double(k + 1);
        sum += x;
        sumAbs += std::fabs(x);
        weighted += w * x;
        weightedAbs += w * std::fabs(x);
        lo = std::min(lo, x);
        hi = std::max(hi, x);
      }
    }
  }
  auto field = [&](size_t i) { return std::stod(ref.fields.at(i)); };
  EXPECT_EQ(double(mine.rows.size()), field(0));
  EXPECT_EQ(double(nComponents), field(1));
  double n = double(mine.rows.size() * nComponents);
  EXPECT_NEAR(sum, field(2), 1e-8 * (sumAbs + n * floor) + slackSum + 1e-300);
  EXPECT_NEAR(sumAbs, field(3), 1e-8 * (sumAbs + n * floor) + slackSum + 1e-300);
  EXPECT_NEAR(weighted, field(4), 1e-8 * (weightedAbs + n * n * floor) + slackWeighted + 1e-300);
  double extent = std::max({std::fabs(lo), std::fabs(hi), floor});
  if (std::isfinite(extent)) {
    EXPECT_NEAR(lo, field(5), 1e-8 * extent + slackMax);
    EXPECT_NEAR(hi, field(6), 1e-8 * extent + slackMax);
  }
  EXPECT_EQ(double(nNaN), field(7));
  EXPECT_EQ(double(nInf), field(8));
  EXPECT_EQ(double(nThrow), field(9));
}

// Compares `mine` with whatever the dump holds for `name`.
void expectMatchesDump(const ReferenceDump& ref, const std::string& name, const Computed& mine, size_t nComponents,
                       const ElementFilter& keep = nullptr, double floor = 0.,
                       const std::vector<double>* slack = nullptr) {
  SCOPED_TRACE(name);
  auto thrown = ref.throws.find(name);
  bool wholeQuantityThrows = thrown != ref.throws.end() && !ref.quantities.count(name) && !ref.summaries.count(name);
  if (wholeQuantityThrows) {
    bool perElementThrows = !mine.threw && !mine.rows.empty();
    for (const auto& row : mine.rows) perElementThrows = perElementThrows && row.empty();
    EXPECT_TRUE(mine.threw || perElementThrows) << "the reference throws: " << thrown->second;
    if (mine.threw) EXPECT_NE(mine.message.find(referenceMessage(thrown->second)), std::string::npos) << mine.message;
    return;
  }
  ASSERT_FALSE(mine.threw) << mine.message;
  if (ref.quantities.count(name)) {
    expectFullMatch(ref.quantities.at(name), mine, keep, floor, slack);
    return;
  }
  ASSERT_TRUE(ref.summaries.count(name)) << "not in the dump";
  if (!keep) expectSummaryMatch(ref.summaries.at(name), mine, nComponents, floor, slack);
}

// Whether every face at v is a triangle: there the reference's vertex frames (which step
// next().next().twin()) are right, and meshq's agree with them.
std::vector<bool> verticesWithOnlyTriangles(SurfaceMesh& mesh) {
  std::vector<bool> out;
  for (Vertex v : mesh.vertices()) {
    bool ok = true;
    for (Face f : v.adjacentFaces()) ok = ok && f.isTriangle();
    out.push_back(ok);
  }
  return out;
}

// max_e ℓ_e |β_e|: the largest term of the dihedral sums (mean curvature, principal directions).
double largestBendingTerm(VertexPositionGeometry& g) {
  g.requireEdgeLengths();
  g.requireEdgeDihedralAngles();
  double m = 0.;
  for (Edge e : g.mesh.edges()) m = std::max(m, g.edgeLengths[e] * std::fabs(g.edgeDihedralAngles[e]));
  return m;
}

// max_e |w_e| ℓ_e: the largest term of the mean-curvature normals (0 on polygon meshes).
double largestCotanTerm(VertexPositionGeometry& g) {
  if (!g.mesh.isTriangular()) return 0.;
  g.requireEdgeLengths();
  g.requireEdgeCotanWeights();
  double m = 0.;
  for (Edge e : g.mesh.edges()) {
    if (std::isfinite(g.edgeCotanWeights[e])) m = std::max(m, std::fabs(g.edgeCotanWeights[e]) * g.edgeLengths[e]);
  }
  return m;
}

// Vertices whose angle-weighted normal sum does not cancel: where |Σ θ n| < 1e-10 Σ θ (the apex
// of two opposite cones) the normal is the direction of rounding noise, in meshq and in the
// reference alike, and is not compared.
std::vector<bool> verticesWithDefinedNormals(VertexPositionGeometry& g) {
  g.requireCornerAngles();
  g.requireFaceNormals();
  std::vector<bool> out;
  for (Vertex v : g.mesh.vertices()) {
    Vector3 sum = Vector3::zero();
    double weight = 0.;
    for (Corner c : v.adjacentCorners()) {
      sum += g.cornerAngles[c] * g.faceNormals[c.face()];
      weight += g.cornerAngles[c];
    }
    out.push_back(sum.norm() >= 1e-10 * weight);
  }
  return out;
}

// The rounding of K_v = 2π − Θ_v (a few 1e-15, from the angles' last bits) moves κ = H ∓ √(H² − K)
// by up to √(δK / A*) where H² ≈ K — flat regions, umbilics. That much is allowed per vertex.
std::vector<double> principalCurvatureSlack(VertexPositionGeometry& g) {
  g.requireVertexDualAreas();
  std::vector<double> out;
  for (Vertex v : g.mesh.vertices()) out.push_back(std::sqrt(1e-14 / g.vertexDualAreas[v]));
  return out;
}

struct LoadedMesh {
  std::unique_ptr<SurfaceMesh> mesh;
  std::unique_ptr<VertexPositionGeometry> geometry;
};

LoadedMesh load(const std::string& name, bool manifold) {
  LoadedMesh out;
  if (manifold) {
    auto read = readManifoldSurfaceMesh(sharedMeshPath(name));
    out.mesh = std::move(std::get<0>(read));
    out.geometry = std::move(std::get<1>(read));
  } else {
    std::tie(out.mesh, out.geometry) = readSurfaceMesh(sharedMeshPath(name));
  }
  return out;
}

// The dump to compare with: the full one if there is one, else the summary.
bool findDump(const std::string& name, bool manifold, ReferenceDump& dump) {
  const std::string mode = manifold ? "manifold" : "general";
  for (const char* kind : {"full", "summary"}) {
    std::string path = referenceDumpPath(name, mode, kind);
    if (fileExists(path)) {
      dump = loadReferenceDump(path);
      return true;
    }
  }
  return false;
}

void checkMesh(const std::string& name, bool manifold, const ReferenceDump& ref, const ReferenceDump* manifoldRef) {
  LoadedMesh loaded = load(name, manifold);
  SurfaceMesh& mesh = *loaded.mesh;
  VertexPositionGeometry& g = *loaded.geometry;
  ASSERT_EQ((long long)mesh.nVertices(), ref.count("nVertices"));
  ASSERT_EQ((long long)mesh.nFaces(), ref.count("nFaces"));
  const bool general = !manifold;
  const bool triangular = mesh.isTriangular();
  std::vector<bool> triangleStar = verticesWithOnlyTriangles(mesh);
  std::vector<bool> definedNormal = verticesWithDefinedNormals(g);
  bool someNormalCancels = std::find(definedNormal.begin(), definedNormal.end(), false) != definedNormal.end();
  ElementFilter normalDefined = [&](size_t v) { return definedNormal[v]; };
  const double bending = largestBendingTerm(g), cotanTerm = largestCotanTerm(g);
  const std::vector<double> kappaSlack = principalCurvatureSlack(g);

  // ---- Cached quantities.
  expectMatchesDump(ref, "vertexPositions", cached([&] { g.requireVertexPositions(); }, mesh.vertices(), g.vertexPositions), 3);
  expectMatchesDump(ref, "edgeLengths", cached([&] { g.requireEdgeLengths(); }, mesh.edges(), g.edgeLengths), 1);
  expectMatchesDump(ref, "faceAreas", cached([&] { g.requireFaceAreas(); }, mesh.faces(), g.faceAreas), 1);
  expectMatchesDump(ref, "cornerAngles", cached([&] { g.requireCornerAngles(); }, mesh.corners(), g.cornerAngles), 1);
  expectMatchesDump(ref, "halfedgeCotanWeights",
                    cached([&] { g.requireHalfedgeCotanWeights(); }, mesh.halfedges(), g.halfedgeCotanWeights), 1);
  expectMatchesDump(ref, "edgeCotanWeights", cached([&] { g.requireEdgeCotanWeights(); }, mesh.edges(), g.edgeCotanWeights), 1);
  expectMatchesDump(ref, "edgeDihedralAngles",
                    cached([&] { g.requireEdgeDihedralAngles(); }, mesh.edges(), g.edgeDihedralAngles), 1);
  expectMatchesDump(ref, "vertexMeanCurvatures",
                    cached([&] { g.requireVertexMeanCurvatures(); }, mesh.vertices(), g.vertexMeanCurvatures), 1,
                    nullptr, bending);
  expectMatchesDump(ref, "vertexMinPrincipalCurvatures",
                    cached([&] { g.requireVertexMinPrincipalCurvatures(); }, mesh.vertices(), g.vertexMinPrincipalCurvatures), 1,
                    nullptr, 0., &kappaSlack);
  expectMatchesDump(ref, "vertexMaxPrincipalCurvatures",
                    cached([&] { g.requireVertexMaxPrincipalCurvatures(); }, mesh.vertices(), g.vertexMaxPrincipalCurvatures), 1,
                    nullptr, 0., &kappaSlack);
  expectMatchesDump(ref, "facePrincipalCurvatureDirections",
                    cached([&] { g.requireFacePrincipalCurvatureDirections(); }, mesh.faces(), g.facePrincipalCurvatureDirections), 2,
                    nullptr, bending);
  expectMatchesDump(ref, "faceNormals", cached([&] { g.requireFaceNormals(); }, mesh.faces(), g.faceNormals), 3);
  expectMatchesDump(ref, "vertexNormals", cached([&] { g.requireVertexNormals(); }, mesh.vertices(), g.vertexNormals), 3,
                    someNormalCancels ? normalDefined : ElementFilter());
  expectMatchesDump(ref, "vertexDualMeanCurvatureNormals",
                    cached([&] { g.requireVertexDualMeanCurvatureNormals(); }, mesh.vertices(), g.vertexDualMeanCurvatureNormals), 3,
                    nullptr, cotanTerm);

  // Tangent-space quantities. Manifold meshes: as the reference, except at vertices touching a
  // polygon, where the reference's frames skip edges (meshq's vertex frames handle polygons) and
  // the face bases of polygons, which meshq defines and the reference refuses. General meshes: the
  // reference throws or uses arbitrary frames (docs/CONVENTIONS.md); meshq's values equal the manifold mesh's
  // where the frames coincide — every face, and every vertex with no boundary edge.
  Computed directions = cached([&] { g.requireVertexPrincipalCurvatureDirections(); }, mesh.vertices(),
                               g.vertexPrincipalCurvatureDirections);
  Computed vertexBases = cached([&] { g.requireVertexTangentBasis(); }, mesh.vertices(), g.vertexTangentBasis);
  Computed faceBases = cached([&] { g.requireFaceTangentBasis(); }, mesh.faces(), g.faceTangentBasis);
  EXPECT_FALSE(directions.threw) << directions.message;
  EXPECT_FALSE(vertexBases.threw) << vertexBases.message;
  EXPECT_FALSE(faceBases.threw) << faceBases.message;
  const ReferenceDump* frameRef = general ? manifoldRef : &ref;
  if (frameRef != nullptr) {
    std::vector<bool> interior;
    for (Vertex v : mesh.vertices()) interior.push_back(!v.isBoundary());
    ElementFilter sameFrames = [&](size_t v) { return triangleStar[v] && (manifold || interior[v]); };
    ElementFilter sameBases = [&](size_t v) { return sameFrames(v) && definedNormal[v]; };
    bool filtered = !triangular || general;
    expectMatchesDump(*frameRef, "vertexPrincipalCurvatureDirections", directions, 2,
                      filtered ? sameFrames : ElementFilter(), bending);
    expectMatchesDump(*frameRef, "vertexTangentBasis", vertexBases, 6,
                      filtered || someNormalCancels ? sameBases : ElementFilter());
    if (triangular) expectMatchesDump(*frameRef, "faceTangentBasis", faceBases, 6);
  }

  // ---- Immediates.
  expectMatchesDump(ref, "imm.edgeLength", perElement(mesh.edges(), [&](Edge e) { return g.edgeLength(e); }), 1);
  expectMatchesDump(ref, "imm.faceArea", perElement(mesh.faces(), [&](Face f) { return g.faceArea(f); }), 1);
  expectMatchesDump(ref, "imm.vertexDualArea", perElement(mesh.vertices(), [&](Vertex v) { return g.vertexDualArea(v); }), 1);
  expectMatchesDump(ref, "imm.cornerAngle", perElement(mesh.corners(), [&](Corner c) { return g.cornerAngle(c); }), 1);
  expectMatchesDump(ref, "imm.halfedgeCotanWeight",
                    perElement(mesh.halfedges(), [&](Halfedge h) { return g.halfedgeCotanWeight(h); }), 1);
  expectMatchesDump(ref, "imm.edgeCotanWeight", perElement(mesh.edges(), [&](Edge e) { return g.edgeCotanWeight(e); }), 1);
  expectMatchesDump(ref, "imm.faceNormal", perElement(mesh.faces(), [&](Face f) { return g.faceNormal(f); }), 3);
  expectMatchesDump(ref, "imm.halfedgeVector", perElement(mesh.halfedges(), [&](Halfedge h) { return g.halfedgeVector(h); }), 3);
  expectMatchesDump(ref, "imm.edgeDihedralAngle", perElement(mesh.edges(), [&](Edge e) { return g.edgeDihedralAngle(e); }), 1);
  expectMatchesDump(ref, "imm.vertexMeanCurvature",
                    perElement(mesh.vertices(), [&](Vertex v) { return g.vertexMeanCurvature(v); }), 1, nullptr, bending);
  // K_v = 2π − Σθ cancels to ~1e-15 on flat meshes: judged against 2π.
  expectMatchesDump(ref, "imm.vertexGaussianCurvature",
                    perElement(mesh.vertices(), [&](Vertex v) { return g.vertexGaussianCurvature(v); }), 1, nullptr,
                    2. * PI);
  expectMatchesDump(ref, "imm.vertexMinPrincipalCurvature",
                    perElement(mesh.vertices(), [&](Vertex v) { return g.vertexMinPrincipalCurvature(v); }), 1,
                    nullptr, 0., &kappaSlack);
  expectMatchesDump(ref, "imm.vertexMaxPrincipalCurvature",
                    perElement(mesh.vertices(), [&](Vertex v) { return g.vertexMaxPrincipalCurvature(v); }), 1,
                    nullptr, 0., &kappaSlack);
  // On general meshes the reference's immediate misses boundary edges that end at v; meshq's
  // equals the cached quantity, so it is compared with the reference's cached values there.
  Computed meanCurvatureNormals =
      perElement(mesh.vertices(), [&](Vertex v) { return g.vertexDualMeanCurvatureNormal(v); });
  bool immediateDiffers = general && mesh.hasBoundary();
  expectMatchesDump(ref, immediateDiffers ? "vertexDualMeanCurvatureNormals" : "imm.vertexDualMeanCurvatureNormal",
                    meanCurvatureNormals, 3, nullptr, cotanTerm);
}

} // namespace

TEST(ExtrinsicReference, EveryQuantityMatchesGeometryCentralOnEveryMesh) {
  MESHQ_REQUIRE_SHARED_MESHES();
  for (const std::string& name : kMeshes) {
    ReferenceDump manifoldRef, generalRef;
    bool haveManifold = findDump(name, true, manifoldRef) && manifoldRef.loadError.empty();
    for (bool manifold : {false, true}) {
      ReferenceDump& ref = manifold ? manifoldRef : generalRef;
      if (!manifold && !findDump(name, false, generalRef)) continue;
      if (!ref.loadError.empty()) continue; // the manifold reader refuses this mesh (tested with the meshes)
      SCOPED_TRACE(name + (manifold ? " (manifold)" : " (general)") + " " + ref.header.at("dump"));
      checkMesh(name, manifold, ref, haveManifold ? &manifoldRef : nullptr);
    }
  }
}
