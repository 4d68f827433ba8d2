// The intrinsic quantities against geometry-central's reference dumps (tests/data/reference), on
// every real mesh in both modes, to a relative 1e-8: per element on full dumps, by per-quantity
// statistics on summary dumps; NaN placement and "throws" entries included.
//
// - EdgeLengthGeometry (elg.*): every intrinsic quantity, the length scales and the immediates,
//   built from the same lengths as the reference's (|p_tip − p_tail|).
// - VertexPositionGeometry: the quantities it shares with the intrinsic level (dual areas, angle
//   sums, scaled angles, curvatures, tangent spaces, length scales), on top of the embedded
//   overrides of areas and angles.
// Deviations (docs/CONVENTIONS.md), checked the meshq way in intrinsic_general_frames_test.cpp:
// vertex tangent spaces on general meshes, where the reference throws, and on polygon faces of
// manifold meshes, where the reference's walk leaves the vertex.

#include "intrinsic_test_helpers.h"
#include "reference_compare.h"
#include "reference_dump.h"

#include "geometrycentral/surface/meshio.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <limits>

using namespace geometrycentral;
using namespace geometrycentral::surface;
using namespace meshq_test;

namespace {

const std::vector<std::string> kMeshes = {
    "bob_small.ply",      "cat_head.obj",       "cow.obj",     "dodecahedron_poly.obj",
    "fan3.obj",           "fandisk.obj",        "fox.ply",     "homer.obj",
    "hourglass_ico.obj",  "lego.ply",           "moebius.obj", "platonic_shelf.obj",
    "rocker-arm.obj",     "sphere_small.ply",   "spot.obj",    "stanford-bunny.obj",
    "stl_box_ascii.stl",  "stl_box_binary.stl", "teapot.obj",  "tet.obj",
    "triple_vierbein.obj"};

constexpr double kRelTol = 1e-8;

bool fileExists(const std::string& path) { return std::ifstream(path).good(); }

// ---- Summary statistics, as the dump defines them (README.md there).
struct Statistics {
  size_t n = 0, nComponents = 0, nNaN = 0, nInf = 0, nThrow = 0, nFinite = 0;
  double sum = 0., sumAbs = 0., sumIndexWeighted = 0., sumIndexWeightedAbs = 0.;
  double min = std::numeric_limits<double>::infinity(), max = -std::numeric_limits<double>::infinity();

  // Element with dense index i (a row of components), or a throw there.
  void add(size_t i, const std::vector<double>& row) {
    n++;
    nComponents = row.size();
    for (size_t k = 0; k < row.size(); k++) {
      double x = row[k];
      if (std::isnan(x)) {
        nNaN++;
      } else if (std::isinf(x)) {
        nInf++;
      } else {
        double weight = double(i + 1) * double(k + 1);
        nFinite++;
        sum += x;
        sumAbs += std::fabs(x);
        sumIndexWeighted += weight * x;
        sumIndexWeightedAbs += weight * std::fabs(x);
        min = std::min(min, x);
        max = std::max(max, x);
      }
    }
  }
  void addThrow() {
    n++;
    nThrow++;
  }
};

// Angle defects are differences of O(2π) numbers: on flat meshes their values, and so their sums,
// are rounding noise, to be judged against the magnitude they cancel from.
double cancellationScale(const std::string& refName) {
  if (refName.find("vertexGaussianCurvature") != std::string::npos) return 2. * PI;
  if (refName.find("faceGaussianCurvature") != std::string::npos) return PI;
  return 0.;
}

// Counts exactly; sums to kRelTol of the summed magnitudes (at least `floor` per component).
::testing::AssertionResult matchesSummary(const Statistics& mine, const ReferenceSummary& ref, double floor = 0.) {
  const std::vector<std::string>& f = ref.fields;
  if (f.size() < 10) return ::testing::AssertionFailure() << "malformed summary";
  auto number = [](const std::string& s) {
    return s == "nan" ? std::numeric_limits<double>::quiet_NaN() : std::stod(s);
  };
  std::ostringstream bad;
  auto count = [&](const char* what, size_t a, const std::string& b) {
    if (double(a) != number(b)) bad << " " << what << " meshq " << a << " reference " << b << ";";
  };
  auto close = [&](const char* what, double a, double b, double tolerance) {
    if (std::isnan(b) ? !std::isnan(a) : !(std::fabs(a - b) <= tolerance)) {
      bad << " " << what << " meshq " << a << " reference " << b << " (tolerance " << tolerance << ");";
    }
  };
  count("n", mine.n, f[0]);
  if (mine.n > mine.nThrow) count("ncomp", mine.nComponents, f[1]);
  count("nNaN", mine.nNaN, f[7]);
  count("nInf", mine.nInf, f[8]);
  count("nThrow", mine.nThrow, f[9]);
  const double nFinite = double(mine.nFinite);
  const double scale = kRelTol * std::max(mine.sumAbs, floor * nFinite);
  close("sum", mine.sum, number(f[2]), scale);
  close("sumAbs", mine.sumAbs, number(f[3]), scale);
  const double meanWeight = mine.nFinite ? double(mine.n + 1) / 2. * double(mine.nComponents + 1) / 2. : 0.;
  close("sumIndexWeighted", mine.sumIndexWeighted, number(f[4]),
        kRelTol * std::max(mine.sumIndexWeightedAbs, floor * nFinite * meanWeight));
  const double range = kRelTol * std::max({std::fabs(number(f[5])), std::fabs(number(f[6])), floor});
  close("min", mine.nFinite == 0 ? NAN : mine.min, number(f[5]), range);
  close("max", mine.nFinite == 0 ? NAN : mine.max, number(f[6]), range);
  if (bad.str().empty()) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << bad.str();
}

template <typename E, typename T>
Statistics statisticsOf(const MeshData<E, T>& data) {
  Statistics stats;
  auto dense = data.toVector();
  for (Eigen::Index i = 0; i < dense.size(); i++) stats.add(size_t(i), components(dense[i]));
  return stats;
}

// Every element of one kind, in iteration order.
template <typename E>
struct AllElements;
template <>
struct AllElements<Vertex> {
  static VertexSet of(SurfaceMesh& m) { return m.vertices(); }
};
template <>
struct AllElements<Halfedge> {
  static HalfedgeSet of(SurfaceMesh& m) { return m.halfedges(); }
};
template <>
struct AllElements<Corner> {
  static CornerSet of(SurfaceMesh& m) { return m.corners(); }
};
template <>
struct AllElements<Edge> {
  static EdgeSet of(SurfaceMesh& m) { return m.edges(); }
};
template <>
struct AllElements<Face> {
  static FaceSet of(SurfaceMesh& m) { return m.faces(); }
};

// ---- One mesh in one mode: its dumps and its geometries.
struct Case {
  std::string meshFile, mode;
  ReferenceDump summary;
  bool hasFull = false;
  ReferenceDump full;
  std::unique_ptr<SurfaceMesh> mesh;
  std::unique_ptr<VertexPositionGeometry> positions;
  std::unique_ptr<EdgeLengthGeometry> lengths;

  const ReferenceDump& dump() const { return hasFull ? full : summary; }
};

// Loads the case, or returns false when the reference could not load the mesh in this mode.
bool loadCase(Case& c) {
  c.summary = loadReferenceDump(referenceDumpPath(c.meshFile, c.mode, "summary"));
  std::string fullPath = referenceDumpPath(c.meshFile, c.mode, "full");
  c.hasFull = fileExists(fullPath);
  if (c.hasFull) c.full = loadReferenceDump(fullPath);
  if (!c.summary.loadError.empty()) return false;
  if (c.mode == "manifold") {
    std::unique_ptr<ManifoldSurfaceMesh> m;
    std::tie(m, c.positions) = readManifoldSurfaceMesh(sharedMeshPath(c.meshFile));
    c.mesh = std::move(m);
  } else {
    std::tie(c.mesh, c.positions) = readSurfaceMesh(sharedMeshPath(c.meshFile));
  }
  c.lengths.reset(new EdgeLengthGeometry(*c.mesh, edgeLengthsOf(*c.mesh, c.positions->inputVertexPositions)));
  return true;
}

// Whether the vertex tangent spaces of this case are a deviation from the reference: general
// meshes (the reference throws) and polygon faces (its walk leaves the vertex).
bool vertexFramesDeviate(const Case& c, const std::string& name) {
  bool vertexFrame = name == "halfedgeVectorsInVertex" || name == "transportVectorsAlongHalfedge";
  return vertexFrame && (c.mode == "general" || !c.mesh->isTriangular());
}

// Compares one cached quantity (getData computes it and returns a pointer to the container).
template <typename GetData>
void checkQuantity(const Case& c, const std::string& prefix, const std::string& name, GetData getData) {
  SCOPED_TRACE(prefix + name);
  const std::string refName = prefix + name;
  const ReferenceDump& dump = c.dump();
  if (vertexFramesDeviate(c, name)) {
    // meshq computes these whenever the scaled angles exist (see intrinsic_general_frames_test).
    if (dump.throws.count(prefix + "cornerScaledAngles")) {
      EXPECT_THROW(getData(), std::runtime_error);
    } else {
      EXPECT_NO_THROW(getData());
    }
    return;
  }
  if (dump.throws.count(refName)) {
    EXPECT_THROW(getData(), std::runtime_error) << "the reference throws: " << dump.throws.at(refName);
    return;
  }
  const auto* data = getData();
  if (c.hasFull && c.full.quantities.count(refName)) {
    EXPECT_TRUE(matchesReference(*data, c.full.quantities.at(refName), kRelTol));
  }
  ASSERT_TRUE(c.summary.summaries.count(refName)) << "no reference entry";
  EXPECT_TRUE(matchesSummary(statisticsOf(*data), c.summary.summaries.at(refName), cancellationScale(refName)));
}

template <typename GetScalar>
void checkScalar(const Case& c, const std::string& refName, GetScalar getScalar) {
  SCOPED_TRACE(refName);
  if (c.summary.throws.count(refName)) {
    EXPECT_THROW(getScalar(), std::runtime_error);
    return;
  }
  ASSERT_TRUE(c.summary.scalars.count(refName));
  double theirs = c.summary.scalars.at(refName);
  EXPECT_NEAR(getScalar(), theirs, kRelTol * std::fabs(theirs));
}

// The quantities computed at the intrinsic level (shared by both realizations).
void checkSharedQuantities(const Case& c, IntrinsicGeometryInterface& g, const std::string& prefix) {
  checkQuantity(c, prefix, "vertexDualAreas", [&] {
    g.requireVertexDualAreas();
    return &g.vertexDualAreas;
  });
  checkQuantity(c, prefix, "vertexAngleSums", [&] {
    g.requireVertexAngleSums();
    return &g.vertexAngleSums;
  });
  checkQuantity(c, prefix, "cornerScaledAngles", [&] {
    g.requireCornerScaledAngles();
    return &g.cornerScaledAngles;
  });
  checkQuantity(c, prefix, "vertexGaussianCurvatures", [&] {
    g.requireVertexGaussianCurvatures();
    return &g.vertexGaussianCurvatures;
  });
  checkQuantity(c, prefix, "faceGaussianCurvatures", [&] {
    g.requireFaceGaussianCurvatures();
    return &g.faceGaussianCurvatures;
  });
  checkQuantity(c, prefix, "halfedgeVectorsInFace", [&] {
    g.requireHalfedgeVectorsInFace();
    return &g.halfedgeVectorsInFace;
  });
  checkQuantity(c, prefix, "transportVectorsAcrossHalfedge", [&] {
    g.requireTransportVectorsAcrossHalfedge();
    return &g.transportVectorsAcrossHalfedge;
  });
  checkQuantity(c, prefix, "halfedgeVectorsInVertex", [&] {
    g.requireHalfedgeVectorsInVertex();
    return &g.halfedgeVectorsInVertex;
  });
  checkQuantity(c, prefix, "transportVectorsAlongHalfedge", [&] {
    g.requireTransportVectorsAlongHalfedge();
    return &g.transportVectorsAlongHalfedge;
  });
  checkScalar(c, prefix + "shapeLengthScale", [&] {
    g.requireShapeLengthScale();
    return g.shapeLengthScale;
  });
  checkScalar(c, prefix + "meshLengthScale", [&] {
    g.requireMeshLengthScale();
    return g.meshLengthScale;
  });
}

// The quantities EdgeLengthGeometry computes from lengths (VertexPositionGeometry overrides them).
void checkLengthBasedQuantities(const Case& c, EdgeLengthGeometry& g) {
  checkQuantity(c, "elg.", "edgeLengths", [&] {
    g.requireEdgeLengths();
    return &g.edgeLengths;
  });
  checkQuantity(c, "elg.", "faceAreas", [&] {
    g.requireFaceAreas();
    return &g.faceAreas;
  });
  checkQuantity(c, "elg.", "cornerAngles", [&] {
    g.requireCornerAngles();
    return &g.cornerAngles;
  });
  checkQuantity(c, "elg.", "halfedgeCotanWeights", [&] {
    g.requireHalfedgeCotanWeights();
    return &g.halfedgeCotanWeights;
  });
  checkQuantity(c, "elg.", "edgeCotanWeights", [&] {
    g.requireEdgeCotanWeights();
    return &g.edgeCotanWeights;
  });
}

// An immediate method over every element of its kind: per element on full dumps (a reference
// "throws" row reads as NaN, so a meshq throw must meet NaN), by statistics on summaries.
template <typename Element, typename Immediate>
void checkImmediate(const Case& c, const std::string& refName, Immediate immediate) {
  SCOPED_TRACE(refName);
  Statistics stats;
  std::map<size_t, double> byRaw;
  std::map<size_t, bool> threwAt;
  size_t i = 0;
  for (Element element : AllElements<Element>::of(*c.mesh)) {
    try {
      double value = immediate(element);
      stats.add(i, {value});
      byRaw[element.getIndex()] = value;
      threwAt[element.getIndex()] = false;
    } catch (const std::runtime_error& error) {
      EXPECT_NE(std::string(error.what()).find("faces must be triangular"), std::string::npos) << error.what();
      stats.addThrow();
      threwAt[element.getIndex()] = true;
    }
    i++;
  }
  if (c.summary.throws.count(refName)) {
    EXPECT_EQ(stats.nThrow, stats.n) << "the reference throws on every element";
    return;
  }
  ASSERT_TRUE(c.summary.summaries.count(refName)) << "no reference entry";
  EXPECT_TRUE(matchesSummary(stats, c.summary.summaries.at(refName), cancellationScale(refName)));
  if (!c.hasFull || !c.full.quantities.count(refName)) return;
  const ReferenceQuantity& ref = c.full.quantities.at(refName);
  double scale = cancellationScale(refName);
  for (const auto& row : ref.values) {
    if (std::isfinite(row[0])) scale = std::max(scale, std::fabs(row[0]));
  }
  size_t nBad = 0;
  for (size_t r = 0; r < ref.values.size(); r++) {
    size_t raw = ref.index[r];
    double theirs = ref.values[r][0];
    bool agree = threwAt.at(raw) ? std::isnan(theirs) : valuesAgree(byRaw.at(raw), theirs, kRelTol, scale);
    if (!agree && nBad++ < 5) {
      ADD_FAILURE() << "element " << raw << ": meshq " << (threwAt.at(raw) ? "throws" : std::to_string(byRaw.at(raw)))
                    << ", reference " << theirs;
    }
  }
}

void checkImmediates(const Case& c, EdgeLengthGeometry& g) {
  checkImmediate<Face>(c, "elg.imm.faceArea", [&](Face f) { return g.faceArea(f); });
  checkImmediate<Vertex>(c, "elg.imm.vertexDualArea", [&](Vertex v) { return g.vertexDualArea(v); });
  checkImmediate<Corner>(c, "elg.imm.cornerAngle", [&](Corner k) { return g.cornerAngle(k); });
  checkImmediate<Halfedge>(c, "elg.imm.halfedgeCotanWeight", [&](Halfedge h) { return g.halfedgeCotanWeight(h); });
  checkImmediate<Edge>(c, "elg.imm.edgeCotanWeight", [&](Edge e) { return g.edgeCotanWeight(e); });
  checkImmediate<Vertex>(c, "elg.imm.vertexGaussianCurvature", [&](Vertex v) { return g.vertexGaussianCurvature(v); });
  checkImmediate<Face>(c, "elg.imm.faceCircumradius", [&](Face f) { return g.faceCircumradius(f); });
}

void runCase(const std::string& meshFile, const std::string& mode, bool positions) {
  SCOPED_TRACE(meshFile + " (" + mode + ")");
  Case c;
  c.meshFile = meshFile;
  c.mode = mode;
  if (!loadCase(c)) return; // the reference could not build this mode; mesh tests cover the error
  if (!positions) {
    checkLengthBasedQuantities(c, *c.lengths);
    checkSharedQuantities(c, *c.lengths, "elg.");
    checkImmediates(c, *c.lengths);
    return;
  }
  checkSharedQuantities(c, *c.positions, "");
}

class IntrinsicReference : public ::testing::TestWithParam<std::string> {};

} // namespace

TEST_P(IntrinsicReference, EdgeLengthGeometryGeneral) {
  MESHQ_REQUIRE_SHARED_MESHES();
  runCase(GetParam(), "general", false);
}
TEST_P(IntrinsicReference, EdgeLengthGeometryManifold) {
  MESHQ_REQUIRE_SHARED_MESHES();
  runCase(GetParam(), "manifold", false);
}
TEST_P(IntrinsicReference, VertexPositionGeometryGeneral) {
  MESHQ_REQUIRE_SHARED_MESHES();
  runCase(GetParam(), "general", true);
}
TEST_P(IntrinsicReference, VertexPositionGeometryManifold) {
  MESHQ_REQUIRE_SHARED_MESHES();
  runCase(GetParam(), "manifold", true);
}

INSTANTIATE_TEST_SUITE_P(AllMeshes, IntrinsicReference, ::testing::ValuesIn(kMeshes),
                         [](const ::testing::TestParamInfo<std::string>& param) {
                           std::string name = param.param;
                           for (char& ch : name) {
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           }
                           return name;
                         });
