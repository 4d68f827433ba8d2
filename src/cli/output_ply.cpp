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

void writePlyOutput(const ExportInput& input, const std::vector<ComputedQuantity>& quantities, std::ostream& out) {
  geometrycentral::surface::SimplePolygonMesh soup(input.mesh.getFaceVertexList(), input.vertexPositions);
  io::PropertyList vertexProperties, faceProperties;
  for (const ComputedQuantity& q : quantities) {
    io::PropertyList& target = q.info->element == ElementKind::Vertex ? vertexProperties : faceProperties;
    std::vector<std::string> suffixes = componentSuffixes(q.info->valueType);
    for (size_t k = 0; k < suffixes.size(); k++) {
      std::vector<double> column(q.values.nElements);
      for (size_t i = 0; i < column.size(); i++) column[i] = q.values.at(i, k);
      target.emplace_back(columnName(q.info->name, suffixes[k]), std::move(column));
    }
  }
  io::writePly(soup, out, !input.plyAscii, vertexProperties, faceProperties);
}

} // namespace

OutputFormat plyOutputFormat() {
  return {".ply", "the mesh with per-vertex and per-face quantities as double properties", checkPly, writePlyOutput};
}

} // namespace cli
} // namespace meshq
