// The one list of quantities (include/meshq/quantity_list.h) against the geometry classes it declares:
// every row is a member that can be required, a row marked Triangles throws on a polygon mesh and only
// then, and the rows are well formed (unique names, Name = capitalised name).

#include "test_support.h"

#include "meshq/quantity_list.h"

#include <gtest/gtest.h>

#include <cctype>
#include <functional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using namespace meshq_test;
using geometrycentral::surface::VertexPositionGeometry;

struct Row {
  std::string kind, name, Name;
  bool trianglesOnly;
  std::function<void(VertexPositionGeometry&)> require;
};

#define MESHQ_TEST_REQUIRE_Cached(Name) [](VertexPositionGeometry& g) { g.require##Name(); }
#define MESHQ_TEST_REQUIRE_Abstract(Name) [](VertexPositionGeometry& g) { g.require##Name(); }
#define MESHQ_TEST_REQUIRE_DECOperators(Name) [](VertexPositionGeometry& g) { g.requireDECOperators(); }
#define MESHQ_TEST_REQUIRE_PolygonDECOperators(Name) [](VertexPositionGeometry& g) { g.requirePolygonDECOperators(); }
#define MESHQ_TEST_ROW(Kind, Type, name, Name, Group, Domain, definition)                                             \
  Row{#Kind, #name, #Name, MESHQ_TRIANGLES_ONLY_##Domain, MESHQ_TEST_REQUIRE_##Kind(Name)},

const std::vector<Row>& rows() {
  static const std::vector<Row> all = {MESHQ_QUANTITIES(MESHQ_TEST_ROW)};
  return all;
}

TEST(QuantityList, RowsAreWellFormed) {
  EXPECT_EQ(rows().size(), 67u); // the quantity reference: 52 own requires + 8 DEC + 7 polygon DEC members
  std::set<std::string> names;
  for (const Row& r : rows()) {
    EXPECT_TRUE(names.insert(r.name).second) << r.name << " listed twice";
    ASSERT_FALSE(r.name.empty());
    EXPECT_TRUE(std::islower(static_cast<unsigned char>(r.name[0]))) << r.name;
    std::string capitalised = r.name;
    capitalised[0] = char(std::toupper(static_cast<unsigned char>(capitalised[0])));
    EXPECT_EQ(r.Name, capitalised) << r.name;
  }
}

// On a triangle mesh every quantity computes; on a quad mesh exactly the Triangles rows throw, with a
// message that says why. A fresh geometry per quantity, so one failure cannot affect the next.
void checkDomains(const TestMesh& mesh, bool polygonal, bool manifold) {
  for (const Row& r : rows()) {
    SCOPED_TRACE(r.name + (manifold ? " (manifold)" : " (general)"));
    auto check = [&](auto& geometry) {
      if (polygonal && r.trianglesOnly) {
        std::string error = errorOf([&] { r.require(*geometry); });
        EXPECT_NE(error.find("triangular"), std::string::npos) << error;
      } else {
        EXPECT_NO_THROW(r.require(*geometry));
      }
    };
    if (manifold) {
      auto [m, geometry] = makeManifold(mesh);
      check(geometry);
    } else {
      auto [m, geometry] = makeGeneral(mesh);
      check(geometry);
    }
  }
}

TEST(QuantityList, TrianglesOnlyRowsThrowOnPolygonMeshesAndOnlyThere) {
  checkDomains(icosphere(1), false, false);
  checkDomains(icosphere(1), false, true);
  checkDomains(cubeQuads(), true, false);
  checkDomains(cubeQuads(), true, true);
}

} // namespace
