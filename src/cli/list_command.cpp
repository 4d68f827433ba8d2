// `meshq list`: the quantity registry as a table, grouped as in the quantity reference; with
// --markdown, the same as the Markdown page docs/QUANTITIES.md.

#include "commands.h"

#include "output_formats.h"
#include "quantity_registry.h"
#include "text_format.h"

#include <algorithm>
#include <iostream>

namespace meshq {
namespace cli {

namespace {

const char* facesName(const QuantityInfo& q) { return q.trianglesOnly ? "triangles" : "any"; }

// A definition as a Markdown table cell: '|' (norms) escaped.
std::string markdownCell(const std::string& text) {
  std::string cell;
  for (char ch : text) {
    if (ch == '|') cell += '\\';
    cell += ch;
  }
  return cell;
}

void printTable() {
  size_t nameWidth = 0;
  for (const QuantityInfo& q : quantityRegistry()) nameWidth = std::max(nameWidth, q.name.size());
  const int width = int(nameWidth);
  std::cout << formatted("  %-*s  %-12s  %-14s  %-9s  %s\n", width, "quantity", "element", "value type", "faces",
                         "definition");
  std::string group;
  for (const QuantityInfo& q : quantityRegistry()) {
    if (q.group != group) {
      group = q.group;
      std::cout << "\n" << group << "\n";
    }
    std::cout << formatted("  %-*s  %-12s  %-14s  %-9s  %s\n", width, q.name.c_str(), elementName(q.element),
                           valueTypeName(q.valueType), facesName(q), q.definition.c_str());
  }
  std::cout << "\n" << quantityRegistry().size() << " quantities. Output types of `meshq compute`:\n";
  for (const OutputFormat& format : outputFormats()) {
    std::cout << formatted("  %-6s %s\n", format.extension.c_str(), format.description.c_str());
  }
}

void printMarkdown() {
  std::cout << "# Quantity reference\n\n"
               "Every quantity meshq computes, as `meshq list --markdown` prints it from the library's one list of\n"
               "quantities (`include/meshq/quantity_list.h`). Each is a member of `VertexPositionGeometry` (and of\n"
               "`EdgeLengthGeometry` for the intrinsic ones) with `require<Name>()` / `unrequire<Name>()`; the DEC\n"
               "operators come together from `requireDECOperators()` and the polygon DEC operators from\n"
               "`requirePolygonDECOperators()`. Curvatures are integrated unless the definition says pointwise.\n"
               "\"faces: triangles\" means the quantity throws on a mesh with a non-triangular face; on\n"
               "`EdgeLengthGeometry` everything computed from lengths needs triangles. Notation: p_v positions,\n"
               "ℓ_e edge lengths, A_f face areas, A*_v vertex dual areas, θ_c corner angles, w cotan weights,\n"
               "β_e dihedral angles, n_f / N_v unit face / vertex normals; Vector2 values are complex numbers\n"
               "x + iy. Conventions and the differences from geometry-central: [CONVENTIONS.md](CONVENTIONS.md).\n";
  std::string group;
  for (const QuantityInfo& q : quantityRegistry()) {
    if (q.group != group) {
      group = q.group;
      std::cout << "\n## " << group << "\n\n"
                << "| quantity | element | value type | faces | definition |\n"
                << "| --- | --- | --- | --- | --- |\n";
    }
    std::cout << "| `" << q.name << "` | " << elementName(q.element) << " | " << valueTypeName(q.valueType) << " | "
              << facesName(q) << " | " << markdownCell(q.definition) << " |\n";
  }
}

} // namespace

int runList(bool markdown) {
  if (markdown) {
    printMarkdown();
  } else {
    printTable();
  }
  return 0;
}

} // namespace cli
} // namespace meshq
