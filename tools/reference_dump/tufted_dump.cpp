// Dumps geometry-central's robust operators on one mesh (general mode): flipToDelaunay flip counts
// (Euclidean, Hyperbolic), and for relative mollification factors 0 and 1e-5 the tufted cover's flip
// count and the tufted Laplacian L and mass M, with every failure (exception, safety assert)
// recorded. Polygon meshes, which the reference refuses, are also dumped after fan-triangulating
// every face from its first vertex ("fan" sections: what meshq's buildTuftedLaplacian does).
// Small meshes get every entry; larger ones per-vertex values at sampled vertices and global sums.
// Format: tests/data/reference/README.md ("Tufted dumps"). Not part of the meshq build.

#include "geometrycentral/surface/intrinsic_mollification.h"
#include "geometrycentral/surface/meshio.h"
#include "geometrycentral/surface/simple_idt.h"
#include "geometrycentral/surface/surface_mesh.h"
#include "geometrycentral/surface/tufted_laplacian.h"
#include "geometrycentral/surface/vertex_position_geometry.h"

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

using namespace geometrycentral;
using namespace geometrycentral::surface;

static FILE* out = nullptr;

static std::string clean(std::string s) {
  for (char& c : s) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return s;
}

// x_i = sin(0.37 i + 0.11): the fixed probe vector (tests compute the same).
static double probe(size_t i) { return std::sin(0.37 * double(i) + 0.11); }

static void flipCounts(SurfaceMesh& mesh, VertexPositionGeometry& geom) {
  for (FlipType type : {FlipType::Euclidean, FlipType::Hyperbolic}) {
    const char* name = type == FlipType::Euclidean ? "euclidean" : "hyperbolic";
    try {
      std::unique_ptr<SurfaceMesh> copy = mesh.copyToSurfaceMesh();
      geom.requireEdgeLengths();
      EdgeData<double> lengths = geom.edgeLengths.reinterpretTo(*copy);
      size_t n = flipToDelaunay(*copy, lengths, type);
      double sum = 0.;
      for (Edge e : copy->edges()) sum += lengths[e];
      std::fprintf(out, "flip %s %zu lengthsum %.17g\n", name, n, sum);
    } catch (std::exception& ex) {
      std::fprintf(out, "flip %s FAIL %s\n", name, clean(ex.what()).c_str());
    }
  }
}

static void tufted(SurfaceMesh& mesh, VertexPositionGeometry& geom, double factor, const char* source, bool full) {
  std::fprintf(out, "section tufted %s factor %.17g\n", source, factor);
  // The cover's own flip count, through the public cover function.
  try {
    std::unique_ptr<SurfaceMesh> copy = mesh.copyToSurfaceMesh();
    VertexPositionGeometry copyGeom(*copy, geom.inputVertexPositions.reinterpretTo(*copy));
    copyGeom.requireEdgeLengths();
    EdgeData<double> lengths = copyGeom.edgeLengths;
    if (factor > 0) mollifyIntrinsic(*copy, lengths, factor);
    buildIntrinsicTuftedCover(*copy, lengths, &copyGeom);
    std::fprintf(out, "coverflips %zu\n", flipToDelaunay(*copy, lengths));
  } catch (std::exception& ex) {
    std::fprintf(out, "coverflips FAIL %s\n", clean(ex.what()).c_str());
  }
  SparseMatrix<double> L, M;
  try {
    std::tie(L, M) = buildTuftedLaplacian(mesh, geom, factor);
  } catch (std::exception& ex) {
    std::fprintf(out, "status FAIL %s\nendsection\n", clean(ex.what()).c_str());
    return;
  }
  std::fprintf(out, "status ok\n");
  const size_t n = L.rows();
  Eigen::VectorXd x(n);
  for (size_t i = 0; i < n; i++) x[i] = probe(i);
  Eigen::VectorXd Lx = L * x;
  std::vector<double> absRow(n, 0.);
  double trace = 0., absSum = 0.;
  for (int k = 0; k < L.outerSize(); k++) {
    for (SparseMatrix<double>::InnerIterator it(L, k); it; ++it) {
      absRow[it.row()] += std::fabs(it.value());
      absSum += std::fabs(it.value());
      if (it.row() == it.col()) trace += it.value();
    }
  }
  double massSum = 0.;
  for (size_t i = 0; i < n; i++) massSum += M.coeff(i, i);
  std::fprintf(out, "scalars n %zu trace %.17g abssum %.17g xLx %.17g normLx2 %.17g masssum %.17g\n", n, trace, absSum,
               x.dot(Lx), Lx.squaredNorm(), massSum);
  if (full) {
    for (int k = 0; k < L.outerSize(); k++) {
      for (SparseMatrix<double>::InnerIterator it(L, k); it; ++it) {
        if (it.row() <= it.col()) std::fprintf(out, "L %ld %ld %.17g\n", long(it.row()), long(it.col()), it.value());
      }
    }
    for (size_t i = 0; i < n; i++) std::fprintf(out, "M %zu %.17g\n", i, M.coeff(i, i));
  } else {
    const size_t stride = n / 400 + 1;
    std::fprintf(out, "stride %zu\n", stride);
    for (size_t i = 0; i < n; i += stride) {
      std::fprintf(out, "V %zu %.17g %.17g %.17g %.17g\n", i, L.coeff(i, i), absRow[i], Lx[i], M.coeff(i, i));
    }
  }
  std::fprintf(out, "endsection\n");
}

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s <mesh> <out> [type]\n", argv[0]);
    return 2;
  }
  std::string path = argv[1], type = argc > 3 ? argv[3] : "";
  out = std::fopen(argv[2], "w");
  if (!out) {
    std::perror("open output");
    return 1;
  }
  std::string base = path.substr(path.find_last_of('/') == std::string::npos ? 0 : path.find_last_of('/') + 1);
  std::fprintf(out, "mesh %s\ngc_commit %s\n", base.c_str(), GC_COMMIT);
  std::unique_ptr<SurfaceMesh> mesh;
  std::unique_ptr<VertexPositionGeometry> geom;
  try {
    std::tie(mesh, geom) = readSurfaceMesh(path, type);
  } catch (std::exception& ex) {
    std::fprintf(out, "load FAIL %s\nend\n", clean(ex.what()).c_str());
    std::fclose(out);
    return 0;
  }
  const bool full = mesh->nVertices() <= 400;
  std::fprintf(out, "counts V %zu F %zu triangular %d\n", mesh->nVertices(), mesh->nFaces(), int(mesh->isTriangular()));
  flipCounts(*mesh, *geom);
  for (double factor : {0., 1e-5}) tufted(*mesh, *geom, factor, "mesh", full);
  if (!mesh->isTriangular()) {
    std::vector<std::vector<size_t>> triangles;
    for (Face f : mesh->faces()) {
      std::vector<size_t> poly;
      for (Vertex v : f.adjacentVertices()) poly.push_back(v.getIndex());
      for (size_t i = 1; i + 1 < poly.size(); i++) triangles.push_back({poly[0], poly[i], poly[i + 1]});
    }
    SurfaceMesh fan(triangles);
    VertexPositionGeometry fanGeom(fan, geom->inputVertexPositions.reinterpretTo(fan));
    for (double factor : {0., 1e-5}) tufted(fan, fanGeom, factor, "fan", full);
  }
  std::fprintf(out, "end\n");
  std::fclose(out);
  return 0;
}
