// RichSurfaceMeshData and PlyData: round trips of every PLY scalar type and list properties on
// every element kind (manifold mesh with boundary, general non-manifold mesh), Δ-complexes through
// addMeshConnectivity / readManifoldMeshAndData, geometry bit for bit (binary) and in shortest text
// (ASCII), files written by geometry-central (tests/data/rich, see below), and malformed files.
//
// tests/data/rich/gc_*.ply were written by geometry-central's RichSurfaceMeshData (built from
// /work/ref/geometry-central) by a throwaway program outside the repository: it builds the meshes
// of gcGrid(), gcNonManifold() and gcDeltaSphere() below, calls addMeshConnectivity(),
// addGeometry(), addIntrinsicGeometry() and adds the properties of addGcProperties() in that
// order, then writes binary (and, for the grid, ASCII) files.

#include "geometrycentral/surface/rich_surface_mesh_data.h"

#include "io_test_helpers.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>

namespace {

using namespace geometrycentral;
using namespace geometrycentral::surface;
using meshq_io_test::TempDir;

template <typename T>
bool sameBits(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

using Twins = std::vector<std::vector<std::tuple<size_t, size_t>>>;

// ---------------------------------------------------------------- sample values

// Values that exercise a type: its extremes, zero, negative zero and awkward fractions.
template <typename T>
T sample(size_t i) {
  using L = std::numeric_limits<T>;
  if constexpr (std::is_floating_point<T>::value) {
    const T values[] = {T(1) / T(3), T(-0.0), L::denorm_min(), L::max(), L::lowest(), L::min(), T(0.1) * T(i)};
    return values[i % 7];
  } else {
    const T values[] = {L::min(), L::max(), T(0), T(i % 100), T(L::max() - T(i % 7))};
    return values[i % 5];
  }
}

// A list of i % 4 items (an empty list every fourth element); element 1 gets 300 items, which
// needs a uint count.
template <typename T>
std::vector<T> sampleList(size_t i) {
  std::vector<T> list(i == 1 ? 300 : i % 4);
  for (size_t k = 0; k < list.size(); k++) list[k] = sample<T>(i + k);
  return list;
}

template <typename E, typename T>
MeshData<E, T> makeData(SurfaceMesh& mesh, T (*value)(size_t)) {
  MeshData<E, T> data(mesh);
  size_t i = 0;
  for (size_t raw = 0; raw < elementIndexSize<E>(&mesh); raw++) {
    if (elementIsLive<E>(&mesh, raw)) data[E(&mesh, raw)] = value(i++);
  }
  return data;
}

template <typename E>
std::string propertyName(const char* type) {
  return typeShortName<E>() + "_" + type;
}

// Adds one property per PLY scalar type and two list properties on element kind E.
template <typename E>
void addEveryType(RichSurfaceMeshData& data, SurfaceMesh& mesh) {
  data.addElementProperty<E>(propertyName<E>("char"), makeData<E, char>(mesh, sample<char>));
  data.addElementProperty<E>(propertyName<E>("int8"), makeData<E, int8_t>(mesh, sample<int8_t>));
  data.addElementProperty<E>(propertyName<E>("uchar"), makeData<E, uint8_t>(mesh, sample<uint8_t>));
  data.addElementProperty<E>(propertyName<E>("short"), makeData<E, int16_t>(mesh, sample<int16_t>));
  data.addElementProperty<E>(propertyName<E>("ushort"), makeData<E, uint16_t>(mesh, sample<uint16_t>));
  data.addElementProperty<E>(propertyName<E>("int"), makeData<E, int32_t>(mesh, sample<int32_t>));
  data.addElementProperty<E>(propertyName<E>("uint"), makeData<E, uint32_t>(mesh, sample<uint32_t>));
  data.addElementProperty<E>(propertyName<E>("float"), makeData<E, float>(mesh, sample<float>));
  data.addElementProperty<E>(propertyName<E>("double"), makeData<E, double>(mesh, sample<double>));
  data.addElementProperty<E>(propertyName<E>("list_int"), makeData<E, std::vector<int32_t>>(mesh, sampleList<int32_t>));
  data.addElementProperty<E>(propertyName<E>("list_double"),
                             makeData<E, std::vector<double>>(mesh, sampleList<double>));
}

template <typename E, typename T>
void expectProperty(RichSurfaceMeshData& data, SurfaceMesh& mesh, const std::string& name, T (*value)(size_t)) {
  MeshData<E, T> read = data.getElementProperty<E, T>(name);
  ASSERT_EQ(read.getMesh(), &mesh);
  size_t i = 0;
  for (size_t raw = 0; raw < elementIndexSize<E>(&mesh); raw++) {
    if (!elementIsLive<E>(&mesh, raw)) continue;
    T expected = value(i++);
    T actual = read[E(&mesh, raw)];
    if constexpr (std::is_arithmetic<T>::value) {
      ASSERT_TRUE(sameBits(expected, actual)) << name << " element " << raw << ": " << +expected << " vs " << +actual;
    } else {
      ASSERT_EQ(expected.size(), actual.size()) << name << " element " << raw;
      for (size_t k = 0; k < expected.size(); k++) ASSERT_TRUE(sameBits(expected[k], actual[k])) << name << " " << raw;
    }
  }
  EXPECT_EQ(i, nElements<E>(&mesh));
}

template <typename E>
void expectEveryType(RichSurfaceMeshData& data, SurfaceMesh& mesh) {
  expectProperty<E, char>(data, mesh, propertyName<E>("char"), sample<char>);
  expectProperty<E, int8_t>(data, mesh, propertyName<E>("int8"), sample<int8_t>);
  expectProperty<E, uint8_t>(data, mesh, propertyName<E>("uchar"), sample<uint8_t>);
  expectProperty<E, int16_t>(data, mesh, propertyName<E>("short"), sample<int16_t>);
  expectProperty<E, uint16_t>(data, mesh, propertyName<E>("ushort"), sample<uint16_t>);
  expectProperty<E, int32_t>(data, mesh, propertyName<E>("int"), sample<int32_t>);
  expectProperty<E, uint32_t>(data, mesh, propertyName<E>("uint"), sample<uint32_t>);
  expectProperty<E, float>(data, mesh, propertyName<E>("float"), sample<float>);
  expectProperty<E, double>(data, mesh, propertyName<E>("double"), sample<double>);
  expectProperty<E, std::vector<int32_t>>(data, mesh, propertyName<E>("list_int"), sampleList<int32_t>);
  expectProperty<E, std::vector<double>>(data, mesh, propertyName<E>("list_double"), sampleList<double>);
}

void addEveryKind(RichSurfaceMeshData& data, SurfaceMesh& mesh) {
  addEveryType<Vertex>(data, mesh);
  addEveryType<Halfedge>(data, mesh);
  addEveryType<Corner>(data, mesh);
  addEveryType<Edge>(data, mesh);
  addEveryType<Face>(data, mesh);
  addEveryType<BoundaryLoop>(data, mesh);
}

void expectEveryKind(RichSurfaceMeshData& data, SurfaceMesh& mesh) {
  expectEveryType<Vertex>(data, mesh);
  expectEveryType<Halfedge>(data, mesh);
  expectEveryType<Corner>(data, mesh);
  expectEveryType<Edge>(data, mesh);
  expectEveryType<Face>(data, mesh);
  expectEveryType<BoundaryLoop>(data, mesh);
}

// ---------------------------------------------------------------- connectivity

void expectSameConnectivity(SurfaceMesh& expected, SurfaceMesh& actual) {
  ASSERT_EQ(expected.usesImplicitTwin(), actual.usesImplicitTwin());
  EXPECT_EQ(expected.nVertices(), actual.nVertices());
  EXPECT_EQ(expected.nEdges(), actual.nEdges());
  EXPECT_EQ(expected.nFaces(), actual.nFaces());
  EXPECT_EQ(expected.nBoundaryLoops(), actual.nBoundaryLoops());
  EXPECT_EQ(expected.rawHalfedgeNext(), actual.rawHalfedgeNext());
  EXPECT_EQ(expected.rawHalfedgeVertex(), actual.rawHalfedgeVertex());
  EXPECT_EQ(expected.rawHalfedgeFace(), actual.rawHalfedgeFace());
  EXPECT_EQ(expected.rawHalfedgeEdge(), actual.rawHalfedgeEdge());
  EXPECT_EQ(expected.rawHalfedgeSibling(), actual.rawHalfedgeSibling());
  EXPECT_EQ(expected.rawVertexHalfedge(), actual.rawVertexHalfedge());
  EXPECT_EQ(expected.rawFaceHalfedge(), actual.rawFaceHalfedge());
  EXPECT_EQ(expected.rawEdgeHalfedge(), actual.rawEdgeHalfedge());
  ASSERT_EQ(expected.nHalfedges(), actual.nHalfedges());
  for (size_t h = 0; h < expected.nHalfedges(); h++) {
    ASSERT_EQ(expected.halfedge(h).twin().getIndex(), actual.halfedge(h).twin().getIndex()) << "halfedge " << h;
    ASSERT_EQ(expected.halfedge(h).orientation(), actual.halfedge(h).orientation()) << "halfedge " << h;
  }
  actual.validateConnectivity();
}

std::string toBytes(RichSurfaceMeshData& data) {
  std::ostringstream out;
  data.write(out);
  return out.str();
}

// The Δ-complex sphere: two pillows N-a-b and S-a-b glued along two distinct edges a-b (vertices
// N = 0, a = 1, b = 2, S = 3): 4 triangles, 6 edges, two of them joining a and b.
std::vector<std::vector<size_t>> deltaPolygons() { return {{0, 1, 2}, {0, 2, 1}, {3, 2, 1}, {3, 1, 2}}; }
Twins deltaTwins() {
  return {{{1, 2}, {2, 1}, {1, 0}}, {{0, 2}, {3, 1}, {0, 0}}, {{3, 2}, {0, 1}, {3, 0}}, {{2, 2}, {1, 1}, {2, 0}}};
}

// ---------------------------------------------------------------- round trips

struct MeshCase {
  const char* name;
  bool manifold;
  meshq_test::TestMesh (*make)();
};

meshq_test::TestMesh cylinderCase() { return meshq_test::cylinder(1., 2., 7, 3); }
meshq_test::TestMesh nonManifoldCase() {
  meshq_test::TestMesh m = meshq_test::nonManifoldFan(3);
  // A quad on one side and a triangle with the other orientation, so the general mesh has
  // several face degrees, inconsistent orientation and boundary.
  const size_t n = m.positions.size();
  m.positions.push_back({2., 0.5, 0.1});
  m.positions.push_back({2., 1.5, -0.2});
  m.positions.push_back({-1., 0.3, 0.4});
  m.polygons.push_back({1, n, n + 1, m.polygons[0][2]});
  m.polygons.push_back({0, 1, n + 2});
  return m;
}

class RichRoundTrip : public ::testing::TestWithParam<std::tuple<MeshCase, PlyDataFormat>> {};

TEST_P(RichRoundTrip, EveryTypeOnEveryElementKindAndTheConnectivity) {
  const MeshCase mc = std::get<0>(GetParam());
  const PlyDataFormat format = std::get<1>(GetParam());
  meshq_test::TestMesh tm = mc.make();
  std::unique_ptr<SurfaceMesh> mesh;
  std::unique_ptr<VertexPositionGeometry> geometry;
  if (mc.manifold) {
    std::tie(mesh, geometry) = meshq_test::makeManifold(tm);
    ASSERT_GT(mesh->nBoundaryLoops(), 1u);
    ASSERT_GT(mesh->nHalfedges(), mesh->nCorners()); // exterior halfedges: corners are fewer
  } else {
    std::tie(mesh, geometry) = meshq_test::makeGeneral(tm);
    ASSERT_FALSE(mesh->isEdgeManifold());
  }

  RichSurfaceMeshData data(*mesh);
  data.outputFormat = format;
  data.addMeshConnectivity();
  data.addGeometry(*geometry);
  addEveryKind(data, *mesh);
  const std::string bytes = toBytes(data);

  if (format == PlyDataFormat::ASCII) {
    // One line per record, also for elements without properties (happly reads ASCII line by line).
    size_t records = 0;
    for (const PlyElement& e : data.plyData.elements) records += e.count;
    const size_t body = bytes.find("end_header\n") + 11;
    EXPECT_EQ(size_t(std::count(bytes.begin() + long(body), bytes.end(), '\n')), records);
  }

  // Onto the same mesh.
  std::istringstream in(bytes);
  RichSurfaceMeshData onto(*mesh, in);
  expectEveryKind(onto, *mesh);
  // The corner element has one record per interior halfedge, the halfedge element one per halfedge.
  EXPECT_EQ(onto.plyData.getElement("corner").count, mesh->nCorners());
  EXPECT_EQ(onto.plyData.getElement("halfedge").count, mesh->nHalfedges());

  // With the mesh: identical connectivity, properties and positions.
  std::istringstream in2(bytes);
  std::unique_ptr<SurfaceMesh> readMesh;
  std::unique_ptr<RichSurfaceMeshData> readData;
  std::tie(readMesh, readData) = RichSurfaceMeshData::readMeshAndData(in2);
  expectSameConnectivity(*mesh, *readMesh);
  expectEveryKind(*readData, *readMesh);
  std::unique_ptr<VertexPositionGeometry> readGeometry = readData->getGeometry();
  for (Vertex v : mesh->vertices()) {
    const Vector3 a = geometry->vertexPositions[v], b = readGeometry->vertexPositions[readMesh->vertex(v.getIndex())];
    ASSERT_TRUE(sameBits(a.x, b.x) && sameBits(a.y, b.y) && sameBits(a.z, b.z)) << "vertex " << v.getIndex();
  }

  // Writing what was read gives the same bytes.
  readData->outputFormat = format;
  EXPECT_EQ(toBytes(*readData), bytes);

  if (mc.manifold) {
    std::istringstream in3(bytes);
    auto [manifold, manifoldData] = RichSurfaceMeshData::readManifoldMeshAndData(in3);
    expectSameConnectivity(*mesh, *manifold);
  } else {
    std::istringstream in3(bytes);
    try {
      RichSurfaceMeshData::readManifoldMeshAndData(in3);
      ADD_FAILURE() << "a general mesh read as a manifold mesh";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("cannot read a ManifoldSurfaceMesh"), std::string::npos) << e.what();
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Meshes, RichRoundTrip,
    ::testing::Combine(::testing::Values(MeshCase{"cylinder", true, cylinderCase},
                                         MeshCase{"nonmanifold", false, nonManifoldCase}),
                       ::testing::Values(PlyDataFormat::Binary, PlyDataFormat::ASCII, PlyDataFormat::BinaryBigEndian)),
    [](const ::testing::TestParamInfo<RichRoundTrip::ParamType>& param) {
      PlyDataFormat f = std::get<1>(param.param);
      return std::string(std::get<0>(param.param).name) +
             (f == PlyDataFormat::ASCII ? "Ascii" : f == PlyDataFormat::Binary ? "Binary" : "BigEndian");
    });

TEST(RichSurfaceMeshData, DeltaComplexRoundTripsThroughItsConnectivity) {
  // The Δ-complex is not a mesh of its faces alone: edge a-b would have four faces.
  EXPECT_THROW(ManifoldSurfaceMesh{deltaPolygons()}, std::runtime_error);

  for (bool withBoundary : {false, true}) {
    std::vector<std::vector<size_t>> polygons = deltaPolygons();
    Twins twins = deltaTwins();
    if (withBoundary) { // drop the last face: its neighbours' sides become boundary
      polygons.pop_back();
      twins.pop_back();
      for (auto& face : twins) {
        for (auto& t : face) {
          if (std::get<0>(t) == 3) t = {INVALID_IND, INVALID_IND};
        }
      }
    }
    ManifoldSurfaceMesh mesh(polygons, twins);
    size_t abEdges = 0;
    for (Edge e : mesh.edges()) {
      size_t a = e.halfedge().tailVertex().getIndex(), b = e.halfedge().tipVertex().getIndex();
      abEdges += (std::min(a, b) == 1 && std::max(a, b) == 2);
    }
    ASSERT_EQ(abEdges, 2u);
    ASSERT_EQ(mesh.nBoundaryLoops(), withBoundary ? 1u : 0u);

    VertexData<Vector3> positions(mesh);
    const Vector3 p[4] = {{0, 0, 1}, {1, 0, 0}, {-1, 0, 0}, {0, 0, -1}};
    for (Vertex v : mesh.vertices()) positions[v] = p[v.getIndex()];
    VertexPositionGeometry geometry(mesh, positions);
    RichSurfaceMeshData data(mesh);
    data.addMeshConnectivity();
    data.addGeometry(geometry);
    data.addIntrinsicGeometry(geometry);

    TempDir dir;
    const std::string file = dir.file("delta.ply");
    data.write(file);
    auto [readMesh, readData] = RichSurfaceMeshData::readManifoldMeshAndData(file);
    expectSameConnectivity(mesh, *readMesh);
    std::unique_ptr<EdgeLengthGeometry> lengths = readData->getIntrinsicGeometry();
    geometry.requireEdgeLengths();
    lengths->requireEdgeLengths();
    for (Edge e : mesh.edges()) {
      ASSERT_TRUE(sameBits(geometry.edgeLengths[e], lengths->edgeLengths[readMesh->edge(e.getIndex())]));
    }
  }
}

// ---------------------------------------------------------------- text and binary values

TEST(RichSurfaceMeshData, AsciiPrintsShortestRoundTripValues) {
  PlyData ply;
  ply.addElement("vertex", 6);
  ply.getElement("vertex").addProperty<double>(
      "d", {0.1, 1. / 3., -0.0, 1e-300, 5e-324, std::numeric_limits<double>::max()});
  ply.getElement("vertex").addProperty<float>("f", {0.1f, 1.f / 3.f, -0.0f, 1e-30f, 1e-45f, 3.4028235e38f});
  ply.getElement("vertex").addProperty<int32_t>("i", {-2147483647 - 1, 2147483647, 0, -1, 7, 42});
  std::ostringstream out;
  ply.write(out, PlyDataFormat::ASCII);
  const std::string text = out.str();
  const std::string body = text.substr(text.find("end_header\n") + 11);
  EXPECT_EQ(body, "0.1 0.1 -2147483648\n"
                  "0.3333333333333333 0.33333334 2147483647\n"
                  "-0 -0 0\n"
                  "1e-300 1e-30 -1\n"
                  "5e-324 1e-45 7\n"
                  "1.7976931348623157e+308 3.4028235e+38 42\n");
  std::istringstream in(text);
  PlyData back(in);
  std::vector<double> d = back.getElement("vertex").getProperty<double>("d");
  std::vector<float> f = back.getElement("vertex").getProperty<float>("f");
  const std::vector<double> d0 = ply.getElement("vertex").getProperty<double>("d");
  const std::vector<float> f0 = ply.getElement("vertex").getProperty<float>("f");
  for (size_t i = 0; i < 6; i++) EXPECT_TRUE(sameBits(d[i], d0[i]) && sameBits(f[i], f0[i])) << i;
}

TEST(RichSurfaceMeshData, GeometryRoundTripsBitwiseInBinaryAndAscii) {
  auto [mesh, geometry] = meshq_test::makeManifold(meshq_test::icosphere(2, 1. / 3.));
  for (PlyDataFormat format : {PlyDataFormat::Binary, PlyDataFormat::ASCII}) {
    RichSurfaceMeshData data(*mesh);
    data.outputFormat = format;
    data.addGeometry(*geometry);
    data.addIntrinsicGeometry(*geometry);
    std::istringstream in(toBytes(data));
    RichSurfaceMeshData back(*mesh, in);
    std::unique_ptr<VertexPositionGeometry> g = back.getGeometry();
    for (Vertex v : mesh->vertices()) {
      const Vector3 a = geometry->vertexPositions[v], b = g->vertexPositions[v];
      ASSERT_TRUE(sameBits(a.x, b.x) && sameBits(a.y, b.y) && sameBits(a.z, b.z)) << "vertex " << v.getIndex();
    }
    std::unique_ptr<EdgeLengthGeometry> intrinsic = back.getIntrinsicGeometry();
    intrinsic->requireFaceAreas();
    geometry->requireFaceAreas();
    geometry->requireEdgeLengths();
    intrinsic->requireEdgeLengths();
    for (Edge e : mesh->edges()) ASSERT_TRUE(sameBits(geometry->edgeLengths[e], intrinsic->edgeLengths[e]));
    // Heron's formula from the lengths against the cross product from positions.
    for (Face f : mesh->faces()) EXPECT_NEAR(intrinsic->faceAreas[f], geometry->faceAreas[f], 1e-15);
  }
}

TEST(RichSurfaceMeshData, ReadsEveryPlyTypeSpellingAndBigEndian) {
  const std::string text = "ply\nformat ascii 1.0\ncomment hello world\nelement thing 2\n"
                           "property int8 a\nproperty uint8 b\nproperty int16 c\nproperty uint16 d\n"
                           "property int32 e\nproperty uint32 f\nproperty float32 g\nproperty float64 h\n"
                           "property list uint16 int8 l\nend_header\n"
                           "-128 255 -32768 65535 -2147483648 4294967295 0.1 0.1 2 -1 1\n"
                           "127 0 32767 0 2147483647 0 -3.4e38 -1e308 0\n";
  std::istringstream in(text);
  PlyData ply(in);
  ASSERT_EQ(ply.comments, std::vector<std::string>{"hello world"});
  const PlyElement& e = ply.getElement("thing");
  EXPECT_EQ(e.getProperty<int8_t>("a"), (std::vector<int8_t>{-128, 127}));
  EXPECT_EQ(e.getProperty<uint8_t>("b"), (std::vector<uint8_t>{255, 0}));
  EXPECT_EQ(e.getProperty<int16_t>("c"), (std::vector<int16_t>{-32768, 32767}));
  EXPECT_EQ(e.getProperty<uint16_t>("d"), (std::vector<uint16_t>{65535, 0}));
  EXPECT_EQ(e.getProperty<int32_t>("e"), (std::vector<int32_t>{-2147483647 - 1, 2147483647}));
  EXPECT_EQ(e.getProperty<uint32_t>("f"), (std::vector<uint32_t>{4294967295u, 0}));
  EXPECT_EQ(e.getProperty<float>("g"), (std::vector<float>{0.1f, -3.4e38f}));
  EXPECT_EQ(e.getProperty<double>("g")[0], double(0.1f)); // float32 values are float32, read as double
  EXPECT_EQ(e.getProperty<double>("h"), (std::vector<double>{0.1, -1e308}));
  EXPECT_EQ(e.getProperty<int32_t>("a"), (std::vector<int32_t>{-128, 127})); // promotion
  EXPECT_EQ(e.getListProperty<int8_t>("l"), (std::vector<std::vector<int8_t>>{{-1, 1}, {}}));
  EXPECT_EQ(e.getPropertyRecord("l").countType, PlyScalarType::UInt16);

  // Binary big-endian and little-endian give the same values back.
  for (PlyDataFormat format : {PlyDataFormat::BinaryBigEndian, PlyDataFormat::Binary}) {
    std::ostringstream out;
    ply.write(out, format);
    std::istringstream bin(out.str());
    PlyData back(bin);
    for (size_t k = 0; k < e.properties.size(); k++) {
      EXPECT_EQ(back.elements[0].properties[k].values, e.properties[k].values) << k;
      EXPECT_EQ(back.elements[0].properties[k].type, e.properties[k].type) << k;
    }
    EXPECT_EQ(back.elements[0].properties.back().listStart, e.properties.back().listStart);
  }
}

// ---------------------------------------------------------------- files written by geometry-central

std::vector<std::vector<size_t>> gcGridPolygons() {
  std::vector<std::vector<size_t>> grid;
  for (size_t j = 0; j < 2; j++) {
    for (size_t i = 0; i < 3; i++) {
      size_t a = j * 4 + i, b = a + 1, c = a + 5, d = a + 4;
      grid.push_back({a, b, c});
      grid.push_back({a, c, d});
    }
  }
  return grid;
}
std::vector<Vector3> gcGridPositions() {
  std::vector<Vector3> p;
  for (size_t j = 0; j <= 2; j++) {
    for (size_t i = 0; i <= 3; i++) p.push_back(Vector3{i / 3.0, j * 0.7, 0.1 * i * j});
  }
  return p;
}
std::vector<std::vector<size_t>> gcNonManifoldPolygons() { return {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}, {1, 5, 6, 2}}; }
std::vector<Vector3> gcNonManifoldPositions() {
  return {{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, -1, 0}, {0.5, 0, 1}, {1.5, 0.2, 0.1}, {1.2, 1.1, -0.3}};
}

// The properties the generator added, as functions of the element's position in iteration order.
double gcVDouble(size_t i) { return 0.1 * double(i) + 1. / 3.; }
char gcVChar(size_t i) { return char(-int(i)); }
unsigned char gcRed(size_t i) { return (unsigned char)(10 * i); }
unsigned char gcGreen(size_t i) { return (unsigned char)(255 - i); }
unsigned char gcBlue(size_t i) { return (unsigned char)(7 * i); }
int32_t gcHeInt(size_t i) { return int32_t(1000 - 37 * int(i)); }
float gcCFloat(size_t i) { return float(i) / 7.f; }
uint16_t gcEUShort(size_t i) { return uint16_t(60000 + i); }
int16_t gcFShort(size_t i) { return int16_t(-300 * int(i)); }
uint32_t gcFUInt(size_t i) { return uint32_t(4000000000u + i); }
double gcBlDouble(size_t i) { return -2.5 - double(i); }

void addGcProperties(RichSurfaceMeshData& data, SurfaceMesh& mesh) {
  data.addVertexProperty("v_double", makeData<Vertex, double>(mesh, gcVDouble));
  data.addVertexProperty("v_char", makeData<Vertex, char>(mesh, gcVChar));
  data.addVertexProperty("red", makeData<Vertex, unsigned char>(mesh, gcRed));
  data.addVertexProperty("green", makeData<Vertex, unsigned char>(mesh, gcGreen));
  data.addVertexProperty("blue", makeData<Vertex, unsigned char>(mesh, gcBlue));
  data.addHalfedgeProperty("he_int", makeData<Halfedge, int32_t>(mesh, gcHeInt));
  data.addCornerProperty("c_float", makeData<Corner, float>(mesh, gcCFloat));
  data.addEdgeProperty("e_ushort", makeData<Edge, uint16_t>(mesh, gcEUShort));
  data.addFaceProperty("f_short", makeData<Face, int16_t>(mesh, gcFShort));
  data.addFaceProperty("f_uint", makeData<Face, uint32_t>(mesh, gcFUInt));
  if (mesh.nBoundaryLoops() > 0) {
    data.addBoundaryLoopProperty("bl_double", makeData<BoundaryLoop, double>(mesh, gcBlDouble));
  }
}

void expectGcProperties(RichSurfaceMeshData& data, SurfaceMesh& mesh) {
  expectProperty<Vertex, double>(data, mesh, "v_double", gcVDouble);
  expectProperty<Vertex, char>(data, mesh, "v_char", gcVChar);
  expectProperty<Halfedge, int32_t>(data, mesh, "he_int", gcHeInt);
  expectProperty<Corner, float>(data, mesh, "c_float", gcCFloat);
  expectProperty<Edge, uint16_t>(data, mesh, "e_ushort", gcEUShort);
  expectProperty<Face, int16_t>(data, mesh, "f_short", gcFShort);
  expectProperty<Face, uint32_t>(data, mesh, "f_uint", gcFUInt);
  if (mesh.nBoundaryLoops() > 0) expectProperty<BoundaryLoop, double>(data, mesh, "bl_double", gcBlDouble);
  VertexData<Vector3> colors = data.getVertexColors();
  size_t i = 0;
  for (Vertex v : mesh.vertices()) {
    EXPECT_EQ(colors[v], (Vector3{gcRed(i) / 255., gcGreen(i) / 255., gcBlue(i) / 255.}));
    i++;
  }
}

std::string readFileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::string withoutCommentLines(const std::string& ply) {
  std::string out;
  size_t p = 0, headerEnd = ply.find("end_header\n");
  while (p < headerEnd) {
    size_t nl = ply.find('\n', p);
    if (ply.compare(p, 8, "comment ") != 0) out += ply.substr(p, nl + 1 - p);
    p = nl + 1;
  }
  return out + ply.substr(p);
}

// Reads a geometry-central file, checks mesh, positions, lengths and properties, and checks that
// meshq writes the same bytes (comments aside) for the same mesh and data in binary.
void checkGcFile(const std::string& name, SurfaceMesh& expectedMesh, const std::vector<Vector3>& positions,
                 bool manifold) {
  SCOPED_TRACE(name);
  const std::string path = meshq_test::testDataPath("rich/" + name);
  std::unique_ptr<SurfaceMesh> mesh;
  std::unique_ptr<RichSurfaceMeshData> data;
  if (manifold) {
    std::tie(mesh, data) = RichSurfaceMeshData::readManifoldMeshAndData(path);
  } else {
    std::tie(mesh, data) = RichSurfaceMeshData::readMeshAndData(path);
  }
  expectSameConnectivity(expectedMesh, *mesh);
  std::unique_ptr<VertexPositionGeometry> geometry = data->getGeometry();
  for (Vertex v : mesh->vertices()) {
    const Vector3 a = positions[v.getIndex()], b = geometry->vertexPositions[v];
    ASSERT_TRUE(sameBits(a.x, b.x) && sameBits(a.y, b.y) && sameBits(a.z, b.z)) << "vertex " << v.getIndex();
  }
  std::unique_ptr<EdgeLengthGeometry> intrinsic = data->getIntrinsicGeometry();
  geometry->requireEdgeLengths();
  intrinsic->requireEdgeLengths();
  for (Edge e : mesh->edges()) EXPECT_DOUBLE_EQ(intrinsic->edgeLengths[e], geometry->edgeLengths[e]);
  expectGcProperties(*data, *mesh);

  if (name.find("binary") != std::string::npos) {
    VertexData<Vector3> p(expectedMesh);
    for (Vertex v : expectedMesh.vertices()) p[v] = positions[v.getIndex()];
    VertexPositionGeometry expectedGeometry(expectedMesh, p);
    RichSurfaceMeshData ours(expectedMesh);
    ours.addMeshConnectivity();
    ours.addGeometry(expectedGeometry);
    ours.addIntrinsicGeometry(expectedGeometry);
    addGcProperties(ours, expectedMesh);
    EXPECT_EQ(withoutCommentLines(toBytes(ours)), withoutCommentLines(readFileBytes(path)));
  }
}

TEST(RichSurfaceMeshData, ReadsFilesWrittenByGeometryCentral) {
  ManifoldSurfaceMesh grid(gcGridPolygons());
  checkGcFile("gc_grid_binary.ply", grid, gcGridPositions(), true);
  checkGcFile("gc_grid_ascii.ply", grid, gcGridPositions(), true);
  SurfaceMesh nonManifold(gcNonManifoldPolygons());
  checkGcFile("gc_nonmanifold_binary.ply", nonManifold, gcNonManifoldPositions(), false);
  ManifoldSurfaceMesh delta(deltaPolygons(), deltaTwins());
  checkGcFile("gc_delta_sphere_binary.ply", delta, {{0, 0, 1}, {1, 0, 0}, {-1, 0, 0}, {0, 0, -1}}, true);
}

// ---------------------------------------------------------------- errors

template <typename F>
std::string errorOf(F f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error";
  return "";
}

#define EXPECT_CONTAINS(text, part) EXPECT_NE(std::string(text).find(part), std::string::npos) << (text)

TEST(RichSurfaceMeshData, PropertyErrorsNameThePropertyAndTheElementKind) {
  auto [mesh, geometry] = meshq_test::makeManifold(meshq_test::planarGrid(2, 2));
  RichSurfaceMeshData data(*mesh);
  data.addGeometry(*geometry);
  std::string e = errorOf([&] { data.getVertexProperty<double>("nope"); });
  EXPECT_CONTAINS(e, "no property 'nope' on the vertices");
  EXPECT_CONTAINS(e, "x, y, z");
  e = errorOf([&] { data.getBoundaryLoopProperty<double>("len"); });
  EXPECT_CONTAINS(e, "no property 'len' on the boundary loops: the file has no element 'boundaryloop'");
  e = errorOf([&] { data.getVertexProperty<float>("x"); });
  EXPECT_CONTAINS(e, "property 'x' of PLY element 'vertex' has type double, which does not read exactly as float");
  e = errorOf([&] { data.getVertexProperty<std::vector<double>>("x"); });
  EXPECT_CONTAINS(e, "is a scalar, not a list");
  e = errorOf([&] { data.getVertexColors(); });
  EXPECT_CONTAINS(e, "no vertex colors");

  // A file for another mesh: the record count differs.
  std::istringstream in(toBytes(data));
  auto [other, otherGeometry] = meshq_test::makeManifold(meshq_test::planarGrid(3, 2));
  RichSurfaceMeshData wrong(*other, in);
  e = errorOf([&] { wrong.getGeometry(); });
  EXPECT_CONTAINS(e, "element 'vertex' has 9 records but the mesh has 12 vertices");
  e = errorOf([&] { wrong.addVertexProperty("w", VertexData<double>(*other)); });
  EXPECT_CONTAINS(e, "element 'vertex' has 9 records");
  e = errorOf([&] { data.addVertexProperty("bad name", VertexData<double>(*mesh)); });
  EXPECT_CONTAINS(e, "invalid property name 'bad name'");
}

TEST(RichSurfaceMeshData, MalformedFilesGiveClearErrors) {
  auto [mesh, geometry] = meshq_test::makeManifold(meshq_test::planarGrid(2, 2));
  RichSurfaceMeshData data(*mesh);
  data.addMeshConnectivity();
  data.addGeometry(*geometry);
  const std::string bytes = toBytes(data);
  TempDir dir;

  // Truncated body, named by file.
  const std::string truncated = dir.write("truncated.ply", bytes.substr(0, bytes.size() - 5));
  std::string e = errorOf([&] { RichSurfaceMeshData::readMeshAndData(truncated); });
  EXPECT_CONTAINS(e, truncated + ", ");
  EXPECT_CONTAINS(e, "truncated");
  // Data after the last element.
  const std::string longer = dir.write("longer.ply", bytes + "xyz");
  e = errorOf([&] { RichSurfaceMeshData::readMeshAndData(longer); });
  EXPECT_CONTAINS(e, "3 unexpected bytes after the last element");
  // An ASCII value that does not fit its type.
  const std::string ascii = "ply\nformat ascii 1.0\nelement vertex 1\nproperty uchar red\nend_header\n300\n";
  std::istringstream in(ascii);
  e = errorOf([&] { PlyData p(in); });
  EXPECT_CONTAINS(e, "<stream>, line 6: element 'vertex' record 0 of 1: the value of property 'red' is 300, which is "
                     "not a uchar value");
  // No connectivity.
  RichSurfaceMeshData plain(*mesh);
  plain.addGeometry(*geometry);
  std::istringstream in2(toBytes(plain));
  e = errorOf([&] { RichSurfaceMeshData::readMeshAndData(in2); });
  EXPECT_CONTAINS(e, "<stream>: the file holds no mesh connectivity");

  // Broken connectivity: an index out of range, a next() cycle through another face, a file
  // numbered differently from a freshly built mesh.
  auto reread = [&](const std::function<void(PlyData&)>& edit) {
    PlyData p = data.plyData;
    edit(p);
    std::ostringstream out;
    p.write(out);
    std::istringstream back(out.str());
    return errorOf([&] { RichSurfaceMeshData::readManifoldMeshAndData(back); });
  };
  auto heNext = [](PlyData& p) -> std::vector<double>& {
    PlyElement& he = p.getElement("gc_internal_halfedge");
    for (PlyProperty& prop : he.properties) {
      if (prop.name == "gc_internal_heNextArr") return prop.values;
    }
    throw std::logic_error("no heNext");
  };
  e = reread([&](PlyData& p) { heNext(p)[3] = 1000; });
  EXPECT_CONTAINS(e, "gc_internal_heNextArr[3] = 1000 is out of range");
  e = reread([&](PlyData& p) {
    const std::vector<double>& f = p.getElement("gc_internal_face").properties[0].values;
    heNext(p)[size_t(f[0])] = f[1]; // face 0's first side leads into face 1
  });
  EXPECT_CONTAINS(e, "the next() cycle of face 0 reaches halfedge");
  EXPECT_CONTAINS(e, "whose face is 1");
  e = reread([&](PlyData& p) {
    // Face 0 starting at its second side: a valid mesh, numbered differently.
    PlyProperty& f = p.getElement("gc_internal_face").properties[0];
    f.values[0] = heNext(p)[size_t(f.values[0])];
  });
  EXPECT_CONTAINS(e, "in the file but");
  EXPECT_CONTAINS(e, "in the mesh rebuilt from the stored faces");
  e = reread([&](PlyData& p) {
    PlyElement& he = p.getElement("gc_internal_halfedge");
    he.properties.erase(he.properties.begin() + 2); // heVertexArr
  });
  EXPECT_CONTAINS(e, "has no property 'gc_internal_heVertexArr'");
  e = reread([&](PlyData& p) { p.getElement("gc_internal_vertex").properties[0].values[0] = 4294967295.; });
  EXPECT_CONTAINS(e, "marks a deleted element");
}

TEST(RichSurfaceMeshData, WritingChecksTheData) {
  PlyData ply;
  ply.addElement("vertex", 2);
  EXPECT_CONTAINS(errorOf([&] { ply.addElement("vertex", 1); }), "element 'vertex' already exists");
  EXPECT_CONTAINS(errorOf([&] { ply.getElement("vertex").addProperty<double>("a", {1.}); }),
                  "property 'a' has 1 value for 2 records");
  ply.getElement("vertex").addProperty<double>("a", {1., std::nan("")});
  std::ostringstream out;
  EXPECT_CONTAINS(errorOf([&] { ply.write(out, PlyDataFormat::ASCII); }), "is not finite");
  std::ostringstream bin;
  ply.write(bin, PlyDataFormat::Binary); // binary holds NaN
  std::istringstream in(bin.str());
  EXPECT_TRUE(std::isnan(PlyData(in).getElement("vertex").getProperty<double>("a")[1]));
  ply.getElement("vertex").properties[0].type = PlyScalarType::UInt8;
  ply.getElement("vertex").properties[0].values = {1., 256.};
  EXPECT_CONTAINS(errorOf([&] { ply.write(out, PlyDataFormat::Binary); }), "value 1 (256) is not a uchar value");
  EXPECT_CONTAINS(errorOf([&] { ply.getElement("face"); }), "no element 'face' (its elements: vertex)");
}

} // namespace
