// .ply: the mesh (vertices in dense order, faces from f.halfedge()) with every per-vertex and
// per-face quantity as `property double <name>` of its element; a Vector3 quantity becomes
// <name>_x, <name>_y, <name>_z (see componentSuffixes). Binary little-endian unless --ascii.
// Written by the IO module's PLY writer.

#include "output_formats.h"

#include "cli_errors.h"

#include "geometrycentral/surface/io_writers.h"

namespace meshq {
namespace cli {

namespace io = geometrycentral::surface::io;

namespace {

void checkPly(const std::vector<const QuantityInfo*>& quantities) {
  requireNoMatrices(quantities, ".ply");
  for (const QuantityInfo* q : quantities) {
    if (q->element != ElementKind::Vertex && q->element != ElementKind::Face) {
      throw UsageError(q->name + " is " + describeQuantityKind(*q) +
                       "; a .ply file holds per-vertex and per-face quantities (use .csv, .npy or .json)");
    }
  }
}

// The PLY writer takes every property at once: each quantity is computed and turned into its
// columns, then released.
void writePlyOutput(const ExportInput& input, std::ostream& out) {
  io::PropertyList vertexProperties, faceProperties;
  for (const QuantityInfo* q : input.quantities) {
    const QuantityValues values = input.compute(*q);
    io::PropertyList& target = q->element == ElementKind::Vertex ? vertexProperties : faceProperties;
    std::vector<std::string> suffixes = componentSuffixes(q->valueType);
    for (size_t k = 0; k < suffixes.size(); k++) {
      std::vector<double> column(values.nElements);
      for (size_t i = 0; i < column.size(); i++) column[i] = values.at(i, k);
      target.emplace_back(columnName(q->name, suffixes[k]), std::move(column));
    }
  }
  geometrycentral::surface::SimplePolygonMesh soup(input.mesh.getFaceVertexList(), input.vertexPositions());
  input.timer.run("write " + input.outputPath,
                  [&]() { io::writePly(soup, out, !input.plyAscii, vertexProperties, faceProperties); });
}

} // namespace

OutputFormat plyOutputFormat() {
  return {".ply", "the mesh with per-vertex and per-face quantities as double properties", checkPly, writePlyOutput};
}

} // namespace cli
} // namespace meshq
