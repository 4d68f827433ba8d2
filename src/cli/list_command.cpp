// `meshq list`: the quantity registry as a table, grouped as in the quantity reference.

#include "commands.h"

#include "output_formats.h"
#include "quantity_registry.h"
#include "text_format.h"

#include <algorithm>
#include <iostream>

namespace meshq {
namespace cli {

int runList() {
  size_t nameWidth = 0;
  for (const QuantityInfo& q : quantityRegistry()) nameWidth = std::max(nameWidth, q.name.size());
  const int width = int(nameWidth);
  std::cout << formatted("  %-*s  %-12s  %-14s  %s\n", width, "quantity", "element", "value type", "definition");
  std::string group;
  for (const QuantityInfo& q : quantityRegistry()) {
    if (q.group != group) {
      group = q.group;
      std::cout << "\n" << group << "\n";
    }
    std::cout << formatted("  %-*s  %-12s  %-14s  %s\n", width, q.name.c_str(), elementName(q.element),
                           valueTypeName(q.valueType), q.definition.c_str());
  }
  std::cout << "\n" << quantityRegistry().size() << " quantities. Output types of `meshq compute`:\n";
  for (const OutputFormat& format : outputFormats()) {
    std::cout << formatted("  %-6s %s\n", format.extension.c_str(), format.description.c_str());
  }
  return 0;
}

} // namespace cli
} // namespace meshq
