// meshq_bench's cases where CGAL has the operation, on CGAL::Surface_mesh over the
// Exact_predicates_inexact_constructions_kernel (double coordinates). Conventions, as
// check_peers.py checks them against meshq:
//   read/obj-manifold           CGAL::IO::read_polygon_mesh (BGL, no repair) into a Surface_mesh
//   construct/manifold          Polygon_mesh_processing::polygon_soup_to_polygon_mesh from point
//                               and polygon vectors in memory (the positions included)
//   faceAreas, edgeLengths      PMP::face_area / PMP::edge_length per element into a vector: the same
//   faceNormals                 PMP::compute_face_normals into a face property map: the same
//   vertexNormals               PMP::compute_vertex_normals (computing the face normals itself): the
//                               "most visible" normal (the direction that maximises the smallest
//                               angle to the incident face normals), not angle-weighted: other values

#include "peer_harness.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <memory>
#include <stdexcept>
#include <vector>

namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using peers::addCase;
using peers::measure;

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;
using Mesh = CGAL::Surface_mesh<Point>;
using FaceIndex = Mesh::Face_index;
using VertexIndex = Mesh::Vertex_index;

// The soup as CGAL's soup functions take it.
struct Soup {
  std::vector<Point> points;
  std::vector<std::vector<size_t>> polygons;
};

const Soup& soup() {
  static const Soup s = [] {
    const bench::PlainSoup& plain = peers::peerMesh().soup;
    Soup out;
    for (size_t v = 0; v < plain.nVertices(); v++) {
      out.points.emplace_back(plain.xyz[3 * v], plain.xyz[3 * v + 1], plain.xyz[3 * v + 2]);
    }
    out.polygons.resize(plain.nFaces());
    for (size_t f = 0; f < plain.nFaces(); f++) {
      out.polygons[f].assign(plain.faceVertex.begin() + plain.faceStart[f],
                             plain.faceVertex.begin() + plain.faceStart[f + 1]);
    }
    return out;
  }();
  return s;
}

std::unique_ptr<Mesh> buildMesh() {
  auto mesh = std::make_unique<Mesh>();
  PMP::polygon_soup_to_polygon_mesh(soup().points, soup().polygons, *mesh);
  return mesh;
}

// The mesh the quantity cases run on, built once.
Mesh& mesh() {
  static std::unique_ptr<Mesh> m = buildMesh();
  return *m;
}

void recordCounts(benchmark::State& state, const std::unique_ptr<Mesh>& m) {
  peers::check(state, "vertices", static_cast<double>(m->number_of_vertices()));
  peers::check(state, "faces", static_cast<double>(m->number_of_faces()));
}

using FaceNormals = Mesh::Property_map<FaceIndex, Vector>;
using VertexNormals = Mesh::Property_map<VertexIndex, Vector>;

void registerCases() {
  addCase("read/obj-manifold", [](benchmark::State& state) {
    measure(
        state,
        [] {
          auto m = std::make_unique<Mesh>();
          if (!CGAL::IO::read_polygon_mesh(peers::peerMesh().path, *m)) {
            throw std::runtime_error("CGAL::IO::read_polygon_mesh failed");
          }
          return m;
        },
        recordCounts);
  });
  addCase("construct/manifold", [](benchmark::State& state) {
    soup();
    measure(state, buildMesh, recordCounts);
  });
  addCase("quantity/faceAreas", [](benchmark::State& state) {
    Mesh& m = mesh();
    measure(
        state,
        [&] {
          std::vector<double> areas(m.number_of_faces());
          for (FaceIndex f : m.faces()) areas[f.idx()] = PMP::face_area(f, m);
          return areas;
        },
        peers::checkValues);
  });
  addCase("quantity/edgeLengths", [](benchmark::State& state) {
    Mesh& m = mesh();
    measure(
        state,
        [&] {
          std::vector<double> lengths(m.number_of_edges());
          for (Mesh::Edge_index e : m.edges()) lengths[e.idx()] = PMP::edge_length(e, m);
          return lengths;
        },
        peers::checkValues);
  });
  addCase("quantity/faceNormals", [](benchmark::State& state) {
    Mesh& m = mesh();
    FaceNormals normals;
    measure(
        state,
        [&] {
          if (auto [old, found] = m.property_map<FaceIndex, Vector>("f:normal"); found) m.remove_property_map(old);
        },
        [&] {
          normals = m.add_property_map<FaceIndex, Vector>("f:normal", CGAL::NULL_VECTOR).first;
          PMP::compute_face_normals(m, normals);
        },
        [&](benchmark::State& s) {
          double dotCentroid = 0, sumSquares = 0;
          for (FaceIndex f : m.faces()) {
            const Vector& n = normals[f];
            dotCentroid += peers::dot(peers::soupCentroid(f.idx()), n.x(), n.y(), n.z());
            sumSquares += n.squared_length();
          }
          peers::check(s, "dot_centroid", dotCentroid);
          peers::check(s, "sum_sq", sumSquares);
        });
  });
  addCase("quantity/vertexNormals", [](benchmark::State& state) {
    Mesh& m = mesh();
    VertexNormals normals;
    measure(
        state,
        [&] {
          if (auto [old, found] = m.property_map<VertexIndex, Vector>("v:normal"); found) m.remove_property_map(old);
        },
        [&] {
          normals = m.add_property_map<VertexIndex, Vector>("v:normal", CGAL::NULL_VECTOR).first;
          PMP::compute_vertex_normals(m, normals);
        },
        [&](benchmark::State& s) {
          double dotPosition = 0;
          for (VertexIndex v : m.vertices()) {
            const Vector& n = normals[v];
            dotPosition += peers::dot(peers::soupPosition(v.idx()), n.x(), n.y(), n.z());
          }
          peers::check(s, "dot_position", dotPosition);
        });
  });
}

} // namespace

int main(int argc, char** argv) { return peers::peerMain(argc, argv, "CGAL", registerCases); }
