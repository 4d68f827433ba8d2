// The immediate methods of the Python geometry classes: the C++ geometries' one-element computations
// (VertexPositionGeometry::edgeLength(e), EdgeLengthGeometry::faceArea(f), ...) under the snake_case
// of their C++ names, taking an element index, or an integer array of indices for one value each.
//
// Indices are in the mesh's index order, the order of the quantity arrays: index k of a corner is
// the k-th corner, also on a manifold mesh with boundary, whose corner slots are interleaved with the
// exterior halfedges'. An index outside [0, count) raises IndexError naming it; a non-integer index
// TypeError; a face the method cannot take (a polygon for a triangles-only method) ValueError, as the
// C++ exception says. Arrays are computed with the GIL released.

#include "bindings.h"

#include "meshq/quantity_list.h"

#include <pybind11/numpy.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace meshq {
namespace python {

using namespace geometrycentral;
using namespace geometrycentral::surface;

namespace {

template <typename E>
const char* elementName();
template <>
const char* elementName<Vertex>() { return "vertex"; }
template <>
const char* elementName<Edge>() { return "edge"; }
template <>
const char* elementName<Face>() { return "face"; }
template <>
const char* elementName<Halfedge>() { return "halfedge"; }
template <>
const char* elementName<Corner>() { return "corner"; }

// The raw slot of the k-th corner (a manifold mesh with boundary interleaves its corner slots with
// the exterior halfedges'), built on first use; callers hold the GIL.
const std::vector<size_t>& cornerSlots(MeshHandle& handle) {
  if (handle.cornerSlots.empty() && handle.mesh->nCorners() > 0) {
    handle.cornerSlots.reserve(handle.mesh->nCorners());
    for (Corner c : handle.mesh->corners()) handle.cornerSlots.push_back(c.getIndex());
  }
  return handle.cornerSlots;
}

// The element of index k in the mesh's index order: Python meshes are compressed, so the k-th slot,
// except for corners (`slots` = cornerSlots(), read without the GIL).
template <typename E>
E elementAt(SurfaceMesh* mesh, const std::vector<size_t>* slots, size_t k) {
  if constexpr (std::is_same<E, Corner>::value) {
    return mesh->corner((*slots)[k]);
  } else {
    return E(mesh, k);
  }
}

template <typename E>
size_t checkedIndex(const char* method, MeshHandle& handle, long long k) {
  const size_t n = nElements<E>(handle.mesh.get());
  if (k < 0 || static_cast<unsigned long long>(k) >= n) {
    throw py::index_error(std::string(method) + ": " + elementName<E>() + " index " + std::to_string(k) +
                          " is out of range (the mesh has " + std::to_string(n) + " " + elementName<E>() +
                          (n == 1 ? "" : "s") + ")");
  }
  return static_cast<size_t>(k);
}

// One value as Python returns it: a float, or a (3,) array for a Vector3.
py::object scalarResult(double x) { return py::float_(x); }
py::object scalarResult(const Vector3& x) {
  py::array_t<double> out(3);
  double* data = out.mutable_data();
  for (int i = 0; i < 3; i++) data[i] = x[i];
  return std::move(out);
}

constexpr int valueWidth(double*) { return 1; }
constexpr int valueWidth(Vector3*) { return 3; }
void store(double* out, double x) { *out = x; }
void store(double* out, const Vector3& x) {
  for (int i = 0; i < 3; i++) out[i] = x[i];
}

// method(index) for an int or an integer array of indices.
template <typename E, typename G, typename R>
py::object evaluate(const char* method, GeometryHandle& handle, G& geometry, R (G::*f)(E) const, py::object index) {
  MeshHandle& mesh = *handle.mesh;
  const std::vector<size_t>* slots = std::is_same<E, Corner>::value ? &cornerSlots(mesh) : nullptr;
  auto element = [&](size_t k) { return elementAt<E>(mesh.mesh.get(), slots, k); };
  if (py::isinstance<py::bool_>(index)) {
    throw py::type_error(std::string(method) + ": expected an integer index or an integer array, got bool");
  }
  if (py::isinstance<py::int_>(index) || (py::hasattr(index, "__index__") && !py::isinstance<py::array>(index))) {
    long long k = py::int_(index.attr("__index__")()).cast<long long>();
    size_t i = checkedIndex<E>(method, mesh, k);
    return scalarResult((geometry.*f)(element(i)));
  }
  py::array array = py::module_::import("numpy").attr("asarray")(index);
  const char kind = array.dtype().kind();
  if (kind != 'i' && kind != 'u') {
    throw py::type_error(std::string(method) + ": expected an integer index or an integer array, got dtype " +
                         std::string(py::str(array.dtype())));
  }
  if (array.ndim() != 1) {
    throw py::value_error(std::string(method) + ": expected a 1-D array of indices, got " +
                          std::to_string(array.ndim()) + " dimensions");
  }
  py::array_t<long long, py::array::c_style | py::array::forcecast> ks(array);
  const py::ssize_t n = ks.shape(0);
  std::vector<size_t> indices(n);
  for (py::ssize_t j = 0; j < n; j++) indices[j] = checkedIndex<E>(method, mesh, ks.at(j));
  constexpr int width = valueWidth(static_cast<std::decay_t<R>*>(nullptr));
  std::vector<py::ssize_t> shape = {n};
  if (width > 1) shape.push_back(width);
  py::array_t<double> out(shape);
  double* data = out.mutable_data();
  {
    py::gil_scoped_release release;
    for (py::ssize_t j = 0; j < n; j++) store(data + j * width, (geometry.*f)(element(indices[j])));
  }
  return std::move(out);
}

template <typename G>
G& geometryOf(GeometryHandle& handle) {
  return static_cast<G&>(*handle.geometry);
}

// The definition of the listed quantity `name` (meshq/quantity_list.h).
std::string definitionOf(const std::string& name) {
#define MESHQ_DEFINITION_OF(Kind, Type, member, Name, Group, Domain, definition)                                     \
  if (name == #member) return definition;
  MESHQ_QUANTITIES(MESHQ_DEFINITION_OF)
#undef MESHQ_DEFINITION_OF
  throw std::logic_error("immediate_bindings: no listed quantity " + name);
}

// The methods added, for immediate_table() (and from it the type stubs).
struct ImmediateRow {
  std::string geometryClass, name, element, returns, docstring;
};
std::vector<ImmediateRow>& immediateRows() {
  static std::vector<ImmediateRow> rows;
  return rows;
}

// Adds method `name` to the Python class `cls`, calling f of the C++ geometry G. `what` is the
// C++ signature, `quantity` the cached quantity whose per-element value it computes (its definition
// is the docstring), or `definition` where there is none.
template <typename G, typename E, typename R>
void addImmediate(py::object cls, const char* name, R (G::*f)(E) const, const std::string& what,
                  const std::string& quantity, const std::string& definition = "") {
  std::string docstring = what + ": " + (quantity.empty() ? definition : definitionOf(quantity)) +
                          (quantity.empty() ? "" : " (one value of " + quantity + ")") + "\n\n`" + elementName<E>() +
                          "`: an index in [0, n_" + elementName<E>() +
                          "s) or an integer array of them (then an array of values).";
  const bool vector = std::is_same<std::decay_t<R>, Vector3>::value;
  immediateRows().push_back({py::str(cls.attr("__name__")), name, elementName<E>(), vector ? "Vector3" : "float",
                             docstring});
  cls.attr(name) = py::cpp_function(
      [name, f](GeometryHandle& handle, py::object index) {
        return evaluate<E>(name, handle, geometryOf<G>(handle), f, index);
      },
      py::name(name), py::is_method(cls), py::arg(elementName<E>()), py::doc(docstring.c_str()));
}

} // namespace

void bindImmediates(py::module_& m) {
  py::object positions = m.attr("VertexPositionGeometry");
  using P = VertexPositionGeometry;
  addImmediate<P>(positions, "edge_length", &P::edgeLength, "edgeLength(e)", "edgeLengths");
  addImmediate<P>(positions, "face_area", &P::faceArea, "faceArea(f), triangles", "faceAreas");
  addImmediate<P>(positions, "vertex_dual_area", &P::vertexDualArea, "vertexDualArea(v)", "vertexDualAreas");
  addImmediate<P>(positions, "corner_angle", &P::cornerAngle, "cornerAngle(c), triangles", "cornerAngles");
  addImmediate<P>(positions, "halfedge_cotan_weight", &P::halfedgeCotanWeight, "halfedgeCotanWeight(he)",
                  "halfedgeCotanWeights");
  addImmediate<P>(positions, "edge_cotan_weight", &P::edgeCotanWeight, "edgeCotanWeight(e)", "edgeCotanWeights");
  addImmediate<P>(positions, "face_normal", &P::faceNormal, "faceNormal(f), (3,)", "faceNormals");
  addImmediate<P>(positions, "halfedge_vector", &P::halfedgeVector, "halfedgeVector(he), (3,)", "",
                  "p_tip − p_tail of the halfedge");
  addImmediate<P>(positions, "edge_dihedral_angle", &P::edgeDihedralAngle, "edgeDihedralAngle(e)",
                  "edgeDihedralAngles");
  addImmediate<P>(positions, "vertex_mean_curvature", &P::vertexMeanCurvature, "vertexMeanCurvature(v)",
                  "vertexMeanCurvatures");
  addImmediate<P>(positions, "vertex_gaussian_curvature", &P::vertexGaussianCurvature,
                  "vertexGaussianCurvature(v), triangles", "vertexGaussianCurvatures");
  addImmediate<P>(positions, "vertex_min_principal_curvature", &P::vertexMinPrincipalCurvature,
                  "vertexMinPrincipalCurvature(v)", "vertexMinPrincipalCurvatures");
  addImmediate<P>(positions, "vertex_max_principal_curvature", &P::vertexMaxPrincipalCurvature,
                  "vertexMaxPrincipalCurvature(v)", "vertexMaxPrincipalCurvatures");
  addImmediate<P>(positions, "vertex_dual_mean_curvature_normal", &P::vertexDualMeanCurvatureNormal,
                  "vertexDualMeanCurvatureNormal(v), (3,)", "vertexDualMeanCurvatureNormals");

  py::object lengths = m.attr("EdgeLengthGeometry");
  using L = EdgeLengthGeometry;
  addImmediate<L>(lengths, "face_area", &L::faceArea, "faceArea(f)", "faceAreas");
  addImmediate<L>(lengths, "vertex_dual_area", &L::vertexDualArea, "vertexDualArea(v)", "vertexDualAreas");
  addImmediate<L>(lengths, "corner_angle", &L::cornerAngle, "cornerAngle(c)", "cornerAngles");
  addImmediate<L>(lengths, "halfedge_cotan_weight", &L::halfedgeCotanWeight, "halfedgeCotanWeight(he)",
                  "halfedgeCotanWeights");
  addImmediate<L>(lengths, "edge_cotan_weight", &L::edgeCotanWeight, "edgeCotanWeight(e)", "edgeCotanWeights");
  addImmediate<L>(lengths, "vertex_gaussian_curvature", &L::vertexGaussianCurvature, "vertexGaussianCurvature(v)",
                  "vertexGaussianCurvatures");
  addImmediate<L>(lengths, "face_circumradius", &L::faceCircumradius, "faceCircumradius(f)", "",
                  "R_f = ℓ_a ℓ_b ℓ_c / (4 A_f) of the triangle");

  m.def(
      "immediate_table",
      []() {
        py::list table;
        for (const ImmediateRow& row : immediateRows()) {
          py::dict entry;
          entry["geometry_class"] = row.geometryClass;
          entry["name"] = row.name;
          entry["element"] = row.element;
          entry["returns"] = row.returns;
          entry["docstring"] = row.docstring;
          table.append(entry);
        }
        return table;
      },
      "Every immediate method of the geometry classes, as dicts (class, name, element, returns, docstring).");
}

} // namespace python
} // namespace meshq
