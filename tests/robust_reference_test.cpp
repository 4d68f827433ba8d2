// The robust operators against geometry-central's dumps (tests/data/reference/*.tufted.txt, written
// by tools/reference_dump/tufted_dump.cpp): flipToDelaunay's flip counts and flipped lengths, the
// tufted cover's flip count, and the tufted Laplacian L and mass M with and without mollification,
// at rel 1e-8 of the largest entry, on every mesh of ../shared/meshes. Where the reference fails
// (open meshes in flipToDelaunay, polygon meshes in the tufted Laplacian) meshq must give a result:
// for polygon meshes it is compared with the reference's result on the fan-triangulated mesh.

#include "geometrycentral/surface/meshio.h"
#include "geometrycentral/surface/simple_idt.h"
#include "geometrycentral/surface/tufted_laplacian.h"
#include "geometrycentral/surface/intrinsic_mollification.h"

#include "reference_compare.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

using namespace geometrycentral;
using namespace geometrycentral::surface;
using namespace meshq_test;

namespace {

struct TuftedSection {
  std::string source; // "mesh" or "fan"
  double factor = 0.;
  bool ok = false;
  std::string coverFlips; // a count or "FAIL ..."
  std::map<std::string, double> scalars;
  std::map<std::pair<long, long>, double> entries; // full: upper triangle of L
  std::vector<double> mass;                        // full: M's diagonal
  std::vector<std::array<double, 5>> samples;      // summary: vertex, diag, |row|, Lx, M
};

struct TuftedDump {
  std::string flipEuclidean, flipHyperbolic; // "count lengthsum" or "FAIL ..."
  std::vector<TuftedSection> sections;
};

TuftedDump readTuftedDump(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  TuftedDump dump;
  std::string line;
  TuftedSection* section = nullptr;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::string key;
    s >> key;
    auto rest = [&]() {
      std::string r;
      std::getline(s, r);
      return r.empty() ? r : r.substr(1);
    };
    if (key == "flip") {
      std::string type;
      s >> type;
      (type == "euclidean" ? dump.flipEuclidean : dump.flipHyperbolic) = rest();
    } else if (key == "section") {
      dump.sections.emplace_back();
      section = &dump.sections.back();
      std::string word;
      s >> word >> section->source >> word >> section->factor;
    } else if (key == "coverflips") {
      section->coverFlips = rest();
    } else if (key == "status") {
      std::string status;
      s >> status;
      section->ok = status == "ok";
    } else if (key == "scalars") {
      std::string name;
      double value;
      while (s >> name >> value) section->scalars[name] = value;
    } else if (key == "L") {
      long i, j;
      double v;
      s >> i >> j >> v;
      section->entries[{i, j}] = v;
    } else if (key == "M") {
      size_t i;
      double v;
      s >> i >> v;
      section->mass.push_back(v);
    } else if (key == "V") {
      std::array<double, 5> row;
      for (double& x : row) s >> x;
      section->samples.push_back(row);
    }
  }
  return dump;
}

double probe(size_t i) { return std::sin(0.37 * double(i) + 0.11); }

// |a − b| ≤ 1e-8 · max(|b|, scale).
::testing::AssertionResult close(double a, double b, double scale, const std::string& what) {
  if (valuesAgree(a, b, 1e-8, scale)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << what << ": meshq " << a << " vs reference " << b << " (scale " << scale
                                       << ")";
}

void compareOperators(const SparseMatrix<double>& L, const SparseMatrix<double>& M, const TuftedSection& ref,
                      const std::string& label) {
  const size_t n = L.rows();
  ASSERT_EQ(size_t(ref.scalars.at("n")), n) << label;
  Eigen::VectorXd x(n);
  for (size_t i = 0; i < n; i++) x[i] = probe(i);
  Eigen::VectorXd Lx = L * x;
  std::vector<double> absRow(n, 0.);
  double trace = 0., absSum = 0., largest = 0.;
  for (int k = 0; k < L.outerSize(); k++) {
    for (SparseMatrix<double>::InnerIterator it(L, k); it; ++it) {
      absRow[it.row()] += std::fabs(it.value());
      absSum += std::fabs(it.value());
      largest = std::max(largest, std::fabs(it.value()));
      if (it.row() == it.col()) trace += it.value();
    }
  }
  double massSum = 0., massLargest = 0.;
  for (size_t i = 0; i < n; i++) {
    massSum += M.coeff(i, i);
    massLargest = std::max(massLargest, M.coeff(i, i));
  }
  EXPECT_TRUE(close(trace, ref.scalars.at("trace"), 0., label + " trace"));
  EXPECT_TRUE(close(absSum, ref.scalars.at("abssum"), 0., label + " sum |L_ij|"));
  EXPECT_TRUE(close(x.dot(Lx), ref.scalars.at("xLx"), ref.scalars.at("trace"), label + " xᵀLx"));
  EXPECT_TRUE(close(Lx.squaredNorm(), ref.scalars.at("normLx2"), 0., label + " |Lx|²"));
  EXPECT_TRUE(close(massSum, ref.scalars.at("masssum"), 0., label + " sum M"));
  if (!ref.entries.empty()) {
    // Every entry of the upper triangle, stored or not on either side.
    std::map<std::pair<long, long>, double> mine;
    for (int k = 0; k < L.outerSize(); k++) {
      for (SparseMatrix<double>::InnerIterator it(L, k); it; ++it) {
        if (it.row() <= it.col()) mine[{long(it.row()), long(it.col())}] += it.value();
      }
    }
    size_t bad = 0;
    for (const auto& [ij, v] : ref.entries) {
      const double a = mine.count(ij) ? mine[ij] : 0.;
      if (!close(a, v, largest, "").operator bool() && bad++ < 5) {
        ADD_FAILURE() << label << " L(" << ij.first << ", " << ij.second << ") = " << a << ", reference " << v;
      }
    }
    for (const auto& [ij, v] : mine) {
      if (!ref.entries.count(ij) && !close(v, 0., largest, "").operator bool() && bad++ < 5) {
        ADD_FAILURE() << label << " L(" << ij.first << ", " << ij.second << ") = " << v << ", reference none";
      }
    }
    EXPECT_EQ(bad, 0u) << label;
    ASSERT_EQ(ref.mass.size(), n);
    for (size_t i = 0; i < n; i++) EXPECT_TRUE(close(M.coeff(i, i), ref.mass[i], massLargest, label + " M_ii"));
  } else {
    ASSERT_FALSE(ref.samples.empty()) << label;
    double diagScale = 0.;
    for (const auto& row : ref.samples) diagScale = std::max(diagScale, row[1]);
    for (const auto& row : ref.samples) {
      const size_t i = size_t(row[0]);
      const std::string at = label + " vertex " + std::to_string(i);
      EXPECT_TRUE(close(L.coeff(i, i), row[1], diagScale, at + " L_ii"));
      EXPECT_TRUE(close(absRow[i], row[2], diagScale, at + " sum_j |L_ij|"));
      EXPECT_TRUE(close(Lx[i], row[3], diagScale, at + " (Lx)_i"));
      EXPECT_TRUE(close(M.coeff(i, i), row[4], massLargest, at + " M_ii"));
    }
  }
}

std::vector<std::string> sharedMeshNames() {
  return {"bob_small.ply",      "cat_head.obj",       "cow.obj",     "dodecahedron_poly.obj",
          "fan3.obj",           "fandisk.obj",        "fox.ply",     "homer.obj",
          "hourglass_ico.obj",  "lego.ply",           "moebius.obj", "platonic_shelf.obj",
          "rocker-arm.obj",     "sphere_small.ply",   "spot.obj",    "stanford-bunny.obj",
          "stl_box_ascii.stl",  "stl_box_binary.stl", "teapot.obj",  "tet.obj",
          "triple_vierbein.obj"};
}

class RobustReference : public ::testing::TestWithParam<std::string> {};

TEST_P(RobustReference, MatchesGeometryCentral) {
  MESHQ_REQUIRE_SHARED_MESHES();
  const std::string file = GetParam(), name = file.substr(0, file.find_last_of('.'));
  const TuftedDump dump = readTuftedDump(testDataPath("reference/" + name + ".tufted.txt"));
  std::unique_ptr<SurfaceMesh> mesh;
  std::unique_ptr<VertexPositionGeometry> geom;
  std::tie(mesh, geom) = readSurfaceMesh(sharedMeshPath(file));

  // flipToDelaunay: the reference's count and lengths wherever it gives them; a result everywhere.
  for (FlipType type : {FlipType::Euclidean, FlipType::Hyperbolic}) {
    const std::string& ref = type == FlipType::Euclidean ? dump.flipEuclidean : dump.flipHyperbolic;
    std::unique_ptr<SurfaceMesh> copy = mesh->copyToSurfaceMesh();
    geom->requireEdgeLengths();
    EdgeData<double> lengths(*copy);
    lengths.raw() = geom->edgeLengths.raw();
    const size_t nFlips = flipToDelaunay(*copy, lengths, type);
    copy->validateConnectivity();
    double sum = 0.;
    for (Edge e : copy->edges()) sum += lengths[e];
    if (ref.rfind("FAIL", 0) == 0) continue; // beyond the reference: checked by the property tests
    std::istringstream s(ref);
    size_t refFlips;
    std::string word;
    double refSum;
    s >> refFlips >> word >> refSum;
    EXPECT_EQ(nFlips, refFlips) << file << (type == FlipType::Euclidean ? " euclidean" : " hyperbolic");
    EXPECT_TRUE(close(sum, refSum, 0., file + " sum of flipped lengths"));
  }

  for (const TuftedSection& section : dump.sections) {
    const std::string label = file + " " + section.source + " factor " + std::to_string(section.factor);
    if (section.source == "fan") {
      // The reference on the fan-triangulated mesh = meshq on the polygon mesh.
      SparseMatrix<double> L, M;
      std::tie(L, M) = buildTuftedLaplacian(*mesh, *geom, section.factor);
      ASSERT_TRUE(section.ok) << label;
      compareOperators(L, M, section, label);
      continue;
    }
    if (!section.ok) {
      EXPECT_FALSE(mesh->isTriangular()) << label << ": the reference fails only on polygon meshes here";
      continue;
    }
    // The cover through the public mesh functions: the reference's element order, so its flip count.
    {
      std::unique_ptr<SurfaceMesh> copy = mesh->copyToSurfaceMesh();
      VertexPositionGeometry copyGeom(*copy, geom->inputVertexPositions.reinterpretTo(*copy));
      copyGeom.requireEdgeLengths();
      EdgeData<double> lengths = copyGeom.edgeLengths;
      if (section.factor > 0) mollifyIntrinsic(*copy, lengths, section.factor);
      buildIntrinsicTuftedCover(*copy, lengths, &copyGeom);
      copy->validateConnectivity();
      EXPECT_EQ(std::to_string(flipToDelaunay(*copy, lengths)), section.coverFlips) << label << " cover flips";
    }
    SparseMatrix<double> L, M;
    std::tie(L, M) = buildTuftedLaplacian(*mesh, *geom, section.factor);
    compareOperators(L, M, section, label);
  }
}

INSTANTIATE_TEST_SUITE_P(SharedMeshes, RobustReference, ::testing::ValuesIn(sharedMeshNames()),
                         [](const ::testing::TestParamInfo<std::string>& param) {
                           std::string n = param.param.substr(0, param.param.find_last_of('.'));
                           for (char& c : n) {
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           }
                           return n;
                         });

} // namespace
