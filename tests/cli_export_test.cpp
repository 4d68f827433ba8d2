// `meshq compute` for every output type: the files are parsed back here (independent parsers in
// cli_test_helpers.h) and compared with the library's values computed in the test — bitwise, since
// every format stores doubles exactly (binary, or 17 significant digits).

#include "cli_test_helpers.h"

#include "geometrycentral/surface/meshio.h"
#include "geometrycentral/surface/tufted_laplacian.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <map>

namespace meshq_cli_test {
namespace {

using namespace geometrycentral;
using namespace geometrycentral::surface;
using Json = nlohmann::json;

struct Loaded {
  std::unique_ptr<SurfaceMesh> mesh;
  std::unique_ptr<VertexPositionGeometry> geometry;
};

// The mesh as the tool reads it (same reader, same file).
Loaded load(const std::string& path, bool manifold) {
  Loaded l;
  if (manifold) {
    std::unique_ptr<ManifoldSurfaceMesh> m;
    std::tie(m, l.geometry) = readManifoldSurfaceMesh(path);
    l.mesh = std::move(m);
  } else {
    std::tie(l.mesh, l.geometry) = readSurfaceMesh(path);
  }
  return l;
}

std::vector<std::string> computeArgs(const std::string& mesh, const std::string& quantities, const std::string& out,
                                     bool manifold) {
  std::vector<std::string> args = {"compute", mesh, "--quantity", quantities, "--output", out, "--quiet"};
  if (manifold) args.push_back("--manifold");
  return args;
}

// Column `k` of rows, from row `first` on.
std::vector<double> column(const Csv& csv, const std::string& name) {
  std::vector<double> values;
  size_t k = csv.column(name);
  for (const auto& row : csv.rows) values.push_back(row[k]);
  return values;
}

::testing::AssertionResult sameValues(const std::vector<double>& actual, const std::vector<double>& expected) {
  if (actual.size() != expected.size()) {
    return ::testing::AssertionFailure() << actual.size() << " values, expected " << expected.size();
  }
  for (size_t i = 0; i < actual.size(); i++) {
    if (!sameBits(actual[i], expected[i])) {
      return ::testing::AssertionFailure() << "value " << i << ": " << actual[i] << ", expected " << expected[i];
    }
  }
  return ::testing::AssertionSuccess();
}

// Component k of every element of flattened values with `n` components.
std::vector<double> component(const std::vector<double>& flat, size_t n, size_t k) {
  std::vector<double> out;
  for (size_t i = k; i < flat.size(); i += n) out.push_back(flat[i]);
  return out;
}

class CliExport : public ::testing::Test {
protected:
  std::string write(const std::string& name, const TestMesh& mesh) {
    std::string path = dir.path(name);
    writeObj(path, mesh);
    return path;
  }
  TempDir dir;
};

// ---- One quantity at a time: compute writes (or spills) each quantity before computing the next.
// Several quantities in one file must give exactly what each gives alone, and leave nothing but
// the output in the directory.

TEST_F(CliExport, SeveralQuantitiesInOneFileEqualEachWrittenAlone) {
  std::string mesh = write("torus.obj", meshq_test::torus(3., 1., 24, 12));
  const std::vector<std::string> vertexQuantities = {"vertexDualAreas", "vertexNormals", "vertexTangentBasis",
                                                     "vertexGaussianCurvatures"};
  std::string all;
  for (const std::string& q : vertexQuantities) all += (all.empty() ? "" : ",") + q;
  ASSERT_TRUE(succeeded(runCli(computeArgs(mesh, all, dir.path("all.csv"), false))));
  Csv together = parseCsv(readFile(dir.path("all.csv")));
  size_t columnIndex = 1; // after the vertex index
  for (const std::string& q : vertexQuantities) {
    ASSERT_TRUE(succeeded(runCli(computeArgs(mesh, q, dir.path(q + ".csv"), false))));
    Csv alone = parseCsv(readFile(dir.path(q + ".csv")));
    ASSERT_EQ(alone.rows.size(), together.rows.size());
    for (size_t k = 1; k < alone.header.size(); k++, columnIndex++) {
      ASSERT_EQ(together.header[columnIndex], alone.header[k]);
      for (size_t i = 0; i < alone.rows.size(); i++) {
        ASSERT_TRUE(sameBits(together.rows[i][columnIndex], alone.rows[i][k])) << q << " row " << i;
      }
    }
  }
  EXPECT_EQ(columnIndex, together.header.size());

  const std::vector<std::string> mixed = {"faceAreas", "cotanLaplacian", "vertexNormals", "vertexConnectionLaplacian"};
  std::string list;
  for (const std::string& q : mixed) list += (list.empty() ? "" : ",") + q;
  ASSERT_TRUE(succeeded(runCli(computeArgs(mesh, list, dir.path("all.json"), false))));
  Json summary = Json::parse(readFile(dir.path("all.json")));
  ASSERT_EQ(summary["quantities"].size(), mixed.size());
  for (const std::string& q : mixed) {
    ASSERT_TRUE(succeeded(runCli(computeArgs(mesh, q, dir.path(q + ".json"), false))));
    EXPECT_EQ(summary["quantities"][q], Json::parse(readFile(dir.path(q + ".json")))["quantities"][q]) << q;
  }
  for (const std::string& name : dir.entries()) EXPECT_NE(name[0], '.') << "left behind: " << name;
}

// ---- CSV

TEST_F(CliExport, CsvHasOneRowPerFaceAndExactValues) {
  std::string mesh = write("sphere.obj", meshq_test::icosphere(2));
  std::string out = dir.path("faces.csv");
  ASSERT_TRUE(succeeded(runCli(computeArgs(mesh, "faceAreas,faceNormals", out, false))));
  Csv csv = parseCsv(readFile(out));
  EXPECT_EQ(csv.header, (std::vector<std::string>{"face", "faceAreas", "faceNormals_x", "faceNormals_y",
                                                   "faceNormals_z"}));
  Loaded l = load(mesh, false);
  ASSERT_EQ(csv.rows.size(), l.mesh->nFaces());
  for (size_t i = 0; i < csv.rows.size(); i++) EXPECT_EQ(csv.rows[i][0], double(i));
  MESHQ_CLI_COMPUTE_OR_SKIP(l.geometry->requireFaceAreas());
  MESHQ_CLI_COMPUTE_OR_SKIP(l.geometry->requireFaceNormals());
  EXPECT_TRUE(sameValues(column(csv, "faceAreas"), flatten(l.geometry->faceAreas)));
  std::vector<double> normals = flatten(l.geometry->faceNormals);
  EXPECT_TRUE(sameValues(column(csv, "faceNormals_x"), component(normals, 3, 0)));
  EXPECT_TRUE(sameValues(column(csv, "faceNormals_y"), component(normals, 3, 1)));
  EXPECT_TRUE(sameValues(column(csv, "faceNormals_z"), component(normals, 3, 2)));
  // On a sphere of radius 1 the faces are nearly regular: total area just below 4π.
  double total = 0.;
  for (double a : column(csv, "faceAreas")) total += a;
  EXPECT_LT(total, 4. * PI);
  EXPECT_GT(total, 0.95 * 4. * PI);
}

TEST_F(CliExport, CsvHalfedgeAndCornerRowsFollowTheMeshKind) {
  std::string mesh = write("grid.obj", meshq_test::planarGrid(3, 3)); // square cells
  for (bool manifold : {false, true}) {
    Loaded l = load(mesh, manifold);
    std::string halfedges = dir.path("h.csv"), corners = dir.path("c.csv");
    CliResult r = runCli(computeArgs(mesh, "halfedgeCotanWeights", halfedges, manifold));
    MESHQ_CLI_COMPUTE_OR_SKIP(l.geometry->requireHalfedgeCotanWeights());
    ASSERT_TRUE(succeeded(r));
    Csv h = parseCsv(readFile(halfedges));
    // Manifold: every halfedge, exterior ones included (cotan weight 0); general: interior only.
    EXPECT_EQ(h.rows.size(), l.mesh->nHalfedges());
    EXPECT_EQ(h.rows.size(), manifold ? 2 * l.mesh->nEdges() : l.mesh->nInteriorHalfedges());
    EXPECT_TRUE(sameValues(column(h, "halfedgeCotanWeights"), flatten(l.geometry->halfedgeCotanWeights)));
    size_t zeros = 0;
    for (double w : column(h, "halfedgeCotanWeights")) zeros += w == 0.;
    EXPECT_GE(zeros, manifold ? l.mesh->nExteriorHalfedges() : 0u);

    ASSERT_TRUE(succeeded(runCli(computeArgs(mesh, "cornerAngles,cornerScaledAngles", corners, manifold))));
    Csv c = parseCsv(readFile(corners));
    EXPECT_EQ(c.header[0], "corner");
    EXPECT_EQ(c.rows.size(), l.mesh->nCorners()); // exterior "corners" are not corners
    MESHQ_CLI_COMPUTE_OR_SKIP(l.geometry->requireCornerAngles());
    EXPECT_TRUE(sameValues(column(c, "cornerAngles"), flatten(l.geometry->cornerAngles)));
    // Angles of the right isosceles triangles of the grid: π/2 and π/4.
    for (double a : column(c, "cornerAngles")) {
      EXPECT_TRUE(std::fabs(a - PI / 2) < 1e-12 || std::fabs(a - PI / 4) < 1e-12) << a;
    }
  }
}

TEST_F(CliExport, CsvIndexQuantitiesWriteNanWhereThereIsNoIndex) {
  std::string mesh = write("grid.obj", meshq_test::planarGrid(3, 3)); // 16 vertices, 4 interior
  std::string out = dir.path("indices.csv");
  ASSERT_TRUE(succeeded(runCli(computeArgs(mesh, "vertexIndices,interiorVertexIndices", out, false))));
  std::string text = readFile(out);
  EXPECT_NE(text.find(",nan\n"), std::string::npos);
  Csv csv = parseCsv(text);
  ASSERT_EQ(csv.rows.size(), 16u);
  Loaded l = load(mesh, false);
  VertexData<bool> boundary = l.mesh->getVertexBoundaryStatus();
  size_t nextInterior = 0;
  for (size_t i = 0; i < 16; i++) {
    EXPECT_EQ(column(csv, "vertexIndices")[i], double(i));
    double interior = column(csv, "interiorVertexIndices")[i];
    if (boundary[l.mesh->vertex(i)]) {
      EXPECT_TRUE(std::isnan(interior)) << i;
    } else {
      EXPECT_EQ(interior, double(nextInterior++)) << i;
    }
  }
  EXPECT_EQ(nextInterior, 4u);
}

TEST_F(CliExport, CsvSingleNumbersHaveOneRowAndNoIndexColumn) {
  std::string mesh = write("grid.obj", meshq_test::planarGrid(4, 4));
  std::string out = dir.path("scales.csv");
  ASSERT_TRUE(succeeded(runCli(computeArgs(mesh, "shapeLengthScale,meshLengthScale", out, false))));
  Csv csv = parseCsv(readFile(out));
  EXPECT_EQ(csv.header, (std::vector<std::string>{"shapeLengthScale", "meshLengthScale"}));
  ASSERT_EQ(csv.rows.size(), 1u);
  EXPECT_NEAR(csv.rows[0][0], 1., 1e-14); // √(area of the unit square)
  Loaded l = load(mesh, false);
  MESHQ_CLI_COMPUTE_OR_SKIP(l.geometry->requireMeshLengthScale());
  EXPECT_TRUE(sameBits(csv.rows[0][1], l.geometry->meshLengthScale));
  // 4 × 4 cells: 40 axis edges of length 1/4 and 16 diagonals of length √2/4.
  EXPECT_NEAR(csv.rows[0][1], (40. * 0.25 + 16. * std::sqrt(2.) / 4.) / 56., 1e-14);
}

// ---- PLY

TEST_F(CliExport, PlyHoldsTheMeshAndNamedPropertiesBinaryAndAscii) {
  std::string mesh = write("torus.obj", meshq_test::torus(3., 1., 12, 8));
  Loaded l = load(mesh, false);
  MESHQ_CLI_COMPUTE_OR_SKIP(l.geometry->requireVertexGaussianCurvatures());
  MESHQ_CLI_COMPUTE_OR_SKIP(l.geometry->requireVertexNormals());
  MESHQ_CLI_COMPUTE_OR_SKIP(l.geometry->requireFaceAreas());
  l.geometry->requireVertexPositions();
  std::vector<double> positions = flatten(l.geometry->vertexPositions);
  for (bool ascii : {false, true}) {
    std::string out = dir.path(ascii ? "ascii.ply" : "binary.ply");
    std::vector<std::string> args = computeArgs(mesh, "vertexGaussianCurvatures,vertexNormals,faceAreas", out, false);
    if (ascii) args.push_back("--ascii");
    ASSERT_TRUE(succeeded(runCli(args)));
    Ply ply = parsePly(readFile(out));
    EXPECT_EQ(ply.format, ascii ? "ascii" : "binary_little_endian");
    EXPECT_EQ(ply.vertexProperties, (std::vector<std::string>{"x", "y", "z", "vertexGaussianCurvatures",
                                                              "vertexNormals_x", "vertexNormals_y", "vertexNormals_z"}));
    EXPECT_EQ(ply.faceProperties, std::vector<std::string>{"faceAreas"});
    ASSERT_EQ(ply.vertexValues.size(), l.mesh->nVertices());
    ASSERT_EQ(ply.faceValues.size(), l.mesh->nFaces());
    EXPECT_EQ(ply.faces, l.mesh->getFaceVertexList());
    std::vector<double> got;
    for (const auto& row : ply.vertexValues) got.insert(got.end(), row.begin(), row.begin() + 3);
    EXPECT_TRUE(sameValues(got, positions));
    got.clear();
    for (const auto& row : ply.vertexValues) got.push_back(row[3]);
    EXPECT_TRUE(sameValues(got, flatten(l.geometry->vertexGaussianCurvatures)));
    got.clear();
    for (const auto& row : ply.vertexValues) got.insert(got.end(), row.begin() + 4, row.end());
    EXPECT_TRUE(sameValues(got, flatten(l.geometry->vertexNormals)));
    got.clear();
    for (const auto& row : ply.faceValues) got.push_back(row[0]);
    EXPECT_TRUE(sameValues(got, flatten(l.geometry->faceAreas)));

    // The library reads the file back as the same mesh.
    Loaded back = load(out, false);
    EXPECT_EQ(back.mesh->getFaceVertexList(), l.mesh->getFaceVertexList());
    back.geometry->requireVertexPositions();
    EXPECT_TRUE(sameValues(flatten(back.geometry->vertexPositions), positions));
  }
}

// ---- NPY

TEST_F(CliExport, NpyShapesFollowTheValueType) {
  std::string mesh = write("sphere.obj", meshq_test::icosphere(1));
  Loaded l = load(mesh, true);
  const size_t V = l.mesh->nVertices();
  struct Case {
    const char* quantity;
    std::vector<size_t> shape;
    std::function<std::vector<double>()> library;
  };
  std::vector<Case> cases = {
      {"vertexDualAreas", {V}, [&]() { l.geometry->requireVertexDualAreas(); return flatten(l.geometry->vertexDualAreas); }},
      {"vertexNormals", {V, 3}, [&]() { l.geometry->requireVertexNormals(); return flatten(l.geometry->vertexNormals); }},
      {"vertexTangentBasis", {V, 2, 3}, [&]() {
         l.geometry->requireVertexTangentBasis();
         return flatten(l.geometry->vertexTangentBasis);
       }},
      {"halfedgeVectorsInFace", {l.mesh->nHalfedges(), 2}, [&]() {
         l.geometry->requireHalfedgeVectorsInFace();
         return flatten(l.geometry->halfedgeVectorsInFace);
       }},
      {"shapeLengthScale", {}, [&]() {
         l.geometry->requireShapeLengthScale();
         return std::vector<double>{l.geometry->shapeLengthScale};
       }},
  };
  for (const Case& c : cases) {
    std::string out = dir.path(std::string(c.quantity) + ".npy");
    ASSERT_TRUE(succeeded(runCli(computeArgs(mesh, c.quantity, out, true)))) << c.quantity;
    Npy npy = parseNpy(readFile(out));
    EXPECT_EQ(npy.shape, c.shape) << c.quantity << ": " << npy.header;
    std::vector<double> expected;
    MESHQ_CLI_COMPUTE_OR_SKIP(expected = c.library());
    EXPECT_TRUE(sameValues(npy.data, expected)) << c.quantity;
  }
  // A tangent basis is orthonormal: X·X = Y·Y = 1, X·Y = 0 (read from the (V, 2, 3) array).
  Npy basis = parseNpy(readFile(dir.path("vertexTangentBasis.npy")));
  for (size_t v = 0; v < V; v++) {
    const double* X = &basis.data[6 * v];
    const double* Y = X + 3;
    EXPECT_NEAR(X[0] * X[0] + X[1] * X[1] + X[2] * X[2], 1., 1e-12);
    EXPECT_NEAR(Y[0] * Y[0] + Y[1] * Y[1] + Y[2] * Y[2], 1., 1e-12);
    EXPECT_NEAR(X[0] * Y[0] + X[1] * Y[1] + X[2] * Y[2], 0., 1e-12);
  }
}

// ---- JSON

// Percentile as NumPy's default (linear interpolation at q (n − 1)).
double percentile(std::vector<double> values, double q) {
  std::sort(values.begin(), values.end());
  double position = q * double(values.size() - 1);
  size_t i = size_t(position);
  double t = position - double(i);
  return i + 1 < values.size() ? values[i] + t * (values[i + 1] - values[i]) : values[i];
}

template <typename S>
size_t nonZeros(const Eigen::SparseMatrix<S>& m) {
  return size_t(m.nonZeros());
}

TEST_F(CliExport, JsonSummarisesPerElementQuantitiesAndMatrices) {
  std::string mesh = write("torus.obj", meshq_test::torus(3., 1., 16, 8));
  Loaded l = load(mesh, true);
  std::string out = dir.path("summary.json");
  CliResult r = runCli(computeArgs(
      mesh, "faceAreas,vertexNormals,cotanLaplacian,vertexConnectionLaplacian,shapeLengthScale", out, true));
  MESHQ_CLI_COMPUTE_OR_SKIP(l.geometry->requireFaceAreas());
  MESHQ_CLI_COMPUTE_OR_SKIP(l.geometry->requireCotanLaplacian());
  MESHQ_CLI_COMPUTE_OR_SKIP(l.geometry->requireVertexConnectionLaplacian());
  MESHQ_CLI_COMPUTE_OR_SKIP(l.geometry->requireVertexNormals());
  ASSERT_TRUE(succeeded(r));
  Json json = Json::parse(readFile(out));
  EXPECT_EQ(json["meshq"], "0.1.0");
  EXPECT_EQ(json["mesh"]["reader"], "manifold");
  EXPECT_EQ(json["mesh"]["vertices"], l.mesh->nVertices());
  EXPECT_EQ(json["mesh"]["faces"], l.mesh->nFaces());

  const Json& areas = json["quantities"]["faceAreas"];
  std::vector<double> a = flatten(l.geometry->faceAreas);
  EXPECT_EQ(areas["element"], "face");
  EXPECT_EQ(areas["count"], a.size());
  const Json& s = areas["statistics"];
  EXPECT_EQ(s["nanCount"], 0);
  EXPECT_EQ(s["finiteCount"], a.size());
  EXPECT_EQ(s["min"].get<double>(), *std::min_element(a.begin(), a.end()));
  EXPECT_EQ(s["max"].get<double>(), *std::max_element(a.begin(), a.end()));
  double total = 0.;
  for (double x : a) total += x;
  EXPECT_NEAR(s["sum"].get<double>(), total, 1e-12 * total);
  EXPECT_NEAR(s["mean"].get<double>(), total / a.size(), 1e-12 * total / a.size());
  EXPECT_NEAR(s["median"].get<double>(), percentile(a, 0.5), 1e-15);
  EXPECT_NEAR(s["percentile2"].get<double>(), percentile(a, 0.02), 1e-15);
  EXPECT_NEAR(s["percentile98"].get<double>(), percentile(a, 0.98), 1e-15);

  const Json& normals = json["quantities"]["vertexNormals"];
  EXPECT_EQ(normals["valueType"], "Vector3");
  for (const char* k : {"x", "y", "z"}) {
    EXPECT_EQ(normals["components"][k]["count"], l.mesh->nVertices()) << k;
    EXPECT_LE(normals["components"][k]["max"].get<double>(), 1.) << k; // unit normals
    EXPECT_GE(normals["components"][k]["min"].get<double>(), -1.) << k;
  }
  // The torus mesh is invariant under rotation by 2π/16 about z, so the normals' x and y components
  // sum to 0.
  EXPECT_NEAR(normals["components"]["x"]["mean"].get<double>(), 0., 1e-12);
  EXPECT_NEAR(normals["components"]["y"]["mean"].get<double>(), 0., 1e-12);

  // Cotan Laplacian: V×V with V + 2E stored entries, symmetric, rows sum to 0 so all entries do.
  const Json& L = json["quantities"]["cotanLaplacian"];
  const size_t V = l.mesh->nVertices(), E = l.mesh->nEdges();
  EXPECT_EQ(L["rows"], V);
  EXPECT_EQ(L["cols"], V);
  EXPECT_EQ(L["nonZeros"], nonZeros(l.geometry->cotanLaplacian));
  EXPECT_EQ(L["nonZeros"], V + 2 * E);
  EXPECT_EQ(L["maxAsymmetry"].get<double>(), 0.);
  EXPECT_NEAR(L["statistics"]["sum"].get<double>(), 0., 1e-10 * L["frobeniusNorm"].get<double>());
  EXPECT_NEAR(L["frobeniusNorm"].get<double>(), l.geometry->cotanLaplacian.norm(), 1e-12 * l.geometry->cotanLaplacian.norm());

  // Connection Laplacian: complex Hermitian, real and imaginary parts summarised separately.
  const Json& C = json["quantities"]["vertexConnectionLaplacian"];
  EXPECT_EQ(C["valueType"], "complex sparse");
  EXPECT_EQ(C["components"]["real"]["count"], nonZeros(l.geometry->vertexConnectionLaplacian));
  EXPECT_EQ(C["components"]["imag"]["count"], nonZeros(l.geometry->vertexConnectionLaplacian));
  EXPECT_LT(C["maxAsymmetry"].get<double>(), 1e-12);

  const Json& scale = json["quantities"]["shapeLengthScale"];
  EXPECT_EQ(scale["element"], "scalar");
  EXPECT_NEAR(scale["statistics"]["min"].get<double>(), std::sqrt(total), 1e-12);
}

TEST_F(CliExport, JsonCountsNanAndLeavesItOutOfTheStatistics) {
  std::string mesh = write("grid.obj", meshq_test::planarGrid(4, 3)); // 20 vertices, 6 interior
  std::string out = dir.path("indices.json");
  ASSERT_TRUE(succeeded(runCli(computeArgs(mesh, "interiorVertexIndices", out, false))));
  const Json s = Json::parse(readFile(out))["quantities"]["interiorVertexIndices"]["statistics"];
  EXPECT_EQ(s["count"], 20);
  EXPECT_EQ(s["nanCount"], 14);
  EXPECT_EQ(s["finiteCount"], 6);
  EXPECT_EQ(s["min"], 0.);
  EXPECT_EQ(s["max"], 5.);
  EXPECT_EQ(s["sum"], 15.);
}

// ---- Matrix Market

template <typename S>
void expectSameMatrix(const MatrixMarket& mm, const Eigen::SparseMatrix<S>& matrix) {
  EXPECT_EQ(mm.rows, size_t(matrix.rows()));
  EXPECT_EQ(mm.cols, size_t(matrix.cols()));
  ASSERT_EQ(mm.nnz, size_t(matrix.nonZeros()));
  size_t i = 0;
  for (Eigen::Index k = 0; k < matrix.outerSize(); k++) {
    for (typename Eigen::SparseMatrix<S>::InnerIterator it(matrix, k); it; ++it, i++) {
      const MatrixMarket::Entry& e = mm.entries[i];
      EXPECT_EQ(e.row, size_t(it.row()));
      EXPECT_EQ(e.col, size_t(it.col()));
      EXPECT_TRUE(sameBits(e.re, std::real(it.value())));
      EXPECT_TRUE(sameBits(e.im, std::imag(it.value())));
    }
  }
}

TEST_F(CliExport, MatrixMarketHoldsRealAndComplexOperatorsExactly) {
  std::string mesh = write("sphere.obj", meshq_test::icosphere(1));
  Loaded l = load(mesh, true);
  struct Case {
    const char* quantity;
    const char* field;
  };
  for (const Case& c : {Case{"cotanLaplacian", "real"}, Case{"d0", "real"}, Case{"vertexConnectionLaplacian", "complex"},
                        Case{"crouzeixRaviartConnectionLaplacian", "complex"}}) {
    std::string out = dir.path(std::string(c.quantity) + ".mtx");
    CliResult r = runCli(computeArgs(mesh, c.quantity, out, true));
    std::string q = c.quantity;
    if (q == "d0") {
      MESHQ_CLI_COMPUTE_OR_SKIP(l.geometry->requireDECOperators());
    } else if (q == "cotanLaplacian") {
      MESHQ_CLI_COMPUTE_OR_SKIP(l.geometry->requireCotanLaplacian());
    } else if (q == "vertexConnectionLaplacian") {
      MESHQ_CLI_COMPUTE_OR_SKIP(l.geometry->requireVertexConnectionLaplacian());
    } else {
      MESHQ_CLI_COMPUTE_OR_SKIP(l.geometry->requireCrouzeixRaviartConnectionLaplacian());
    }
    ASSERT_TRUE(succeeded(r)) << q;
    MatrixMarket mm = parseMatrixMarket(readFile(out));
    EXPECT_EQ(mm.field, c.field) << q;
    if (q == "d0") {
      expectSameMatrix(mm, l.geometry->d0);
      EXPECT_EQ(mm.rows, l.mesh->nEdges()); // E × V, ±1 entries
      for (const auto& e : mm.entries) EXPECT_EQ(std::fabs(e.re), 1.);
    } else if (q == "cotanLaplacian") {
      expectSameMatrix(mm, l.geometry->cotanLaplacian);
    } else if (q == "vertexConnectionLaplacian") {
      expectSameMatrix(mm, l.geometry->vertexConnectionLaplacian);
    } else {
      expectSameMatrix(mm, l.geometry->crouzeixRaviartConnectionLaplacian);
    }
  }
}

// The robust operators: buildTuftedLaplacian's matrices bit for bit, with the mollification factor
// of --mollify-factor (default 1e-5), on a non-manifold mesh.
TEST_F(CliExport, TuftedOperatorsTakeTheMollifyFactor) {
  std::string mesh = write("fan.obj", meshq_test::nonManifoldFan(5));
  Loaded l = load(mesh, false);
  for (double factor : {1e-5, 1e-2, 0.}) {
    std::vector<std::string> laplacian = computeArgs(mesh, "tuftedLaplacian", dir.path("L.mtx"), false);
    std::vector<std::string> mass = computeArgs(mesh, "tuftedLumpedMassMatrix", dir.path("M.mtx"), false);
    if (factor != 1e-5) {
      for (auto* args : {&laplacian, &mass}) args->insert(args->end(), {"--mollify-factor", std::to_string(factor)});
    }
    ASSERT_TRUE(succeeded(runCli(laplacian)));
    ASSERT_TRUE(succeeded(runCli(mass)));
    auto [L, M] = geometrycentral::surface::buildTuftedLaplacian(*l.mesh, *l.geometry, factor);
    expectSameMatrix(parseMatrixMarket(readFile(dir.path("L.mtx"))), L);
    expectSameMatrix(parseMatrixMarket(readFile(dir.path("M.mtx"))), M);
  }
  CliResult bad =
      runCli({"compute", mesh, "-q", "tuftedLaplacian", "-o", dir.path("bad.mtx"), "--mollify-factor", "-1"});
  EXPECT_NE(bad.exitCode, 0);
  EXPECT_NE(bad.err.find("--mollify-factor"), std::string::npos) << bad.err;
}

} // namespace
} // namespace meshq_cli_test
