// meshq._meshq._tufted_laplacian: buildTuftedLaplacian (geometrycentral/surface/tufted_laplacian.h)
// on a VertexPositionGeometry, as two scipy.sparse.csc_matrix over the computed matrices' own arrays
// (the matrices are not cached on the geometry: each is moved into the capsule its arrays share).
// The Python face, meshq.robust_laplacian, is in python/meshq/__init__.py.

#include "bindings.h"

#include "geometrycentral/surface/tufted_laplacian.h"

#include <tuple>

namespace meshq {
namespace python {

namespace {

// A csc_matrix over the arrays of `matrix`, which is moved into the capsule that owns them.
py::object cscMatrixTaking(Eigen::SparseMatrix<double>& matrix) {
  matrix.makeCompressed();
  auto* held = new Eigen::SparseMatrix<double>(std::move(matrix));
  py::capsule owner(held, [](void* p) { delete static_cast<Eigen::SparseMatrix<double>*>(p); });
  const py::ssize_t nnz = held->nonZeros(), nOuter = held->outerSize() + 1;
  py::array values(py::dtype::of<double>(), {nnz}, {py::ssize_t(sizeof(double))}, held->valuePtr(), owner);
  py::array indices(py::dtype::of<int32_t>(), {nnz}, {py::ssize_t(sizeof(int32_t))}, held->innerIndexPtr(), owner);
  py::array indptr(py::dtype::of<int32_t>(), {nOuter}, {py::ssize_t(sizeof(int32_t))}, held->outerIndexPtr(), owner);
  static py::object csc = py::module_::import("scipy.sparse").attr("csc_matrix");
  return csc(py::make_tuple(values, indices, indptr), py::arg("shape") = py::make_tuple(held->rows(), held->cols()),
             py::arg("copy") = false);
}

} // namespace

void bindRobustOperators(py::module_& m) {
  m.def(
      "_tufted_laplacian",
      [](std::shared_ptr<GeometryHandle> geometry, double relativeMollificationFactor) {
        if (geometry->embedded == nullptr) throw py::type_error("tufted Laplacian: needs a VertexPositionGeometry");
        Eigen::SparseMatrix<double> L, M;
        {
          py::gil_scoped_release release;
          applyPythonThreadCount();
          std::tie(L, M) =
              gcs::buildTuftedLaplacian(*geometry->mesh->mesh, *geometry->embedded, relativeMollificationFactor);
        }
        return py::make_tuple(cscMatrixTaking(L), cscMatrixTaking(M));
      },
      py::arg("geometry"), py::arg("relative_mollification_factor"),
      "(L, M) of buildTuftedLaplacian: the tufted Laplacian and lumped mass (Sharp & Crane 2020), both\n"
      "scipy.sparse.csc_matrix (nV, nV); see meshq.robust_laplacian.");
}

} // namespace python
} // namespace meshq
