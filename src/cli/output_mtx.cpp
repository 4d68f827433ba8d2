// .mtx: one sparse operator in Matrix Market coordinate format ("real general" or "complex
// general"), 1-based row and column indices (rows and columns are dense element indices + 1),
// entries column by column as the operator stores them, explicit zeros included. scipy.io.mmread
// and MATLAB's mmread read it.

#include "output_formats.h"

#include "cli_errors.h"
#include "text_format.h"

#include "geometrycentral/surface/io_writers.h"

namespace meshq {
namespace cli {

namespace io = geometrycentral::surface::io;

namespace {

void checkMtx(const std::vector<const QuantityInfo*>& quantities) {
  requireOneQuantity(quantities, ".mtx");
  const QuantityInfo& q = *quantities.front();
  if (q.element != ElementKind::Matrix) {
    throw UsageError(q.name + " is " + describeQuantityKind(q) +
                     ", not a sparse matrix; a .mtx file holds one operator (use .csv, .npy or .json)");
  }
}

void putEntry(io::OutputBuffer& out, double value) { putReal(out, value); }
void putEntry(io::OutputBuffer& out, const std::complex<double>& value) {
  putReal(out, value.real());
  out.put(' ');
  putReal(out, value.imag());
}

template <typename Scalar>
void writeMatrix(const ExportInput& input, const QuantityInfo& info, const Eigen::SparseMatrix<Scalar>& matrix,
                 const char* field, std::ostream& stream) {
  io::OutputBuffer out(stream);
  out.put("%%MatrixMarket matrix coordinate ");
  out.put(field);
  out.put(" general\n% ");
  out.put(info.name);
  out.put(" of ");
  out.put(singleLine(input.meshDescription));
  out.put(", written by meshq " MESHQ_VERSION "\n");
  out.putUnsigned(size_t(matrix.rows()));
  out.put(' ');
  out.putUnsigned(size_t(matrix.cols()));
  out.put(' ');
  out.putUnsigned(size_t(matrix.nonZeros()));
  out.put('\n');
  for (Eigen::Index column = 0; column < matrix.outerSize(); column++) {
    for (typename Eigen::SparseMatrix<Scalar>::InnerIterator it(matrix, column); it; ++it) {
      out.putUnsigned(size_t(it.row()) + 1);
      out.put(' ');
      out.putUnsigned(size_t(it.col()) + 1);
      out.put(' ');
      putEntry(out, it.value());
      out.put('\n');
    }
  }
  out.finish();
}

void writeMtx(const ExportInput& input, std::ostream& stream) {
  const QuantityInfo& info = *input.quantities.front();
  const QuantityValues values = input.compute(info);
  input.timer.run("write " + input.outputPath, [&]() {
    if (info.valueType == ValueType::ComplexMatrix) {
      writeMatrix(input, info, values.complexMatrix, "complex", stream);
    } else {
      writeMatrix(input, info, values.realMatrix, "real", stream);
    }
  });
}

} // namespace

OutputFormat mtxOutputFormat() { return {".mtx", "one sparse operator, Matrix Market coordinate", checkMtx, writeMtx}; }

} // namespace cli
} // namespace meshq
