#pragma once
// The file types `meshq compute` writes, chosen by the output's extension:
//   .ply   the mesh, with each per-vertex / per-face quantity as named double properties
//   .csv   one row per element, a header row
//   .npy   one quantity as a NumPy array of float64
//   .json  summary statistics of every quantity
//   .mtx   one sparse operator in Matrix Market coordinate format
// Each format first checks that it can hold the requested quantities (from the registry alone,
// before the mesh is read), then computes and writes them. A format asks for each quantity when it
// needs it and lets it go when done, so what is in memory at once is the mesh plus:
//   .json  one quantity (and its statistics' sorted copy);
//   .npy, .mtx  the one quantity;
//   .csv   one quantity: each is computed in turn and its values spilled to an unnamed temporary
//          file in the output's directory (gone however the run ends), the last one is kept; the
//          rows are then assembled from those;
//   .ply   every requested quantity, as the columns the PLY writer takes (one quantity's values
//          more while it is converted), plus the vertex positions.

#include "quantity_registry.h"
#include "step_timer.h"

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

struct ExportInput {
  geometrycentral::surface::SurfaceMesh& mesh;
  std::string meshDescription; // the input file name
  std::string outputPath;      // where the stream goes (spill files of .csv go beside it)
  bool manifoldReader;
  bool plyAscii; // .ply only: ascii instead of binary little-endian
  std::vector<const QuantityInfo*> quantities; // to write, in order
  // Evaluates one quantity (a timed step "compute <name>"); the caller owns the result.
  std::function<QuantityValues(const QuantityInfo&)> compute;
  // The vertex positions in dense order (.ply only).
  std::function<std::vector<geometrycentral::Vector3>()> vertexPositions;
  // For the formats' own steps ("write <file>"); a step never contains a compute.
  StepTimer& timer;
};

struct OutputFormat {
  std::string extension; // with the dot, lower case
  std::string description;
  // Throws UsageError if the format cannot hold these quantities.
  std::function<void(const std::vector<const QuantityInfo*>&)> check;
  // Computes the quantities through input.compute and writes them to the stream.
  std::function<void(const ExportInput&, std::ostream&)> write;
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
