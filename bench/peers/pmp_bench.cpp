// meshq_bench's cases where pmp-library has the operation, on pmp::SurfaceMesh built with 64-bit
// scalars (PMP_SCALAR_TYPE_64; pmp's default is float). Conventions, as check_peers.py checks them
// against meshq:
//   read/obj-manifold           pmp::read into a SurfaceMesh (halfedge mesh, manifold only)
//   construct/manifold          add_vertex + add_triangle per face (the positions included)
//   faceAreas, edgeLengths      pmp::face_area / pmp::edge_length per element into a vector: the same
//   faceNormals                 pmp::face_normals into the property "f:normal": the same
//   vertexNormals               pmp::vertex_normals ("v:normal"), angle-weighted: the same values
//                               (pmp computes the face normals itself)
//   vertexGaussianCurvatures,   pmp::curvature (one CurvatureAnalyzer pass into "v:curv"): pointwise
//   vertexMeanCurvatures,       values over the mixed Voronoi area (Meyer et al. 2003) from the cotan
//   vertexMin/MaxPrincipal...   Laplacian of the positions; meshq's Gaussian and mean curvatures are
//                               integrated (angle defect; sum of l_e theta_e / 4) and its principal
//                               curvatures pointwise over the barycentric dual area: a different
//                               discretisation, compared as work, not as values
//   cotanLaplacian              pmp::laplace_matrix: negative semi-definite, off-diagonal
//                               (cot a + cot b) / 2, i.e. -L (factor -1 on the trace)
//   vertexLumpedMassMatrix      pmp::mass_matrix: mixed Voronoi areas (Meyer et al. 2003), not
//                               barycentric thirds: the same trace (the total area), other entries

#include "peer_harness.h"

#include <pmp/algorithms/curvature.h>
#include <pmp/algorithms/differential_geometry.h>
#include <pmp/algorithms/laplace.h>
#include <pmp/algorithms/normals.h>
#include <pmp/algorithms/utilities.h>
#include <pmp/io/io.h>
#include <pmp/surface_mesh.h>

#include <memory>
#include <stdexcept>
#include <vector>

namespace {

using peers::addCase;
using peers::measure;

std::unique_ptr<pmp::SurfaceMesh> buildMesh() {
  const bench::PlainSoup& soup = peers::peerMesh().soup;
  auto mesh = std::make_unique<pmp::SurfaceMesh>();
  std::vector<pmp::Vertex> vertices(soup.nVertices());
  for (size_t v = 0; v < soup.nVertices(); v++) {
    vertices[v] = mesh->add_vertex(pmp::Point(soup.xyz[3 * v], soup.xyz[3 * v + 1], soup.xyz[3 * v + 2]));
  }
  for (size_t f = 0; f < soup.nFaces(); f++) {
    const int* c = &soup.faceVertex[soup.faceStart[f]];
    if (soup.faceStart[f + 1] - soup.faceStart[f] != 3) {
      throw std::runtime_error(peers::peerMesh().path + ": face " + std::to_string(f) + " is not a triangle");
    }
    mesh->add_triangle(vertices[c[0]], vertices[c[1]], vertices[c[2]]);
  }
  return mesh;
}

// The mesh the quantity cases run on, built once.
pmp::SurfaceMesh& mesh() {
  static std::unique_ptr<pmp::SurfaceMesh> m = buildMesh();
  return *m;
}

void recordCounts(benchmark::State& state, const pmp::SurfaceMesh& m) {
  peers::check(state, "vertices", m.n_vertices());
  peers::check(state, "faces", m.n_faces());
}

template <typename T>
void dropVertexProperty(pmp::SurfaceMesh& m, const char* name) {
  if (auto p = m.get_vertex_property<T>(name)) m.remove_vertex_property(p);
}

void registerCases() {
  addCase("read/obj-manifold", [](benchmark::State& state) {
    measure(
        state,
        [] {
          auto m = std::make_unique<pmp::SurfaceMesh>();
          pmp::read(*m, peers::peerMesh().path);
          return m;
        },
        [](benchmark::State& s, const std::unique_ptr<pmp::SurfaceMesh>& m) { recordCounts(s, *m); });
  });
  addCase("construct/manifold", [](benchmark::State& state) {
    measure(state, buildMesh,
            [](benchmark::State& s, const std::unique_ptr<pmp::SurfaceMesh>& m) { recordCounts(s, *m); });
  });
  addCase("quantity/faceAreas", [](benchmark::State& state) {
    pmp::SurfaceMesh& m = mesh();
    measure(
        state,
        [&] {
          std::vector<double> areas(m.n_faces());
          for (pmp::Face f : m.faces()) areas[f.idx()] = pmp::face_area(m, f);
          return areas;
        },
        peers::checkValues);
  });
  addCase("quantity/edgeLengths", [](benchmark::State& state) {
    pmp::SurfaceMesh& m = mesh();
    measure(
        state,
        [&] {
          std::vector<double> lengths(m.n_edges());
          for (pmp::Edge e : m.edges()) lengths[e.idx()] = pmp::edge_length(m, e);
          return lengths;
        },
        peers::checkValues);
  });
  addCase("quantity/faceNormals", [](benchmark::State& state) {
    pmp::SurfaceMesh& m = mesh();
    measure(
        state,
        [&] {
          if (auto p = m.get_face_property<pmp::Normal>("f:normal")) m.remove_face_property(p);
        },
        [&] { pmp::face_normals(m); },
        [&](benchmark::State& s) {
          auto normals = m.get_face_property<pmp::Normal>("f:normal");
          double dotCentroid = 0, sumSquares = 0;
          for (pmp::Face f : m.faces()) {
            const pmp::Normal& n = normals[f];
            dotCentroid += peers::dot(peers::soupCentroid(f.idx()), n[0], n[1], n[2]);
            sumSquares += pmp::sqrnorm(n);
          }
          peers::check(s, "dot_centroid", dotCentroid);
          peers::check(s, "sum_sq", sumSquares);
        });
  });
  addCase("quantity/vertexNormals", [](benchmark::State& state) {
    pmp::SurfaceMesh& m = mesh();
    measure(
        state, [&] { dropVertexProperty<pmp::Normal>(m, "v:normal"); }, [&] { pmp::vertex_normals(m); },
        [&](benchmark::State& s) {
          auto normals = m.get_vertex_property<pmp::Normal>("v:normal");
          double dotPosition = 0;
          for (pmp::Vertex v : m.vertices()) {
            const pmp::Normal& n = normals[v];
            dotPosition += peers::dot(peers::soupPosition(v.idx()), n[0], n[1], n[2]);
          }
          peers::check(s, "dot_position", dotPosition);
        });
  });
  for (auto [name, kind] : {std::pair{"quantity/vertexGaussianCurvatures", pmp::Curvature::Gauss},
                            std::pair{"quantity/vertexMeanCurvatures", pmp::Curvature::Mean},
                            std::pair{"quantity/vertexMinPrincipalCurvatures", pmp::Curvature::Min},
                            std::pair{"quantity/vertexMaxPrincipalCurvatures", pmp::Curvature::Max}}) {
    addCase(name, [kind = kind](benchmark::State& state) {
      pmp::SurfaceMesh& m = mesh();
      measure(
          state, [&] { dropVertexProperty<pmp::Scalar>(m, "v:curv"); }, [&] { pmp::curvature(m, kind); },
          [&](benchmark::State& s) {
            auto curvatures = m.get_vertex_property<pmp::Scalar>("v:curv");
            peers::Sums sums;
            for (pmp::Vertex v : m.vertices()) sums.add(curvatures[v]);
            sums.record(s);
          });
    });
  }
  addCase("quantity/cotanLaplacian", [](benchmark::State& state) {
    pmp::SurfaceMesh& m = mesh();
    measure(
        state,
        [&] {
          pmp::SparseMatrix L;
          pmp::laplace_matrix(m, L);
          return L;
        },
        peers::checkSparse<pmp::SparseMatrix>);
  });
  addCase("quantity/vertexLumpedMassMatrix", [](benchmark::State& state) {
    pmp::SurfaceMesh& m = mesh();
    measure(
        state,
        [&] {
          pmp::DiagonalMatrix M;
          pmp::mass_matrix(m, M);
          return M;
        },
        [](benchmark::State& s, const pmp::DiagonalMatrix& M) {
          peers::check(s, "frobenius2", M.diagonal().squaredNorm());
          peers::check(s, "trace", M.diagonal().sum());
        });
  });
}

} // namespace

int main(int argc, char** argv) { return peers::peerMain(argc, argv, "pmp-library", registerCases); }
