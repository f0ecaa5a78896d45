// morphosphere-cli run with one failing specimen: the others are mapped and analysed, stdout names
// the failed specimen with its stage and message before the summary, report.json lists it with
// "status": "partial", and the exit code is 3 (0 only when every specimen is in the output).
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/io/mesh_io.h"
#include "core/mesh/icosphere.h"
#include "core/project/project.h"
#include "core/sample/sample_project.h"
#include "tests/cli_check/cli_runner.h"
#include "tests/pipeline/failing_specimen.h"
#include "tests/pipeline/pipeline_test_support.h"

namespace ms {
namespace {
namespace fs = std::filesystem;

using ms::testing::CliResult;
using ms::testing::runCli;

TEST(RunCli, AFailedSpecimenIsListedOnStdoutAndInTheReportAndTheExitCodeIsThree) {
  const fs::path root = fs::temp_directory_path() / ("ms_run_cli_" + std::to_string(::getpid()));
  fs::remove_all(root);
  Project project = test::smallSample(root / "project", 3);
  project.specimens.push_back(addFailingSpecimen(project, root / "project" / "bad"));
  const fs::path projectFile = root / "project" / "with_bad.json";
  saveProject(project, projectFile);

  const fs::path out = root / "out";
  const CliResult r = runCli("run '" + projectFile.string() + "' --out '" + out.string() + "' --quiet --no-cache");
  EXPECT_EQ(r.exitCode, 3) << r.output;
  EXPECT_EQ(r.output.rfind("FAILED: 1 of 5 specimens could not be mapped and are not in the output:\n  mirrored [" +
                               std::string(kFailingSpecimenStage) + "]: ",
                           0),
            0u)
      << r.output;
  EXPECT_NE(r.output.find("4 of 5 specimens mapped and analysed (1 failed, 0 skipped)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("\"status\": \"partial\""), std::string::npos) << r.output;

  std::ifstream in(out / "report.json");
  ASSERT_TRUE(in.good());
  const nlohmann::json report = nlohmann::json::parse(in);
  EXPECT_EQ(report["status"], "partial");
  ASSERT_EQ(report["failed"].size(), 1u);
  EXPECT_EQ(report["failed"][0]["id"], "mirrored");
  EXPECT_EQ(report["failed"][0]["stage"], kFailingSpecimenStage);
  EXPECT_NE(r.output.find(report["failed"][0]["message"].get<std::string>()), std::string::npos) << r.output;
  EXPECT_EQ(report["analysis"]["specimen_count"], 4);

  // Without the failing specimen: complete, exit code 0.
  project.specimens.pop_back();
  saveProject(project, projectFile);
  const CliResult ok = runCli("run '" + projectFile.string() + "' --out '" + (root / "ok").string() + "' --quiet --no-cache");
  EXPECT_EQ(ok.exitCode, 0) << ok.output;
  EXPECT_EQ(ok.output.find("FAILED"), std::string::npos) << ok.output;
  fs::remove_all(root);
}

// The CLI links the runtime tuning (core/runtime_tuning): map's report says that CHOLMOD's OpenMP
// regions run inline and OpenBLAS runs one thread per call.
TEST(MapCli, TheReportsBlasFieldShowsTheRuntimeTuning) {
  const fs::path root = fs::temp_directory_path() / ("ms_map_cli_" + std::to_string(::getpid()));
  fs::remove_all(root);
  fs::create_directories(root);
  writePly(root / "sphere.ply", makeIcosphere(3));
  const CliResult r = runCli("map " + ms::testing::quoted((root / "sphere.ply").string()) + " --out " +
                             ms::testing::quoted((root / "out.ply").string()) + " --report " +
                             ms::testing::quoted((root / "report.json").string()));
  ASSERT_EQ(r.exitCode, 0) << r.output;
  std::ifstream in(root / "report.json");
  const std::string blas = nlohmann::json::parse(in)["blas"].get<std::string>();
  EXPECT_NE(blas.find("CHOLMOD's OpenMP regions inline"), std::string::npos) << blas;
  if (blas.find("OpenBLAS") != std::string::npos) {
    EXPECT_NE(blas.find("1 thread per call"), std::string::npos) << blas;
  }
  fs::remove_all(root);
}

// `run` reads the conformal maps it stored in the XDG cache folder on the next run (same output
// files), and --no-cache computes them all again.
TEST(RunCli, UsesTheConformalMapCacheOfTheXdgFolderUnlessNoCache) {
  const fs::path root = fs::temp_directory_path() / ("ms_run_cli_cache_" + std::to_string(::getpid()));
  fs::remove_all(root);
  Project project = test::smallSample(root / "project", 3);
  const fs::path projectFile = root / "project" / "level3.json";
  saveProject(project, projectFile);
  const auto run = [&](const std::string& out, const std::string& flags) {
    const CliResult r = ms::testing::runShell("XDG_CACHE_HOME=" + ms::testing::quoted((root / "cache").string()) + " " +
                                              ms::testing::quoted(MORPHOSPHERE_BINARY_DIR "/bin/morphosphere-cli") +
                                              " run " + ms::testing::quoted(projectFile.string()) + " --out " +
                                              ms::testing::quoted((root / out).string()) + " --quiet " + flags +
                                              " 2>/dev/null");
    EXPECT_EQ(r.exitCode, 0) << r.output;
    std::ifstream in(root / out / "report.json");
    const nlohmann::json report = nlohmann::json::parse(in);
    int cached = 0;
    for (const auto& s : report["specimens"]) cached += s["conformal"]["from_cache"].get<bool>();
    return cached;
  };
  const auto bytes = [&](const std::string& file) {
    std::ifstream in(root / file, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), {});
  };
  EXPECT_EQ(run("first", ""), 0);
  EXPECT_TRUE(fs::exists(root / "cache" / "morphosphere" / "conformal-maps"));
  EXPECT_EQ(run("second", ""), 4);
  EXPECT_EQ(run("uncached", "--no-cache"), 0);
  for (const SpecimenEntry& s : project.specimens) {
    EXPECT_EQ(bytes("first/spheres/" + s.id + ".ply"), bytes("second/spheres/" + s.id + ".ply")) << s.id;
    EXPECT_EQ(bytes("first/remesh/" + s.id + ".ply"), bytes("uncached/remesh/" + s.id + ".ply")) << s.id;
  }
  EXPECT_EQ(bytes("first/pca/scores.csv"), bytes("second/pca/scores.csv"));
  fs::remove_all(root);
}

}  // namespace
}  // namespace ms
