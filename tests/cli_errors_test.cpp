// Bad input to the meshq tool: each case must give one short line on stderr naming the file or
// quantity and the problem, a non-zero exit status (2 for a wrong command line, 1 for a failure),
// no crash and no stack trace, and no output file — not even a temporary one — left behind. An
// existing output file is left untouched by a failed run.

#include "cli_test_helpers.h"

namespace meshq_cli_test {
namespace {

class CliErrors : public ::testing::Test {
protected:
  void SetUp() override {
    writeObj(dir.path("quads.obj"), meshq_test::cubeQuads());
    writeObj(dir.path("tet.obj"), meshq_test::tetrahedron());
    writeObj(dir.path("fan.obj"), meshq_test::nonManifoldFan(3));
    writeObj(dir.path("moebius.obj"), meshq_test::mobiusStrip(12, 2));
    std::ofstream(dir.path("malformed.obj")) << "v 0 0 0\nv 1 0 0\nv 0 oops 0\nf 1 2 3\n";
    std::ofstream(dir.path("truncated.ply")) << "ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\n"
                                                "property double y\nproperty double z\nelement face 1\n"
                                                "property list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n";
  }

  // Runs the tool and checks the common error contract; returns the single stderr line.
  std::string expectFailure(const std::vector<std::string>& args, int status, const std::string& output = "") {
    std::vector<std::string> before = dir.entries();
    CliResult r = runCli(args);
    EXPECT_EQ(r.exitCode, status) << "stderr: " << r.err;
    std::vector<std::string> lines = r.errLines();
    EXPECT_EQ(lines.size(), 1u) << "stderr: " << r.err;
    if (lines.empty()) return "";
    EXPECT_EQ(lines[0].rfind("meshq: error: ", 0), 0u) << lines[0];
    EXPECT_LT(lines[0].size(), 400u) << lines[0];
    EXPECT_EQ(lines[0].find("terminate called"), std::string::npos);
    EXPECT_EQ(r.out, "");
    if (!output.empty()) EXPECT_FALSE(fs::exists(dir.path(output))) << output << " was left behind";
    EXPECT_EQ(dir.entries().size(), before.size()) << "a file was left in the directory";
    return lines[0];
  }

  std::string path(const std::string& name) const { return dir.path(name); }
  TempDir dir;
};

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST_F(CliErrors, MissingAndMalformedFilesNameTheFile) {
  std::string line = expectFailure({"compute", path("absent.obj"), "-q", "faceAreas", "-o", path("a.csv")}, 1, "a.csv");
  EXPECT_TRUE(contains(line, "absent.obj")) << line;
  EXPECT_TRUE(contains(line, "not found") || contains(line, "No such file")) << line;

  line = expectFailure({"info", path("malformed.obj")}, 1);
  EXPECT_TRUE(contains(line, "malformed.obj, line 3")) << line;

  line = expectFailure({"render", path("truncated.ply"), "-q", "faceAreas", "-o", path("a.png")}, 1, "a.png");
  EXPECT_TRUE(contains(line, "truncated.ply")) << line;

  std::ofstream(path("mesh.xyz")) << "nothing";
  line = expectFailure({"info", path("mesh.xyz")}, 2);
  EXPECT_TRUE(contains(line, "mesh.xyz")) << line;
  EXPECT_TRUE(contains(line, "--format obj|ply|off|stl")) << line; // the option the message suggests exists
  std::ofstream(path("noextension")) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  line = expectFailure({"info", path("noextension")}, 2);
  EXPECT_TRUE(contains(line, "noextension: cannot tell the mesh type from the file name (no extension)")) << line;
  line = expectFailure({"info", path("noextension"), "--format", "xyz"}, 2);
  EXPECT_TRUE(contains(line, "--format")) << line;
}

TEST_F(CliErrors, UnknownQuantitySuggestsTheClosestName) {
  std::string line = expectFailure({"compute", path("tet.obj"), "-q", "faceArea", "-o", path("a.csv")}, 2, "a.csv");
  EXPECT_TRUE(contains(line, "unknown quantity 'faceArea'")) << line;
  EXPECT_TRUE(contains(line, "did you mean faceAreas?")) << line;
  line = expectFailure({"render", path("tet.obj"), "-q", "curvature", "-o", path("a.png")}, 2, "a.png");
  EXPECT_TRUE(contains(line, "unknown quantity 'curvature'")) << line;
  EXPECT_TRUE(contains(line, "meshq list")) << line;
}

TEST_F(CliErrors, TriangleOnlyQuantityOnQuadsShowsTheLibraryMessage) {
  for (const char* quantity : {"cotanLaplacian", "halfedgeCotanWeights", "faceGaussianCurvatures"}) {
    std::string out = std::string(quantity) == "cotanLaplacian" ? "L.mtx" : "q.csv";
    std::string line = expectFailure({"compute", path("quads.obj"), "-q", quantity, "-o", path(out)}, 1, out);
    EXPECT_TRUE(contains(line, "quads.obj: cannot compute " + std::string(quantity) + ": ")) << line;
    EXPECT_TRUE(contains(line, "triangular")) << line;
    EXPECT_FALSE(contains(line, "not implemented")) << "library stub: " << line;
  }
}

TEST_F(CliErrors, ManifoldReaderOnBadInputAndFailingDependencies) {
  // Non-manifold and non-orientable inputs are refused by the manifold reader.
  std::string line = expectFailure({"info", path("fan.obj"), "--manifold"}, 1);
  EXPECT_TRUE(contains(line, "fan.obj")) << line;
  line = expectFailure({"compute", path("moebius.obj"), "--manifold", "-q", "faceAreas", "-o", path("a.csv")}, 1,
                       "a.csv");
  EXPECT_TRUE(contains(line, "moebius.obj")) << line;
  EXPECT_TRUE(contains(line, "orient")) << line;
  // A triangle-only quantity (through its dependency halfedgeVectorsInFace) on a manifold quad mesh.
  line = expectFailure({"compute", path("quads.obj"), "--manifold", "-q", "transportVectorsAcrossHalfedge", "-o",
                        path("t.csv")},
                       1, "t.csv");
  EXPECT_TRUE(contains(line, "quads.obj: cannot compute transportVectorsAcrossHalfedge: ")) << line;
  EXPECT_TRUE(contains(line, "triangular")) << line;
}

TEST_F(CliErrors, UnwritableOutputs) {
  std::string line =
      expectFailure({"compute", path("tet.obj"), "-q", "vertexPositions", "-o", path("no/such/dir/a.csv")}, 1);
  EXPECT_TRUE(contains(line, "no/such/dir/a.csv: cannot write")) << line;
  fs::create_directory(path("adir"));
  line = expectFailure({"compute", path("tet.obj"), "-q", "vertexPositions", "-o", path("adir")}, 1);
  EXPECT_TRUE(contains(line, "cannot write (it is a directory)")) << line;
  line = expectFailure({"render", path("tet.obj"), "-q", "vertexIndices", "-o", path("no/dir/a.png")}, 1);
  EXPECT_TRUE(contains(line, "cannot write")) << line;
}

TEST_F(CliErrors, OutputTypeMustHoldTheQuantities) {
  struct Case {
    std::string quantities, output, expected;
  };
  const Case cases[] = {
      {"faceAreas", "a.xyz", "unsupported output type '.xyz'"},
      {"faceAreas", "noextension", "unsupported output type (no extension)"},
      {"faceAreas,vertexDualAreas", "a.csv", "faceAreas is a per-face quantity and vertexDualAreas is a per-vertex"},
      {"cotanLaplacian", "a.csv", "cotanLaplacian is a real sparse matrix"},
      {"d0", "a.npy", "d0 is a real sparse matrix"},
      {"vertexConnectionLaplacian", "a.ply", "vertexConnectionLaplacian is a complex sparse matrix"},
      {"edgeLengths", "a.ply", "edgeLengths is a per-edge quantity; a .ply file holds per-vertex and per-face"},
      {"faceAreas", "a.mtx", "faceAreas is a per-face quantity, not a sparse matrix"},
      {"cotanLaplacian,hodge0", "a.mtx", "a .mtx file holds one quantity, got 2"},
      {"faceAreas,faceNormals", "a.npy", "a .npy file holds one quantity, got 2"},
  };
  for (const Case& c : cases) {
    // Checked before the mesh is read: even a missing mesh file gives the usage error.
    std::string line =
        expectFailure({"compute", path("absent.obj"), "-q", c.quantities, "-o", path(c.output)}, 2, c.output);
    EXPECT_TRUE(contains(line, c.expected)) << line;
  }
}

TEST_F(CliErrors, RenderNeedsAScalarOnMeshElementsAndAPngName) {
  std::string line = expectFailure({"render", path("tet.obj"), "-q", "vertexNormals", "-o", path("a.png")}, 2, "a.png");
  EXPECT_TRUE(contains(line, "vertexNormals is a per-vertex Vector3 quantity")) << line;
  line = expectFailure({"render", path("tet.obj"), "-q", "cotanLaplacian", "-o", path("a.png")}, 2, "a.png");
  EXPECT_TRUE(contains(line, "cotanLaplacian is a real sparse matrix")) << line;
  line = expectFailure({"render", path("tet.obj"), "-q", "boundaryLoopIndices", "-o", path("a.png")}, 2, "a.png");
  EXPECT_TRUE(contains(line, "per-boundaryLoop")) << line;
  line = expectFailure({"render", path("tet.obj"), "-q", "edgeLengths", "--per-area", "-o", path("a.png")}, 2, "a.png");
  EXPECT_TRUE(contains(line, "--per-area")) << line;
  line = expectFailure({"render", path("tet.obj"), "-q", "faceAreas", "-o", path("a.jpg")}, 2, "a.jpg");
  EXPECT_TRUE(contains(line, "a.jpg")) << line;
  for (const char* size : {"10x10", "800", "axb", "800x600x3", "5000x100", "-800x600"}) {
    line = expectFailure({"render", path("tet.obj"), "-q", "faceAreas", "-o", path("a.png"), "--size", size}, 2,
                         "a.png");
    EXPECT_TRUE(contains(line, "--size")) << line;
  }
  line = expectFailure({"render", path("tet.obj"), "-q", "faceAreas", "-o", path("a.png"), "--up", "w"}, 2, "a.png");
  EXPECT_TRUE(contains(line, "--up")) << line;
}

TEST_F(CliErrors, CommandLineMistakes) {
  // An unknown command is named as such, with the commands there are (and a near miss suggested).
  std::string line = expectFailure({"bogus"}, 2);
  EXPECT_TRUE(contains(line, "unknown command 'bogus'; the commands are info, list, compute, render")) << line;
  EXPECT_FALSE(contains(line, "not expected")) << line;
  line = expectFailure({"--quiet", "comptue", path("tet.obj")}, 2);
  EXPECT_TRUE(contains(line, "unknown command 'comptue' (did you mean compute?)")) << line;
  line = expectFailure({path("tet.obj")}, 2);
  EXPECT_TRUE(contains(line, "meshq info " + path("tet.obj"))) << line;
  line = expectFailure({"info"}, 2);
  EXPECT_TRUE(contains(line, "mesh is required")) << line;
  EXPECT_TRUE(contains(line, "meshq info --help")) << line;
  line = expectFailure({"compute", path("tet.obj"), "-o", path("a.csv")}, 2, "a.csv");
  EXPECT_TRUE(contains(line, "--quantity is required")) << line;
  line = expectFailure({"compute", path("tet.obj"), "-q", "faceAreas"}, 2);
  EXPECT_TRUE(contains(line, "--output is required")) << line;
  line = expectFailure({"info", path("tet.obj"), "--no-such-option"}, 2);
  EXPECT_TRUE(contains(line, "--no-such-option")) << line;
  line = expectFailure({"--resolution", "1"}, 2);
  EXPECT_TRUE(contains(line, "--resolution")) << line;
}

CliLaunch withDelay(const std::string& delay) { return CliLaunch{"/dev/null", {"MESHQ_PROGRESS_DELAY=" + delay}}; }

// Options that would be silently ignored, or would draw nothing, are refused before any work.
TEST_F(CliErrors, IgnoredOrMeaninglessOptionsAreRefused) {
  for (const char* view : {"nan,0", "inf,0", "0,-inf", "0,nan", "10,95"}) {
    std::string line =
        expectFailure({"render", path("tet.obj"), "-q", "faceAreas", "-o", path("a.png"), "--view", view}, 2, "a.png");
    EXPECT_TRUE(contains(line, "--view")) << view << ": " << line;
  }
  std::string line = expectFailure({"compute", path("tet.obj"), "-q", "faceAreas", "-o", path("a.csv"), "--ascii"}, 2,
                                   "a.csv");
  EXPECT_TRUE(contains(line, "--ascii")) << line;
  EXPECT_TRUE(contains(line, ".csv")) << line;
  line = expectFailure({"info", path("tet.obj"), "--resolution", "8"}, 2);
  EXPECT_TRUE(contains(line, "--resolution")) << line;
  for (const char* delay : {"soon", "-1", "2s", "nan"}) {
    std::vector<std::string> before = dir.entries();
    CliResult r = runCli({"info", path("tet.obj")}, withDelay(delay));
    EXPECT_EQ(r.exitCode, 2) << delay;
    EXPECT_TRUE(contains(r.err, "MESHQ_PROGRESS_DELAY='" + std::string(delay) + "'")) << r.err;
    EXPECT_EQ(r.out, "");
  }
  // Accepted: a number, with blanks around it; an empty value means the default.
  for (const char* delay : {"0.5", " 2 ", ""}) {
    EXPECT_TRUE(succeeded(runCli({"info", path("tet.obj")}, withDelay(delay))))
        << "'" << delay << "'";
  }
  // --ascii with .ply still works.
  EXPECT_TRUE(
      succeeded(runCli({"compute", path("tet.obj"), "-q", "faceAreas", "-o", path("a.ply"), "--ascii", "--quiet"})));
}

// A file with vertices but no faces reads as an empty mesh (the library readers keep that); the
// tool says the file has no faces instead of reporting on, computing or drawing nothing.
TEST_F(CliErrors, FilesWithoutFacesAreRefused) {
  std::ofstream(path("cloud.obj")) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n";
  // Triangle strips whose every triangle repeats a vertex: the reader drops them all.
  std::ofstream(path("strips.ply")) << "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                       "property float z\nelement tristrips 1\nproperty list int int vertex_indices\n"
                                       "end_header\n0 0 0\n1 0 0\n0 1 0\n4 0 0 1 1\n";
  for (const char* file : {"cloud.obj", "strips.ply"}) {
    // The library indeed reads an empty mesh (so the test cannot pass by a read error).
    auto [mesh, geometry] = geometrycentral::surface::readSurfaceMesh(path(file));
    EXPECT_EQ(mesh->nFaces(), 0u);
    const std::string expected = path(file) + ": the file has no faces";
    std::string line = expectFailure({"info", path(file)}, 1);
    EXPECT_TRUE(contains(line, expected)) << line;
    line = expectFailure({"compute", path(file), "-q", "vertexPositions", "-o", path("out.csv")}, 1, "out.csv");
    EXPECT_TRUE(contains(line, expected)) << line;
    line = expectFailure({"compute", path(file), "--manifold", "-q", "faceAreas", "-o", path("out.json")}, 1,
                         "out.json");
    EXPECT_TRUE(contains(line, expected)) << line;
    line = expectFailure({"render", path(file), "-q", "vertexIndices", "-o", path("out.png")}, 1, "out.png");
    EXPECT_TRUE(contains(line, expected)) << line;
  }
}

TEST_F(CliErrors, AFailedRunLeavesAnExistingOutputUntouched) {
  const std::string previous = "previous contents\n";
  std::ofstream(path("keep.csv")) << previous;
  std::ofstream(path("keep.mtx")) << previous;
  // Fails while computing (quads), and fails while reading.
  CliResult r = runCli({"compute", path("quads.obj"), "-q", "cotanLaplacian", "-o", path("keep.mtx")});
  EXPECT_EQ(r.exitCode, 1);
  r = runCli({"compute", path("malformed.obj"), "-q", "faceAreas", "-o", path("keep.csv")});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_EQ(readFile(path("keep.mtx")), previous);
  EXPECT_EQ(readFile(path("keep.csv")), previous);
  // A successful run replaces it.
  ASSERT_TRUE(succeeded(runCli({"compute", path("tet.obj"), "-q", "vertexPositions", "-o", path("keep.csv"), "--quiet"})));
  EXPECT_EQ(parseCsv(readFile(path("keep.csv"))).rows.size(), 4u);
}

TEST_F(CliErrors, DegenerateInputDoesNotCrash) {
  // A zero-area triangle, a needle, and an isolated face: quantities may be NaN or inf where the
  // spec puts them, but the tool must finish and write its file.
  TestMesh degenerate;
  degenerate.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {0, 1, 1e-300}};
  degenerate.polygons = {{0, 1, 3}, {1, 2, 3}, {0, 2, 1}, {3, 4, 0}};
  writeObj(path("degenerate.obj"), degenerate);
  CliResult r = runCli({"compute", path("degenerate.obj"), "-q", "faceAreas,faceNormals", "-o", path("d.csv"),
                        "--quiet"});
  EXPECT_TRUE(succeeded(r));
  r = runCli({"compute", path("degenerate.obj"), "-q", "cotanLaplacian", "-o", path("d.json"), "--quiet"});
  EXPECT_NE(r.exitCode, -1) << "crashed";
  r = runCli({"info", path("degenerate.obj")});
  EXPECT_NE(r.exitCode, -1) << "crashed";
  r = runCli({"render", path("degenerate.obj"), "-q", "faceAreas", "-o", path("d.png"), "--quiet"});
  EXPECT_TRUE(succeeded(r));
}

} // namespace
} // namespace meshq_cli_test
