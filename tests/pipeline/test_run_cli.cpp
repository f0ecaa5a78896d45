// morphosphere-cli run with one failing specimen: the others are mapped and analysed, stdout names
// the failed specimen with its stage and message before the summary, report.json lists it with
// "status": "partial", and the exit code is 3 (0 only when every specimen is in the output).
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/project/project.h"
#include "core/sample/sample_project.h"
#include "tests/cli_check/cli_runner.h"
#include "tests/pipeline/failing_specimen.h"

namespace ms {
namespace {
namespace fs = std::filesystem;

using ms::testing::CliResult;
using ms::testing::runCli;

TEST(RunCli, AFailedSpecimenIsListedOnStdoutAndInTheReportAndTheExitCodeIsThree) {
  const fs::path root = fs::temp_directory_path() / ("ms_run_cli_" + std::to_string(::getpid()));
  fs::remove_all(root);
  SampleOptions sample;
  sample.specimensPerGroup = 2;
  sample.meshLevel = 4;
  Project project = loadProject(writeSampleProject(root / "project", sample).projectFile);
  project.settings.samplingLevel = 3;
  project.specimens.push_back(addFailingSpecimen(project, root / "project" / "bad"));
  const fs::path projectFile = root / "project" / "with_bad.json";
  saveProject(project, projectFile);

  const fs::path out = root / "out";
  const CliResult r = runCli("run '" + projectFile.string() + "' --out '" + out.string() + "' --quiet");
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
  const CliResult ok = runCli("run '" + projectFile.string() + "' --out '" + (root / "ok").string() + "' --quiet");
  EXPECT_EQ(ok.exitCode, 0) << ok.output;
  EXPECT_EQ(ok.output.find("FAILED"), std::string::npos) << ok.output;
  fs::remove_all(root);
}

}  // namespace
}  // namespace ms
