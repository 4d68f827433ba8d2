// .csv: one row per element in dense order, preceded by a header row. The first column is the
// element index, named after the element ("vertex", "face", ...; absent for single numbers); then
// one column per component of each quantity, named as in componentSuffixes (faceNormals_x, ...).
// Values read back to the same bits; NaN is written "nan", infinities "inf" / "-inf".

#include "output_formats.h"

#include "geometrycentral/surface/io_writers.h"

namespace meshq {
namespace cli {

namespace io = geometrycentral::surface::io;

namespace {

void checkCsv(const std::vector<const QuantityInfo*>& quantities) {
  requireNoMatrices(quantities, ".csv");
  requireOneElementKind(quantities, ".csv");
}

void writeCsv(const ExportInput&, const std::vector<ComputedQuantity>& quantities, std::ostream& stream) {
  io::OutputBuffer out(stream);
  const ElementKind element = quantities.front().info->element;
  const bool indexColumn = element != ElementKind::Scalar;
  bool first = true;
  auto separator = [&]() {
    if (!first) out.put(',');
    first = false;
  };
  if (indexColumn) {
    separator();
    out.put(elementName(element));
  }
  for (const ComputedQuantity& q : quantities) {
    for (const std::string& suffix : componentSuffixes(q.info->valueType)) {
      separator();
      out.put(columnName(q.info->name, suffix));
    }
  }
  out.put('\n');
  const size_t nElements = quantities.front().values.nElements;
  for (size_t i = 0; i < nElements; i++) {
    first = true;
    if (indexColumn) {
      separator();
      out.putUnsigned(i);
    }
    for (const ComputedQuantity& q : quantities) {
      for (size_t k = 0; k < q.values.nComponents; k++) {
        separator();
        putReal(out, q.values.at(i, k));
      }
    }
    out.put('\n');
  }
  out.finish();
}

} // namespace

OutputFormat csvOutputFormat() {
  return {".csv", "one row per element, header row; quantities on one element type", checkCsv, writeCsv};
}

} // namespace cli
} // namespace meshq
