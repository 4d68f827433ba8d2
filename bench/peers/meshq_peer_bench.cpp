// meshq in the peers' terms: every case any peer program has, through the same harness, on the same
// soup, on one thread, recording the same check values (bench/peers/check_peers.py compares the
// peers' with these). Each quantity case is timed from positions, as the peers compute it: a fresh
// VertexPositionGeometry per iteration (untimed) and the require timed with every dependency it
// computes (meshq_bench's cases time the quantity's own kernel, its dependencies required
// untimed). construct/manifold includes the positions, as the peers' constructions do.

#include "peer_harness.h"

#include "geometrycentral/surface/manifold_surface_mesh.h"
#include "geometrycentral/surface/meshio.h"
#include "geometrycentral/surface/simple_polygon_mesh.h"
#include "geometrycentral/surface/vertex_position_geometry.h"
#include "geometrycentral/utilities/parallel.h"

#include <memory>
#include <tuple>
#include <vector>

namespace {

using namespace geometrycentral;
using namespace geometrycentral::surface;
using peers::addCase;

struct Built {
  std::unique_ptr<ManifoldSurfaceMesh> mesh;
  std::unique_ptr<VertexPositionGeometry> geometry;
};

// The soup's polygons as meshq's constructors take them (prepared once, untimed, as meshq_bench does).
const std::vector<std::vector<size_t>>& polygons() {
  static const std::vector<std::vector<size_t>> p = [] {
    const bench::PlainSoup& soup = peers::peerMesh().soup;
    std::vector<std::vector<size_t>> out(soup.nFaces());
    for (size_t f = 0; f < soup.nFaces(); f++) {
      out[f].assign(soup.faceVertex.begin() + soup.faceStart[f], soup.faceVertex.begin() + soup.faceStart[f + 1]);
    }
    return out;
  }();
  return p;
}

// The manifold mesh and a geometry on the soup's positions.
Built build() {
  const bench::PlainSoup& soup = peers::peerMesh().soup;
  Built b;
  b.mesh = std::make_unique<ManifoldSurfaceMesh>(polygons());
  VertexData<Vector3> positions(*b.mesh);
  for (Vertex v : b.mesh->vertices()) {
    const double* p = &soup.xyz[3 * v.getIndex()];
    positions[v] = Vector3{p[0], p[1], p[2]};
  }
  b.geometry = std::make_unique<VertexPositionGeometry>(*b.mesh, positions);
  return b;
}

Built& built() {
  static Built b = build();
  return b;
}

// Per iteration: a fresh geometry on the built mesh (untimed), require() timed; then
// record(state, geometry) of the last one.
template <typename Require, typename Record>
void once(benchmark::State& state, Require require, Record record) {
  Built& b = built();
  std::unique_ptr<VertexPositionGeometry> g;
  for (auto _ : state) {
    g.reset();
    g = std::make_unique<VertexPositionGeometry>(*b.mesh, b.geometry->vertexPositions);
    bench::timeIteration(state, [&] { require(*g); });
  }
  record(state, *g);
}

template <typename Data, typename Elements>
void recordSums(benchmark::State& state, const Data& data, Elements elements) {
  peers::Sums sums;
  for (auto e : elements) sums.add(data[e]);
  sums.record(state);
}

void recordCounts(benchmark::State& state, const SurfaceMesh& mesh) {
  peers::check(state, "vertices", static_cast<double>(mesh.nVertices()));
  peers::check(state, "faces", static_cast<double>(mesh.nFaces()));
}

void registerCases() {
  addCase("parse/obj", [](benchmark::State& state) {
    std::unique_ptr<SimplePolygonMesh> soup;
    for (auto _ : state)
      bench::timeIteration(state, [&] { soup = std::make_unique<SimplePolygonMesh>(peers::peerMesh().path); });
    peers::check(state, "vertices", static_cast<double>(soup->nVertices()));
    peers::check(state, "faces", static_cast<double>(soup->nFaces()));
  });
  addCase("read/obj-manifold", [](benchmark::State& state) {
    std::unique_ptr<ManifoldSurfaceMesh> read;
    std::unique_ptr<VertexPositionGeometry> geometry;
    for (auto _ : state) {
      bench::timeIteration(state, [&] { std::tie(read, geometry) = readManifoldSurfaceMesh(peers::peerMesh().path); });
    }
    recordCounts(state, *read);
  });
  addCase("construct/manifold", [](benchmark::State& state) {
    polygons();
    Built constructed;
    for (auto _ : state) {
      constructed.geometry.reset(); // the geometry before the mesh it lives on
      constructed.mesh.reset();
      bench::timeIteration(state, [&] { constructed = build(); });
    }
    recordCounts(state, *constructed.mesh);
  });
  SurfaceMesh& mesh = *built().mesh;
  addCase("quantity/faceAreas", [&](benchmark::State& state) {
    once(
        state, [](VertexPositionGeometry& g) { g.requireFaceAreas(); },
        [&](benchmark::State& s, VertexPositionGeometry& g) { recordSums(s, g.faceAreas, mesh.faces()); });
  });
  addCase("quantity/edgeLengths", [&](benchmark::State& state) {
    once(
        state, [](VertexPositionGeometry& g) { g.requireEdgeLengths(); },
        [&](benchmark::State& s, VertexPositionGeometry& g) { recordSums(s, g.edgeLengths, mesh.edges()); });
  });
  addCase("quantity/cornerAngles", [&](benchmark::State& state) {
    once(
        state, [](VertexPositionGeometry& g) { g.requireCornerAngles(); },
        [&](benchmark::State& s, VertexPositionGeometry& g) { recordSums(s, g.cornerAngles, mesh.corners()); });
  });
  addCase("quantity/edgeDihedralAngles", [&](benchmark::State& state) {
    once(
        state, [](VertexPositionGeometry& g) { g.requireEdgeDihedralAngles(); },
        [&](benchmark::State& s, VertexPositionGeometry& g) { recordSums(s, g.edgeDihedralAngles, mesh.edges()); });
  });
  addCase("quantity/vertexGaussianCurvatures", [&](benchmark::State& state) {
    once(
        state, [](VertexPositionGeometry& g) { g.requireVertexGaussianCurvatures(); },
        [&](benchmark::State& s, VertexPositionGeometry& g) {
          recordSums(s, g.vertexGaussianCurvatures, mesh.vertices());
        });
  });
  addCase("quantity/vertexMeanCurvatures", [&](benchmark::State& state) {
    once(
        state, [](VertexPositionGeometry& g) { g.requireVertexMeanCurvatures(); },
        [&](benchmark::State& s, VertexPositionGeometry& g) {
          recordSums(s, g.vertexMeanCurvatures, mesh.vertices());
        });
  });
  addCase("quantity/vertexMinPrincipalCurvatures", [&](benchmark::State& state) {
    once(
        state, [](VertexPositionGeometry& g) { g.requireVertexMinPrincipalCurvatures(); },
        [&](benchmark::State& s, VertexPositionGeometry& g) {
          recordSums(s, g.vertexMinPrincipalCurvatures, mesh.vertices());
        });
  });
  addCase("quantity/vertexMaxPrincipalCurvatures", [&](benchmark::State& state) {
    once(
        state, [](VertexPositionGeometry& g) { g.requireVertexMaxPrincipalCurvatures(); },
        [&](benchmark::State& s, VertexPositionGeometry& g) {
          recordSums(s, g.vertexMaxPrincipalCurvatures, mesh.vertices());
        });
  });
  addCase("quantity/faceNormals", [&](benchmark::State& state) {
    once(
        state, [](VertexPositionGeometry& g) { g.requireFaceNormals(); },
        [&](benchmark::State& s, VertexPositionGeometry& g) {
          double dotCentroid = 0, sumSquares = 0;
          for (Face f : mesh.faces()) {
            Vector3 n = g.faceNormals[f];
            dotCentroid += peers::dot(peers::soupCentroid(f.getIndex()), n.x, n.y, n.z);
            sumSquares += norm2(n);
          }
          peers::check(s, "dot_centroid", dotCentroid);
          peers::check(s, "sum_sq", sumSquares);
        });
  });
  addCase("quantity/vertexNormals", [&](benchmark::State& state) {
    once(
        state, [](VertexPositionGeometry& g) { g.requireVertexNormals(); },
        [&](benchmark::State& s, VertexPositionGeometry& g) {
          double dotPosition = 0;
          for (Vertex v : mesh.vertices()) {
            Vector3 n = g.vertexNormals[v];
            dotPosition += peers::dot(peers::soupPosition(v.getIndex()), n.x, n.y, n.z);
          }
          peers::check(s, "dot_position", dotPosition);
        });
  });
  addCase("quantity/cotanLaplacian", [](benchmark::State& state) {
    once(
        state, [](VertexPositionGeometry& g) { g.requireCotanLaplacian(); },
        [](benchmark::State& s, VertexPositionGeometry& g) { peers::checkSparse(s, g.cotanLaplacian); });
  });
  addCase("quantity/vertexLumpedMassMatrix", [](benchmark::State& state) {
    once(
        state, [](VertexPositionGeometry& g) { g.requireVertexLumpedMassMatrix(); },
        [](benchmark::State& s, VertexPositionGeometry& g) { peers::checkSparse(s, g.vertexLumpedMassMatrix); });
  });
  addCase("quantity/vertexGalerkinMassMatrix", [](benchmark::State& state) {
    once(
        state, [](VertexPositionGeometry& g) { g.requireVertexGalerkinMassMatrix(); },
        [](benchmark::State& s, VertexPositionGeometry& g) { peers::checkSparse(s, g.vertexGalerkinMassMatrix); });
  });
}

} // namespace

int main(int argc, char** argv) {
  geometrycentral::setNumThreads(1); // the peers are single-threaded
  return peers::peerMain(argc, argv, "meshq", registerCases);
}
