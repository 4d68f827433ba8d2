// .json: summary statistics, no per-element values. Layout:
//   { "meshq": version, "mesh": {file, reader, vertices, edges, faces},
//     "quantities": { <name>: { "element", "valueType", "definition", ... } } }
// A per-element quantity has "count" (elements) and "statistics" (one number per element) or
// "components" (one statistics object per component: x, y, z, ...). A sparse matrix has "rows",
// "cols", "nonZeros", the statistics of its stored entries (real and imaginary parts separately
// for complex ones), the Frobenius norm and the largest |A − Aᴴ| entry ("maxAsymmetry", 0 for a
// symmetric / Hermitian matrix). Statistics: count, finiteCount, nanCount, infCount, min, max,
// mean, sum, standardDeviation, percentile2, median, percentile98 — over the finite values; JSON
// has no NaN, so statistics of no finite value are null.

#include "output_formats.h"

#include "statistics.h"

#include <nlohmann/json.hpp>

#include <cmath>

namespace meshq {
namespace cli {

namespace {

using Json = nlohmann::ordered_json;

Json number(double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); }

Json statisticsJson(const std::vector<double>& values, size_t offset = 0, size_t stride = 1) {
  Summary s = summarize(values, offset, stride);
  return Json{{"count", s.count},
              {"finiteCount", s.finiteCount},
              {"nanCount", s.nanCount},
              {"infCount", s.infCount},
              {"min", number(s.min)},
              {"max", number(s.max)},
              {"mean", number(s.mean)},
              {"sum", number(s.sum)},
              {"standardDeviation", number(s.standardDeviation)},
              {"percentile2", number(s.percentile2)},
              {"median", number(s.median)},
              {"percentile98", number(s.percentile98)}};
}

double magnitude(double x) { return std::fabs(x); }
double magnitude(const std::complex<double>& z) { return std::abs(z); }
double conjugate(double x) { return x; }
std::complex<double> conjugate(const std::complex<double>& z) { return std::conj(z); }

template <typename Scalar>
void addMatrixStatistics(const Eigen::SparseMatrix<Scalar>& matrix, Json& json) {
  json["rows"] = matrix.rows();
  json["cols"] = matrix.cols();
  json["nonZeros"] = matrix.nonZeros();
  std::vector<double> real, imaginary;
  for (Eigen::Index column = 0; column < matrix.outerSize(); column++) {
    for (typename Eigen::SparseMatrix<Scalar>::InnerIterator it(matrix, column); it; ++it) {
      real.push_back(std::real(it.value()));
      imaginary.push_back(std::imag(it.value()));
    }
  }
  if (std::is_same<Scalar, double>::value) {
    json["statistics"] = statisticsJson(real);
  } else {
    json["components"] = Json{{"real", statisticsJson(real)}, {"imag", statisticsJson(imaginary)}};
  }
  json["frobeniusNorm"] = number(matrix.norm());
  if (matrix.rows() == matrix.cols()) {
    Eigen::SparseMatrix<Scalar> adjoint = matrix.transpose();
    for (Eigen::Index k = 0; k < adjoint.outerSize(); k++) {
      for (typename Eigen::SparseMatrix<Scalar>::InnerIterator it(adjoint, k); it; ++it) it.valueRef() = conjugate(it.value());
    }
    Eigen::SparseMatrix<Scalar> difference = matrix - adjoint;
    double largest = 0.;
    for (Eigen::Index k = 0; k < difference.outerSize(); k++) {
      for (typename Eigen::SparseMatrix<Scalar>::InnerIterator it(difference, k); it; ++it) {
        largest = std::max(largest, magnitude(it.value()));
      }
    }
    json["maxAsymmetry"] = number(largest);
  }
}

Json quantityJson(const QuantityInfo& info, const QuantityValues& values) {
  Json json{{"element", elementName(info.element)},
            {"valueType", valueTypeName(info.valueType)},
            {"definition", info.definition}};
  if (info.valueType == ValueType::RealMatrix) {
    addMatrixStatistics(values.realMatrix, json);
  } else if (info.valueType == ValueType::ComplexMatrix) {
    addMatrixStatistics(values.complexMatrix, json);
  } else {
    json["count"] = values.nElements;
    std::vector<std::string> suffixes = componentSuffixes(info.valueType);
    if (suffixes.size() == 1) {
      json["statistics"] = statisticsJson(values.values);
    } else {
      Json components = Json::object();
      for (size_t k = 0; k < suffixes.size(); k++) {
        components[suffixes[k]] = statisticsJson(values.values, k, suffixes.size());
      }
      json["components"] = components;
    }
  }
  return json;
}

// Each quantity is computed, summarized and released before the next: only summaries accumulate.
void writeJson(const ExportInput& input, std::ostream& out) {
  Json json;
  json["meshq"] = MESHQ_VERSION;
  json["mesh"] = Json{{"file", input.meshDescription},
                      {"reader", input.manifoldReader ? "manifold" : "general"},
                      {"vertices", input.mesh.nVertices()},
                      {"edges", input.mesh.nEdges()},
                      {"faces", input.mesh.nFaces()}};
  Json all = Json::object();
  for (const QuantityInfo* q : input.quantities) all[q->name] = quantityJson(*q, input.compute(*q));
  json["quantities"] = all;
  // Invalid UTF-8 (e.g. in a file name) is replaced rather than thrown on.
  input.timer.run("write " + input.outputPath,
                  [&]() { out << json.dump(2, ' ', false, Json::error_handler_t::replace) << '\n'; });
}

} // namespace

OutputFormat jsonOutputFormat() {
  return {".json", "summary statistics of every quantity (any kind)", [](const std::vector<const QuantityInfo*>&) {},
          writeJson};
}

} // namespace cli
} // namespace meshq
