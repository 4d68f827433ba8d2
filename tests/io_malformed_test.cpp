// The malformed-input corpus: every broken file must raise std::runtime_error naming the file,
// the line (text) or byte offset (binary), and the problem.

#include "geometrycentral/surface/meshio.h"

#include "io_test_helpers.h"

using namespace meshq_io_test;
using geometrycentral::surface::readManifoldSurfaceMesh;
using geometrycentral::surface::readSurfaceMesh;

namespace {

struct BadInput {
  const char* label;
  std::string type;
  std::string content;
  std::string where; // e.g. "line 3" or "byte offset 84"; empty for whole-file problems
  std::string what;  // a phrase the message must contain
};

// A binary PLY with 3 float vertices and one face of `degree` int indices (0, 1, 2, 0, ...).
const size_t plyHeaderBytes = 169;
std::string plyBinaryFace(uint8_t degree = 3) {
  std::string file = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                     "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  EXPECT_EQ(file.size(), plyHeaderBytes);
  for (float v : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f}) appendScalar<float>(file, v);
  appendScalar<uint8_t>(file, degree); // the face record starts at plyHeaderBytes + 36
  for (int32_t i = 0; i < degree; i++) appendScalar<int32_t>(file, i % 3);
  return file;
}

std::string at(size_t offset) { return "byte offset " + std::to_string(offset); }

std::string plyAscii(const std::string& faceHeader, const std::string& body) {
  return "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n" + faceHeader +
         "end_header\n" + body;
}

std::string stlBinary(uint32_t count, size_t triangles, float firstCoordinate = 0.f) {
  std::string file(80, ' ');
  appendScalar<uint32_t>(file, count);
  for (size_t t = 0; t < triangles; t++) {
    for (int k = 0; k < 12; k++) appendScalar<float>(file, k == 3 ? firstCoordinate : float(k % 3));
    appendScalar<uint16_t>(file, 0);
  }
  return file;
}

const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
const std::string faceList = "element face 1\nproperty list uchar int vertex_indices\n";

std::vector<BadInput> corpus() {
  const size_t faceRecord = plyHeaderBytes + 36;
  std::string truncatedPly = plyBinaryFace();
  truncatedPly.resize(plyHeaderBytes + 20);
  std::string truncatedQuadPly = plyBinaryFace(4);
  truncatedQuadPly.resize(truncatedQuadPly.size() - 2);
  std::string nanPly = plyBinaryFace();
  float nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(&nanPly[plyHeaderBytes + 16], &nan, 4); // vertex 1, y
  std::string badIndexPly = plyBinaryFace();
  badIndexPly[badIndexPly.size() - 4] = 9; // last index -> 9
  std::string trailingPly = plyBinaryFace() + "xyz";
  std::string longLine = "v 0 0 0\nv 1 0 0 " + std::string(5000000, '7') + "x\n";
  std::string longNumber = "v 0 0 0\nv 1 0 1" + std::string(3000000, '0') + "\nv 0 1 0\nf 1 2 3\n";
  std::string garbage;
  for (int i = 0; i < 4096; i++) garbage.push_back(char((i * 7919 + 13) % 256));

  return {
      // ---- OBJ
      {"obj empty", "obj", "", "", "empty"},
      {"obj only comments", "obj", "# nothing\n\n", "", "no vertices"},
      {"obj non-numeric coordinate", "obj", tri + "v 1 abc 0\n", "line 4", "y coordinate 'abc'"},
      {"obj missing coordinate", "obj", tri + "v 1 2\nf 1 2 3\n", "line 4", "missing z coordinate"},
      {"obj number with junk", "obj", "v 1.5x 0 0\n", "line 1", "'1.5x'"},
      {"obj nan", "obj", tri + "\nv nan 0 0\n", "line 5", "NaN"},
      {"obj inf", "obj", "v 0 0 inf\n", "line 1", "NaN and infinite"},
      {"obj overflow", "obj", "v 0 0 1e999\n", "line 1", "not a finite number"},
      {"obj index 0", "obj", tri + "f 0 1 2\n", "line 4", "index 0 is invalid"},
      {"obj index out of range", "obj", tri + "f 1 2 4\n", "line 4", "vertex index 4 is out of range"},
      {"obj huge index", "obj", tri + "f 1 2 99999999999999999999999\n", "line 4", "invalid vertex index"},
      {"obj relative beyond start", "obj", tri + "f -1 -2 -4\n", "line 4", "reaches before the first vertex"},
      {"obj relative beyond running count", "obj", "v 0 0 0\nv 1 0 0\nf -1 -2 -3\nv 0 1 0\n", "line 3",
       "only 2 vertices read so far"},
      {"obj texture index out of range", "obj", tri + "vt 0 0\nf 1/1 2/2 3/1\n", "line 5", "texture coordinate index 2"},
      {"obj face with two vertices", "obj", tri + "f 1 2\n", "line 4", "at least 3"},
      {"obj bad corner", "obj", tri + "vt 0 0\nvn 0 0 1\nf 1/1/1/1 2 3\n", "line 6", "more than three"},
      {"obj unknown record", "obj", tri + "q 1 2 3\n", "line 4", "unknown OBJ record 'q'"},
      {"obj binary garbage", "obj", garbage, "line 1", "unknown OBJ record"},
      {"obj extremely long line", "obj", longLine, "line 2", "vertex value"},
      {"obj extremely long number", "obj", longNumber, "line 2", "z coordinate"},
      // ---- PLY
      {"ply empty", "ply", "", "", "empty"},
      {"ply not ply", "ply", "plyx\nformat ascii 1.0\n", "line 1", "not a PLY file"},
      {"ply no end_header", "ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n", "", "end_header"},
      {"ply unknown type", "ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty real x\nend_header\n", "line 4",
       "unknown PLY property type 'real'"},
      {"ply truncated binary (vertices)", "ply", truncatedPly, "line 3", "truncated file or bad count"},
      {"ply truncated binary (list)", "ply", truncatedQuadPly, at(faceRecord + 1), "exceeds the rest of the file"},
      {"ply binary nan", "ply", nanPly, at(plyHeaderBytes + 12), "record 1 of 3: non-finite"},
      {"ply binary index out of range", "ply", badIndexPly, at(faceRecord), "vertex index 9 is out of range"},
      {"ply trailing bytes", "ply", trailingPly, at(faceRecord + 13), "3 unexpected bytes"},
      {"ply absurd vertex count", "ply",
       "ply\nformat binary_little_endian 1.0\nelement vertex 18446744073709551615\nproperty float x\n"
       "property float y\nproperty float z\nend_header\nabc",
       "line 3", "declares 18446744073709551615 records"},
      {"ply absurd face count", "ply",
       plyAscii("element face 4000000000\nproperty list uchar int vertex_indices\n", "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
       "line 7", "declares 4000000000 records"},
      {"ply absurd list length", "ply", plyAscii(faceList, "0 0 0\n1 0 0\n0 1 0\n4000000000 0 1 2\n"), "line 13",
       "exceeds the rest of the file"},
      {"ply wrong counts (too few records)", "ply", plyAscii(faceList, "0 0 0\n1 0 0\n0 1 0\n"), "line 7",
       "truncated file or bad count"},
      {"ply wrong counts (short list)", "ply", plyAscii(faceList, "0 0 0\n1 0 0\n0 1 0\n4 0 1 2\n"), "line 13",
       "the line ends before the record's last value"},
      {"ply wrong counts (too many records)", "ply", plyAscii(faceList, "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 2\n"),
       "line 14", "after the last element"},
      {"ply non-numeric", "ply", plyAscii(faceList, "0 0 0\n1 zero 0\n0 1 0\n3 0 1 2\n"), "line 11", "'zero'"},
      {"ply ascii nan", "ply", plyAscii(faceList, "0 0 0\n1 0 0\n0 nan 0\n3 0 1 2\n"), "line 12", "NaN"},
      {"ply face with 0 vertices", "ply", plyAscii(faceList, "0 0 0\n1 0 0\n0 1 0\n0\n"), "line 13", "face with 0"},
      {"ply negative index", "ply", plyAscii(faceList, "0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n"), "line 13",
       "vertex index -1"},
      {"ply float index list", "ply", plyAscii("element face 1\nproperty list uchar float vertex_indices\n", ""),
       "line 7", "list of integers"},
      {"ply no vertex element", "ply", "ply\nformat ascii 1.0\nelement face 0\nproperty list uchar int vertex_indices\n"
                                       "end_header\n",
       "", "no 'vertex' element"},
      {"ply missing z", "ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                               "end_header\n0 0\n",
       "line 3", "no 'z' property"},
      {"ply binary garbage", "ply", "ply\n" + garbage, "line 2", ""},
      // ---- OFF
      {"off empty", "off", "", "", "empty"},
      {"off not off", "off", "HELLO\n3 1 0\n", "line 1", "not an OFF file"},
      {"off 4D", "off", "4OFF\n1 0 0\n0 0 0 0\n", "line 1", "unsupported OFF variant"},
      {"off binary", "off", "OFF BINARY\n", "line 1", "binary OFF"},
      {"off too few vertices", "off", "OFF\n3 1 0\n0 0 0\n1 0 0\n", "line 5", "2 of 3 vertices"},
      {"off too few faces", "off", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "line 7", "1 of 2 faces"},
      {"off trailing data", "off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 2\n", "line 7", "after the last face"},
      {"off missing coordinate", "off", "OFF\n3 1 0\n0 0 0\n1 0\n0 1 0\n3 0 1 2\n", "line 4", "missing z coordinate"},
      {"off index out of range", "off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", "line 6", "vertex index 3"},
      {"off negative index", "off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n", "line 6", "invalid vertex index"},
      {"off face with two vertices", "off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n", "line 6", "at least 3"},
      {"off absurd counts", "off", "OFF\n999999999999 1 0\n0 0 0\n", "line 4", "1 of 999999999999 vertices"},
      {"off inf", "off", "OFF\n3 1 0\n0 0 0\n1 0 -inf\n0 1 0\n3 0 1 2\n", "line 4", "NaN and infinite"},
      // ---- STL
      {"stl empty", "stl", "", "", "empty"},
      {"stl too short", "stl", "hello", "", "too short"},
      {"stl truncated binary", "stl", stlBinary(2, 1), "byte offset 80", "declares 2 triangles"},
      {"stl binary zero triangles", "stl", stlBinary(0, 0), "byte offset 80", "no triangles"},
      {"stl binary nan", "stl", stlBinary(1, 1, std::numeric_limits<float>::quiet_NaN()), "byte offset 96",
       "non-finite"},
      {"stl ascii missing vertex", "stl",
       "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\nendfacet\nendsolid\n", "line 6",
       "expected 'vertex'"},
      {"stl ascii extra vertex", "stl",
       "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nvertex 1 1 0\nendloop\n"
       "endfacet\nendsolid\n",
       "line 7", "more than 3 vertices"},
      {"stl ascii truncated", "stl", "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n", "line 5",
       "unexpected end of file"},
      {"stl ascii no endsolid", "stl",
       "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n",
       "line 9", "missing 'endsolid'"},
      {"stl ascii non-numeric", "stl", "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 zero\n", "line 4", "'zero'"},
      {"stl ascii empty solid", "stl", "solid s\nendsolid s\n", "", "no facets"},
      {"stl binary garbage", "stl", garbage, "byte offset 80", "not a valid binary STL"},
  };
}

} // namespace

TEST(IoMalformed, CorpusErrorsNameFileLocationAndProblem) {
  for (const BadInput& bad : corpus()) {
    std::string message = parseError(bad.content, bad.type, "bad-input." + bad.type);
    SCOPED_TRACE(bad.label);
    EXPECT_EQ(message.rfind("bad-input." + bad.type, 0), 0u) << message;
    if (!bad.where.empty()) EXPECT_NE(message.find(", " + bad.where + ":"), std::string::npos) << message;
    EXPECT_NE(message.find(bad.what), std::string::npos) << message;
  }
}

// readSurfaceMesh and readManifoldSurfaceMesh parse through the flat soup: the same messages.
TEST(IoMalformed, ReadFunctionsReportTheReaderErrors) {
  TempDir dir;
  for (const BadInput& bad : corpus()) {
    SCOPED_TRACE(bad.label);
    std::string path = dir.write("bad-input." + bad.type, bad.content);
    std::string expected = parseError(bad.content, bad.type, path);
    for (bool manifold : {false, true}) {
      try {
        if (manifold) {
          readManifoldSurfaceMesh(path);
        } else {
          readSurfaceMesh(path);
        }
        ADD_FAILURE() << "no error";
      } catch (const std::runtime_error& e) {
        EXPECT_EQ(std::string(e.what()), expected);
      }
    }
  }
}

// Streams are named "<stream>".
TEST(IoMalformed, StreamErrorsSayStream) {
  std::istringstream in("v 0 0 0\nv 1 x 0\n");
  try {
    SimplePolygonMesh m(in, "obj");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("<stream>, line 2:", 0), 0u) << e.what();
  }
}

TEST(IoMalformed, FileLevelErrors) {
  TempDir dir;
  auto messageFor = [](const std::string& file, const std::string& type) -> std::string {
    try {
      SimplePolygonMesh m(file, type);
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "";
  };
  std::string missing = dir.file("missing.obj");
  EXPECT_EQ(messageFor(missing, ""), missing + ": file not found");
  std::filesystem::create_directories(dir.file("folder.obj"));
  EXPECT_NE(messageFor(dir.file("folder.obj"), "").find("is a directory"), std::string::npos);
  std::string unknown = dir.write("mesh.xyz", "v 0 0 0\n");
  EXPECT_NE(messageFor(unknown, "").find("cannot detect the mesh type from the extension '.xyz'"), std::string::npos);
  std::string noExt = dir.write("mesh", "v 0 0 0\n");
  EXPECT_NE(messageFor(noExt, "").find("no extension"), std::string::npos);
  std::string obj = dir.write("mesh.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_NE(messageFor(obj, "OBJ").find("unknown mesh type 'OBJ'"), std::string::npos);
  EXPECT_NE(messageFor(obj, "dae").find("unknown mesh type 'dae'"), std::string::npos);
  // The extension is matched case-insensitively; the file's content decides nothing about its type.
  std::string upper = dir.write("MESH.OBJ", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  std::string detected;
  SimplePolygonMesh m;
  m.readMeshFromFile(upper, "", detected);
  EXPECT_EQ(detected, "obj");
  EXPECT_EQ(m.nFaces(), 1u);
}

// Writers refuse meshes their format cannot represent rather than writing a broken file.
TEST(IoMalformed, WritersRejectInvalidMeshes) {
  SimplePolygonMesh bad({{0, 1, 5}}, {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  for (const char* type : {"obj", "ply", "off", "stl"}) {
    std::ostringstream out;
    EXPECT_THROW(bad.writeMesh(out, type), std::runtime_error) << type;
  }
  TempDir dir;
  EXPECT_THROW(bad.writeMesh(dir.file("a.xyz")), std::runtime_error);
  EXPECT_THROW(bad.writeMesh(dir.file("no/such/dir/a.obj")), std::runtime_error);
}

// The fuzzers' seed inputs are valid files of their format (so fuzzing starts from real structure).
TEST(IoMalformed, FuzzSeedsAreValid) {
  const std::filesystem::path corpus = std::filesystem::path(MESHQ_TEST_DATA_DIR) / ".." / ".." / "fuzz" / "corpus";
  if (!std::filesystem::is_directory(corpus)) GTEST_SKIP() << "skipped: fuzz/corpus not found";
  size_t seen = 0;
  for (const char* type : {"obj", "ply", "off", "stl"}) {
    for (const auto& entry : std::filesystem::directory_iterator(corpus / type)) {
      SCOPED_TRACE(entry.path().string());
      SimplePolygonMesh m(entry.path().string(), type);
      EXPECT_GT(m.nFaces(), 0u);
      seen++;
    }
  }
  EXPECT_GE(seen, 8u);
}
