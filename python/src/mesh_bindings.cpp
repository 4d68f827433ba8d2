// The Mesh class of the Python module: counts, predicates and connectivity as NumPy arrays, all in
// the mesh's own (dense) index order, the order every quantity's rows follow. Connectivity arrays
// are fresh int64 copies (the mesh stores raw slots and per-kind navigation, not these arrays).

#include "bindings.h"

#include "geometrycentral/surface/manifold_surface_mesh.h"

#include <pybind11/stl.h>

#include <cstdint>
#include <cstring>
#include <vector>

namespace meshq {
namespace python {

using namespace geometrycentral;
using namespace geometrycentral::surface;

namespace {

py::array_t<int64_t> int64Array(const std::vector<int64_t>& values, std::vector<py::ssize_t> shape) {
  py::array_t<int64_t> out(shape);
  if (!values.empty()) std::memcpy(out.mutable_data(), values.data(), values.size() * sizeof(int64_t));
  return out;
}

// The dense index of each element (INVALID_IND -> -1).
int64_t denseIndex(const MeshData<Vertex, size_t>& indices, Vertex v) { return int64_t(indices[v]); }

struct Numbering {
  VertexData<size_t> vertex;
  HalfedgeData<size_t> halfedge;
  EdgeData<size_t> edge;
  FaceData<size_t> face;
  explicit Numbering(gcs::SurfaceMesh& mesh)
      : vertex(mesh.getVertexIndices()), halfedge(mesh.getHalfedgeIndices()), edge(mesh.getEdgeIndices()),
        face(mesh.getFaceIndices()) {}
};

// Face degrees and the CSR (offsets, vertex indices) of the faces, each face from f.halfedge().
void faceLists(gcs::SurfaceMesh& mesh, std::vector<int64_t>& offsets, std::vector<int64_t>& indices) {
  VertexData<size_t> vertexIndex = mesh.getVertexIndices();
  offsets.assign(1, 0);
  indices.clear();
  indices.reserve(mesh.nCorners());
  for (Face f : mesh.faces()) {
    Halfedge first = f.halfedge();
    Halfedge h = first;
    do {
      indices.push_back(denseIndex(vertexIndex, h.tailVertex()));
      h = h.next();
    } while (h != first);
    offsets.push_back(int64_t(indices.size()));
  }
}

// Per halfedge (dense order) one integer computed by `value`.
template <typename F>
py::array_t<int64_t> perHalfedge(gcs::SurfaceMesh& mesh, F value) {
  std::vector<int64_t> out;
  out.reserve(mesh.nHalfedges());
  for (Halfedge h : mesh.halfedges()) out.push_back(value(h));
  return int64Array(out, {py::ssize_t(out.size())});
}

} // namespace

void bindMesh(py::module_& m) {
  auto mesh = py::class_<MeshHandle, std::shared_ptr<MeshHandle>>(
      m, "Mesh",
      "A surface mesh: a general SurfaceMesh, or a ManifoldSurfaceMesh when built with manifold=True.\n\n"
      "Element arrays are in the mesh's index order, the row order of every quantity. Halfedges include a\n"
      "manifold mesh's exterior (boundary) halfedges; corners are the interior halfedges.");
  mesh.def_property_readonly(
      "is_manifold_mesh", [](MeshHandle& h) { return h.manifold; },
      "True for a ManifoldSurfaceMesh (read or built with manifold=True)");
  mesh.def_property_readonly("n_vertices", [](MeshHandle& h) { return h.mesh->nVertices(); });
  mesh.def_property_readonly("n_edges", [](MeshHandle& h) { return h.mesh->nEdges(); });
  mesh.def_property_readonly("n_faces", [](MeshHandle& h) { return h.mesh->nFaces(); });
  mesh.def_property_readonly(
      "n_halfedges", [](MeshHandle& h) { return h.mesh->nHalfedges(); },
      "2E on a manifold mesh (exterior halfedges included), the sum of face degrees otherwise");
  mesh.def_property_readonly("n_interior_halfedges", [](MeshHandle& h) { return h.mesh->nInteriorHalfedges(); });
  mesh.def_property_readonly("n_exterior_halfedges", [](MeshHandle& h) { return h.mesh->nExteriorHalfedges(); });
  mesh.def_property_readonly("n_corners", [](MeshHandle& h) { return h.mesh->nCorners(); });
  mesh.def_property_readonly(
      "n_boundary_loops", [](MeshHandle& h) { return h.mesh->nBoundaryLoops(); },
      "boundary loops of a manifold mesh (0 on general meshes)");
  mesh.def_property_readonly("n_interior_vertices", [](MeshHandle& h) { return h.mesh->nInteriorVertices(); });
  mesh.def_property_readonly("n_connected_components", [](MeshHandle& h) { return h.mesh->nConnectedComponents(); });
  mesh.def_property_readonly("euler_characteristic", [](MeshHandle& h) { return h.mesh->eulerCharacteristic(); });
  mesh.def_property_readonly("genus", [](MeshHandle& h) { return h.mesh->genus(); });
  mesh.def("has_boundary", [](MeshHandle& h) { return h.mesh->hasBoundary(); });
  mesh.def("is_triangular", [](MeshHandle& h) { return h.mesh->isTriangular(); });
  mesh.def(
      "is_manifold", [](MeshHandle& h) { return h.mesh->isManifold(); }, "edge- and vertex-manifold");
  mesh.def("is_edge_manifold", [](MeshHandle& h) { return h.mesh->isEdgeManifold(); });
  mesh.def("is_oriented", [](MeshHandle& h) { return h.mesh->isOriented(); });

  mesh.def_property_readonly(
      "face_degrees",
      [](MeshHandle& h) {
        std::vector<int64_t> offsets, indices;
        faceLists(*h.mesh, offsets, indices);
        std::vector<int64_t> degrees(h.mesh->nFaces());
        for (size_t f = 0; f < degrees.size(); f++) degrees[f] = offsets[f + 1] - offsets[f];
        return int64Array(degrees, {py::ssize_t(degrees.size())});
      },
      "(nF,) number of vertices of each face");
  mesh.def_property_readonly(
      "faces",
      [](MeshHandle& h) {
        std::vector<int64_t> offsets, indices;
        faceLists(*h.mesh, offsets, indices);
        const size_t nFaces = h.mesh->nFaces();
        const int64_t degree = nFaces > 0 ? offsets[1] : 3;
        for (size_t f = 0; f < nFaces; f++) {
          if (offsets[f + 1] - offsets[f] != degree) {
            throw py::value_error("faces: face " + std::to_string(f) + " has " +
                                  std::to_string(offsets[f + 1] - offsets[f]) + " vertices and face 0 has " +
                                  std::to_string(degree) +
                                  "; a polygon mesh of mixed degrees has face_offsets and face_vertex_indices");
          }
        }
        return int64Array(indices, {py::ssize_t(nFaces), py::ssize_t(degree)});
      },
      "(nF, k) vertex indices of each face, counter-clockwise from f.halfedge(), for meshes whose faces all\n"
      "have k vertices (ValueError otherwise: use face_offsets / face_vertex_indices)");
  mesh.def_property_readonly(
      "face_offsets",
      [](MeshHandle& h) {
        std::vector<int64_t> offsets, indices;
        faceLists(*h.mesh, offsets, indices);
        return int64Array(offsets, {py::ssize_t(offsets.size())});
      },
      "(nF + 1,) face f's vertices are face_vertex_indices[face_offsets[f]:face_offsets[f + 1]]");
  mesh.def_property_readonly(
      "face_vertex_indices",
      [](MeshHandle& h) {
        std::vector<int64_t> offsets, indices;
        faceLists(*h.mesh, offsets, indices);
        return int64Array(indices, {py::ssize_t(indices.size())});
      },
      "every face's vertex indices, concatenated in face order (see face_offsets)");
  mesh.def_property_readonly(
      "edges",
      [](MeshHandle& h) {
        VertexData<size_t> vertexIndex = h.mesh->getVertexIndices();
        std::vector<int64_t> out;
        out.reserve(2 * h.mesh->nEdges());
        for (Edge e : h.mesh->edges()) {
          out.push_back(denseIndex(vertexIndex, e.halfedge().tailVertex()));
          out.push_back(denseIndex(vertexIndex, e.halfedge().tipVertex()));
        }
        return int64Array(out, {py::ssize_t(h.mesh->nEdges()), 2});
      },
      "(nE, 2) tail and tip vertex of each edge's halfedge e.halfedge()");
  mesh.def_property_readonly(
      "halfedge_tail",
      [](MeshHandle& h) {
        Numbering n(*h.mesh);
        return perHalfedge(*h.mesh, [&](Halfedge he) { return int64_t(n.vertex[he.tailVertex()]); });
      },
      "(nH,) tail vertex of each halfedge");
  mesh.def_property_readonly(
      "halfedge_tip",
      [](MeshHandle& h) {
        Numbering n(*h.mesh);
        return perHalfedge(*h.mesh, [&](Halfedge he) { return int64_t(n.vertex[he.tipVertex()]); });
      },
      "(nH,) tip vertex of each halfedge");
  mesh.def_property_readonly(
      "halfedge_next",
      [](MeshHandle& h) {
        Numbering n(*h.mesh);
        return perHalfedge(*h.mesh, [&](Halfedge he) { return int64_t(n.halfedge[he.next()]); });
      },
      "(nH,) next halfedge around the face (around the boundary loop for exterior halfedges)");
  mesh.def_property_readonly(
      "halfedge_twin",
      [](MeshHandle& h) {
        Numbering n(*h.mesh);
        return perHalfedge(*h.mesh, [&](Halfedge he) { return int64_t(n.halfedge[he.twin()]); });
      },
      "(nH,) twin halfedge: the opposite one on a manifold mesh; on a general mesh the next halfedge of\n"
      "the same edge (sibling), itself on a boundary edge");
  mesh.def_property_readonly(
      "halfedge_face",
      [](MeshHandle& h) {
        Numbering n(*h.mesh);
        return perHalfedge(*h.mesh,
                           [&](Halfedge he) { return he.isInterior() ? int64_t(n.face[he.face()]) : int64_t(-1); });
      },
      "(nH,) face of each halfedge, -1 on exterior halfedges");
  mesh.def_property_readonly(
      "halfedge_edge",
      [](MeshHandle& h) {
        Numbering n(*h.mesh);
        return perHalfedge(*h.mesh, [&](Halfedge he) { return int64_t(n.edge[he.edge()]); });
      },
      "(nH,) edge of each halfedge");
  mesh.def_property_readonly(
      "halfedge_is_interior",
      [](MeshHandle& h) {
        py::array_t<bool> out(py::ssize_t(h.mesh->nHalfedges()));
        bool* flags = out.mutable_data();
        size_t i = 0;
        for (Halfedge he : h.mesh->halfedges()) flags[i++] = he.isInterior();
        return out;
      },
      "(nH,) False on a manifold mesh's exterior halfedges");
  mesh.def_property_readonly(
      "corner_halfedge",
      [](MeshHandle& h) {
        Numbering n(*h.mesh);
        std::vector<int64_t> out;
        out.reserve(h.mesh->nCorners());
        for (Corner c : h.mesh->corners()) out.push_back(int64_t(n.halfedge[c.halfedge()]));
        return int64Array(out, {py::ssize_t(out.size())});
      },
      "(nC,) the halfedge of each corner (leaving the corner's vertex in its face)");
  mesh.def_property_readonly(
      "boundary_loops",
      [](MeshHandle& h) {
        VertexData<size_t> vertexIndex = h.mesh->getVertexIndices();
        py::list loops;
        for (BoundaryLoop loop : h.mesh->boundaryLoops()) {
          std::vector<int64_t> vertices;
          Halfedge first = loop.halfedge();
          Halfedge he = first;
          do {
            vertices.push_back(denseIndex(vertexIndex, he.tailVertex()));
            he = he.next();
          } while (he != first);
          loops.append(int64Array(vertices, {py::ssize_t(vertices.size())}));
        }
        return loops;
      },
      "list of (k,) vertex index arrays, one per boundary loop, following its exterior halfedges\n"
      "(manifold meshes; a general mesh has no boundary loops)");
  mesh.def_property_readonly(
      "vertex_is_boundary",
      [](MeshHandle& h) {
        py::array_t<bool> out(py::ssize_t(h.mesh->nVertices()));
        bool* flags = out.mutable_data();
        size_t i = 0;
        for (Vertex v : h.mesh->vertices()) flags[i++] = v.isBoundary();
        return out;
      },
      "(nV,) True on boundary vertices");
  mesh.def(py::pickle(
      [](MeshHandle& h) {
        std::vector<int64_t> offsets, indices;
        faceLists(*h.mesh, offsets, indices);
        return py::make_tuple(int64Array(offsets, {py::ssize_t(offsets.size())}),
                              int64Array(indices, {py::ssize_t(indices.size())}), h.manifold);
      },
      [](py::tuple state) {
        auto offsets = state[0].cast<py::array_t<int64_t, py::array::c_style | py::array::forcecast>>();
        auto indices = state[1].cast<py::array_t<int64_t, py::array::c_style | py::array::forcecast>>();
        return buildMesh(offsets, indices, state[2].cast<bool>());
      }));
}

std::shared_ptr<MeshHandle> buildMesh(py::array_t<int64_t, py::array::c_style | py::array::forcecast> offsets,
                                      py::array_t<int64_t, py::array::c_style | py::array::forcecast> indices,
                                      bool manifold) {
  const int64_t* off = offsets.data();
  const int64_t* idx = indices.data();
  const size_t nFaces = offsets.size() > 0 ? size_t(offsets.size() - 1) : 0;
  if (offsets.ndim() != 1 || indices.ndim() != 1 || offsets.size() == 0 || off[0] != 0 ||
      off[nFaces] != int64_t(indices.size())) {
    throw py::value_error("face lists: offsets must be 1-D, start at 0 and end at the number of indices");
  }
  for (size_t f = 0; f < nFaces; f++) {
    if (off[f + 1] < off[f]) throw py::value_error("face lists: offsets decrease at face " + std::to_string(f));
  }
  for (py::ssize_t k = 0; k < indices.size(); k++) {
    if (idx[k] < 0) throw py::value_error("face lists: negative vertex index " + std::to_string(idx[k]));
  }
  std::vector<std::vector<size_t>> polygons(nFaces);
  for (size_t f = 0; f < nFaces; f++) {
    for (int64_t k = off[f]; k < off[f + 1]; k++) polygons[f].push_back(size_t(idx[k]));
  }
  auto handle = std::make_shared<MeshHandle>();
  handle->manifold = manifold;
  py::gil_scoped_release release;
  applyPythonThreadCount();
  if (manifold) {
    handle->mesh = std::make_shared<gcs::ManifoldSurfaceMesh>(polygons);
  } else {
    handle->mesh = std::make_shared<gcs::SurfaceMesh>(polygons);
  }
  return handle;
}

} // namespace python
} // namespace meshq
