// The meshq tool's commands, run as a subprocess: the built-in surface report (against the torus's
// exact values, with convergence rates), `info` on files, `list`, `--help`, `--version`, `--quiet`.

#include "cli_test_helpers.h"
#include "reference_dump.h"

#include "geometrycentral/surface/meshio.h"

#include <cerrno>
#include <cmath>
#include <map>
#include <pty.h>
#include <regex>

namespace meshq_cli_test {
namespace {

using namespace geometrycentral;
using namespace geometrycentral::surface;

// The report line starting with `label` (after the indentation).
std::string reportLine(const std::string& report, const std::string& label) {
  std::istringstream in(report);
  for (std::string line; std::getline(in, line);) {
    size_t start = line.find_first_not_of(' ');
    if (start != std::string::npos && line.compare(start, label.size(), label) == 0) return line;
  }
  ADD_FAILURE() << "no line '" << label << "' in:\n" << report;
  return "";
}

// Every number in a line, in order.
std::vector<double> numbersIn(const std::string& line) {
  static const std::regex number(R"([-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?)");
  std::vector<double> values;
  for (std::sregex_iterator it(line.begin(), line.end(), number), end; it != end; ++it) {
    values.push_back(std::stod(it->str()));
  }
  return values;
}

struct CurvatureRow {
  double min, median, max, exactLow, exactHigh;
};
CurvatureRow curvatureRow(const std::string& report, const std::string& label) {
  std::string line = reportLine(report, label);
  std::vector<double> v = numbersIn(line.substr(line.find(label) + label.size()));
  if (v.size() < 5) {
    ADD_FAILURE() << "curvature row without exact values: " << line;
    return {};
  }
  return {v[0], v[1], v[2], v[3], v[4]};
}

CliResult builtinReport(int resolution) {
  CliResult r = runCli({"--resolution", std::to_string(resolution), "--quiet"});
  EXPECT_TRUE(succeeded(r));
  return r;
}

TEST(CliReport, BuiltinTorusCountsTopologyAndGaussBonnet) {
  const int n = 16; // tube segments; 2n around the axis
  CliResult r = builtinReport(n);
  std::vector<double> counts = numbersIn(reportLine(r.out, "elements"));
  ASSERT_GE(counts.size(), 5u);
  const double V = 2. * n * n;
  EXPECT_EQ(counts[0], V);
  EXPECT_EQ(counts[1], 3. * V); // a triangulated torus: E = 3V, F = 2V (χ = V − E + F = 0)
  EXPECT_EQ(counts[2], 2. * V);
  EXPECT_EQ(counts[3], 6. * V); // halfedges = 2E
  EXPECT_NE(reportLine(r.out, "elements").find("all triangles"), std::string::npos);
  EXPECT_NE(reportLine(r.out, "topology").find("chi = 0, genus 1, 1 component, 0 boundary loops; manifold, oriented"),
            std::string::npos);
  // Σ K_v = 2πχ = 0 holds exactly on any closed triangle mesh (up to rounding).
  std::vector<double> gb = numbersIn(reportLine(r.out, "Gauss-Bonnet"));
  ASSERT_GE(gb.size(), 3u);
  EXPECT_NEAR(gb[0], 0., 1e-9);
  EXPECT_LT(gb.back(), 1e-9);
  // Timings: one line per step, and a total.
  EXPECT_NE(r.out.find("generate torus"), std::string::npos);
  EXPECT_NE(r.out.find("vertexGaussianCurvatures"), std::string::npos);
  EXPECT_NE(reportLine(r.out, "total").find("ms"), std::string::npos);
}

TEST(CliReport, BuiltinTorusAreaAndCurvaturesConvergeToExactValues) {
  CliResult coarse = builtinReport(16), fine = builtinReport(32);
  const double exactArea = 4. * PI * PI * 3. * 1.;
  std::vector<double> areaCoarse = numbersIn(reportLine(coarse.out, "area"));
  std::vector<double> areaFine = numbersIn(reportLine(fine.out, "area"));
  ASSERT_GE(areaFine.size(), 2u);
  EXPECT_NEAR(areaFine[areaFine.size() - 2], exactArea, 1e-6); // "[exact 4 pi^2 R r = 118.43..., relative error e]"
  // The inscribed mesh's area error is O(h²): halving h divides it by ≈ 4 (observed 3.98).
  double errorCoarse = exactArea - areaCoarse[0], errorFine = exactArea - areaFine[0];
  EXPECT_GT(errorFine, 0.);
  EXPECT_NEAR(std::log2(errorCoarse / errorFine), 2., 0.1);
  EXPECT_LT(errorFine / exactArea, 3e-3);

  // Extreme pointwise curvatures approach the exact ranges at rate 2 (observed: K min error
  // 6.1e-3 → 1.6e-3, H max 2.8e-3 → 6.6e-4, κ_min min 5.5e-3 → 1.4e-3).
  struct Row {
    const char* label;
    double CurvatureRow::*measured;
    double CurvatureRow::*exact;
  };
  const Row rows[] = {{"Gaussian K", &CurvatureRow::min, &CurvatureRow::exactLow},
                      {"mean H", &CurvatureRow::max, &CurvatureRow::exactHigh},
                      {"min principal", &CurvatureRow::min, &CurvatureRow::exactLow}};
  for (const Row& row : rows) {
    CurvatureRow c = curvatureRow(coarse.out, row.label), f = curvatureRow(fine.out, row.label);
    double ec = std::fabs(c.*row.measured - c.*row.exact), ef = std::fabs(f.*row.measured - f.*row.exact);
    EXPECT_LT(ef, 2e-3) << row.label;
    EXPECT_NEAR(std::log2(ec / ef), 2., 0.3) << row.label;
  }
  // Exact ranges printed for R = 3, r = 1: K ∈ [−1/2, 1/4], H ∈ [1/4, 5/8], κ_min ∈ [−1/2, 1/4], κ_max = 1.
  CurvatureRow k = curvatureRow(fine.out, "Gaussian K"), h = curvatureRow(fine.out, "mean H");
  CurvatureRow kmin = curvatureRow(fine.out, "min principal"), kmax = curvatureRow(fine.out, "max principal");
  EXPECT_EQ(k.exactLow, -0.5);
  EXPECT_EQ(k.exactHigh, 0.25);
  EXPECT_EQ(h.exactLow, 0.25);
  EXPECT_EQ(h.exactHigh, 0.625);
  EXPECT_EQ(kmin.exactLow, -0.5);
  EXPECT_EQ(kmin.exactHigh, 0.25);
  EXPECT_EQ(kmax.exactLow, 1.);
  EXPECT_EQ(kmax.exactHigh, 1.);
  EXPECT_NEAR(kmax.median, 1., 5e-3);
  EXPECT_LE(kmin.max, kmax.min); // κ_min ≤ κ_max everywhere on a torus (here by a wide margin)
}

TEST(CliReport, NoArgumentsRunsTheBuiltinReport) {
  CliResult r = runCli({});
  ASSERT_TRUE(succeeded(r));
  EXPECT_NE(r.out.find("surface report"), std::string::npos);
  EXPECT_NE(r.out.find("built-in torus R = 3, r = 1, 128 x 64 grid"), std::string::npos);
}

// ---- info on files.

class CliInfo : public ::testing::Test {
protected:
  TempDir dir;
};

TEST_F(CliInfo, IcosphereCountsAreaAndGaussBonnetMatchTheLibrary) {
  std::string path = dir.path("icosphere.obj");
  writeObj(path, meshq_test::icosphere(2));
  for (bool manifold : {false, true}) {
    std::vector<std::string> args = {"info", path};
    if (manifold) args.push_back("--manifold");
    CliResult r = runCli(args);
    ASSERT_TRUE(succeeded(r));
    // 10·4² + 2 vertices, 30·4² edges, 20·4² faces.
    std::vector<double> counts = numbersIn(reportLine(r.out, "elements"));
    EXPECT_EQ(counts[0], 162.);
    EXPECT_EQ(counts[1], 480.);
    EXPECT_EQ(counts[2], 320.);
    EXPECT_NE(reportLine(r.out, "surface").find(manifold ? "ManifoldSurfaceMesh" : "general SurfaceMesh"),
              std::string::npos);
    EXPECT_NE(reportLine(r.out, "topology").find("chi = 2, genus 0, 1 component, 0 boundary loops"),
              std::string::npos);
    std::vector<double> gb = numbersIn(reportLine(r.out, "Gauss-Bonnet"));
    EXPECT_NEAR(gb[0], 4. * PI, 1e-9); // Σ K_v = 2πχ = 4π exactly on a closed genus-0 mesh
    EXPECT_EQ(r.out.find("[exact"), std::string::npos); // no exact values for a file

    std::unique_ptr<SurfaceMesh> mesh;
    std::unique_ptr<VertexPositionGeometry> geometry;
    std::tie(mesh, geometry) = readSurfaceMesh(path);
    double area = 0.;
    MESHQ_CLI_COMPUTE_OR_SKIP(geometry->requireFaceAreas());
    for (Face f : mesh->faces()) area += geometry->faceAreas[f];
    EXPECT_NEAR(numbersIn(reportLine(r.out, "area"))[0], area, 1e-9 * area); // printed to 10 digits
  }
}

// --format reads a file whatever its name, and "-" reads standard input (which needs --format):
// the same mesh as from the named file, so the same report and the same exported values.
TEST_F(CliInfo, FormatOptionAndStandardInputReadTheSameMesh) {
  std::string obj = dir.path("icosphere.obj"), unnamed = dir.path("icosphere.mesh"), ply = dir.path("icosphere.ply");
  TestMesh sphere = meshq_test::icosphere(2);
  writeObj(obj, sphere);
  writeObj(unnamed, sphere);
  {
    auto [mesh, geometry] = readSurfaceMesh(obj);
    writeSurfaceMesh(*mesh, *geometry, ply); // binary PLY, so standard input is read as bytes
  }
  CliResult reference = runCli({"info", obj, "--quiet"});
  ASSERT_TRUE(succeeded(reference));
  std::string counts = reportLine(reference.out, "elements"), area = reportLine(reference.out, "area");
  const std::vector<std::pair<std::vector<std::string>, std::string>> runs = {
      {{"info", unnamed, "--format", "obj", "--quiet"}, "/dev/null"},
      {{"info", "-", "--format", "obj", "--quiet"}, obj},
      {{"info", "-", "--format", "ply", "--manifold", "--quiet"}, ply},
  };
  for (const auto& run : runs) {
    CliResult r = runCli(run.first, CliLaunch{run.second, {}});
    ASSERT_TRUE(succeeded(r)) << run.first[1];
    EXPECT_EQ(reportLine(r.out, "elements"), counts);
    EXPECT_EQ(reportLine(r.out, "area"), area);
  }
  CliResult fromStdin = runCli({"info", "-", "--format", "obj"}, CliLaunch{obj, {}});
  EXPECT_NE(reportLine(fromStdin.out, "surface").find("<stdin>"), std::string::npos);

  std::string a = dir.path("a.csv"), b = dir.path("b.csv");
  ASSERT_TRUE(succeeded(runCli({"compute", obj, "-q", "vertexNormals,vertexDualAreas", "-o", a, "--quiet"})));
  ASSERT_TRUE(succeeded(runCli({"compute", "-", "--format", "ply", "-q", "vertexNormals,vertexDualAreas", "-o", b,
                                "--quiet"},
                               CliLaunch{ply, {}})));
  EXPECT_EQ(readFile(a), readFile(b));

  // Without --format, standard input is refused with the option to use; a reader error names <stdin>.
  CliResult r = runCli({"info", "-"}, CliLaunch{obj, {}});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("standard input (-) needs --format obj|ply|off|stl"), std::string::npos) << r.err;
  r = runCli({"info", "-", "--format", "ply"}, CliLaunch{obj, {}});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("<stdin>"), std::string::npos) << r.err;
}

TEST_F(CliInfo, BoundaryLoopsAndGaussBonnetWithGeodesicCurvature) {
  std::string path = dir.path("annulus.obj");
  writeObj(path, meshq_test::annulus(0.5, 1., 24, 4));
  for (bool manifold : {false, true}) {
    std::vector<std::string> args = {"info", path, "--quiet"};
    if (manifold) args.push_back("--manifold");
    CliResult r = runCli(args);
    ASSERT_TRUE(succeeded(r));
    // An annulus: genus 0 (the reference says −1; docs/CONVENTIONS.md), two boundary loops on either reader.
    EXPECT_NE(reportLine(r.out, "topology").find("genus 0, 1 component, 2 boundary loops; manifold, oriented"),
              std::string::npos)
        << r.out;
    // Σ_interior K_v + Σ_boundary (π − Θ_v) = 2π(V − E + F) = 0 for an annulus, exactly.
    std::string gbLine = reportLine(r.out, "Gauss-Bonnet");
    EXPECT_NE(gbLine.find("sum_boundary (pi - angle sum)"), std::string::npos);
    std::vector<double> gb = numbersIn(gbLine.substr(gbLine.find('=')));
    EXPECT_NEAR(gb[0], 0., 1e-9);
    EXPECT_LT(gb.back(), 1e-9);
  }
}

TEST_F(CliInfo, PolygonAndNonManifoldMeshesAreReportedWithoutFailing) {
  std::string cube = dir.path("cube.obj"), fan = dir.path("fan.obj");
  writeObj(cube, meshq_test::cubeQuads());
  writeObj(fan, meshq_test::nonManifoldFan(3));
  CliResult r = runCli({"info", cube});
  ASSERT_TRUE(succeeded(r));
  EXPECT_NE(reportLine(r.out, "elements").find("8 vertices, 12 edges, 6 faces (all of degree 4)"), std::string::npos);
  std::string single = dir.path("one.obj");
  writeObj(single, meshq_test::singleTriangle());
  CliResult one = runCli({"info", single});
  ASSERT_TRUE(succeeded(one));
  EXPECT_NE(reportLine(one.out, "elements").find("3 vertices, 3 edges, 1 face ("), std::string::npos) << one.out;
  EXPECT_NEAR(numbersIn(reportLine(r.out, "area"))[0], 6., 1e-9); // the unit cube
  // Planar quads: each vertex has angle sum 3π/2, K_v = π/2, Σ = 4π exactly.
  EXPECT_NEAR(numbersIn(reportLine(r.out, "Gauss-Bonnet"))[0], 4. * PI, 1e-9);

  r = runCli({"info", fan});
  ASSERT_TRUE(succeeded(r));
  EXPECT_NE(reportLine(r.out, "topology").find("non-manifold"), std::string::npos);
  EXPECT_NE(r.out.find("not expected to hold on a non-manifold mesh"), std::string::npos);
}

// Numbers that are not what their name promises carry a word of why: the genus of a non-manifold
// mesh, the Gauss-Bonnet sum with zero-area faces. The timings cover every step of the report.
TEST_F(CliInfo, CaveatsWhereANumberIsNotWhatItsNameSays) {
  std::string fan = dir.path("fan.obj"), tet = dir.path("tet.obj"), squashed = dir.path("squashed.obj");
  writeObj(fan, meshq_test::nonManifoldFan(5));
  writeObj(tet, meshq_test::tetrahedron());
  // A closed tetrahedron whose vertex 3 sits on vertex 2: the two faces with both are of zero area.
  TestMesh coincident;
  coincident.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 1, 0}};
  coincident.polygons = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {2, 0, 3}};
  writeObj(squashed, coincident);

  CliResult r = runCli({"info", fan});
  ASSERT_TRUE(succeeded(r));
  EXPECT_NE(r.out.find("a non-manifold mesh is not a surface, so it has no genus"), std::string::npos) << r.out;
  r = runCli({"info", tet});
  ASSERT_TRUE(succeeded(r));
  EXPECT_EQ(r.out.find("no genus"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("zero area"), std::string::npos) << r.out;
  for (const char* step : {"read mesh", "topology", "faceAreas", "vertexGaussianCurvatures",
                           "statistics of vertexGaussianCurvatures", "statistics of vertexMaxPrincipalCurvatures"}) {
    EXPECT_NE(r.out.find("    " + std::string(step) + " "), std::string::npos) << step << " missing from\n" << r.out;
  }
  r = runCli({"info", squashed});
  ASSERT_TRUE(succeeded(r));
  EXPECT_NE(r.out.find("2 faces of zero area: their corner angles are undefined"), std::string::npos) << r.out;
}

TEST_F(CliInfo, RealMeshesMatchTheirReferenceCounts) {
  MESHQ_REQUIRE_SHARED_MESHES();
  for (const char* name : {"spot.obj", "platonic_shelf.obj", "bob_small.ply"}) {
    CliResult r = runCli({"info", meshq_test::sharedMeshPath(name), "--quiet"});
    ASSERT_TRUE(succeeded(r)) << name;
    meshq_test::ReferenceDump dump =
        meshq_test::loadReferenceDump(meshq_test::referenceDumpPath(name, "general", "summary"));
    std::vector<double> counts = numbersIn(reportLine(r.out, "elements"));
    EXPECT_EQ(counts[0], double(dump.count("nVertices"))) << name;
    EXPECT_EQ(counts[1], double(dump.count("nEdges"))) << name;
    EXPECT_EQ(counts[2], double(dump.count("nFaces"))) << name;
    std::vector<double> topology = numbersIn(reportLine(r.out, "topology"));
    EXPECT_EQ(topology[2], double(dump.count("nConnectedComponents"))) << name;
  }
}

// ---- list, help, version, quiet.

// Every quantity of docs/QUANTITIES.md with its element and value type, written out independently of the
// tool's registry.
const std::map<std::string, std::pair<std::string, std::string>>& specQuantities() {
  static const std::map<std::string, std::pair<std::string, std::string>> table = {
      {"vertexIndices", {"vertex", "index"}},
      {"tuftedLaplacian", {"matrix", "real sparse"}},
      {"tuftedLumpedMassMatrix", {"matrix", "real sparse"}},
      {"interiorVertexIndices", {"vertex", "index"}},
      {"halfedgeIndices", {"halfedge", "index"}},
      {"cornerIndices", {"corner", "index"}},
      {"edgeIndices", {"edge", "index"}},
      {"faceIndices", {"face", "index"}},
      {"boundaryLoopIndices", {"boundaryLoop", "index"}},
      {"edgeLengths", {"edge", "double"}},
      {"faceAreas", {"face", "double"}},
      {"vertexDualAreas", {"vertex", "double"}},
      {"cornerAngles", {"corner", "double"}},
      {"vertexAngleSums", {"vertex", "double"}},
      {"cornerScaledAngles", {"corner", "double"}},
      {"halfedgeCotanWeights", {"halfedge", "double"}},
      {"edgeCotanWeights", {"edge", "double"}},
      {"shapeLengthScale", {"scalar", "double"}},
      {"meshLengthScale", {"scalar", "double"}},
      {"vertexGaussianCurvatures", {"vertex", "double"}},
      {"faceGaussianCurvatures", {"face", "double"}},
      {"vertexMeanCurvatures", {"vertex", "double"}},
      {"vertexMinPrincipalCurvatures", {"vertex", "double"}},
      {"vertexMaxPrincipalCurvatures", {"vertex", "double"}},
      {"halfedgeVectorsInFace", {"halfedge", "Vector2"}},
      {"transportVectorsAcrossHalfedge", {"halfedge", "Vector2"}},
      {"halfedgeVectorsInVertex", {"halfedge", "Vector2"}},
      {"transportVectorsAlongHalfedge", {"halfedge", "Vector2"}},
      {"cotanLaplacian", {"matrix", "real sparse"}},
      {"vertexLumpedMassMatrix", {"matrix", "real sparse"}},
      {"vertexGalerkinMassMatrix", {"matrix", "real sparse"}},
      {"vertexConnectionLaplacian", {"matrix", "complex sparse"}},
      {"faceGalerkinMassMatrix", {"matrix", "real sparse"}},
      {"faceConnectionLaplacian", {"matrix", "complex sparse"}},
      {"crouzeixRaviartLaplacian", {"matrix", "real sparse"}},
      {"crouzeixRaviartMassMatrix", {"matrix", "real sparse"}},
      {"crouzeixRaviartConnectionLaplacian", {"matrix", "complex sparse"}},
      {"hodge0", {"matrix", "real sparse"}},
      {"hodge0Inverse", {"matrix", "real sparse"}},
      {"hodge1", {"matrix", "real sparse"}},
      {"hodge1Inverse", {"matrix", "real sparse"}},
      {"hodge2", {"matrix", "real sparse"}},
      {"hodge2Inverse", {"matrix", "real sparse"}},
      {"d0", {"matrix", "real sparse"}},
      {"d1", {"matrix", "real sparse"}},
      {"edgeDihedralAngles", {"edge", "double"}},
      {"vertexPrincipalCurvatureDirections", {"vertex", "Vector2"}},
      {"facePrincipalCurvatureDirections", {"face", "Vector2"}},
      {"vertexPositions", {"vertex", "Vector3"}},
      {"faceNormals", {"face", "Vector3"}},
      {"vertexNormals", {"vertex", "Vector3"}},
      {"faceTangentBasis", {"face", "tangent basis"}},
      {"vertexTangentBasis", {"vertex", "tangent basis"}},
      {"vertexDualMeanCurvatureNormals", {"vertex", "Vector3"}},
      {"simplePolygonLaplacian", {"matrix", "real sparse"}},
      {"simplePolygonVertexGalerkinMassMatrix", {"matrix", "real sparse"}},
      {"simplePolygonVertexLumpedMassMatrix", {"matrix", "real sparse"}},
      {"polygonLaplacian", {"matrix", "real sparse"}},
      {"polygonGradientMatrix", {"matrix", "real sparse"}},
      {"polygonDivergenceMatrix", {"matrix", "real sparse"}},
      {"polygonVertexLumpedMassMatrix", {"matrix", "real sparse"}},
      {"polygonVertexConnectionLaplacian", {"matrix", "complex sparse"}},
      {"polygonD0", {"matrix", "real sparse"}},
      {"polygonD1", {"matrix", "real sparse"}},
      {"polygonHodge0", {"matrix", "real sparse"}},
      {"polygonHodge0Inverse", {"matrix", "real sparse"}},
      {"polygonHodge1", {"matrix", "real sparse"}},
      {"polygonHodge2", {"matrix", "real sparse"}},
      {"polygonHodge2Inverse", {"matrix", "real sparse"}},
  };
  return table;
}

TEST(CliList, ListsEverySpecQuantityWithElementTypeAndDefinition) {
  CliResult r = runCli({"list"});
  ASSERT_TRUE(succeeded(r));
  std::map<std::string, std::string> lines; // name → its line
  std::istringstream in(r.out);
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::string first;
    words >> first;
    if (specQuantities().count(first)) {
      EXPECT_EQ(lines.count(first), 0u) << first << " listed twice";
      lines[first] = line;
    }
  }
  for (const auto& q : specQuantities()) {
    ASSERT_EQ(lines.count(q.first), 1u) << q.first << " missing from meshq list";
    const std::string& line = lines[q.first];
    std::string rest = line.substr(line.find(q.first) + q.first.size());
    std::string element = q.second.first, type = q.second.second;
    EXPECT_NE(rest.find(" " + element + " "), std::string::npos) << line;
    EXPECT_NE(rest.find(" " + type + " "), std::string::npos) << line;
    size_t definitionStart = rest.find(type) + type.size();
    EXPECT_GT(rest.find_first_not_of(' ', definitionStart), definitionStart) << "no definition: " << line;
  }
  EXPECT_NE(r.out.find(std::to_string(specQuantities().size()) + " quantities"), std::string::npos);
  for (const char* extension : {".ply", ".csv", ".npy", ".json", ".mtx"}) {
    EXPECT_NE(r.out.find(extension), std::string::npos) << extension;
  }
}

TEST(CliHelp, VersionAndHelpForEveryCommand) {
  CliResult version = runCli({"--version"});
  ASSERT_TRUE(succeeded(version));
  EXPECT_EQ(version.out, "meshq 0.1.0\n");

  CliResult help = runCli({"--help"});
  ASSERT_TRUE(succeeded(help));
  for (const char* command : {"info", "list", "compute", "render", "--quiet", "--version"}) {
    EXPECT_NE(help.out.find(command), std::string::npos) << command;
  }
  const std::map<std::string, std::vector<std::string>> options = {
      {"info", {"mesh", "--manifold"}},
      {"list", {}},
      {"compute", {"--quantity", "--output", "--manifold", "--ascii", ".mtx"}},
      {"render", {"--quantity", "--output", "--size", "--view", "--up", "--edges"}}};
  for (const auto& command : options) {
    CliResult r = runCli({command.first, "--help"});
    ASSERT_TRUE(succeeded(r)) << command.first;
    EXPECT_NE(r.out.find("Usage: meshq " + command.first), std::string::npos) << r.out;
    for (const std::string& option : command.second) EXPECT_NE(r.out.find(option), std::string::npos) << option;
  }
}

TEST(CliHelp, QuietSilencesStatusLinesButNotResults) {
  TempDir dir;
  std::string mesh = dir.path("tet.obj"), out = dir.path("areas.csv");
  writeObj(mesh, meshq_test::tetrahedron());
  CliResult loud = runCli({"compute", mesh, "-q", "vertexPositions", "-o", out});
  ASSERT_TRUE(succeeded(loud));
  EXPECT_NE(loud.out.find("wrote " + out + ": vertexPositions"), std::string::npos);
  for (std::vector<std::string> args : {std::vector<std::string>{"--quiet", "compute", mesh, "-q", "vertexPositions",
                                                                 "-o", out},
                                        std::vector<std::string>{"compute", mesh, "-q", "vertexPositions", "-o", out,
                                                                 "--quiet"}}) {
    CliResult quiet = runCli(args);
    ASSERT_TRUE(succeeded(quiet));
    EXPECT_EQ(quiet.out, "");
    EXPECT_TRUE(fs::exists(out));
  }
  // The report is the result of `info`, so it is printed even when quiet.
  CliResult info = runCli({"info", mesh, "--quiet"});
  ASSERT_TRUE(succeeded(info));
  EXPECT_NE(info.out.find("surface report"), std::string::npos);
}

// Runs `meshq --resolution 16` with stderr on a pseudo-terminal and MESHQ_PROGRESS_DELAY set;
// returns what the terminal received.
std::string builtinReportOnTerminal(const std::string& progressDelay) {
  int master = -1, slave = -1;
  if (openpty(&master, &slave, nullptr, nullptr, nullptr) != 0) throw std::runtime_error("openpty failed");
  TempDir dir;
  std::string report = dir.path("report.txt");
  std::string program = MESHQ_CLI_PATH, resolutionFlag = "--resolution", resolution = "16";
  std::vector<char*> argv{program.data(), resolutionFlag.data(), resolution.data(), nullptr};
  std::vector<std::string> environment = {"MESHQ_PROGRESS_DELAY=" + progressDelay};
  for (char** e = environ; *e; e++) {
    if (std::string(*e).rfind("MESHQ_PROGRESS_DELAY=", 0) != 0) environment.push_back(*e);
  }
  std::vector<char*> envp;
  for (std::string& e : environment) envp.push_back(e.data());
  envp.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, report.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, slave, STDERR_FILENO);
  posix_spawn_file_actions_addclose(&actions, master);
  posix_spawn_file_actions_addclose(&actions, slave);
  pid_t pid;
  int spawned = posix_spawn(&pid, program.c_str(), &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  close(slave);
  if (spawned != 0) throw std::runtime_error("cannot run " + program);
  std::string terminal;
  char buffer[256];
  for (;;) {
    ssize_t n = read(master, buffer, sizeof buffer);
    if (n > 0) {
      terminal.append(buffer, size_t(n));
    } else if (!(n < 0 && errno == EINTR)) {
      break; // EIO once the child has closed the terminal
    }
  }
  close(master);
  int status = 0;
  waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  EXPECT_NE(readFile(report).find("surface report"), std::string::npos);
  return terminal;
}

// Progress lines appear only on a terminal, for steps running longer than the delay (1 s by
// default; MESHQ_PROGRESS_DELAY=0 shows every step), each finished with "done in <t> s".
TEST(CliHelp, ProgressLinesOnlyOnATerminalForStepsLongerThanTheDelay) {
  std::string every = builtinReportOnTerminal("0");
  for (const char* step : {"generate torus", "faceAreas", "vertexGaussianCurvatures", "vertexMeanCurvatures"}) {
    EXPECT_NE(every.find("meshq: " + std::string(step) + " ... done in"), std::string::npos) << step << ": " << every;
  }
  EXPECT_EQ(builtinReportOnTerminal("100"), ""); // no step of this small report takes 100 s
  // Not a terminal: nothing on stderr, whatever the delay.
  setenv("MESHQ_PROGRESS_DELAY", "0", 1);
  CliResult r = runCli({"--resolution", "16"});
  unsetenv("MESHQ_PROGRESS_DELAY");
  EXPECT_TRUE(succeeded(r));
}

} // namespace
} // namespace meshq_cli_test
