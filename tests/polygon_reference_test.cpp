// The polygon operators against geometry-central's numbers (tests/data/reference).
//
// PolygonReferenceKernels feeds the reference's own face areas, face normals and vertex tangent
// bases into the polygon kernels (through the protected compute hooks), so it checks the polygon
// code alone, in both mesh modes, including the connection Laplacian on general meshes where the
// reference's frames differ from meshq's. PolygonReferenceDumps runs the whole meshq pipeline.

#include "polygon_test_support.h"
#include "reference_compare.h"
#include "reference_dump.h"

#include "geometrycentral/surface/meshio.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

using namespace geometrycentral;
using namespace geometrycentral::surface;

namespace meshq_test {
namespace {

const std::vector<std::string> polygonMatrixNames = {
    "simplePolygonLaplacian", "simplePolygonVertexGalerkinMassMatrix", "simplePolygonVertexLumpedMassMatrix",
    "polygonLaplacian",       "polygonGradientMatrix",                 "polygonDivergenceMatrix",
    "polygonVertexLumpedMassMatrix"};
const std::vector<std::string> polygonDECNames = {"polygonD0",     "polygonD1",     "polygonHodge0",
                                                  "polygonHodge0Inverse", "polygonHodge1", "polygonHodge2",
                                                  "polygonHodge2Inverse"};

const Eigen::SparseMatrix<double>& requireRealOperator(EmbeddedGeometryInterface& g, const std::string& name) {
  if (name == "simplePolygonLaplacian") return g.requireSimplePolygonLaplacian(), g.simplePolygonLaplacian;
  if (name == "simplePolygonVertexGalerkinMassMatrix")
    return g.requireSimplePolygonVertexGalerkinMassMatrix(), g.simplePolygonVertexGalerkinMassMatrix;
  if (name == "simplePolygonVertexLumpedMassMatrix")
    return g.requireSimplePolygonVertexLumpedMassMatrix(), g.simplePolygonVertexLumpedMassMatrix;
  if (name == "polygonLaplacian") return g.requirePolygonLaplacian(), g.polygonLaplacian;
  if (name == "polygonGradientMatrix") return g.requirePolygonGradientMatrix(), g.polygonGradientMatrix;
  if (name == "polygonDivergenceMatrix") return g.requirePolygonDivergenceMatrix(), g.polygonDivergenceMatrix;
  if (name == "polygonVertexLumpedMassMatrix")
    return g.requirePolygonVertexLumpedMassMatrix(), g.polygonVertexLumpedMassMatrix;
  g.requirePolygonDECOperators();
  if (name == "polygonD0") return g.polygonD0;
  if (name == "polygonD1") return g.polygonD1;
  if (name == "polygonHodge0") return g.polygonHodge0;
  if (name == "polygonHodge0Inverse") return g.polygonHodge0Inverse;
  if (name == "polygonHodge1") return g.polygonHodge1;
  if (name == "polygonHodge2") return g.polygonHodge2;
  return g.polygonHodge2Inverse;
}

// A VertexPositionGeometry whose face areas, face normals and vertex tangent bases are the reference's.
class ReferenceInputGeometry : public VertexPositionGeometry {
public:
  ReferenceInputGeometry(SurfaceMesh& mesh_, const VertexData<Vector3>& positions, const ReferenceDump& dump_)
      : VertexPositionGeometry(mesh_, positions), dump(dump_) {}

protected:
  void computeFaceAreas() override {
    faceAreas = FaceData<double>(mesh);
    const ReferenceQuantity& q = dump.quantities.at("faceAreas");
    for (size_t r = 0; r < q.index.size(); r++) faceAreas[q.index[r]] = q.values[r][0];
  }
  void computeFaceNormals() override {
    faceNormals = FaceData<Vector3>(mesh);
    const ReferenceQuantity& q = dump.quantities.at("faceNormals");
    for (size_t r = 0; r < q.index.size(); r++) faceNormals[q.index[r]] = vector3(q.values[r], 0);
  }
  void computeVertexTangentBasis() override {
    vertexTangentBasis = VertexData<TangentBasis>(mesh);
    const ReferenceQuantity& q = dump.quantities.at("vertexTangentBasis");
    for (size_t r = 0; r < q.index.size(); r++) {
      vertexTangentBasis[q.index[r]] = {{vector3(q.values[r], 0), vector3(q.values[r], 3)}};
    }
  }

private:
  static Vector3 vector3(const std::vector<double>& row, size_t first) {
    return Vector3{row[first], row[first + 1], row[first + 2]};
  }
  const ReferenceDump& dump;
};

struct LoadedMesh {
  std::unique_ptr<SurfaceMesh> mesh;
  std::unique_ptr<VertexPositionGeometry> geometry;
};

LoadedMesh loadAs(const std::string& meshFile, const std::string& mode) {
  LoadedMesh out;
  if (mode == "manifold") {
    auto loaded = readManifoldSurfaceMesh(sharedMeshPath(meshFile));
    out.mesh = std::move(std::get<0>(loaded));
    out.geometry = std::move(std::get<1>(loaded));
  } else {
    std::tie(out.mesh, out.geometry) = readSurfaceMesh(sharedMeshPath(meshFile));
  }
  return out;
}

// The dumps of one kind ("full" or "summary") whose mesh loaded in the reference.
std::vector<ReferenceDump> loadableDumps(const std::string& kind) {
  std::vector<ReferenceDump> dumps;
  for (const auto& entry : std::filesystem::directory_iterator(testDataPath("reference"))) {
    std::string name = entry.path().filename().string();
    if (name.size() < kind.size() + 5 || name.compare(name.size() - kind.size() - 4, kind.size() + 4, kind + ".txt") != 0)
      continue;
    ReferenceDump dump = loadReferenceDump(entry.path().string());
    if (dump.loadError.empty()) dumps.push_back(std::move(dump));
  }
  return dumps;
}

std::string label(const ReferenceDump& dump) { return dump.header.at("mesh") + " (" + dump.header.at("mode") + ")"; }

// The reference finds Bunge et al.'s virtual-vertex weights through a (d+1)×d weight-space system,
// which squares the conditioning of the problem; meshq solves two centred 3×3 problems (see
// PolygonVirtualRefinement.*Weights*). Where the reference's weights are measurably off — by up to
// 2e-2 on stanford-bunny's small triangles far from the origin, 2e-8 on platonic_shelf's slightly
// non-planar pentagons — its virtual-refinement matrices are off by as much (docs/CONVENTIONS.md).
double referenceTolerance(const ReferenceDump& dump, const std::string& name) {
  const std::string& mesh = dump.header.at("mesh");
  if (mesh == "platonic_shelf.obj" && name.rfind("simplePolygon", 0) == 0) return 1e-7;
  if (mesh == "stanford-bunny.obj" && name == "simplePolygonLaplacian") return 1e-4;
  return 1e-8;
}

// Every real polygon operator of `geometry` against the full dump.
void expectRealOperatorsMatch(EmbeddedGeometryInterface& geometry, const ReferenceDump& dump) {
  std::vector<std::string> names = polygonMatrixNames;
  names.insert(names.end(), polygonDECNames.begin(), polygonDECNames.end());
  for (const std::string& name : names) {
    ASSERT_TRUE(dump.matrices.count(name)) << label(dump) << ": no reference " << name;
    EXPECT_TRUE(matchesReference(requireRealOperator(geometry, name), dump.matrices.at(name),
                                 referenceTolerance(dump, name)))
        << label(dump) << " " << name;
  }
}

// Both matrices with every entry outside rows and columns `keep` removed.
ComplexSparse restrictTo(const ComplexSparse& m, const std::vector<bool>& keep) {
  ComplexSparse r = m;
  r.prune([&](Eigen::Index i, Eigen::Index j, const Complex&) { return keep[i] && keep[j]; });
  return r;
}
ReferenceMatrix restrictTo(const ReferenceMatrix& m, const std::vector<bool>& keep) {
  ReferenceMatrix r = m;
  r.entries.clear();
  for (const auto& e : m.entries) {
    if (keep[e.row] && keep[e.col]) r.entries.push_back(e);
  }
  return r;
}

TEST(PolygonReferenceKernels, EveryFullDumpGivenReferenceNormalsAreasAndFrames) {
  MESHQ_REQUIRE_SHARED_MESHES();
  for (const ReferenceDump& dump : loadableDumps("full")) {
    LoadedMesh loaded = loadAs(dump.header.at("mesh"), dump.header.at("mode"));
    ReferenceInputGeometry geometry(*loaded.mesh, loaded.geometry->vertexPositions, dump);
    expectRealOperatorsMatch(geometry, dump);

    // With the reference's frames (arbitrary ones on general meshes) the connection Laplacian
    // matches wherever the reference computes it, except at vertices whose area-weighted normal
    // Σ A_f n_f cancels to rounding (hourglass_ico's apex, where two mirror-image cones meet): its
    // direction there is noise in both implementations.
    if (dump.matrices.count("polygonVertexConnectionLaplacian")) {
      geometry.requirePolygonVertexConnectionLaplacian();
      geometry.requireFaceAreas();
      geometry.requireFaceNormals();
      std::vector<Vector3> normalSum(loaded.mesh->nVertices(), Vector3::zero());
      std::vector<double> areaSum(loaded.mesh->nVertices(), 0.);
      for (Face f : loaded.mesh->faces()) {
        for (Vertex v : f.adjacentVertices()) {
          normalSum[v.getIndex()] += geometry.faceAreas[f] * geometry.faceNormals[f];
          areaSum[v.getIndex()] += geometry.faceAreas[f];
        }
      }
      std::vector<bool> welldefined(loaded.mesh->nVertices());
      for (size_t v = 0; v < welldefined.size(); v++) welldefined[v] = norm(normalSum[v]) > 1e-6 * areaSum[v];
      EXPECT_TRUE(matchesReference(restrictTo(geometry.polygonVertexConnectionLaplacian, welldefined),
                                   restrictTo(dump.matrices.at("polygonVertexConnectionLaplacian"), welldefined),
                                   1e-8))
          << label(dump);
    }
  }
}

TEST(PolygonReferenceDumps, EveryFullDump) {
  MESHQ_REQUIRE_SHARED_MESHES();
  for (const ReferenceDump& dump : loadableDumps("full")) {
    LoadedMesh loaded = loadAs(dump.header.at("mesh"), dump.header.at("mode"));
    expectRealOperatorsMatch(*loaded.geometry, dump);
  }
}

// Manifold mode: the reference's frames are meshq's. General mode: meshq builds its frames with
// the manifold rule (docs/CONVENTIONS.md), so on a mesh that is also manifold the general-mode result equals
// the reference's manifold-mode one at every vertex whose v.halfedge() is the same side in both
// modes (at boundary vertices M picks the side along the boundary, G the last corner's).
TEST(PolygonReferenceDumps, ConnectionLaplacianUsesManifoldFramesInBothModes) {
  MESHQ_REQUIRE_SHARED_MESHES();
  size_t compared = 0;
  for (const ReferenceDump& dump : loadableDumps("full")) {
    if (dump.header.at("mode") != "manifold" || !dump.matrices.count("polygonVertexConnectionLaplacian")) continue;
    LoadedMesh manifold = loadAs(dump.header.at("mesh"), "manifold");
    LoadedMesh general = loadAs(dump.header.at("mesh"), "general");
    const ReferenceMatrix& reference = dump.matrices.at("polygonVertexConnectionLaplacian");

    manifold.geometry->requirePolygonVertexConnectionLaplacian();
    EXPECT_TRUE(matchesReference(manifold.geometry->polygonVertexConnectionLaplacian, reference, 1e-8))
        << dump.header.at("mesh") << " (manifold)";

    std::vector<bool> sameFrameAxis(general.mesh->nVertices());
    for (size_t v = 0; v < sameFrameAxis.size(); v++) {
      sameFrameAxis[v] = general.mesh->vertex(v).halfedge().tipVertex().getIndex() ==
                         manifold.mesh->vertex(v).halfedge().tipVertex().getIndex();
    }
    general.geometry->requirePolygonVertexConnectionLaplacian();
    EXPECT_TRUE(matchesReference(restrictTo(general.geometry->polygonVertexConnectionLaplacian, sameFrameAxis),
                                 restrictTo(reference, sameFrameAxis), 1e-8))
        << dump.header.at("mesh") << " (general)";
    compared++;
  }
  EXPECT_GE(compared, 6u);
}

// Where the reference throws (non-triangular manifold meshes), meshq computes the connection
// Laplacian, identically in both modes.
TEST(PolygonReferenceDumps, ConnectionLaplacianWorksWhereTheReferenceThrows) {
  MESHQ_REQUIRE_SHARED_MESHES();
  for (const std::string meshFile : {"dodecahedron_poly.obj", "platonic_shelf.obj"}) {
    ReferenceDump dump = loadReferenceDump(referenceDumpPath(meshFile, "manifold", "full"));
    ASSERT_TRUE(dump.throws.count("polygonVertexConnectionLaplacian")) << meshFile;

    LoadedMesh manifold = loadAs(meshFile, "manifold"), general = loadAs(meshFile, "general");
    manifold.geometry->requirePolygonVertexConnectionLaplacian();
    general.geometry->requirePolygonVertexConnectionLaplacian();
    const ComplexSparse& L = manifold.geometry->polygonVertexConnectionLaplacian;
    EXPECT_TRUE(L.isApprox(general.geometry->polygonVertexConnectionLaplacian, 1e-12)) << meshFile;
    EXPECT_TRUE(dense(L).allFinite()) << meshFile;
    EXPECT_LT(relativeDifference(ComplexSparse(L.adjoint()), L), 1e-15) << meshFile;
    Eigen::VectorXd spectrum = hermitianEigenvalues(L);
    EXPECT_GT(spectrum.minCoeff(), -1e-12 * spectrum.maxCoeff()) << meshFile; // positive semidefinite
  }
}

// ---- Summaries (every mesh, large ones included).

struct MatrixSummary {
  double sum = 0, sumAbs = 0, sumIndexWeighted = 0, indexWeightedAbs = 0;
  double min = std::numeric_limits<double>::infinity(), max = -std::numeric_limits<double>::infinity();
  size_t nNaN = 0, nInf = 0;
};

template <typename S>
MatrixSummary summarize(const Eigen::SparseMatrix<S>& m) {
  MatrixSummary s;
  for (int k = 0; k < m.outerSize(); k++) {
    for (typename Eigen::SparseMatrix<S>::InnerIterator it(m, k); it; ++it) {
      std::complex<double> z(it.value());
      const double parts[2] = {z.real(), z.imag()};
      for (int c = 0; c < (Eigen::NumTraits<S>::IsComplex ? 2 : 1); c++) {
        double x = parts[c];
        if (std::isnan(x)) { s.nNaN++; continue; }
        if (std::isinf(x)) { s.nInf++; continue; }
        double weight = double(it.row() + 1) * double(it.col() + 1) * double(c + 1);
        s.sum += x;
        s.sumAbs += std::fabs(x);
        s.sumIndexWeighted += weight * x;
        s.indexWeightedAbs += weight * std::fabs(x);
        s.min = std::min(s.min, x);
        s.max = std::max(s.max, x);
      }
    }
  }
  return s;
}

// fields: rows cols nnz kind sum sumAbs sumIndexWeighted min max nNaN nInf
template <typename S>
::testing::AssertionResult matchesSummary(const Eigen::SparseMatrix<S>& m, const ReferenceSummary& ref, double tol) {
  const std::vector<std::string>& f = ref.fields;
  if (size_t(m.rows()) != std::stoul(f[0]) || size_t(m.cols()) != std::stoul(f[1]))
    return ::testing::AssertionFailure() << "size " << m.rows() << "x" << m.cols();
  if (size_t(m.nonZeros()) != std::stoul(f[2]))
    return ::testing::AssertionFailure() << "nnz " << m.nonZeros() << ", reference " << f[2];
  MatrixSummary s = summarize(m);
  auto num = [&](size_t i) { return f[i] == "nan" ? std::numeric_limits<double>::quiet_NaN() : std::stod(f[i]); };
  const double extremes = std::max(std::fabs(num(7)), std::fabs(num(8)));
  struct Check {
    const char* what;
    double mine, theirs, scale;
  } checks[] = {{"sum", s.sum, num(4), s.sumAbs},
                {"sumAbs", s.sumAbs, num(5), s.sumAbs},
                {"sumIndexWeighted", s.sumIndexWeighted, num(6), s.indexWeightedAbs},
                {"min", s.min, num(7), extremes},
                {"max", s.max, num(8), extremes}};
  for (const Check& c : checks) {
    if (!(std::fabs(c.mine - c.theirs) <= tol * c.scale))
      return ::testing::AssertionFailure() << c.what << ": meshq " << c.mine << ", reference " << c.theirs;
  }
  if (s.nNaN != std::stoul(f[9]) || s.nInf != std::stoul(f[10]))
    return ::testing::AssertionFailure() << "NaN/inf counts " << s.nNaN << "/" << s.nInf;
  return ::testing::AssertionSuccess();
}

TEST(PolygonReferenceDumps, EverySummaryDump) {
  MESHQ_REQUIRE_SHARED_MESHES();
  for (const ReferenceDump& dump : loadableDumps("summary")) {
    LoadedMesh loaded = loadAs(dump.header.at("mesh"), dump.header.at("mode"));
    std::vector<std::string> names = polygonMatrixNames;
    names.insert(names.end(), polygonDECNames.begin(), polygonDECNames.end());
    for (const std::string& name : names) {
      EXPECT_TRUE(matchesSummary(requireRealOperator(*loaded.geometry, name), dump.summaries.at(name),
                                 referenceTolerance(dump, name)))
          << label(dump) << " " << name;
    }
    if (dump.header.at("mode") == "manifold" && dump.summaries.count("polygonVertexConnectionLaplacian")) {
      loaded.geometry->requirePolygonVertexConnectionLaplacian();
      EXPECT_TRUE(matchesSummary(loaded.geometry->polygonVertexConnectionLaplacian,
                                 dump.summaries.at("polygonVertexConnectionLaplacian"), 1e-8))
          << label(dump);
    }
    loaded.geometry->purgeQuantities();
  }
}

} // namespace
} // namespace meshq_test
