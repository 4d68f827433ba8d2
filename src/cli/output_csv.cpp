// .csv: one row per element in dense order, preceded by a header row. The first column is the
// element index, named after the element ("vertex", "face", ...; absent for single numbers); then
// one column per component of each quantity, named as in componentSuffixes (faceNormals_x, ...).
// Values read back to the same bits; NaN is written "nan", infinities "inf" / "-inf".
//
// A row holds every quantity, but the quantities are computed one at a time: each but the last is
// spilled, as raw doubles, to an unnamed temporary file in the output's directory (O_TMPFILE, or
// tmpfile() where the file system lacks it), so none disappears into memory and nothing is left
// behind however the run ends; the rows are then assembled reading those files in step.

#include "output_formats.h"

#include "geometrycentral/surface/io_writers.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <unistd.h>

namespace meshq {
namespace cli {

namespace io = geometrycentral::surface::io;

namespace {

void checkCsv(const std::vector<const QuantityInfo*>& quantities) {
  requireNoMatrices(quantities, ".csv");
  requireOneElementKind(quantities, ".csv");
}

// One quantity's values (element-major) in an unnamed temporary file, read back element by element.
class SpilledValues {
public:
  SpilledValues(const std::string& outputPath, const QuantityValues& values) : nComponents(values.nComponents) {
    std::filesystem::path directory = std::filesystem::path(outputPath).parent_path();
    if (directory.empty()) directory = ".";
    errno = 0;
    int descriptor = open(directory.c_str(), O_TMPFILE | O_RDWR, 0600);
    file = descriptor >= 0 ? fdopen(descriptor, "w+b") : std::tmpfile();
    if (!file && descriptor >= 0) close(descriptor);
    if (!file) fail("cannot create a temporary file");
    std::setvbuf(file, nullptr, _IOFBF, size_t(1) << 20);
    if (std::fwrite(values.values.data(), sizeof(double), values.values.size(), file) != values.values.size() ||
        std::fflush(file) != 0 || std::fseek(file, 0, SEEK_SET) != 0) {
      fail("writing a temporary file failed");
    }
  }
  ~SpilledValues() {
    if (file) std::fclose(file);
  }
  SpilledValues(const SpilledValues&) = delete;
  SpilledValues& operator=(const SpilledValues&) = delete;

  // The next element's nComponents values.
  const double* next() {
    buffer.resize(nComponents);
    if (std::fread(buffer.data(), sizeof(double), nComponents, file) != nComponents) {
      fail("reading back a temporary file failed");
    }
    return buffer.data();
  }

  const size_t nComponents;

private:
  [[noreturn]] void fail(const std::string& what) {
    const std::string reason = errno ? std::string(" (") + std::strerror(errno) + ")" : "";
    throw std::runtime_error(what + " for the .csv columns" + reason);
  }
  std::FILE* file = nullptr;
  std::vector<double> buffer;
};

void writeCsv(const ExportInput& input, std::ostream& stream) {
  const std::vector<const QuantityInfo*>& quantities = input.quantities;
  std::vector<std::unique_ptr<SpilledValues>> spilled;
  QuantityValues last;
  for (size_t q = 0; q < quantities.size(); q++) {
    QuantityValues values = input.compute(*quantities[q]);
    if (q + 1 < quantities.size()) {
      spilled.push_back(std::make_unique<SpilledValues>(input.outputPath, values));
    } else {
      last = std::move(values);
    }
  }
  input.timer.run("write " + input.outputPath, [&]() {
  io::OutputBuffer out(stream);
  const ElementKind element = quantities.front()->element;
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
  for (const QuantityInfo* q : quantities) {
    for (const std::string& suffix : componentSuffixes(q->valueType)) {
      separator();
      out.put(columnName(q->name, suffix));
    }
  }
  out.put('\n');
  const size_t nElements = last.nElements; // every quantity is on the same elements
  for (size_t i = 0; i < nElements; i++) {
    first = true;
    if (indexColumn) {
      separator();
      out.putUnsigned(i);
    }
    for (const std::unique_ptr<SpilledValues>& values : spilled) {
      const double* row = values->next();
      for (size_t k = 0; k < values->nComponents; k++) {
        separator();
        putReal(out, row[k]);
      }
    }
    for (size_t k = 0; k < last.nComponents; k++) {
      separator();
      putReal(out, last.at(i, k));
    }
    out.put('\n');
  }
  out.finish();
  });
}

} // namespace

OutputFormat csvOutputFormat() {
  return {".csv", "one row per element, header row; quantities on one element type", checkCsv, writeCsv};
}

} // namespace cli
} // namespace meshq
