// morphosphere-cli check --json on all 100 finch skulls of the shared data.
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "tests/cli_check/cli_runner.h"

namespace ms {
namespace {

namespace fs = std::filesystem;

TEST(CliCheckRealData, FinchSkullReportsAreExplainedByTheirCounts) {
  const fs::path folder = fs::path(MORPHOSPHERE_SOURCE_DIR) / ".." / "shared" / "data" / "finch-skulls";
  if (!fs::is_directory(folder)) GTEST_SKIP() << "../shared/data/finch-skulls is absent: no real data to check.";
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(folder)) files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  ASSERT_EQ(files.size(), 100u);
  std::string arguments = "check --json";
  for (const std::string& f : files) arguments += " " + testing::quoted(f);
  const testing::CliResult run = testing::runCli(arguments);
  const nlohmann::json j = nlohmann::json::parse(run.output, nullptr, false);
  ASSERT_TRUE(j.is_array()) << run.output.substr(0, 2000);
  ASSERT_EQ(j.size(), 100u);
  bool anyInvalid = false;
  for (const auto& r : j) {
    SCOPED_TRACE(r["file"].get<std::string>());
    ASSERT_FALSE(r.contains("error")) << r["error"];
    const bool valid = r["components"] == 1 && r["boundary_edges"] == 0 && r["nonmanifold_edges"] == 0 &&
                       r["nonmanifold_vertices"] == 0 && r["consistently_oriented"] == true &&
                       r["euler_characteristic"] == 2 && r["outward_oriented"] == true && r["degenerate_faces"] == 0 &&
                       r["duplicate_faces"] == 0 && r["unreferenced_vertices"] == 0;
    EXPECT_EQ(r["valid_genus0"].get<bool>(), valid);
    EXPECT_EQ(r["problems"].empty(), valid);
    if (r["components"] == 1 && !r["genus"].is_null()) {
      EXPECT_EQ(2 * r["genus"].get<int>(), 2 - r["euler_characteristic"].get<int>());
    }
    anyInvalid = anyInvalid || !valid;
  }
  EXPECT_EQ(run.exitCode, anyInvalid ? 1 : 0);
}

}  // namespace
}  // namespace ms
