// docs/QUANTITIES.md is what `meshq list --markdown` prints from the one list of quantities: the page
// cannot drift from the library. Regenerate it with
//   ./build/meshq list --markdown > docs/QUANTITIES.md

#include "cli_test_helpers.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace meshq_cli_test {
namespace {

TEST(CliList, MarkdownIsTheCommittedQuantityReference) {
  CliResult r = runCli({"list", "--markdown"});
  ASSERT_TRUE(succeeded(r)) << r.err;
  std::ifstream page(meshq_test::testDataPath("../../docs/QUANTITIES.md"));
  ASSERT_TRUE(page.good()) << "docs/QUANTITIES.md is missing";
  std::stringstream committed;
  committed << page.rdbuf();
  EXPECT_EQ(r.out, committed.str()) << "docs/QUANTITIES.md is stale: regenerate it with meshq list --markdown";
  // Every quantity appears once as a table row, with its face-degree column.
  size_t rows = 0;
  for (size_t at = r.out.find("\n| `"); at != std::string::npos; at = r.out.find("\n| `", at + 1)) rows++;
  EXPECT_EQ(rows, 69u); // the 67 rows of meshq/quantity_list.h and the two robust operators
  EXPECT_NE(r.out.find("| `cotanLaplacian` | matrix | real sparse | triangles |"), std::string::npos);
  EXPECT_NE(r.out.find("| `polygonLaplacian` | matrix | real sparse | any |"), std::string::npos);
  EXPECT_NE(r.out.find("| `tuftedLaplacian` | matrix | real sparse | any |"), std::string::npos);
}

} // namespace
} // namespace meshq_cli_test
