#pragma once
// The file types `meshq compute` writes, chosen by the output's extension:
//   .ply   the mesh, with each per-vertex / per-face quantity as named double properties
//   .csv   one row per element, a header row
//   .npy   one quantity as a NumPy array of float64
//   .json  summary statistics of every quantity
//   .mtx   one sparse operator in Matrix Market coordinate format
// Each format first checks that it can hold the requested quantities (from the registry alone,
// before the mesh is read), then writes the computed values to a stream.

#include "quantity_registry.h"

#include "geometrycentral/surface/surface_mesh.h"

#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace geometrycentral {
namespace surface {
namespace io {
class OutputBuffer;
}
} // namespace surface
} // namespace geometrycentral

namespace meshq {
namespace cli {

struct ComputedQuantity {
  const QuantityInfo* info;
  QuantityValues values;
};

struct ExportInput {
  geometrycentral::surface::SurfaceMesh& mesh;
  std::vector<geometrycentral::Vector3> vertexPositions; // dense vertex order
  std::string meshDescription;                           // the input file name
  bool manifoldReader;
  bool plyAscii; // .ply only: ascii instead of binary little-endian
};

struct OutputFormat {
  std::string extension; // with the dot, lower case
  std::string description;
  // Throws UsageError if the format cannot hold these quantities.
  std::function<void(const std::vector<const QuantityInfo*>&)> check;
  std::function<void(const ExportInput&, const std::vector<ComputedQuantity>&, std::ostream&)> write;
};

// Every format, and the one for a file name (by its lower-cased extension; throws UsageError).
const std::vector<OutputFormat>& outputFormats();
const OutputFormat& outputFormatFor(const std::string& path);

// The formats, one per file.
OutputFormat plyOutputFormat();
OutputFormat csvOutputFormat();
OutputFormat npyOutputFormat();
OutputFormat jsonOutputFormat();
OutputFormat mtxOutputFormat();

// ---- Checks shared by the formats; `format` is the extension used in messages.
void requireOneQuantity(const std::vector<const QuantityInfo*>& quantities, const std::string& format);
void requireNoMatrices(const std::vector<const QuantityInfo*>& quantities, const std::string& format);
void requireOneElementKind(const std::vector<const QuantityInfo*>& quantities, const std::string& format);

// A double as text that reads back to the same bits (%.17g); every NaN is written "nan".
void putReal(geometrycentral::surface::io::OutputBuffer& out, double value);

} // namespace cli
} // namespace meshq
