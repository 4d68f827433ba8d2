// meshq._meshq._tufted_laplacian: buildTuftedLaplacian (geometrycentral/surface/tufted_laplacian.h)
// on a VertexPositionGeometry, as two scipy.sparse.csc_matrix that own copies of the arrays (the
// matrices are not cached on the geometry). The Python face, meshq.robust_laplacian, is in
// python/meshq/__init__.py.

#include "bindings.h"

#include "geometrycentral/surface/tufted_laplacian.h"

#include <cstring>
#include <tuple>

namespace meshq {
namespace python {

namespace {

// A csc_matrix owning float64 data and int32 index arrays copied from the compressed matrix.
py::object ownedCscMatrix(Eigen::SparseMatrix<double>& matrix) {
  if (!matrix.isCompressed()) matrix.makeCompressed();
  const py::ssize_t nnz = matrix.nonZeros(), nOuter = matrix.outerSize() + 1;
  py::array_t<double> values(nnz);
  py::array_t<int32_t> indices(nnz), indptr(nOuter);
  if (nnz > 0) {
    std::memcpy(values.mutable_data(), matrix.valuePtr(), sizeof(double) * size_t(nnz));
    std::memcpy(indices.mutable_data(), matrix.innerIndexPtr(), sizeof(int32_t) * size_t(nnz));
  }
  std::memcpy(indptr.mutable_data(), matrix.outerIndexPtr(), sizeof(int32_t) * size_t(nOuter));
  static py::object csc = py::module_::import("scipy.sparse").attr("csc_matrix");
  return csc(py::make_tuple(values, indices, indptr), py::arg("shape") = py::make_tuple(matrix.rows(), matrix.cols()),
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
        return py::make_tuple(ownedCscMatrix(L), ownedCscMatrix(M));
      },
      py::arg("geometry"), py::arg("relative_mollification_factor"),
      "(L, M) of buildTuftedLaplacian: the tufted Laplacian and lumped mass (Sharp & Crane 2020), both\n"
      "scipy.sparse.csc_matrix (nV, nV); see meshq.robust_laplacian.");
}

} // namespace python
} // namespace meshq
