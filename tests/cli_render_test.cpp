// `meshq render`: the PNG is decoded with libpng and checked for its size, real content (the
// surface fills the view, many distinct colours, a title), the colour bar (present, with the end
// colours of the map the data calls for), the grey used for NaN, and determinism.

#include "cli_test_helpers.h"

#include <png.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>

#include "geometrycentral/surface/meshio.h"
#include "geometrycentral/utilities/utilities.h"

namespace meshq_cli_test {
namespace {

struct Picture {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
  std::array<int, 3> at(int x, int y) const {
    const unsigned char* p = &rgb[3 * (size_t(y) * width + x)];
    return {p[0], p[1], p[2]};
  }
};

Picture decodePng(const std::string& path) {
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str())) throw std::runtime_error("not a PNG: " + path);
  image.format = PNG_FORMAT_RGB;
  Picture picture;
  picture.width = int(image.width);
  picture.height = int(image.height);
  picture.rgb.resize(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, picture.rgb.data(), 0, nullptr)) {
    throw std::runtime_error("PNG decoding failed: " + path);
  }
  return picture;
}

int distance(std::array<int, 3> a, std::array<int, 3> b) {
  return std::max({std::abs(a[0] - b[0]), std::abs(a[1] - b[1]), std::abs(a[2] - b[2])});
}

// The colour bar: the longest vertical run, in the right third of the picture, of rows that are
// uniform over 6 pixels, differ from the background and change smoothly from one row to the next.
struct ColourBar {
  int x = -1, top = 0, bottom = 0; // bottom exclusive
};
ColourBar findColourBar(const Picture& p) {
  auto barRow = [&](int x, int y) {
    for (int k = 1; k < 6; k++) {
      if (p.at(x + k, y) != p.at(x, y)) return false;
    }
    return distance(p.at(x, y), p.at(0, y)) > 12;
  };
  ColourBar best;
  for (int x = 2 * p.width / 3; x + 6 < p.width; x++) {
    int start = 0;
    for (int y = 1; y <= p.height; y++) {
      bool continues = y < p.height && barRow(x, y) && barRow(x, y - 1) && distance(p.at(x, y), p.at(x, y - 1)) <= 12;
      if (!continues) {
        if (y - start > best.bottom - best.top) best = {x, start, y};
        start = y;
      }
    }
  }
  return best;
}

// Pixels that differ from the background (which depends only on the row, and fills column 0).
struct Coverage {
  int minX, maxX, minY, maxY;
  size_t count;
};
Coverage surfaceCoverage(const Picture& p, int xEnd, int yBegin) {
  Coverage c{p.width, -1, p.height, -1, 0};
  for (int y = yBegin; y < p.height; y++) {
    for (int x = 0; x < xEnd; x++) {
      if (distance(p.at(x, y), p.at(0, y)) > 12) {
        c.count++;
        c.minX = std::min(c.minX, x);
        c.maxX = std::max(c.maxX, x);
        c.minY = std::min(c.minY, y);
        c.maxY = std::max(c.maxY, y);
      }
    }
  }
  return c;
}

size_t distinctColours(const Picture& p) {
  std::set<int> colours;
  for (size_t i = 0; i < p.rgb.size(); i += 3) colours.insert(p.rgb[i] << 16 | p.rgb[i + 1] << 8 | p.rgb[i + 2]);
  return colours.size();
}

class CliRender : public ::testing::Test {
protected:
  CliResult render(const std::string& meshName, const TestMesh& mesh, const std::string& quantity,
                   const std::string& output, std::vector<std::string> extra = {}) {
    std::string meshPath = dir.path(meshName);
    if (!fs::exists(meshPath)) writeObj(meshPath, mesh);
    std::vector<std::string> args = {"render", meshPath, "--quantity", quantity, "--output", dir.path(output)};
    args.insert(args.end(), extra.begin(), extra.end());
    return runCli(args);
  }
  TempDir dir;
};

// "0,<x>" with x to 17 digits, for --range.
std::string rangeUpTo(double x) {
  char text[64];
  std::snprintf(text, sizeof text, "0,%.17g", x);
  return text;
}

// Two regular icosahedra side by side, of circumradius 1 (left, centred at x = −2) and 2 (right, at
// x = +3). Every vertex has the same angle defect π/3, so the integrated Gaussian curvature is one
// value on both, while per unit area it is 4 times larger on the small one (dual areas scale as
// r²); edge lengths are twice as long on the big one.
TestMesh twoIcosahedra() {
  TestMesh small = meshq_test::icosahedron(), both;
  for (int k = 0; k < 2; k++) {
    const double scale = k == 0 ? 1. : 2., shift = k == 0 ? -2. : 3.;
    size_t offset = both.positions.size();
    for (const geometrycentral::Vector3& p : small.positions) {
      both.positions.push_back(p * scale + geometrycentral::Vector3{shift, 0., 0.});
    }
    for (std::vector<size_t> f : small.polygons) {
      for (size_t& v : f) v += offset;
      both.polygons.push_back(f);
    }
  }
  return both;
}

// The brightness (sum of channels) at the centre of the surface's bounding box left and right of
// the split column. Seen head-on (--view 0,0) the centre of an icosahedron is the midpoint of a
// front edge whose ends carry the same value, and both icosahedra show their faces at the same
// angles, so the shading is the same: the ratio of the two is the ratio of the mapped values.
std::pair<int, int> centreBrightnessLeftAndRight(const Picture& p, int split, int xEnd, int yBegin) {
  auto centreBrightness = [&](int x0, int x1) {
    Coverage c{p.width, -1, p.height, -1, 0};
    for (int y = yBegin; y < p.height; y++) {
      for (int x = x0; x < x1; x++) {
        if (distance(p.at(x, y), p.at(0, y)) <= 12) continue;
        c.minX = std::min(c.minX, x), c.maxX = std::max(c.maxX, x);
        c.minY = std::min(c.minY, y), c.maxY = std::max(c.maxY, y);
      }
    }
    std::array<int, 3> centre = p.at((c.minX + c.maxX) / 2, (c.minY + c.maxY) / 2);
    return centre[0] + centre[1] + centre[2];
  };
  return {centreBrightness(0, split), centreBrightness(split, xEnd)};
}

// The split between the two icosahedra: the middle of the widest run of background columns.
int gapColumn(const Picture& p, int xEnd, int yBegin) {
  int bestStart = 0, bestLength = 0, start = -1;
  for (int x = 0; x <= xEnd; x++) {
    bool empty = x < xEnd;
    for (int y = yBegin; y < p.height && empty; y++) empty = distance(p.at(x, y), p.at(0, y)) <= 12;
    if (empty && start < 0) start = x;
    if (!empty && start >= 0) {
      // Only gaps with surface on both sides.
      if (start > 0 && x < xEnd && x - start > bestLength) bestStart = start, bestLength = x - start;
      start = -1;
    }
  }
  return bestStart + bestLength / 2;
}

// Integrated curvatures are drawn per unit area by default (the title says so); --integrated
// keeps them. Checked by the brightness of each icosahedron under the grey map over a given range:
// the range [0, K_small / 0.8] puts the small one at 0.8 grey (not white, which would merge with
// the background) and the big one at a quarter of that per area, both at the same grey when
// integrated.
TEST_F(CliRender, IntegratedCurvaturesAreDrawnPerUnitAreaByDefault) {
  const std::string mesh = dir.path("two.obj");
  writeObj(mesh, twoIcosahedra());
  auto [m, geometry] = geometrycentral::surface::readSurfaceMesh(mesh);
  MESHQ_CLI_COMPUTE_OR_SKIP(geometry->requireVertexDualAreas());
  MESHQ_CLI_COMPUTE_OR_SKIP(geometry->requireVertexGaussianCurvatures());
  geometrycentral::surface::Vertex first = m->vertex(0); // on the small icosahedron
  const double smallK = geometry->vertexGaussianCurvatures[first] / geometry->vertexDualAreas[first];
  EXPECT_NEAR(geometry->vertexGaussianCurvatures[first], geometrycentral::PI / 3., 1e-12);

  const std::string range = rangeUpTo(smallK / 0.8);
  CliResult r = render("two.obj", {}, "vertexGaussianCurvatures", "area.png",
                       {"--range", range, "--colormap", "greys", "--view", "0,0", "--edges", "off"});
  ASSERT_TRUE(succeeded(r));
  EXPECT_NE(r.out.find("vertexGaussianCurvatures / vertexDualAreas"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("per unit area"), std::string::npos) << r.out;
  Picture area = decodePng(dir.path("area.png"));
  ColourBar bar = findColourBar(area);
  ASSERT_GE(bar.x, 0);
  int split = gapColumn(area, bar.x - 40, area.height / 10);
  auto [smallBright, bigBright] = centreBrightnessLeftAndRight(area, split, bar.x - 40, area.height / 10);
  ASSERT_GT(smallBright, 450); // 0.8 × 255 per channel, lit almost head-on
  EXPECT_NEAR(double(bigBright) / smallBright, 0.25, 0.03);

  r = render("two.obj", {}, "vertexGaussianCurvatures", "integrated.png",
             {"--integrated", "--range", rangeUpTo(geometrycentral::PI / 3. / 0.8), "--colormap", "greys", "--view",
              "0,0", "--edges", "off"});
  ASSERT_TRUE(succeeded(r));
  EXPECT_NE(r.out.find("integrated over the dual cells"), std::string::npos) << r.out;
  Picture integrated = decodePng(dir.path("integrated.png"));
  auto [smallIntegrated, bigIntegrated] = centreBrightnessLeftAndRight(integrated, split, bar.x - 40, area.height / 10);
  EXPECT_NEAR(double(bigIntegrated) / smallIntegrated, 1., 0.03);
  EXPECT_GT(smallIntegrated, 450);

  // Edge lengths averaged to the vertices: the big icosahedron's are twice as long.
  r = render("two.obj", {}, "edgeLengths", "edges.png",
             {"--range", rangeUpTo(2. * 4. / std::sqrt(10. + 2. * std::sqrt(5.)) / 0.8), "--colormap", "greys",
              "--view", "0,0", "--edges", "off"});
  ASSERT_TRUE(succeeded(r));
  EXPECT_NE(r.out.find("edge values averaged to vertices"), std::string::npos) << r.out;
  Picture edges = decodePng(dir.path("edges.png"));
  auto [smallEdges, bigEdges] = centreBrightnessLeftAndRight(edges, split, bar.x - 40, area.height / 10);
  EXPECT_NEAR(double(smallEdges) / bigEdges, 0.5, 0.03);
  r = render("two.obj", {}, "cornerAngles", "corners.png", {"--average-to", "faces", "--quiet"});
  EXPECT_TRUE(succeeded(r));
  r = render("two.obj", {}, "halfedgeCotanWeights", "halfedges.png", {});
  ASSERT_TRUE(succeeded(r));
  EXPECT_NE(r.out.find("halfedge values averaged to vertices"), std::string::npos) << r.out;
}

// A given --range fixes the colour bar: the same bar and labels for two different meshes (so their
// pictures share one scale), a different one for another range; values outside are clamped.
TEST_F(CliRender, AGivenRangeGivesTheSameColourBarForDifferentMeshes) {
  auto barPanel = [](const Picture& p, int x0) {
    std::vector<std::array<int, 3>> pixels;
    for (int y = 0; y < p.height; y++) {
      for (int x = x0; x < p.width; x++) pixels.push_back(p.at(x, y));
    }
    return pixels;
  };
  ASSERT_TRUE(succeeded(
      render("sphere.obj", meshq_test::icosphere(2), "vertexDualAreas", "a.png", {"--range", "0,0.1", "--quiet"})));
  CliResult r =
      render("torus.obj", meshq_test::torus(3., 1., 24, 12), "vertexDualAreas", "b.png", {"--range", "0,0.1"});
  ASSERT_TRUE(succeeded(r));
  EXPECT_NE(r.out.find("colour map over [0, 0.1] (given)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("288 values clamped"), std::string::npos) << r.out; // every dual area of this torus is > 0.1
  ASSERT_TRUE(succeeded(render("torus.obj", {}, "vertexDualAreas", "c.png", {"--range", "0,0.2", "--quiet"})));
  ASSERT_TRUE(succeeded(render("torus.obj", {}, "vertexDualAreas", "d.png", {"--quiet"})));
  Picture a = decodePng(dir.path("a.png")), b = decodePng(dir.path("b.png")), c = decodePng(dir.path("c.png")),
          d = decodePng(dir.path("d.png"));
  ColourBar bar = findColourBar(a);
  ASSERT_GE(bar.x, 0);
  EXPECT_EQ(findColourBar(b).x, bar.x);
  EXPECT_TRUE(barPanel(a, bar.x - 2) == barPanel(b, bar.x - 2)) << "same range, different colour bar";
  EXPECT_FALSE(barPanel(a, bar.x - 2) == barPanel(c, bar.x - 2)) << "the labels should differ for another range";
  EXPECT_FALSE(barPanel(b, bar.x - 2) == barPanel(d, bar.x - 2));
  // The torus is clamped to the top colour of viridis (yellow), shaded.
  Coverage cov = surfaceCoverage(b, bar.x - 60, 60);
  size_t yellow = 0;
  for (int y = cov.minY; y <= cov.maxY; y++) {
    for (int x = cov.minX; x <= cov.maxX; x++) {
      std::array<int, 3> q = b.at(x, y);
      yellow += q[0] > 2 * q[2] + 20 && q[1] > 2 * q[2] + 20;
    }
  }
  EXPECT_GT(yellow, cov.count / 2);
  for (const char* bad : {"1,0", "0,0", "0,inf", "nan,1"}) {
    r = render("torus.obj", {}, "vertexDualAreas", "e.png", {"--range", bad});
    EXPECT_EQ(r.exitCode, 2) << bad;
    EXPECT_NE(r.err.find("--range"), std::string::npos) << r.err;
  }
  r = render("torus.obj", {}, "vertexDualAreas", "e.png", {"--integrated"});
  EXPECT_EQ(r.exitCode, 2);
  r = render("torus.obj", {}, "vertexDualAreas", "e.png", {"--average-to", "faces"});
  EXPECT_EQ(r.exitCode, 2);
  r = render("torus.obj", {}, "vertexDualAreas", "e.png", {"--colormap", "jet"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_FALSE(fs::exists(dir.path("e.png")));
}

// A flat mesh's curvatures are zero up to rounding: one colour and a caption saying so, not a
// full-range map of the rounding errors.
TEST_F(CliRender, RoundingNoiseIsDrawnAsOneColourWithACaption) {
  TestMesh grid = meshq_test::planarGrid(12, 9);
  for (geometrycentral::Vector3& p : grid.positions) {
    p = geometrycentral::Vector3{0.37 * p.x + 0.11 * p.y, 0.91 * p.y, 0.};
  }
  CliResult r = render("flat.obj", grid, "vertexGaussianCurvatures", "flat.png", {"--edges", "off"});
  ASSERT_TRUE(succeeded(r));
  EXPECT_TRUE(r.out.find("values are rounding noise") != std::string::npos ||
              r.out.find("all values are exactly 0") != std::string::npos)
      << r.out;
  Picture p = decodePng(dir.path("flat.png"));
  ColourBar bar = findColourBar(p);
  ASSERT_GE(bar.x, 0);
  EXPECT_EQ(p.at(bar.x, bar.top), p.at(bar.x, bar.bottom - 1)); // a single-colour bar
  EXPECT_LE(distance(p.at(bar.x, bar.top), {221, 221, 221}), 2); // the diverging map's neutral middle
  Coverage c = surfaceCoverage(p, bar.x - 60, p.height / 8);
  ASSERT_GT(c.count, 10000u);
  size_t tinted = 0;
  for (int y = c.minY; y <= c.maxY; y++) {
    for (int x = c.minX; x <= c.maxX; x++) {
      std::array<int, 3> q = p.at(x, y);
      tinted += std::abs(q[0] - q[2]) > 12;
    }
  }
  EXPECT_EQ(tinted, 0u) << "the rounding errors are drawn in colour";
  // The caption, in its warning colour, under the title.
  size_t caption = 0;
  for (int y = 0; y < p.height / 8; y++) {
    for (int x = 0; x < p.width / 2; x++) caption += distance(p.at(x, y), {170, 40, 20}) < 30;
  }
  EXPECT_GT(caption, 30u);
}

TEST_F(CliRender, SignedDataUsesTheDivergingMapWithAColourBar) {
  // Gaussian curvature of a torus: negative inside, positive outside.
  CliResult r = render("torus.obj", meshq_test::torus(3., 1., 48, 24), "vertexGaussianCurvatures", "k.png",
                       {"--size", "640x480", "--view", "20,50"});
  if (r.err.find("not implemented") != std::string::npos) GTEST_SKIP() << r.err;
  ASSERT_TRUE(succeeded(r));
  EXPECT_NE(r.out.find("2nd-98th percentiles"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("diverging colour map"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("symmetric about 0"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("wrote " + dir.path("k.png") + " (640 x 480)"), std::string::npos) << r.out;

  Picture p = decodePng(dir.path("k.png"));
  ASSERT_EQ(p.width, 640);
  ASSERT_EQ(p.height, 480);
  EXPECT_GT(distinctColours(p), 500u);

  ColourBar bar = findColourBar(p);
  ASSERT_GE(bar.x, 0);
  EXPECT_GT(bar.bottom - bar.top, p.height / 2) << "colour bar too short";
  // Cool-to-warm: dark red at the top (high), blue at the bottom, light grey in the middle.
  EXPECT_LE(distance(p.at(bar.x, bar.top), {180, 4, 38}), 12);
  EXPECT_LE(distance(p.at(bar.x, bar.bottom - 1), {59, 76, 192}), 12);
  EXPECT_LE(distance(p.at(bar.x, (bar.top + bar.bottom) / 2), {221, 221, 221}), 12);

  // The surface fills the view left of the bar: its bounding box spans most of the width or the
  // height, without touching the picture's border.
  Coverage c = surfaceCoverage(p, bar.x - 40, p.height / 10);
  EXPECT_GT(c.count, size_t(p.width * p.height / 6));
  EXPECT_GT(c.minX, 0);
  EXPECT_LT(c.maxY, p.height - 1);
  EXPECT_TRUE(c.maxX - c.minX > 0.8 * (bar.x - 40) || c.maxY - c.minY > 0.75 * p.height)
      << c.minX << ".." << c.maxX << " x " << c.minY << ".." << c.maxY;
  // Red (positive K, outer side) and blue (negative K, inner side) both appear on the surface.
  size_t reddish = 0, bluish = 0;
  for (int y = c.minY; y <= c.maxY; y++) {
    for (int x = c.minX; x <= c.maxX; x++) {
      std::array<int, 3> q = p.at(x, y);
      reddish += q[0] > q[2] + 40;
      bluish += q[2] > q[0] + 40;
    }
  }
  EXPECT_GT(reddish, 1000u);
  EXPECT_GT(bluish, 1000u);
  // A title: dark text pixels in the top left corner.
  size_t dark = 0;
  for (int y = 0; y < p.height / 12; y++) {
    for (int x = 0; x < p.width / 3; x++) dark += distance(p.at(x, y), {40, 40, 48}) < 30;
  }
  EXPECT_GT(dark, 50u);
}

TEST_F(CliRender, PositiveDataUsesTheSequentialMap) {
  CliResult r = render("sphere.obj", meshq_test::icosphere(3), "vertexDualAreas", "a.png", {"--size", "400x300"});
  if (r.err.find("not implemented") != std::string::npos) GTEST_SKIP() << r.err;
  ASSERT_TRUE(succeeded(r));
  EXPECT_NE(r.out.find("sequential colour map"), std::string::npos) << r.out;
  Picture p = decodePng(dir.path("a.png"));
  ASSERT_EQ(p.width, 400);
  ASSERT_EQ(p.height, 300);
  ColourBar bar = findColourBar(p);
  ASSERT_GE(bar.x, 0);
  EXPECT_GT(bar.bottom - bar.top, p.height / 2);
  // Viridis: yellow at the top, dark purple at the bottom.
  EXPECT_LE(distance(p.at(bar.x, bar.top), {253, 231, 37}), 12);
  EXPECT_LE(distance(p.at(bar.x, bar.bottom - 1), {68, 1, 84}), 12);
  EXPECT_GT(distinctColours(p), 200u);
}

TEST_F(CliRender, PerFaceConstantFieldIsOneColourAndEdgesCanBeDrawn) {
  // Every face of the unit cube has area 1: a single-value range, drawn in the map's middle colour.
  CliResult r = render("cube.obj", meshq_test::cubeQuads(), "faceAreas", "plain.png", {"--edges", "off"});
  ASSERT_TRUE(succeeded(r));
  EXPECT_NE(r.out.find("per face, flat"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("[1, 1]"), std::string::npos) << r.out;
  Picture plain = decodePng(dir.path("plain.png"));
  EXPECT_EQ(plain.width, 800);
  EXPECT_EQ(plain.height, 600);
  ColourBar bar = findColourBar(plain);
  ASSERT_GE(bar.x, 0);
  EXPECT_LE(distance(plain.at(bar.x, bar.top), {33, 145, 140}), 12); // viridis(0.5), the whole bar
  EXPECT_LE(distance(plain.at(bar.x, bar.bottom - 1), {33, 145, 140}), 12);
  // Shaded teal on the surface: green and blue channels above red wherever the surface is.
  Coverage c = surfaceCoverage(plain, bar.x - 60, 60);
  ASSERT_GT(c.count, 10000u);
  size_t teal = 0;
  for (int y = c.minY; y <= c.maxY; y++) {
    for (int x = c.minX; x <= c.maxX; x++) {
      std::array<int, 3> q = plain.at(x, y);
      teal += q[1] > q[0] + 20 && q[2] > q[0] + 20;
    }
  }
  EXPECT_GT(teal, c.count * 8 / 10);

  // Polygon sides as lines: a flat grid of unit-area quads, with and without edges.
  TestMesh grid = meshq_test::planarQuadGrid(4, 4);
  ASSERT_TRUE(succeeded(render("grid.obj", grid, "faceAreas", "edges.png", {"--edges", "on", "--quiet"})));
  ASSERT_TRUE(succeeded(render("grid.obj", grid, "faceAreas", "noedges.png", {"--edges", "off", "--quiet"})));
  Picture with = decodePng(dir.path("edges.png")), without = decodePng(dir.path("noedges.png"));
  size_t darker = 0;
  for (size_t i = 0; i < with.rgb.size(); i += 3) darker += with.rgb[i + 1] + 30 < without.rgb[i + 1];
  EXPECT_GT(darker, 2000u) << "edge lines expected"; // 3 + 3 interior lines across the grid, and the border
}

TEST_F(CliRender, NanValuesAreGreyWithASwatch) {
  // interiorVertexIndices has no value (NaN) on the 24 boundary vertices of a 6 × 6 grid.
  CliResult r = render("grid.obj", meshq_test::planarGrid(6, 6), "interiorVertexIndices", "nan.png");
  ASSERT_TRUE(succeeded(r));
  EXPECT_NE(r.out.find("24 non-finite drawn grey"), std::string::npos) << r.out;
  Picture p = decodePng(dir.path("nan.png"));
  ColourBar bar = findColourBar(p);
  ASSERT_GE(bar.x, 0);
  // The swatch: a block of (128, 128, 128) below the bar.
  size_t swatch = 0;
  for (int y = bar.bottom; y < p.height; y++) {
    for (int x = bar.x - 20; x < bar.x + 20; x++) swatch += distance(p.at(x, y), {128, 128, 128}) == 0;
  }
  EXPECT_GT(swatch, 100u);
  // Triangles touching the boundary are grey (shaded): many pixels with r = g = b on the surface.
  Coverage c = surfaceCoverage(p, bar.x - 60, 60);
  size_t grey = 0;
  for (int y = c.minY; y <= c.maxY; y++) {
    for (int x = c.minX; x <= c.maxX; x++) {
      std::array<int, 3> q = p.at(x, y);
      grey += q[0] == q[1] && q[1] == q[2] && q[0] < 160;
    }
  }
  EXPECT_GT(grey, 5000u);
}

TEST_F(CliRender, NoFiniteValueAtAllGivesAGreyPicture) {
  // Every vertex of a lone triangle is on the boundary: interiorVertexIndices is NaN everywhere.
  CliResult r = render("triangle.obj", meshq_test::singleTriangle(), "interiorVertexIndices", "grey.png");
  ASSERT_TRUE(succeeded(r));
  EXPECT_NE(r.out.find("3 non-finite drawn grey"), std::string::npos) << r.out;
  Picture p = decodePng(dir.path("grey.png"));
  ColourBar bar = findColourBar(p);
  ASSERT_GE(bar.x, 0);
  EXPECT_EQ(p.at(bar.x, (bar.top + bar.bottom) / 2), (std::array<int, 3>{128, 128, 128}));
}

// A 16,000-sided polygon is drawn as a fan of 15,998 long, thin triangles, each with a bounding box
// of about half the picture: visiting every box sample took 15 s on a quiet machine (64 s on a
// loaded one); visiting each row's covered span takes about a second (5 s loaded), so the bound
// leaves room for a busy machine and still fails the old rasterizer. The disc must be drawn whole.
TEST_F(CliRender, AManySidedPolygonRendersInTimeProportionalToItsPixels) {
  TestMesh disc;
  const int n = 16000;
  std::vector<size_t> face;
  for (int i = 0; i < n; i++) {
    double t = 2. * geometrycentral::PI * i / n;
    disc.positions.push_back({std::cos(t), std::sin(t), 0.});
    face.push_back(size_t(i));
  }
  disc.polygons.push_back(face);
  const auto start = std::chrono::steady_clock::now();
  CliResult r = render("disc.obj", disc, "faceAreas", "disc.png", {"--view", "0,0", "--quiet"});
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_TRUE(succeeded(r));
  EXPECT_LT(seconds, 10.) << "rendering a 16,000-gon took " << seconds << " s";
  Picture p = decodePng(dir.path("disc.png"));
  ColourBar bar = findColourBar(p);
  ASSERT_GE(bar.x, 0);
  Coverage c = surfaceCoverage(p, bar.x - 60, p.height / 10);
  // Seen head-on, a circle: as wide as tall, covering π/4 of its bounding square.
  const double width = c.maxX - c.minX + 1, height = c.maxY - c.minY + 1;
  EXPECT_NEAR(width / height, 1., 0.02);
  EXPECT_NEAR(double(c.count) / (width * height), geometrycentral::PI / 4., 0.02);
}

TEST_F(CliRender, TheSmallestAndAWidePictureHaveTheirSize) {
  for (const char* size : {"64x64", "1200x200"}) {
    ASSERT_TRUE(succeeded(render("sphere.obj", meshq_test::icosphere(1), "vertexIndices", "s.png", {"--size", size,
                                                                                                 "--quiet"})));
    Picture p = decodePng(dir.path("s.png"));
    EXPECT_EQ(std::to_string(p.width) + "x" + std::to_string(p.height), size);
    EXPECT_GT(distinctColours(p), 20u);
  }
}

// In a small picture the overlays give way to the surface: the colour bar's labels and the
// subtitle are left out, so a sphere in a 96 x 64 picture is about as tall as the picture, not
// squeezed into what a full-size title block and labelled bar would leave (38 x 44 pixels).
TEST_F(CliRender, InSmallPicturesTheOverlaysDoNotCrowdOutTheSurface) {
  ASSERT_TRUE(succeeded(render("sphere.obj", meshq_test::icosphere(3), "vertexDualAreas", "small.png",
                               {"--size", "96x64", "--quiet"})));
  Picture p = decodePng(dir.path("small.png"));
  ASSERT_EQ(p.width, 96);
  ColourBar bar = findColourBar(p);
  ASSERT_GE(bar.x, 0); // still a bar, without labels
  EXPECT_GE(bar.x, 76);
  Coverage c = surfaceCoverage(p, bar.x - 2, 12); // below the title line
  EXPECT_GE(c.maxX - c.minX + 1, 44) << "the sphere is squeezed by the overlays";
  EXPECT_GE(c.maxY - c.minY + 1, 44);
}

// Without --up, a mesh tallest along z is drawn z-up (a y-up camera would look at it lying down,
// from below); the report says which axis was chosen and why.
TEST_F(CliRender, TheUpAxisIsChosenFromTheMeshUnlessGiven) {
  TestMesh tall = meshq_test::cylinder(0.5, 3., 32, 12); // axis z, 3 tall, 1 wide
  CliResult r = render("tall.obj", tall, "vertexIndices", "auto.png", {"--view", "90,0"});
  ASSERT_TRUE(succeeded(r));
  EXPECT_NE(r.out.find("+z up (chosen: the bounding box is tallest along z)"), std::string::npos) << r.out;
  r = render("tall.obj", tall, "vertexIndices", "y.png", {"--view", "90,0", "--up", "y"});
  ASSERT_TRUE(succeeded(r));
  EXPECT_NE(r.out.find("+y up (given)"), std::string::npos) << r.out;
  Picture upright = decodePng(dir.path("auto.png")), lying = decodePng(dir.path("y.png"));
  Coverage a = surfaceCoverage(upright, findColourBar(upright).x - 60, upright.height / 8);
  Coverage b = surfaceCoverage(lying, findColourBar(lying).x - 60, lying.height / 8);
  EXPECT_GT(a.maxY - a.minY, 2 * (a.maxX - a.minX)) << "z-up: the cylinder stands";
  EXPECT_GT(b.maxX - b.minX, 2 * (b.maxY - b.minY)) << "y-up: the cylinder lies";
  // A torus about z is flat along z: y stays up.
  r = render("torus.obj", meshq_test::torus(2., 0.7, 24, 12), "vertexIndices", "t.png", {});
  ASSERT_TRUE(succeeded(r));
  EXPECT_NE(r.out.find("+y up (chosen: the default"), std::string::npos) << r.out;
}

// Without --view, a mesh much longer front to back than across is seen from the side (spot is long
// along z: the default front, +z, would show its rear); with --view the azimuth keeps its default
// front. The report says which front was used and why.
TEST_F(CliRender, TheFrontIsChosenFromTheMeshUnlessAViewIsGiven) {
  TestMesh lying = meshq_test::cylinder(0.5, 3., 32, 12); // axis z, 3 long, 1 across; drawn y-up
  CliResult r = render("lying.obj", lying, "vertexIndices", "auto.png", {"--up", "y"});
  ASSERT_TRUE(succeeded(r));
  EXPECT_NE(r.out.find("front +x (chosen: the bounding box is longest along z"), std::string::npos) << r.out;
  r = render("lying.obj", lying, "vertexIndices", "given.png", {"--up", "y", "--view", "0,0"});
  ASSERT_TRUE(succeeded(r));
  EXPECT_NE(r.out.find("front +z (the default for a given --view)"), std::string::npos) << r.out;
  Picture side = decodePng(dir.path("auto.png")), end = decodePng(dir.path("given.png"));
  Coverage a = surfaceCoverage(side, findColourBar(side).x - 60, side.height / 8);
  Coverage b = surfaceCoverage(end, findColourBar(end).x - 60, end.height / 8);
  EXPECT_GT(a.maxX - a.minX, 2 * (a.maxY - a.minY)) << "chosen front: the long side";
  EXPECT_LT(b.maxX - b.minX, 1.3 * (b.maxY - b.minY)) << "given view 0,0: end-on, a disc";
  // Not much longer one way than the other: the default front.
  r = render("torus.obj", meshq_test::torus(2., 0.7, 24, 12), "vertexIndices", "t.png", {});
  ASSERT_TRUE(succeeded(r));
  EXPECT_NE(r.out.find("front +z (chosen: the default"), std::string::npos) << r.out;
}

TEST_F(CliRender, DeterministicAndTheViewChangesThePicture) {
  TestMesh mesh = meshq_test::torus(2., 0.7, 24, 12);
  ASSERT_TRUE(succeeded(render("t.obj", mesh, "vertexIndices", "a.png", {"--quiet"})));
  ASSERT_TRUE(succeeded(render("t.obj", mesh, "vertexIndices", "b.png", {"--quiet"})));
  EXPECT_EQ(readFile(dir.path("a.png")), readFile(dir.path("b.png")));
  ASSERT_TRUE(succeeded(render("t.obj", mesh, "vertexIndices", "c.png", {"--quiet", "--view", "90,10", "--up", "z"})));
  EXPECT_NE(readFile(dir.path("a.png")), readFile(dir.path("c.png")));
  // Seen from the side with z up, the torus (axis z) is a wide, flat band: wider than tall.
  Picture side = decodePng(dir.path("c.png"));
  ColourBar bar = findColourBar(side);
  Coverage c = surfaceCoverage(side, bar.x - 60, 60);
  EXPECT_GT(c.maxX - c.minX, 2 * (c.maxY - c.minY));
}

} // namespace
} // namespace meshq_cli_test
