// meshq_bench's cases where OpenMesh has the operation, on a TriMesh_ArrayKernelT with double
// points and normals. Conventions, as check_peers.py checks them against meshq:
//   read/obj-manifold           OpenMesh::IO::read_mesh (its OBJ reader; manifold halfedge mesh)
//   construct/manifold          add_vertex + add_face per face (the positions included)
//   faceAreas, edgeLengths      calc_face_area / calc_edge_length per element into a vector: the same
//   cornerAngles                calc_sector_angle per interior halfedge (the angle of the corner
//                               the halfedge points into): the same set of values
//   edgeDihedralAngles          calc_dihedral_angle per edge (from its own sector normals): the same
//                               values, up to its acos (about 1e-8 rad on nearly flat edges)
//   faceNormals                 request_face_normals + update_face_normals: the same
//   vertexNormals               request + update of the face normals, then of the vertex normals
//                               (OpenMesh's vertex normals need the face normals): the normalised
//                               plain sum of the face normals, not angle-weighted: other values

#include "peer_harness.h"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <memory>
#include <stdexcept>
#include <vector>

namespace {

using peers::addCase;
using peers::measure;

struct DoubleTraits : public OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
};
using Mesh = OpenMesh::TriMesh_ArrayKernelT<DoubleTraits>;

std::unique_ptr<Mesh> buildMesh() {
  const bench::PlainSoup& soup = peers::peerMesh().soup;
  auto mesh = std::make_unique<Mesh>();
  std::vector<Mesh::VertexHandle> vertices(soup.nVertices());
  for (size_t v = 0; v < soup.nVertices(); v++) {
    vertices[v] = mesh->add_vertex(Mesh::Point(soup.xyz[3 * v], soup.xyz[3 * v + 1], soup.xyz[3 * v + 2]));
  }
  for (size_t f = 0; f < soup.nFaces(); f++) {
    const int* c = &soup.faceVertex[soup.faceStart[f]];
    if (soup.faceStart[f + 1] - soup.faceStart[f] != 3) {
      throw std::runtime_error(peers::peerMesh().path + ": face " + std::to_string(f) + " is not a triangle");
    }
    if (!mesh->add_face(vertices[c[0]], vertices[c[1]], vertices[c[2]]).is_valid()) {
      throw std::runtime_error(peers::peerMesh().path + ": OpenMesh rejected face " + std::to_string(f));
    }
  }
  return mesh;
}

// The mesh the quantity cases run on, built once.
Mesh& mesh() {
  static std::unique_ptr<Mesh> m = buildMesh();
  return *m;
}

void recordCounts(benchmark::State& state, const std::unique_ptr<Mesh>& m) {
  peers::check(state, "vertices", static_cast<double>(m->n_vertices()));
  peers::check(state, "faces", static_cast<double>(m->n_faces()));
}

void registerCases() {
  addCase("read/obj-manifold", [](benchmark::State& state) {
    measure(
        state,
        [] {
          auto m = std::make_unique<Mesh>();
          if (!OpenMesh::IO::read_mesh(*m, peers::peerMesh().path)) throw std::runtime_error("read_mesh failed");
          return m;
        },
        recordCounts);
  });
  addCase("construct/manifold", [](benchmark::State& state) { measure(state, buildMesh, recordCounts); });
  addCase("quantity/faceAreas", [](benchmark::State& state) {
    Mesh& m = mesh();
    measure(
        state,
        [&] {
          std::vector<double> areas(m.n_faces());
          for (Mesh::FaceHandle f : m.faces()) areas[f.idx()] = m.calc_face_area(f);
          return areas;
        },
        peers::checkValues);
  });
  addCase("quantity/edgeLengths", [](benchmark::State& state) {
    Mesh& m = mesh();
    measure(
        state,
        [&] {
          std::vector<double> lengths(m.n_edges());
          for (Mesh::EdgeHandle e : m.edges()) lengths[e.idx()] = m.calc_edge_length(e);
          return lengths;
        },
        peers::checkValues);
  });
  addCase("quantity/cornerAngles", [](benchmark::State& state) {
    Mesh& m = mesh();
    measure(
        state,
        [&] {
          std::vector<double> angles(m.n_halfedges());
          for (Mesh::HalfedgeHandle h : m.halfedges()) {
            if (!m.is_boundary(h)) angles[h.idx()] = m.calc_sector_angle(h);
          }
          return angles;
        },
        peers::checkValues);
  });
  addCase("quantity/edgeDihedralAngles", [](benchmark::State& state) {
    Mesh& m = mesh();
    measure(
        state,
        [&] {
          std::vector<double> angles(m.n_edges());
          for (Mesh::EdgeHandle e : m.edges()) angles[e.idx()] = m.calc_dihedral_angle(e);
          return angles;
        },
        peers::checkValues);
  });
  addCase("quantity/faceNormals", [](benchmark::State& state) {
    Mesh& m = mesh();
    measure(
        state, [&] { m.release_face_normals(); },
        [&] {
          m.request_face_normals();
          m.update_face_normals();
        },
        [&](benchmark::State& s) {
          double dotCentroid = 0, sumSquares = 0;
          for (Mesh::FaceHandle f : m.faces()) {
            const Mesh::Normal& n = m.normal(f);
            dotCentroid += peers::dot(peers::soupCentroid(static_cast<size_t>(f.idx())), n[0], n[1], n[2]);
            sumSquares += n.sqrnorm();
          }
          peers::check(s, "dot_centroid", dotCentroid);
          peers::check(s, "sum_sq", sumSquares);
        });
  });
  addCase("quantity/vertexNormals", [](benchmark::State& state) {
    Mesh& m = mesh();
    measure(
        state,
        [&] {
          m.release_vertex_normals();
          m.release_face_normals();
        },
        [&] {
          m.request_face_normals();
          m.update_face_normals();
          m.request_vertex_normals();
          m.update_vertex_normals();
        },
        [&](benchmark::State& s) {
          double dotPosition = 0;
          for (Mesh::VertexHandle v : m.vertices()) {
            const Mesh::Normal& n = m.normal(v);
            dotPosition += peers::dot(peers::soupPosition(static_cast<size_t>(v.idx())), n[0], n[1], n[2]);
          }
          peers::check(s, "dot_position", dotPosition);
        });
  });
}

} // namespace

int main(int argc, char** argv) { return peers::peerMain(argc, argv, "OpenMesh", registerCases); }
