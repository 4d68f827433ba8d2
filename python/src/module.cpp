// The extension module meshq._meshq: reading and writing meshes, the thread count, the error
// translation, and the mesh / geometry classes (mesh_bindings.cpp, geometry_bindings.cpp). The Python
// package python/meshq/__init__.py checks array arguments and re-exports these.

#include "bindings.h"

#include "geometrycentral/surface/meshio.h"
#include "geometrycentral/utilities/parallel.h"

#include <pybind11/stl.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <sys/stat.h>

namespace meshq {
namespace python {

namespace {

std::atomic<int> gThreadCount{0};

bool pathExists(const std::string& path) {
  struct stat info;
  return ::stat(path.c_str(), &info) == 0;
}

[[noreturn]] void raise(PyObject* type, const std::string& message) {
  PyErr_SetString(type, message.c_str());
  throw py::error_already_set();
}

} // namespace

void applyPythonThreadCount() { geometrycentral::setNumThreads(gThreadCount.load()); }
int pythonThreadCount() { return gThreadCount.load(); }
void setPythonThreadCount(int n) { gThreadCount.store(n > 0 ? n : 0); }

// The readers (src/io/io_common.cpp) throw std::runtime_error "<file>: file not found", "<file>: is a
// directory, not a mesh file", "<file>: cannot open file: <strerror>", "<file>: read error: ..." when
// the file cannot be read, and "<file>, line N: ..." / "<file>, byte offset N: ..." / "<file>: ..." for
// bad contents (ValueError).
void raiseReadError(const std::string& path, const std::exception& error) {
  const std::string message = error.what();
  const std::string prefix = path + ": ";
  auto says = [&](const char* what) {
    return message.compare(0, prefix.size() + std::strlen(what), prefix + what) == 0;
  };
  if (says("file not found")) raise(PyExc_FileNotFoundError, message);
  if (says("is a directory")) raise(PyExc_IsADirectoryError, message);
  if (says("cannot open file") || says("read error")) {
    raise(pathExists(path) ? PyExc_OSError : PyExc_FileNotFoundError, message);
  }
  raise(PyExc_ValueError, message);
}

// meshq reports bad input with std::runtime_error (naming the file, element or argument): ValueError.
// std::logic_error (a misuse, e.g. an unbalanced unrequire) becomes RuntimeError; pybind11's own
// exceptions and std::invalid_argument / std::out_of_range keep pybind11's mapping.
void registerExceptionTranslation() {
  py::register_exception_translator([](std::exception_ptr pointer) {
    if (!pointer) return;
    try {
      std::rethrow_exception(pointer);
    } catch (const py::builtin_exception&) {
      throw;
    } catch (const std::invalid_argument&) {
      throw;
    } catch (const std::out_of_range&) {
      throw;
    } catch (const std::runtime_error& error) {
      PyErr_SetString(PyExc_ValueError, error.what());
    } catch (const std::logic_error& error) {
      PyErr_SetString(PyExc_RuntimeError, error.what());
    }
  });
}

} // namespace python
} // namespace meshq

PYBIND11_MODULE(_meshq, m) {
  using namespace meshq::python;
  m.doc() = "meshq's C++ library (discrete differential geometry of surface meshes); see the package meshq";
  registerExceptionTranslation();
  bindMesh(m);
  bindGeometry(m);
  bindImmediates(m);
  bindRobustOperators(m);

  m.def(
      "_read",
      [](const std::string& path, bool manifold, const std::string& type) {
        auto mesh = std::make_shared<MeshHandle>();
        mesh->manifold = manifold;
        std::unique_ptr<gcs::VertexPositionGeometry> geometry;
        try {
          py::gil_scoped_release release;
          applyPythonThreadCount();
          if (manifold) {
            auto result = gcs::readManifoldSurfaceMesh(path, type);
            mesh->mesh = std::move(std::get<0>(result));
            geometry = std::move(std::get<1>(result));
          } else {
            auto result = gcs::readSurfaceMesh(path, type);
            mesh->mesh = std::move(std::get<0>(result));
            geometry = std::move(std::get<1>(result));
          }
        } catch (const std::runtime_error& error) {
          raiseReadError(path, error);
        }
        std::shared_ptr<GeometryHandle> handle = adoptVertexPositionGeometry(mesh, std::move(geometry));
        return py::make_tuple(mesh, handle);
      },
      py::arg("path"), py::arg("manifold"), py::arg("type"));
  m.def("_build_mesh", &buildMesh, py::arg("offsets"), py::arg("indices"), py::arg("manifold"));
  m.def(
      "_write",
      [](std::shared_ptr<GeometryHandle> geometry, const std::string& path, const std::string& type,
         std::optional<py::array_t<double, py::array::c_style | py::array::forcecast>> uvs) {
        if (geometry->embedded == nullptr) throw py::type_error("write: needs a VertexPositionGeometry");
        gcs::SurfaceMesh& mesh = *geometry->mesh->mesh;
        std::optional<gcs::CornerData<geometrycentral::Vector2>> corners;
        if (uvs) { // (nCorners, 2), checked by the package: corner k of the mesh's index order
          corners.emplace(mesh);
          const double* uv = uvs->data();
          size_t k = 0;
          for (gcs::Corner c : mesh.corners()) {
            (*corners)[c] = geometrycentral::Vector2{uv[2 * k], uv[2 * k + 1]};
            k++;
          }
        }
        try {
          py::gil_scoped_release release;
          if (corners) {
            gcs::writeSurfaceMesh(mesh, *geometry->embedded, *corners, path, type);
          } else {
            gcs::writeSurfaceMesh(mesh, *geometry->embedded, path, type);
          }
        } catch (const std::runtime_error& error) {
          const std::string message = error.what();
          bool cannotOpen = message.find("cannot open") != std::string::npos;
          PyErr_SetString(cannotOpen ? PyExc_OSError : PyExc_ValueError, message.c_str());
          throw py::error_already_set();
        }
      },
      py::arg("geometry"), py::arg("path"), py::arg("type"), py::arg("uvs") = py::none());
  m.def("set_num_threads", &setPythonThreadCount, py::arg("n"),
        "Threads meshq's kernels use, from any Python thread: n >= 1, or 0 for the default (OMP_NUM_THREADS\n"
        "or one per hardware thread). Results are bitwise identical for any count.");
  m.def(
      "get_num_threads", []() { return pythonThreadCount(); },
      "The count set by set_num_threads (0: the library's default).");
}
