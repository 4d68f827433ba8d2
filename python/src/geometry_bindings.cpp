// The geometry classes of the Python module: every row of meshq/quantity_list.h as a read-only
// attribute (snake_case of the C++ member) and through quantity("cppName"), as zero-copy NumPy views
// and SciPy sparse matrices.
//
// Caching rule: the first access to a quantity requires it (as requireName() in C++, computing it
// with the GIL released) and Python keeps it required until unrequire(name) or the geometry's end;
// later accesses read the cache. Views: each array is a read-only view of the cache's memory whose
// base object (a BufferOwner) holds the Python geometry, so the geometry and its mesh outlive every
// view. refresh() and purge_quantities() first move each viewed buffer into its BufferOwner and leave
// a copy in the geometry: an old view keeps the values it had before the refresh / purge, a new
// access sees the recomputed ones.

#include "bindings.h"

#include "meshq/quantity_list.h"

#include <pybind11/stl.h>

#include <Eigen/SparseCore>

#include <array>
#include <cmath>
#include <complex>
#include <cstring>
#include <functional>
#include <type_traits>
#include <vector>

namespace meshq {
namespace python {

using namespace geometrycentral;
using namespace geometrycentral::surface;
using TangentBasis = std::array<Vector3, 2>;

static_assert(sizeof(Vector2) == 2 * sizeof(double) && std::is_standard_layout<Vector2>::value,
              "Vector2 must be two doubles to be viewed as complex128");
static_assert(sizeof(Vector3) == 3 * sizeof(double), "Vector3 must be three doubles to be viewed as (n, 3)");
static_assert(sizeof(TangentBasis) == 6 * sizeof(double), "a tangent basis must be six doubles");

namespace {

// ---- The handles of the two Python geometry classes (distinct C++ types for pybind11's hierarchy).
struct VertexPositionGeometryHandle : GeometryHandle {};
struct EdgeLengthGeometryHandle : GeometryHandle {};

// Clears NumPy's writeable flag (the view is of a cache the library owns).
void makeReadOnly(py::array& array) {
  py::detail::array_proxy(array.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
}

// The base object for views of `member`: the owner of its current buffer, made on first use.
// `takeBuffer` moves the buffer out of the member (leaving a copy) when it is retired.
py::object ownerOf(py::object self, GeometryHandle& handle, const void* member,
                   std::function<std::shared_ptr<void>()> takeBuffer) {
  auto found = handle.owners.find(member);
  if (found != handle.owners.end()) return py::cast(found->second.owner, py::return_value_policy::reference);
  auto* owner = new BufferOwner(self, &handle, member);
  py::object object = py::cast(owner, py::return_value_policy::take_ownership);
  handle.owners[member] = {owner, std::move(takeBuffer)};
  return object;
}

// ---- Per-element value layout: the NumPy dtype and the shape of one element's value.
template <typename T>
struct ValueLayout;
template <>
struct ValueLayout<double> {
  static py::dtype dtype() { return py::dtype::of<double>(); }
  static std::vector<py::ssize_t> shape() { return {}; }
};
template <>
struct ValueLayout<size_t> {
  static py::dtype dtype() { return py::dtype::of<uint64_t>(); }
  static std::vector<py::ssize_t> shape() { return {}; }
};
template <>
struct ValueLayout<Vector2> {
  static py::dtype dtype() { return py::dtype::of<std::complex<double>>(); }
  static std::vector<py::ssize_t> shape() { return {}; }
};
template <>
struct ValueLayout<Vector3> {
  static py::dtype dtype() { return py::dtype::of<double>(); }
  static std::vector<py::ssize_t> shape() { return {3}; }
};
template <>
struct ValueLayout<TangentBasis> {
  static py::dtype dtype() { return py::dtype::of<double>(); }
  static std::vector<py::ssize_t> shape() { return {2, 3}; }
};

// True when the live elements of kind E are exactly the first nElements raw slots (then a view of the
// leading part is the dense array). False for the corners of a manifold mesh with boundary, whose
// exterior halfedges' slots are interleaved with the corners'.
template <typename E>
bool liveElementsLead(GeometryHandle& handle) {
  const std::string key = typeShortName<E>();
  auto found = handle.leadingLive.find(key);
  if (found != handle.leadingLive.end()) return found->second;
  gcs::SurfaceMesh* mesh = handle.mesh->mesh.get();
  size_t n = nElements<E>(mesh);
  bool lead = true;
  for (size_t i = 0; i < n && lead; i++) lead = elementIsLive<E>(mesh, i);
  handle.leadingLive[key] = lead;
  return lead;
}

// An array over the values of `data`, one row per element in the mesh's index order: a view of the
// leading slots when the live elements lead (see liveElementsLead), else a copy.
template <typename E, typename T>
py::object meshDataArray(py::object self, GeometryHandle& handle, MeshData<E, T>& data, bool writable) {
  const size_t n = nElements<E>(handle.mesh->mesh.get());
  std::vector<py::ssize_t> shape = {py::ssize_t(n)};
  std::vector<py::ssize_t> tail = ValueLayout<T>::shape();
  shape.insert(shape.end(), tail.begin(), tail.end());
  std::vector<py::ssize_t> strides(shape.size());
  py::ssize_t stride = py::ssize_t(sizeof(double));
  if (std::is_same<T, Vector2>::value) stride = sizeof(std::complex<double>);
  if (std::is_same<T, size_t>::value) stride = sizeof(uint64_t);
  for (size_t k = shape.size(); k-- > 0;) {
    strides[k] = stride;
    stride *= shape[k];
  }
  if (!liveElementsLead<E>(handle)) {
    Eigen::Matrix<T, Eigen::Dynamic, 1> dense = data.toVector();
    py::array copy(ValueLayout<T>::dtype(), shape, strides);
    if (n > 0) std::memcpy(copy.mutable_data(), dense.data(), n * sizeof(T));
    makeReadOnly(copy);
    return std::move(copy);
  }
  py::object base;
  if (static_cast<const void*>(&data) == handle.inputBuffer) {
    base = self; // the input is never reallocated: the geometry itself keeps it
  } else {
    base = ownerOf(self, handle, &data, [&data]() -> std::shared_ptr<void> {
      auto held = std::make_shared<Eigen::Matrix<T, Eigen::Dynamic, 1>>();
      held->swap(data.raw());
      data.raw() = *held;
      return held;
    });
  }
  py::array view(ValueLayout<T>::dtype(), shape, strides, n > 0 ? data.raw().data() : nullptr, base);
  if (!writable) makeReadOnly(view);
  return std::move(view);
}

// A scipy.sparse.csc_matrix whose data / indices / indptr arrays are read-only views of the
// compressed Eigen matrix (SciPy keeps them as given: float64 / complex128 values, int32 indices).
template <typename S>
py::object sparseMatrix(py::object self, GeometryHandle& handle, Eigen::SparseMatrix<S>& matrix) {
  static_assert(std::is_same<typename Eigen::SparseMatrix<S>::StorageIndex, int>::value, "int32 indices expected");
  if (!matrix.isCompressed()) matrix.makeCompressed();
  py::object base = ownerOf(self, handle, &matrix, [&matrix]() -> std::shared_ptr<void> {
    auto held = std::make_shared<Eigen::SparseMatrix<S>>();
    held->swap(matrix);
    matrix = *held;
    return held;
  });
  const py::ssize_t nnz = matrix.nonZeros();
  py::array values(py::dtype::of<S>(), {nnz}, {py::ssize_t(sizeof(S))}, matrix.valuePtr(), base);
  py::array indices(py::dtype::of<int32_t>(), {nnz}, {py::ssize_t(sizeof(int32_t))}, matrix.innerIndexPtr(), base);
  py::array indptr(py::dtype::of<int32_t>(), {py::ssize_t(matrix.outerSize() + 1)}, {py::ssize_t(sizeof(int32_t))},
                   matrix.outerIndexPtr(), base);
  makeReadOnly(values);
  makeReadOnly(indices);
  makeReadOnly(indptr);
  static py::object csc = py::module_::import("scipy.sparse").attr("csc_matrix");
  return csc(py::make_tuple(values, indices, indptr), py::arg("shape") = py::make_tuple(matrix.rows(), matrix.cols()),
             py::arg("copy") = false);
}

template <typename E, typename T>
py::object valueOf(py::object self, GeometryHandle& handle, MeshData<E, T>& data) {
  return meshDataArray(self, handle, data, false);
}
template <typename S>
py::object valueOf(py::object self, GeometryHandle& handle, Eigen::SparseMatrix<S>& matrix) {
  return sparseMatrix(self, handle, matrix);
}
py::object valueOf(py::object, GeometryHandle&, double& scalar) { return py::float_(scalar); }

// Python's description of a member type.
template <typename E, typename T>
std::string pythonTypeOf(const MeshData<E, T>*) {
  std::string rows = std::string("n") + typeShortName<E>();
  if (std::is_same<T, double>::value) return "float64 (" + rows + ",)";
  if (std::is_same<T, size_t>::value) return "uint64 (" + rows + ",)";
  if (std::is_same<T, Vector2>::value) return "complex128 (" + rows + ",)";
  if (std::is_same<T, Vector3>::value) return "float64 (" + rows + ", 3)";
  return "float64 (" + rows + ", 2, 3)";
}
std::string pythonTypeOf(const Eigen::SparseMatrix<double>*) { return "scipy.sparse.csc_matrix float64"; }
std::string pythonTypeOf(const Eigen::SparseMatrix<std::complex<double>>*) {
  return "scipy.sparse.csc_matrix complex128";
}
std::string pythonTypeOf(const double*) { return "float"; }

template <typename E, typename T>
bool isCornerData(const MeshData<E, T>*) {
  return std::is_same<E, Corner>::value;
}
template <typename M>
bool isCornerData(const M*) {
  return false;
}

// "vertexGaussianCurvatures" -> "vertex_gaussian_curvatures", "hodge0Inverse" -> "hodge0_inverse".
std::string snakeCase(const std::string& name) {
  std::string out;
  for (char c : name) {
    if (c >= 'A' && c <= 'Z') {
      out += '_';
      out += char(c - 'A' + 'a');
    } else {
      out += c;
    }
  }
  return out;
}

// One row of the list as Python sees it.
struct QuantityRow {
  std::string name, snake, kind, cppType, pythonType, group, definition, geometryClass, requireKey;
  bool trianglesOnly = false;
  bool cornerCopy = false; // corner data: a copy on manifold meshes with boundary
  std::function<py::object(py::object)> get;
};

std::vector<QuantityRow>& quantityRows() {
  static std::vector<QuantityRow> rows;
  return rows;
}

// The value of one quantity: requires it on first access (GIL released), then reads the cache.
template <typename Interface, typename Member>
py::object readQuantity(py::object self, const std::string& name, const std::string& requireKey,
                        void (Interface::*require)(), void (Interface::*unrequire)(), Member Interface::*member) {
  GeometryHandle& handle = self.cast<GeometryHandle&>();
  Interface* geometry = dynamic_cast<Interface*>(handle.geometry.get());
  if (geometry == nullptr) throw py::type_error("this geometry has no quantity '" + requireKey + "'");
  if (handle.requiredByPython.count(requireKey) == 0) {
    {
      py::gil_scoped_release release;
      applyPythonThreadCount();
      try {
        (geometry->*require)(); // a require that throws leaves the count as it was
      } catch (const std::runtime_error& error) {
        // A group's compute names the group ("DECOperators: faces must be triangular ..."): name the member too.
        std::string message = error.what();
        if (message.compare(0, name.size() + 1, name + ":") != 0) message = name + ": " + message;
        throw std::runtime_error(message);
      }
    }
    if (!handle.requiredByPython.insert(requireKey).second) {
      py::gil_scoped_release release; // another Python thread required it meanwhile: keep one count
      (geometry->*unrequire)();
    }
  }
  return valueOf(self, handle, geometry->*member);
}

// Releases Python's requirement of one quantity (its group, for the DEC operators).
template <typename Interface>
void releaseQuantity(GeometryHandle& handle, const std::string& requireKey, void (Interface::*unrequire)()) {
  if (handle.requiredByPython.erase(requireKey) == 0) return;
  Interface* geometry = dynamic_cast<Interface*>(handle.geometry.get());
  py::gil_scoped_release release;
  (geometry->*unrequire)();
}

std::map<std::string, std::function<void(GeometryHandle&)>>& releasers() {
  static std::map<std::string, std::function<void(GeometryHandle&)>> table;
  return table;
}

template <typename Interface, typename Member>
void addRow(const char* kind, const char* cppType, const char* name, const char* group, bool trianglesOnly,
            const char* definition, const char* geometryClass, std::string requireKey, void (Interface::*require)(),
            void (Interface::*unrequire)(), Member Interface::*member) {
  const Member* tag = nullptr;
  QuantityRow row;
  row.name = name;
  row.snake = snakeCase(name);
  row.kind = kind;
  row.cppType = cppType;
  row.pythonType = pythonTypeOf(tag);
  row.group = group;
  row.definition = definition;
  row.geometryClass = geometryClass;
  row.requireKey = requireKey;
  row.trianglesOnly = trianglesOnly;
  row.cornerCopy = isCornerData(tag);
  row.get = [name = row.name, requireKey, require, unrequire, member](py::object self) {
    return readQuantity(self, name, requireKey, require, unrequire, member);
  };
  releasers()[requireKey] = [requireKey, unrequire](GeometryHandle& handle) {
    releaseQuantity(handle, requireKey, unrequire);
  };
  quantityRows().push_back(std::move(row));
}

const char* const kGroupTitles[] = {
#define MESHQ_PY_GROUP_TITLE(Group, title) title,
    MESHQ_QUANTITY_GROUPS(MESHQ_PY_GROUP_TITLE)
#undef MESHQ_PY_GROUP_TITLE
};
enum class GroupId {
#define MESHQ_PY_GROUP_ENUM(Group, title) Group,
  MESHQ_QUANTITY_GROUPS(MESHQ_PY_GROUP_ENUM)
#undef MESHQ_PY_GROUP_ENUM
};

// The require / unrequire pair and the key Python counts requirements under, per kind of row.
#define MESHQ_PY_REQUIRE_Cached(I, Name) #Name, &I::require##Name, &I::unrequire##Name
#define MESHQ_PY_REQUIRE_Abstract(I, Name) #Name, &I::require##Name, &I::unrequire##Name
#define MESHQ_PY_REQUIRE_DECOperators(I, Name) "DECOperators", &I::requireDECOperators, &I::unrequireDECOperators
#define MESHQ_PY_REQUIRE_PolygonDECOperators(I, Name)                                                                  \
  "PolygonDECOperators", &I::requirePolygonDECOperators, &I::unrequirePolygonDECOperators
#define MESHQ_PY_ROW(I, geometryClass, Kind, Type, name, Name, Group, Domain, definition)                              \
  addRow<I>(#Kind, #Type, #name, kGroupTitles[int(GroupId::Group)], MESHQ_TRIANGLES_ONLY_##Domain, definition,         \
            geometryClass, MESHQ_PY_REQUIRE_##Kind(I, Name), &I::name);
#define MESHQ_PY_BASE_ROW(...) MESHQ_PY_ROW(gcs::BaseGeometryInterface, "IntrinsicGeometry", __VA_ARGS__)
#define MESHQ_PY_INTRINSIC_ROW(...) MESHQ_PY_ROW(gcs::IntrinsicGeometryInterface, "IntrinsicGeometry", __VA_ARGS__)
#define MESHQ_PY_EXTRINSIC_ROW(...) MESHQ_PY_ROW(gcs::ExtrinsicGeometryInterface, "VertexPositionGeometry", __VA_ARGS__)
#define MESHQ_PY_EMBEDDED_ROW(...) MESHQ_PY_ROW(gcs::EmbeddedGeometryInterface, "VertexPositionGeometry", __VA_ARGS__)

void buildQuantityRows() {
  if (!quantityRows().empty()) return;
  MESHQ_BASE_QUANTITIES(MESHQ_PY_BASE_ROW)
  MESHQ_INTRINSIC_QUANTITIES(MESHQ_PY_INTRINSIC_ROW)
  MESHQ_EXTRINSIC_QUANTITIES(MESHQ_PY_EXTRINSIC_ROW)
  MESHQ_EMBEDDED_QUANTITIES(MESHQ_PY_EMBEDDED_ROW)
}

#undef MESHQ_PY_REQUIRE_Cached
#undef MESHQ_PY_REQUIRE_Abstract
#undef MESHQ_PY_REQUIRE_DECOperators
#undef MESHQ_PY_REQUIRE_PolygonDECOperators
#undef MESHQ_PY_ROW
#undef MESHQ_PY_BASE_ROW
#undef MESHQ_PY_INTRINSIC_ROW
#undef MESHQ_PY_EXTRINSIC_ROW
#undef MESHQ_PY_EMBEDDED_ROW

// The attribute's docstring: the row's definition, then what Python hands out.
std::string docstringOf(const QuantityRow& row) {
  std::string doc = row.definition + "\n\nC++: " + row.name + " (" + row.cppType + "), section \"" + row.group +
                    "\". Python: " + row.pythonType + ".";
  if (row.trianglesOnly) doc += " Triangle meshes only (ValueError naming the quantity and face otherwise).";
  if (row.pythonType.rfind("scipy", 0) == 0) {
    doc += " The matrix's data, indices and indptr are read-only views of the cached operator.";
  } else if (row.pythonType != "float") {
    doc += row.cornerCopy ? " A read-only view of the cache, one row per corner; a copy on a manifold mesh with "
                            "boundary (whose exterior halfedges' slots lie between the corners')."
                          : " A read-only view of the cache, one row per element in the mesh's index order.";
  }
  if (row.requireKey == "DECOperators" || row.requireKey == "PolygonDECOperators") {
    doc += " Computed with its group (" + row.requireKey + ").";
  }
  return doc;
}

const QuantityRow* findRow(const std::string& name) {
  for (const QuantityRow& row : quantityRows()) {
    if (row.name == name) return &row;
  }
  return nullptr;
}

void checkLengths(GeometryHandle& handle, const py::array_t<double, py::array::c_style>& lengths) {
  const size_t nEdges = handle.mesh->mesh->nEdges();
  if (lengths.ndim() != 1 || size_t(lengths.shape(0)) != nEdges) {
    throw py::value_error("edge_lengths: expected shape (" + std::to_string(nEdges) + ",), one length per edge, got " +
                          py::str(lengths.attr("shape")).cast<std::string>());
  }
  const double* x = lengths.data();
  for (size_t e = 0; e < nEdges; e++) {
    if (!std::isfinite(x[e]) || x[e] < 0.) {
      throw py::value_error("edge_lengths: edge " + std::to_string(e) + " has length " +
                            py::repr(py::float_(x[e])).cast<std::string>() + " (lengths must be finite and >= 0)");
    }
  }
}

} // namespace

void GeometryHandle::retireViewedBuffers() {
  std::map<const void*, ViewedBuffer> viewed;
  viewed.swap(owners);
  for (auto& entry : viewed) entry.second.owner->retire(entry.second.takeBuffer());
}

std::shared_ptr<GeometryHandle> makeVertexPositionGeometry(std::shared_ptr<MeshHandle> mesh,
                                                           py::array_t<double, py::array::c_style> positions) {
  auto handle = std::make_shared<VertexPositionGeometryHandle>();
  handle->mesh = std::move(mesh);
  gcs::SurfaceMesh& surface = *handle->mesh->mesh;
  const size_t n = surface.nVertices();
  if (positions.ndim() != 2 || size_t(positions.shape(0)) != n || positions.shape(1) != 3) {
    throw py::value_error("vertices: expected shape (" + std::to_string(n) + ", 3)");
  }
  auto geometry = std::make_unique<gcs::VertexPositionGeometry>(surface);
  const double* p = positions.data();
  size_t i = 0;
  for (Vertex v : surface.vertices()) {
    geometry->inputVertexPositions[v] = Vector3{p[3 * i], p[3 * i + 1], p[3 * i + 2]};
    i++;
  }
  handle->embedded = geometry.get();
  handle->inputBuffer = &geometry->inputVertexPositions;
  handle->geometry = std::move(geometry);
  return handle;
}

std::shared_ptr<GeometryHandle> adoptVertexPositionGeometry(std::shared_ptr<MeshHandle> mesh,
                                                            std::unique_ptr<gcs::VertexPositionGeometry> geometry) {
  auto handle = std::make_shared<VertexPositionGeometryHandle>();
  handle->mesh = std::move(mesh);
  handle->embedded = geometry.get();
  handle->inputBuffer = &geometry->inputVertexPositions;
  handle->geometry = std::move(geometry);
  return handle;
}

namespace {

std::shared_ptr<EdgeLengthGeometryHandle> makeEdgeLengthGeometry(std::shared_ptr<MeshHandle> mesh,
                                                                 py::array_t<double, py::array::c_style> lengths) {
  auto handle = std::make_shared<EdgeLengthGeometryHandle>();
  handle->mesh = std::move(mesh);
  checkLengths(*handle, lengths);
  gcs::SurfaceMesh& surface = *handle->mesh->mesh;
  EdgeData<double> input(surface);
  const double* x = lengths.data();
  size_t i = 0;
  for (Edge e : surface.edges()) input[e] = x[i++];
  auto geometry = std::make_unique<gcs::EdgeLengthGeometry>(surface, input);
  handle->inputBuffer = &geometry->inputEdgeLengths;
  handle->geometry = std::move(geometry);
  return handle;
}

py::object quantityByName(py::object self, const std::string& name) {
  const QuantityRow* row = findRow(name);
  if (row == nullptr) {
    throw py::value_error("unknown quantity '" + name + "'; meshq.quantity_names() lists every quantity");
  }
  GeometryHandle& handle = self.cast<GeometryHandle&>();
  if (row->geometryClass == "VertexPositionGeometry" && handle.embedded == nullptr) {
    throw py::value_error("quantity '" + name + "' needs vertex positions (a VertexPositionGeometry)");
  }
  return row->get(self);
}

void unrequireByName(GeometryHandle& handle, const std::string& name) {
  const QuantityRow* row = findRow(name);
  if (row == nullptr) throw py::value_error("unknown quantity '" + name + "'");
  releasers()[row->requireKey](handle);
}

} // namespace

void bindGeometry(py::module_& m) {
  buildQuantityRows();

  py::class_<BufferOwner>(m, "_BufferOwner", "Keeps a cached buffer (and its geometry) alive for NumPy views.");

  auto base = py::class_<GeometryHandle, std::shared_ptr<GeometryHandle>>(
      m, "IntrinsicGeometry",
      "The quantities computable from edge lengths (base of VertexPositionGeometry and EdgeLengthGeometry).\n\n"
      "Each quantity is an attribute computed on first access and kept required for the geometry's life\n"
      "(unrequire(name) releases it); arrays are read-only views of the cache.");
  base.def_property_readonly(
      "mesh", [](GeometryHandle& handle) { return handle.mesh; }, "the mesh this geometry is on");
  base.def(
      "quantity", [](py::object self, const std::string& name) { return quantityByName(self, name); }, py::arg("name"),
      "The quantity of C++ member name `name` (e.g. \"vertexGaussianCurvatures\"), as its attribute.");
  base.def("unrequire", &unrequireByName, py::arg("name"),
           "Releases Python's requirement of quantity `name` (C++ name); purge_quantities() may then free it.");
  base.def(
      "refresh",
      [](GeometryHandle& handle) {
        handle.retireViewedBuffers();
        py::gil_scoped_release release;
        applyPythonThreadCount();
        handle.geometry->refreshQuantities();
      },
      "Recomputes every required quantity from the current input (refreshQuantities()). Arrays taken before\n"
      "keep their old values; access the attribute again for the new ones.");
  base.def(
      "purge_quantities",
      [](GeometryHandle& handle) {
        handle.retireViewedBuffers();
        py::gil_scoped_release release;
        handle.geometry->purgeQuantities();
      },
      "Frees every quantity nobody requires (purgeQuantities()). Arrays taken before stay valid.");
  base.def_property_readonly(
      "required_quantities",
      [](GeometryHandle& handle) {
        return std::vector<std::string>(handle.requiredByPython.begin(), handle.requiredByPython.end());
      },
      "the require keys Python holds (quantity names; DECOperators / PolygonDECOperators for those groups)");

  auto positions =
      py::class_<VertexPositionGeometryHandle, GeometryHandle, std::shared_ptr<VertexPositionGeometryHandle>>(
          m, "VertexPositionGeometry", "A surface given by vertex positions in R^3: every quantity.");
  positions.def(
      py::init([](std::shared_ptr<MeshHandle> mesh,
                  py::array_t<double, py::array::c_style | py::array::forcecast> vertices) {
        return std::static_pointer_cast<VertexPositionGeometryHandle>(makeVertexPositionGeometry(mesh, vertices));
      }),
      py::arg("mesh"), py::arg("vertices"), "A geometry on `mesh` with vertex positions (nV, 3) in index order.");
  positions.def_property_readonly(
      "input_vertex_positions",
      [](py::object self) {
        GeometryHandle& handle = self.cast<GeometryHandle&>();
        return meshDataArray(self, handle, handle.embedded->inputVertexPositions, true);
      },
      "WRITABLE (nV, 3) view of the input positions (the same memory as vertex_positions): edit, then refresh().");
  positions.def(py::pickle(
      [](py::object self) {
        GeometryHandle& handle = self.cast<GeometryHandle&>();
        py::array current = meshDataArray(self, handle, handle.embedded->inputVertexPositions, false);
        return py::make_tuple(handle.mesh, py::array(current.attr("copy")()));
      },
      [](py::tuple state) {
        return std::static_pointer_cast<VertexPositionGeometryHandle>(makeVertexPositionGeometry(
            state[0].cast<std::shared_ptr<MeshHandle>>(), state[1].cast<py::array_t<double, py::array::c_style>>()));
      }));

  auto lengths = py::class_<EdgeLengthGeometryHandle, GeometryHandle, std::shared_ptr<EdgeLengthGeometryHandle>>(
      m, "EdgeLengthGeometry", "An intrinsic surface given by edge lengths: the IntrinsicGeometry quantities.");
  lengths.def(py::init([](std::shared_ptr<MeshHandle> mesh,
                          py::array_t<double, py::array::c_style | py::array::forcecast> edgeLengths) {
                return makeEdgeLengthGeometry(mesh, edgeLengths);
              }),
              py::arg("mesh"), py::arg("edge_lengths"),
              "A geometry on `mesh` from one length per edge (nE,) in edge index order (finite, >= 0).");
  lengths.def_property_readonly(
      "input_edge_lengths",
      [](py::object self) {
        GeometryHandle& handle = self.cast<GeometryHandle&>();
        auto* geometry = static_cast<gcs::EdgeLengthGeometry*>(handle.geometry.get());
        return meshDataArray(self, handle, geometry->inputEdgeLengths, true);
      },
      "WRITABLE (nE,) view of the input lengths (the same memory as edge_lengths): edit, then refresh().");
  lengths.def(py::pickle(
      [](py::object self) {
        GeometryHandle& handle = self.cast<GeometryHandle&>();
        auto* geometry = static_cast<gcs::EdgeLengthGeometry*>(handle.geometry.get());
        py::array current = meshDataArray(self, handle, geometry->inputEdgeLengths, false);
        return py::make_tuple(handle.mesh, py::array(current.attr("copy")()));
      },
      [](py::tuple state) {
        return makeEdgeLengthGeometry(state[0].cast<std::shared_ptr<MeshHandle>>(),
                                      state[1].cast<py::array_t<double, py::array::c_style>>());
      }));

  for (const QuantityRow& row : quantityRows()) {
    py::object cls = row.geometryClass == "IntrinsicGeometry" ? py::object(base) : py::object(positions);
    auto getter = py::cpp_function(row.get);
    cls.attr(row.snake.c_str()) =
        py::module_::import("builtins").attr("property")(getter, py::none(), py::none(), docstringOf(row));
  }

  m.def(
      "quantity_table",
      []() {
        py::list table;
        for (const QuantityRow& row : quantityRows()) {
          py::dict entry;
          entry["name"] = row.name;
          entry["attribute"] = row.snake;
          entry["kind"] = row.kind;
          entry["cpp_type"] = row.cppType;
          entry["python_type"] = row.pythonType;
          entry["group"] = row.group;
          entry["triangles_only"] = row.trianglesOnly;
          entry["definition"] = row.definition;
          entry["geometry_class"] = row.geometryClass;
          entry["docstring"] = docstringOf(row);
          table.append(entry);
        }
        return table;
      },
      "Every row of meshq's quantity list (include/meshq/quantity_list.h), in the list's order, as dicts.");
}

} // namespace python
} // namespace meshq
