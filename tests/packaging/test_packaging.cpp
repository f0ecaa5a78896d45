// The version in one place, and the resources that are generated or must agree with the code:
// the CLI and every report carry CMake's project(VERSION) (the GUI: test_desktop_integration); the colour-map tables are
// colorMapAt's values; the example template is the sample's; the icon PNGs have
// their sizes.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "core/common/version.h"
#include "core/sample/sample_project.h"
#if __has_include("core/landmarks/landmark_template_io.h")
#include "core/landmarks/landmark_template_io.h"
#endif
#include "tests/cli_check/cli_runner.h"
#include "tests/common/process_scratch.h"
#include "tests/packaging/colormap_tables.h"

#ifndef MORPHOSPHERE_PROJECT_VERSION
#error "MORPHOSPHERE_PROJECT_VERSION is CMake's PROJECT_VERSION, set by tests/packaging/CMakeLists.txt"
#endif

namespace {

namespace fs = std::filesystem;
using ms::testing::quoted;
using ms::testing::runShell;

const ms::test::ProcessScratch scratch("morphosphere_packaging_test_");
const fs::path kSource = MORPHOSPHERE_SOURCE_DIR;
const std::string kCli = MORPHOSPHERE_BINARY_DIR "/bin/morphosphere-cli";

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

nlohmann::json readJson(const fs::path& path) { return nlohmann::json::parse(readText(path)); }

// The 8-bit colour "r8,g8,b8" at the end of a colour-map table row.
std::string bytesOfRow(const std::string& row) {
  size_t at = row.size();
  for (int commas = 0; commas < 3 && at > 0; ++commas) at = row.rfind(',', at - 1);
  return row.substr(at + 1);
}

TEST(Version, TheGeneratedHeaderIsTheProjectVersion) { EXPECT_STREQ(ms::kVersion, MORPHOSPHERE_PROJECT_VERSION); }

TEST(Version, TheCliPrintsTheProjectVersion) {
  const auto r = runShell(quoted(kCli) + " --version");
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_EQ(r.output, "morphosphere-cli " MORPHOSPHERE_PROJECT_VERSION "\n");
}

TEST(Version, MapPrepareAndRunReportsCarryTheProjectVersion) {
  const fs::path dir = scratch.fresh("reports");
  // A small sample (two specimens per group at icosphere level 3) keeps `run` short ...
  ms::SampleOptions options;
  options.specimensPerGroup = 2;
  options.meshLevel = 3;
  const ms::SampleResult sample = ms::writeSampleProject(dir / "sample", options);
  // ... and a level-4 remesh instead of the sample's level 7 (the report is what is tested here).
  nlohmann::json project = readJson(sample.projectFile);
  project["settings"]["sampling_level"] = 4;
  std::ofstream(sample.projectFile, std::ios::binary) << project.dump(2) << "\n";

  const auto map = runShell(quoted(kCli) + " map " + quoted(sample.meshes.front().string()) + " --out " +
                            quoted((dir / "sphere.ply").string()) + " --report " +
                            quoted((dir / "map.json").string()) + " >/dev/null 2>&1");
  ASSERT_EQ(map.exitCode, 0);
  EXPECT_EQ(readJson(dir / "map.json").at("morphosphere_version"), MORPHOSPHERE_PROJECT_VERSION);

  const auto prepare = runShell(quoted(kCli) + " prepare " + quoted(sample.meshes.front().string()) + " --out " +
                                quoted((dir / "prepared.ply").string()) + " --report " +
                                quoted((dir / "prepare.json").string()) + " --quiet >/dev/null 2>&1");
  ASSERT_EQ(prepare.exitCode, 0);
  EXPECT_EQ(readJson(dir / "prepare.json").at("morphosphere_version"), MORPHOSPHERE_PROJECT_VERSION);

  const auto run = runShell(quoted(kCli) + " run " + quoted(sample.projectFile.string()) + " --out " +
                            quoted((dir / "result").string()) + " >/dev/null 2>&1");
  ASSERT_EQ(run.exitCode, 0);
  const nlohmann::json report = readJson(dir / "result" / "report.json");
  EXPECT_EQ(report.at("format"), "morphosphere-run-report");
  EXPECT_EQ(report.at("morphosphere_version"), MORPHOSPHERE_PROJECT_VERSION);
}

TEST(Version, CitationFileCarriesTheProjectVersion) {
  // CITATION.cff is read by citation tools straight from the repository, so it cannot be generated.
  EXPECT_NE(readText(kSource / "CITATION.cff").find("\nversion: " MORPHOSPHERE_PROJECT_VERSION "\n"), std::string::npos)
      << "update CITATION.cff's version to " MORPHOSPHERE_PROJECT_VERSION;
}

TEST(Resources, ColourMapTablesAreColorMapAtsValues) {
  // MORPHOSPHERE_WRITE_RESOURCES=1 rewrites the tables (after a colour map changed on purpose).
  const bool write = std::getenv("MORPHOSPHERE_WRITE_RESOURCES") != nullptr;
  for (const ms::test::ColorMapTable& table : ms::test::colorMapTables()) {
    const fs::path file = kSource / "resources" / "colormaps" / table.fileName;
    if (write) {
      std::ofstream(file, std::ios::binary) << table.csv;
      continue;
    }
    ASSERT_TRUE(fs::exists(file)) << file << " is missing: run this test with MORPHOSPHERE_WRITE_RESOURCES=1";
    EXPECT_EQ(readText(file), table.csv)
        << file << " differs from viz's colorMapAt: rerun this test with MORPHOSPHERE_WRITE_RESOURCES=1";
  }
}

TEST(Resources, ColourMapTablesEndAtTheMapsPublishedEndpoints) {
  // An independent check of the generator: Moreland's cool-warm runs from (59,76,192) to (180,4,38),
  // viridis from #440154 to #fde725 (viz/render/color_map.h); 256 rows plus the header.
  for (const ms::test::ColorMapTable& table : ms::test::colorMapTables()) {
    std::istringstream lines(table.csv);
    std::string header, first, line, last;
    std::getline(lines, header);
    std::getline(lines, first);
    int rows = 1;
    while (std::getline(lines, line)) last = line, ++rows;
    EXPECT_EQ(header, "t,r,g,b,r8,g8,b8");
    EXPECT_EQ(rows, 256) << table.fileName;
    if (table.fileName == "cool-warm.csv") {
      EXPECT_EQ(bytesOfRow(first), "59,76,192");
      EXPECT_EQ(bytesOfRow(last), "180,4,38");
    }
    if (table.fileName == "viridis.csv") {
      EXPECT_EQ(bytesOfRow(first), "68,1,84");
      EXPECT_EQ(bytesOfRow(last), "253,231,37");
    }
  }
}

TEST(Resources, TheExampleTemplateIsTheSampleTemplate) {
  const fs::path file = kSource / "resources" / "templates" / "braincase-7.json";
#if __has_include("core/landmarks/landmark_template_io.h")
  // With the template reader and core's sample template (from the annotation work): the file is
  // exactly that template, read back through the program's own reader. MORPHOSPHERE_WRITE_RESOURCES=1
  // rewrites it with the program's writer.
  if (std::getenv("MORPHOSPHERE_WRITE_RESOURCES") != nullptr) ms::writeLandmarkTemplateFile(file, ms::sampleLandmarkTemplate());
  ms::LandmarkTemplate read = ms::readLandmarkTemplateFile(file);
  ms::LandmarkTemplate sample = ms::sampleLandmarkTemplate();
  read.padDetails();
  sample.padDetails();
  EXPECT_EQ(read.names, sample.names);
  EXPECT_EQ(read.descriptions, sample.descriptions);
  EXPECT_EQ(read.midplane, sample.midplane);
  EXPECT_EQ(read.directions, sample.directions);
#else
  const nlohmann::json t = readJson(file);
  EXPECT_EQ(t.at("format"), "morphosphere-landmark-template");
  const std::vector<std::string> names = ms::sampleLandmarkNames();
  ASSERT_EQ(t.at("landmarks").size(), names.size());
  for (size_t k = 0; k < names.size(); ++k) {
    EXPECT_EQ(t["landmarks"][k].at("name"), names[k]);
    EXPECT_GT(t["landmarks"][k].at("description").get<std::string>().size(), 20u) << names[k];
  }
#endif
}

TEST(Resources, EveryIconPngHasItsSize) {
  for (int size : {16, 22, 24, 32, 48, 64, 128, 256, 512}) {
    const std::string dim = std::to_string(size) + "x" + std::to_string(size);
    const std::string png = readText(kSource / "resources" / "icons" / "hicolor" / dim / "morphosphere.png");
    ASSERT_GE(png.size(), 24u) << dim;
    ASSERT_EQ(png.substr(1, 3), "PNG") << dim;
    // IHDR: big-endian width at byte 16, height at byte 20.
    auto be32 = [&png](size_t at) {
      return (static_cast<unsigned char>(png[at]) << 24) | (static_cast<unsigned char>(png[at + 1]) << 16) |
             (static_cast<unsigned char>(png[at + 2]) << 8) | static_cast<unsigned char>(png[at + 3]);
    };
    EXPECT_EQ(be32(16), size) << dim;
    EXPECT_EQ(be32(20), size) << dim;
  }
}

}  // namespace
