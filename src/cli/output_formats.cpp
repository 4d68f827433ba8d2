#include "output_formats.h"

#include "cli_errors.h"

#include "geometrycentral/surface/io_writers.h"

#include <algorithm>
#include <cctype>
#include <cmath>

namespace meshq {
namespace cli {

const std::vector<OutputFormat>& outputFormats() {
  static const std::vector<OutputFormat> formats = {plyOutputFormat(), csvOutputFormat(), npyOutputFormat(),
                                                    jsonOutputFormat(), mtxOutputFormat()};
  return formats;
}

const OutputFormat& outputFormatFor(const std::string& path) {
  size_t slash = path.find_last_of('/');
  size_t dot = path.find_last_of('.');
  std::string extension;
  if (dot != std::string::npos && (slash == std::string::npos || dot > slash)) extension = path.substr(dot);
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  std::string known;
  for (const OutputFormat& format : outputFormats()) {
    if (format.extension == extension) return format;
    known += (known.empty() ? "" : ", ") + format.extension;
  }
  throw UsageError(path + ": unsupported output type " + (extension.empty() ? "(no extension)" : "'" + extension + "'") +
                   "; use one of " + known);
}

void requireOneQuantity(const std::vector<const QuantityInfo*>& quantities, const std::string& format) {
  if (quantities.size() == 1) return;
  std::string names;
  for (const QuantityInfo* q : quantities) names += (names.empty() ? "" : ", ") + q->name;
  throw UsageError("a " + format + " file holds one quantity, got " + std::to_string(quantities.size()) + " (" +
                   names + "); use .csv or .json for several");
}

void requireNoMatrices(const std::vector<const QuantityInfo*>& quantities, const std::string& format) {
  for (const QuantityInfo* q : quantities) {
    if (q->element == ElementKind::Matrix) {
      throw UsageError(q->name + " is " + describeQuantityKind(*q) + ", which a " + format +
                       " file cannot hold; write it to .mtx (or .json for its statistics)");
    }
  }
}

void requireOneElementKind(const std::vector<const QuantityInfo*>& quantities, const std::string& format) {
  for (const QuantityInfo* q : quantities) {
    if (q->element != quantities.front()->element) {
      throw UsageError("a " + format + " file has one row per element, but " + quantities.front()->name + " is " +
                       describeQuantityKind(*quantities.front()) + " and " + q->name + " is " +
                       describeQuantityKind(*q) + "; write them to separate files");
    }
  }
}

void putReal(geometrycentral::surface::io::OutputBuffer& out, double value) {
  if (std::isnan(value)) {
    out.put("nan");
  } else {
    out.putDouble(value);
  }
}

} // namespace cli
} // namespace meshq
