// The 17 intrinsic operators against geometry-central's matrices (tests/data/reference): every
// mesh, both mesh modes, from vertex positions and from an EdgeLengthGeometry ("elg."). Full dumps
// are compared entry by entry with the exact sparsity pattern, summaries by nnz and statistics;
// a quantity the reference throws on throws here too, except the deviations of
// docs/CONVENTIONS.md, which are checked the meshq way:
// - vertexConnectionLaplacian on general meshes is computed (docs/CONVENTIONS.md);
// - faceConnectionLaplacian on general meshes couples faces across two-sided edges only, where
//   the reference writes NaN on boundary faces and an inconsistent cycle on non-manifold edges;
// - d1 follows the halfedge orientation where two sides of an edge run the same way.

#include "operators_test_helpers.h"
#include "reference_compare.h"
#include "reference_dump.h"

#include "geometrycentral/surface/meshio.h"

#include <dirent.h>
#include <set>

using namespace geometrycentral;
using namespace geometrycentral::surface;
using namespace meshq_test;

namespace {

const std::vector<std::string> operatorNames = {"cotanLaplacian",
                                                "vertexLumpedMassMatrix",
                                                "vertexGalerkinMassMatrix",
                                                "vertexConnectionLaplacian",
                                                "faceGalerkinMassMatrix",
                                                "faceConnectionLaplacian",
                                                "crouzeixRaviartLaplacian",
                                                "crouzeixRaviartMassMatrix",
                                                "crouzeixRaviartConnectionLaplacian",
                                                "hodge0",
                                                "hodge0Inverse",
                                                "hodge1",
                                                "hodge1Inverse",
                                                "hodge2",
                                                "hodge2Inverse",
                                                "d0",
                                                "d1"};

// One operator of a geometry, as a complex matrix (real ones converted exactly).
ComplexSparse computeOperator(IntrinsicGeometryInterface& g, const std::string& name) {
  auto real = [](const RealSparse& m) { return ComplexSparse(m.cast<Complex>()); };
  if (name == "cotanLaplacian") return g.requireCotanLaplacian(), real(g.cotanLaplacian);
  if (name == "vertexLumpedMassMatrix") return g.requireVertexLumpedMassMatrix(), real(g.vertexLumpedMassMatrix);
  if (name == "vertexGalerkinMassMatrix") return g.requireVertexGalerkinMassMatrix(), real(g.vertexGalerkinMassMatrix);
  if (name == "vertexConnectionLaplacian") return g.requireVertexConnectionLaplacian(), g.vertexConnectionLaplacian;
  if (name == "faceGalerkinMassMatrix") return g.requireFaceGalerkinMassMatrix(), real(g.faceGalerkinMassMatrix);
  if (name == "faceConnectionLaplacian") return g.requireFaceConnectionLaplacian(), g.faceConnectionLaplacian;
  if (name == "crouzeixRaviartLaplacian") return g.requireCrouzeixRaviartLaplacian(), real(g.crouzeixRaviartLaplacian);
  if (name == "crouzeixRaviartMassMatrix") {
    return g.requireCrouzeixRaviartMassMatrix(), real(g.crouzeixRaviartMassMatrix);
  }
  if (name == "crouzeixRaviartConnectionLaplacian") {
    return g.requireCrouzeixRaviartConnectionLaplacian(), g.crouzeixRaviartConnectionLaplacian;
  }
  g.requireDECOperators();
  for (auto [dec, matrix] : std::vector<std::pair<const char*, RealSparse*>>{{"hodge0", &g.hodge0},
                                                                             {"hodge0Inverse", &g.hodge0Inverse},
                                                                             {"hodge1", &g.hodge1},
                                                                             {"hodge1Inverse", &g.hodge1Inverse},
                                                                             {"hodge2", &g.hodge2},
                                                                             {"hodge2Inverse", &g.hodge2Inverse},
                                                                             {"d0", &g.d0},
                                                                             {"d1", &g.d1}}) {
    if (name == dec) return real(*matrix);
  }
  throw std::logic_error("unknown operator " + name);
}

bool isComplexOperator(const std::string& name) { return name.find("ConnectionLaplacian") != std::string::npos; }

// The reference matrix as a compressed complex matrix (its stored entries, in its order).
ComplexSparse referenceMatrix(const ReferenceMatrix& ref) {
  std::vector<Eigen::Triplet<Complex>> triplets;
  for (const auto& e : ref.entries) triplets.emplace_back(e.row, e.col, Complex(e.re, e.im));
  ComplexSparse m(ref.rows, ref.cols);
  m.setFromTriplets(triplets.begin(), triplets.end());
  return m;
}

// Statistics of the stored entries, as in the summary dumps (README.md there).
struct MatrixStats {
  double sum = 0, sumAbs = 0, sumIndexWeighted = 0, sumIndexWeightedAbs = 0;
  double min = NAN, max = NAN;
  size_t nNaN = 0, nInf = 0;
};
MatrixStats statistics(const ComplexSparse& m, bool complex) {
  MatrixStats s;
  for (Eigen::Index j = 0; j < m.outerSize(); j++) {
    for (ComplexSparse::InnerIterator it(m, j); it; ++it) {
      double components[2] = {it.value().real(), it.value().imag()};
      for (int k = 0; k < (complex ? 2 : 1); k++) {
        double x = components[k];
        if (std::isnan(x)) {
          s.nNaN++;
          continue;
        }
        if (std::isinf(x)) {
          s.nInf++;
          continue;
        }
        double weight = double(it.row() + 1) * double(j + 1) * (k + 1);
        s.sum += x;
        s.sumAbs += std::abs(x);
        s.sumIndexWeighted += weight * x;
        s.sumIndexWeightedAbs += weight * std::abs(x);
        s.min = std::isnan(s.min) ? x : std::min(s.min, x);
        s.max = std::isnan(s.max) ? x : std::max(s.max, x);
      }
    }
  }
  return s;
}

::testing::AssertionResult matchesSummary(const ComplexSparse& m, const ReferenceSummary& ref, bool checkValues) {
  const std::vector<std::string>& f = ref.fields; // rows cols nnz kind sum sumAbs sumIndexWeighted min max nNaN nInf
  if (f.size() < 11) return ::testing::AssertionFailure() << "malformed summary";
  if (std::stoul(f[0]) != size_t(m.rows()) || std::stoul(f[1]) != size_t(m.cols()) ||
      std::stoul(f[2]) != size_t(m.nonZeros())) {
    return ::testing::AssertionFailure() << "size/nnz " << m.rows() << "x" << m.cols() << " nnz " << m.nonZeros()
                                         << ", reference " << f[0] << "x" << f[1] << " nnz " << f[2];
  }
  if (!checkValues) return ::testing::AssertionSuccess();
  MatrixStats s = statistics(m, f[3] == "complex");
  auto number = [](const std::string& t) { return t == "nan" ? NAN : std::stod(t); };
  const double tol = 1e-8;
  auto near = [&](double mine, double theirs, double scale) {
    if (std::isnan(theirs)) return std::isnan(mine);
    return std::abs(mine - theirs) <= tol * scale + 1e-300;
  };
  double extent = std::max(std::abs(number(f[7])), std::abs(number(f[8])));
  std::ostringstream bad;
  if (!near(s.sum, number(f[4]), s.sumAbs)) bad << " sum " << s.sum << " vs " << f[4];
  if (!near(s.sumAbs, number(f[5]), s.sumAbs)) bad << " sumAbs " << s.sumAbs << " vs " << f[5];
  if (!near(s.sumIndexWeighted, number(f[6]), s.sumIndexWeightedAbs)) {
    bad << " sumIndexWeighted " << s.sumIndexWeighted << " vs " << f[6];
  }
  if (!near(s.min, number(f[7]), extent)) bad << " min " << s.min << " vs " << f[7];
  if (!near(s.max, number(f[8]), extent)) bad << " max " << s.max << " vs " << f[8];
  if (s.nNaN != std::stoul(f[9])) bad << " nNaN " << s.nNaN << " vs " << f[9];
  if (s.nInf != std::stoul(f[10])) bad << " nInf " << s.nInf << " vs " << f[10];
  if (bad.str().empty()) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << bad.str();
}

// Entry by entry, and the same stored positions.
::testing::AssertionResult matchesFull(const ComplexSparse& m, const ReferenceMatrix& ref) {
  ComplexSparse theirs = referenceMatrix(ref);
  if (size_t(theirs.nonZeros()) != ref.nnz) return ::testing::AssertionFailure() << "reference has duplicates";
  ::testing::AssertionResult pattern = samePattern(m, theirs);
  if (!pattern) return pattern;
  return matchesReference(m, ref);
}

// Rows of `m` whose face has three two-sided edges agree with the reference rows.
::testing::AssertionResult interiorFaceRowsMatch(SurfaceMesh& mesh, const ComplexSparse& m,
                                                 const ReferenceMatrix& ref) {
  Eigen::MatrixXcd mine = dense(m), theirs = dense(referenceMatrix(ref));
  size_t nRows = 0;
  for (Face f : mesh.faces()) {
    bool interior = true;
    for (Edge e : f.adjacentEdges()) interior = interior && e.isManifold() && !e.isBoundary();
    if (!interior) continue;
    nRows++;
    double gap = (mine.row(f.getIndex()) - theirs.row(f.getIndex())).cwiseAbs().maxCoeff();
    if (!(gap <= 1e-8)) return ::testing::AssertionFailure() << "face " << f.getIndex() << " differs by " << gap;
  }
  return ::testing::AssertionSuccess() << nRows << " rows compared";
}

// The reference's d1: −1 on every side but e.halfedge(), where meshq follows the orientation.
ComplexSparse referenceSignedD1(SurfaceMesh& mesh, const ComplexSparse& meshqD1) {
  ComplexSparse flipped = meshqD1;
  for (Face f : mesh.faces()) {
    for (Halfedge h : f.adjacentHalfedges()) {
      if (h != h.edge().halfedge() && h.orientation()) flipped.coeffRef(f.getIndex(), h.edge().getIndex()) *= -1.;
    }
  }
  return flipped;
}

struct MeshCase {
  std::string file; // e.g. "tet.obj"
  std::string base; // e.g. "tet"
};
void PrintTo(const MeshCase& c, std::ostream* out) { *out << c.file; }

std::vector<MeshCase> referenceMeshes() {
  std::vector<MeshCase> cases;
  std::set<std::string> bases;
  if (DIR* dir = opendir(testDataPath("reference").c_str())) {
    while (dirent* entry = readdir(dir)) {
      std::string name = entry->d_name;
      size_t pos = name.find(".general.summary.txt");
      if (pos != std::string::npos) bases.insert(name.substr(0, pos));
    }
    closedir(dir);
  }
  for (const std::string& base : bases) {
    ReferenceDump summary = loadReferenceDump(referenceDumpPath(base, "general", "summary"));
    cases.push_back({summary.header.at("mesh"), base});
  }
  return cases;
}

ReferenceDump loadBestDump(const std::string& base, const std::string& mode) {
  std::ifstream full(referenceDumpPath(base, mode, "full"));
  return loadReferenceDump(referenceDumpPath(base, mode, full ? "full" : "summary"));
}

class OperatorsReferenceTest : public ::testing::TestWithParam<MeshCase> {};

// Checks every operator of one geometry against one dump (names prefixed by `prefix`), with the
// manifold-mode dump of the same mesh (if it loaded) for the general-mode deviations.
// Returns the number of operators checked.
size_t checkGeometry(SurfaceMesh& mesh, IntrinsicGeometryInterface& geometry, const ReferenceDump& ref,
                     const ReferenceDump* manifoldRef, const std::string& prefix) {
  const bool general = !mesh.usesImplicitTwin();
  size_t nChecked = 0;
  for (const std::string& name : operatorNames) {
    const std::string key = prefix + name;
    SCOPED_TRACE(key);
    nChecked++;
    auto thrown = ref.throws.find(key);
    const bool computedByDeviation = general && name == "vertexConnectionLaplacian" && thrown != ref.throws.end() &&
                                     thrown->second.find("Tangent spaces") != std::string::npos;
    if (thrown != ref.throws.end() && !computedByDeviation) {
      try {
        computeOperator(geometry, name);
        ADD_FAILURE() << "the reference throws (" << thrown->second << "), meshq does not";
      } catch (const std::runtime_error& e) {
        if (thrown->second.find("triangular") != std::string::npos) {
          EXPECT_NE(std::string(e.what()).find("triangular"), std::string::npos) << e.what();
        }
      }
      continue;
    }
    ComplexSparse mine = computeOperator(geometry, name);
    if (computedByDeviation) {
      // docs/CONVENTIONS.md: compare with the manifold reference up to the frames (magnitudes, diagonal).
      if (!manifoldRef || !manifoldRef->matrices.count(key)) continue;
      ComplexSparse theirs = referenceMatrix(manifoldRef->matrices.at(key));
      if (!samePattern(mine, theirs)) {
        ADD_FAILURE() << "pattern differs from the manifold reference";
        continue;
      }
      for (Eigen::Index k = 0; k < mine.nonZeros(); k++) {
        EXPECT_NEAR(std::abs(mine.valuePtr()[k]), std::abs(theirs.valuePtr()[k]), 1e-8 * maxAbsEntry(theirs));
      }
      EXPECT_LE((dense(mine).diagonal() - dense(theirs).diagonal()).cwiseAbs().maxCoeff(), 1e-8 * maxAbsEntry(theirs));
      continue;
    }
    bool faceDeviation = false;
    if (general && name == "faceConnectionLaplacian") {
      EXPECT_TRUE(exactlyHermitian(mine));
      EXPECT_EQ(statistics(mine, true).nNaN, 0u);
      faceDeviation = ref.matrices.count(key) ? statistics(referenceMatrix(ref.matrices.at(key)), true).nNaN > 0
                                              : std::stoul(ref.summaries.at(key).fields.at(9)) > 0;
      if (faceDeviation && manifoldRef) {
        // On a manifold mesh read as general, the manifold reference is the meshq answer.
        if (manifoldRef->matrices.count(key)) {
          EXPECT_TRUE(matchesFull(mine, manifoldRef->matrices.at(key)));
        } else {
          EXPECT_TRUE(matchesSummary(mine, manifoldRef->summaries.at(key), true));
        }
        continue;
      }
    }
    if (name == "d1") {
      EXPECT_EQ(maxAbsEntry(RealSparse(geometry.d1 * geometry.d0)), 0.); // on every mesh, unlike the reference
      if (general && !mesh.isOriented()) mine = referenceSignedD1(mesh, mine);
    }
    if (ref.matrices.count(key)) {
      if (faceDeviation) {
        EXPECT_TRUE(interiorFaceRowsMatch(mesh, mine, ref.matrices.at(key)));
      } else {
        EXPECT_TRUE(matchesFull(mine, ref.matrices.at(key)));
      }
    } else {
      if (!ref.summaries.count(key)) {
        ADD_FAILURE() << "no reference entry";
        continue;
      }
      EXPECT_TRUE(matchesSummary(mine, ref.summaries.at(key), !faceDeviation));
    }
    EXPECT_EQ(isComplexOperator(name),
              ref.matrices.count(key) ? ref.matrices.at(key).complex : ref.summaries.at(key).fields.at(3) == "complex");
  }
  return nChecked;
}

} // namespace

TEST_P(OperatorsReferenceTest, EveryOperatorMatchesTheReferenceInBothModes) {
  MESHQ_REQUIRE_SHARED_MESHES();
  const MeshCase& c = GetParam();
  ReferenceDump manifoldRef = loadBestDump(c.base, "manifold");
  for (const std::string mode : {"general", "manifold"}) {
    SCOPED_TRACE(mode);
    ReferenceDump ref = mode == "general" ? loadBestDump(c.base, mode) : manifoldRef;
    if (!ref.loadError.empty()) continue; // the manifold load fails in the reference (and in meshq)
    std::unique_ptr<SurfaceMesh> mesh;
    std::unique_ptr<VertexPositionGeometry> positions;
    if (mode == "general") {
      std::tie(mesh, positions) = readSurfaceMesh(sharedMeshPath(c.file));
    } else {
      std::tie(mesh, positions) = readManifoldSurfaceMesh(sharedMeshPath(c.file));
    }
    const ReferenceDump* manifold = manifoldRef.loadError.empty() ? &manifoldRef : nullptr;
    EXPECT_EQ(checkGeometry(*mesh, *positions, ref, manifold, ""), operatorNames.size());
    positions->requireEdgeLengths();
    EdgeLengthGeometry lengths(*mesh, positions->edgeLengths);
    EXPECT_EQ(checkGeometry(*mesh, lengths, ref, manifold, "elg."), operatorNames.size());
  }
}

INSTANTIATE_TEST_SUITE_P(Operators, OperatorsReferenceTest, ::testing::ValuesIn(referenceMeshes()),
                         [](const ::testing::TestParamInfo<MeshCase>& testCase) {
                           std::string name = testCase.param.base;
                           for (char& ch : name) {
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           }
                           return name;
                         });
