// The one OBJ writer (io::writeObj), through both of its callers: SimplePolygonMesh / meshio and
// the legacy WavefrontOBJ::write with per-corner texture coordinates and normals. The file is read
// back line by line here, independently of meshq's OBJ reader: every f record's v, vt and vn
// indices must name the corner's vertex position, texture coordinate and normal.

#include "geometrycentral/surface/meshio.h"
#include "geometrycentral/surface/surface_mesh_factories.h"

#include "io_test_helpers.h"

#include <array>
#include <fstream>
#include <stdexcept>

using namespace meshq_io_test;
using namespace geometrycentral;
using namespace geometrycentral::surface;

namespace {

struct ObjText {
  std::vector<Vector3> v, vn;
  std::vector<Vector2> vt;
  // Per face, per corner: the 1-based v, vt, vn indices (0 when absent).
  std::vector<std::vector<std::array<size_t, 3>>> faces;
};

// Parses the records the writer emits: v, vt, vn and f with v, v/t, v//n or v/t/n corners.
ObjText parseObjText(const std::string& text) {
  ObjText obj;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::istringstream fields(line);
    std::string keyword;
    fields >> keyword;
    if (keyword == "v") {
      Vector3 p;
      fields >> p.x >> p.y >> p.z;
      obj.v.push_back(p);
    } else if (keyword == "vt") {
      Vector2 t;
      fields >> t.x >> t.y;
      obj.vt.push_back(t);
    } else if (keyword == "vn") {
      Vector3 n;
      fields >> n.x >> n.y >> n.z;
      obj.vn.push_back(n);
    } else if (keyword == "f") {
      std::vector<std::array<size_t, 3>> face;
      for (std::string corner; fields >> corner;) {
        std::array<size_t, 3> index{0, 0, 0};
        size_t k = 0, start = 0;
        for (size_t i = 0; i <= corner.size(); i++) {
          if (i == corner.size() || corner[i] == '/') {
            if (i > start) index[k] = std::stoul(corner.substr(start, i - start));
            k++;
            start = i + 1;
          }
        }
        face.push_back(index);
      }
      obj.faces.push_back(face);
    }
  }
  return obj;
}

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A square pyramid: one quad and four triangles, so corner numbering crosses faces of two degrees.
const std::vector<std::vector<size_t>> kPyramid = {{0, 3, 2, 1}, {0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};
const std::vector<Vector3> kPyramidPositions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, 0.75}};

} // namespace

TEST(IoObjWriter, LegacyWriterNamesEachCornersTexCoordAndNormal) {
  auto [mesh, geometry] = makeManifoldSurfaceMeshAndGeometry(kPyramid, kPyramidPositions);
  CornerData<Vector2> uv(*mesh);
  CornerData<Vector3> normal(*mesh);
  for (Corner c : mesh->corners()) {
    double i = double(c.getIndex());
    uv[c] = Vector2{0.25 * i, -i};
    normal[c] = Vector3{i, 1. / (i + 3.), -0.5 * i};
  }
  TempDir dir;
  for (int variant = 0; variant < 3; variant++) { // uv + normals, normals only, uv only
    SCOPED_TRACE(variant);
    std::string path = dir.file("pyramid" + std::to_string(variant) + ".obj");
    bool written = variant == 0   ? WavefrontOBJ::write(path, *geometry, uv, normal)
                   : variant == 1 ? WavefrontOBJ::write(path, *geometry, normal)
                                  : WavefrontOBJ::write(path, *geometry, uv);
    ASSERT_TRUE(written);
    ObjText obj = parseObjText(readText(path));
    const bool withUV = variant != 1, withNormals = variant != 2;
    ASSERT_EQ(obj.v.size(), mesh->nVertices());
    EXPECT_EQ(obj.vt.size(), withUV ? mesh->nCorners() : 0u);
    EXPECT_EQ(obj.vn.size(), withNormals ? mesh->nCorners() : 0u);
    ASSERT_EQ(obj.faces.size(), mesh->nFaces());
    size_t f = 0;
    for (Face face : mesh->faces()) {
      size_t k = 0;
      ASSERT_EQ(obj.faces[f].size(), face.degree());
      for (Halfedge h : face.adjacentHalfedges()) {
        const std::array<size_t, 3>& index = obj.faces[f][k++];
        ASSERT_GE(index[0], 1u);
        EXPECT_EQ(obj.v[index[0] - 1], geometry->vertexPositions[h.vertex()]);
        if (withUV) {
          ASSERT_GE(index[1], 1u);
          EXPECT_EQ(obj.vt[index[1] - 1], uv[h.corner()]);
        } else {
          EXPECT_EQ(index[1], 0u);
        }
        if (withNormals) {
          ASSERT_GE(index[2], 1u);
          EXPECT_EQ(obj.vn[index[2] - 1], normal[h.corner()]);
        } else {
          EXPECT_EQ(index[2], 0u);
        }
      }
      f++;
    }
  }
}

TEST(IoObjWriter, SoupWriterRoundTripsAndChecksTheNormalCount) {
  SimplePolygonMesh soup(kPyramid, kPyramidPositions);
  std::string text = writeToString(soup, "obj");
  ObjText obj = parseObjText(text);
  EXPECT_EQ(obj.v, kPyramidPositions);
  EXPECT_TRUE(obj.vt.empty());
  EXPECT_TRUE(obj.vn.empty());
  ASSERT_EQ(obj.faces.size(), kPyramid.size());
  for (size_t f = 0; f < kPyramid.size(); f++) {
    ASSERT_EQ(obj.faces[f].size(), kPyramid[f].size());
    for (size_t k = 0; k < kPyramid[f].size(); k++) {
      EXPECT_EQ(obj.faces[f][k], (std::array<size_t, 3>{kPyramid[f][k] + 1, 0, 0}));
    }
  }
  expectSameMesh(soup, parse(text, "obj"));
  std::ostringstream out;
  EXPECT_THROW(io::writeObj(soup, out, std::vector<Vector3>(3)), std::runtime_error); // 16 corners
}
