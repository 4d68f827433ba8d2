// End to end against geometry-central: `meshq compute` on the real meshes with full reference dumps,
// in both reader modes, must reproduce the reference values (relative 1e-8, NaN where the reference
// has NaN) in dense element order, and must fail, naming the quantity, where the reference throws.
// Only quantities without a documented deviation (docs/CONVENTIONS.md) are used here.

#include "cli_test_helpers.h"
#include "reference_compare.h"
#include "reference_dump.h"

#include <complex>

namespace meshq_cli_test {
namespace {

using meshq_test::ReferenceDump;
using meshq_test::ReferenceQuantity;

// Per element type, quantities exported together as one CSV.
const std::vector<std::vector<std::string>> kElementGroups = {
    {"vertexPositions", "vertexDualAreas", "vertexAngleSums", "vertexGaussianCurvatures", "vertexMeanCurvatures",
     "vertexNormals"},
    {"faceAreas", "faceNormals", "faceGaussianCurvatures"},
    {"edgeLengths", "edgeCotanWeights", "edgeDihedralAngles"},
    {"cornerAngles", "cornerScaledAngles"},
    {"halfedgeCotanWeights", "halfedgeVectorsInFace", "transportVectorsAcrossHalfedge"},
};
const std::vector<std::string> kMatrices = {"cotanLaplacian", "vertexLumpedMassMatrix", "d0", "polygonLaplacian"};

// The CSV columns of `name` (name, or name_x, name_y, ...) against the reference rows.
::testing::AssertionResult csvMatches(const Csv& csv, const std::string& name, const ReferenceQuantity& ref) {
  std::vector<size_t> columns;
  for (size_t k = 0; k < csv.header.size(); k++) {
    if (csv.header[k] == name || csv.header[k].rfind(name + "_", 0) == 0) columns.push_back(k);
  }
  if (columns.size() != ref.nComponents) {
    return ::testing::AssertionFailure() << columns.size() << " columns, reference " << ref.nComponents;
  }
  if (csv.rows.size() != ref.values.size()) {
    return ::testing::AssertionFailure() << csv.rows.size() << " rows, reference " << ref.values.size();
  }
  double scale = 0.;
  for (const auto& row : ref.values) {
    for (double x : row) {
      if (std::isfinite(x)) scale = std::max(scale, std::fabs(x));
    }
  }
  for (size_t i = 0; i < csv.rows.size(); i++) {
    for (size_t k = 0; k < columns.size(); k++) {
      double mine = csv.rows[i][columns[k]], theirs = ref.values[i][k];
      if (!meshq_test::valuesAgree(mine, theirs, 1e-8, scale)) {
        return ::testing::AssertionFailure() << "row " << i << " component " << k << ": meshq " << mine
                                             << ", reference " << theirs;
      }
    }
  }
  return ::testing::AssertionSuccess();
}

struct Case {
  std::string mesh, mode;
};
void PrintTo(const Case& c, std::ostream* out) { *out << c.mesh << " (" << c.mode << ")"; }
std::string caseName(const ::testing::TestParamInfo<Case>& info) {
  std::string name = info.param.mesh.substr(0, info.param.mesh.find('.')) + "_" + info.param.mode;
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
}

class CliReference : public ::testing::TestWithParam<Case> {
protected:
  void SetUp() override {
    MESHQ_REQUIRE_SHARED_MESHES();
    dump = meshq_test::loadReferenceDump(meshq_test::referenceDumpPath(GetParam().mesh, GetParam().mode, "full"));
    meshPath = meshq_test::sharedMeshPath(GetParam().mesh);
  }
  std::vector<std::string> args(const std::string& quantities, const std::string& output) const {
    std::vector<std::string> a = {"compute", meshPath, "-q", quantities, "-o", dir.path(output), "--quiet"};
    if (GetParam().mode == "manifold") a.push_back("--manifold");
    return a;
  }
  // A quantity the reference cannot compute: the tool must fail and say which quantity.
  void expectThrows(const std::string& quantity, const std::string& output) {
    CliResult r = runCli(args(quantity, output));
    EXPECT_EQ(r.exitCode, 1) << quantity << " computes here but throws in the reference: "
                             << dump.throws.at(quantity);
    EXPECT_NE(r.err.find("cannot compute " + quantity), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir.path(output)));
  }
  bool throwsInReference(const std::string& quantity) const { return dump.throws.count(quantity) > 0; }

  ReferenceDump dump;
  std::string meshPath;
  TempDir dir;
};

TEST_P(CliReference, LoadingFollowsTheReference) {
  std::vector<std::string> info = {"info", meshPath, "--quiet"};
  if (GetParam().mode == "manifold") info.push_back("--manifold");
  CliResult r = runCli(info);
  if (!dump.loadError.empty()) {
    EXPECT_EQ(r.exitCode, 1) << "the manifold reader accepts what the reference refuses: " << dump.loadError;
    return;
  }
  ASSERT_TRUE(succeeded(r));
  EXPECT_NE(r.out.find(std::to_string(dump.count("nVertices")) + " vertices, " + std::to_string(dump.count("nEdges")) +
                       " edges, " + std::to_string(dump.count("nFaces")) + " faces"),
            std::string::npos)
      << r.out;
}

TEST_P(CliReference, PerElementQuantitiesMatchInDenseOrder) {
  if (!dump.loadError.empty()) GTEST_SKIP() << "the reference cannot load this mesh in this mode";
  for (const std::vector<std::string>& group : kElementGroups) {
    std::string names;
    std::vector<std::string> computable;
    for (const std::string& q : group) {
      if (throwsInReference(q)) {
        expectThrows(q, q + ".csv");
      } else {
        computable.push_back(q);
        names += (names.empty() ? "" : ",") + q;
      }
    }
    if (computable.empty()) continue;
    std::string output = computable.front() + "_group.csv";
    CliResult r = runCli(args(names, output));
    ASSERT_TRUE(succeeded(r)) << names;
    Csv csv = parseCsv(readFile(dir.path(output)));
    for (const std::string& q : computable) {
      ASSERT_EQ(dump.quantities.count(q), 1u) << q << " missing from the dump";
      EXPECT_TRUE(csvMatches(csv, q, dump.quantities.at(q))) << q;
    }
  }
}

TEST_P(CliReference, SparseOperatorsMatchEntryByEntry) {
  if (!dump.loadError.empty()) GTEST_SKIP() << "the reference cannot load this mesh in this mode";
  for (const std::string& q : kMatrices) {
    if (throwsInReference(q)) {
      expectThrows(q, q + ".mtx");
      continue;
    }
    ASSERT_TRUE(succeeded(runCli(args(q, q + ".mtx")))) << q;
    MatrixMarket mm = parseMatrixMarket(readFile(dir.path(q + ".mtx")));
    std::vector<Eigen::Triplet<std::complex<double>>> triplets;
    for (const auto& e : mm.entries) triplets.emplace_back(Eigen::Index(e.row), Eigen::Index(e.col), std::complex<double>(e.re, e.im));
    Eigen::SparseMatrix<std::complex<double>> matrix(Eigen::Index(mm.rows), Eigen::Index(mm.cols));
    matrix.setFromTriplets(triplets.begin(), triplets.end());
    ASSERT_EQ(dump.matrices.count(q), 1u) << q;
    EXPECT_TRUE(meshq_test::matchesReference(matrix, dump.matrices.at(q))) << q;
  }
}

INSTANTIATE_TEST_SUITE_P(CliFullDumps, CliReference,
                         ::testing::Values(Case{"tet.obj", "general"}, Case{"tet.obj", "manifold"},
                                           Case{"cat_head.obj", "general"}, Case{"cat_head.obj", "manifold"},
                                           Case{"dodecahedron_poly.obj", "general"},
                                           Case{"dodecahedron_poly.obj", "manifold"}, Case{"moebius.obj", "general"},
                                           Case{"moebius.obj", "manifold"}, Case{"fan3.obj", "general"},
                                           Case{"platonic_shelf.obj", "general"},
                                           Case{"platonic_shelf.obj", "manifold"}),
                         caseName);

} // namespace
} // namespace meshq_cli_test
