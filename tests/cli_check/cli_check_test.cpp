#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/cli_check/cli_runner.h"
#include "tests/topology/test_meshes.h"

namespace ms {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::runCli;

json parsed(const std::string& text) {
  json j = json::parse(text, nullptr, false);
  EXPECT_FALSE(j.is_discarded()) << text;
  return j;
}

TEST(CliCheck, ValidSphereExitsZeroWithItsCounts) {
  const fs::path folder = testing::scratchFolder("valid");
  testing::writeOff(folder / "sphere.off", testing::icosphere(3));
  const auto run = runCli("check --json " + testing::quoted((folder / "sphere.off").string()));
  EXPECT_EQ(run.exitCode, 0) << run.output;
  const json j = parsed(run.output);
  ASSERT_TRUE(j.is_array());
  ASSERT_EQ(j.size(), 1u);
  const json& r = j[0];
  EXPECT_EQ(r["file"], (folder / "sphere.off").string());
  EXPECT_EQ(r["vertices"], 642);
  EXPECT_EQ(r["faces"], 1280);
  EXPECT_EQ(r["edges"], 1920);
  EXPECT_EQ(r["boundary_edges"], 0);
  EXPECT_EQ(r["nonmanifold_edges"], 0);
  EXPECT_EQ(r["components"], 1);
  EXPECT_EQ(r["euler_characteristic"], 2);
  EXPECT_EQ(r["genus"], 0);
  EXPECT_EQ(r["valid_genus0"], true);
  EXPECT_EQ(r["outward_oriented"], true);
  EXPECT_TRUE(r["problems"].empty());
  EXPECT_TRUE(r["self_intersecting_faces"].is_null());
}

TEST(CliCheck, TorusExitsOneAndNamesItsHandle) {
  const fs::path folder = testing::scratchFolder("torus");
  testing::writeOff(folder / "torus.off", testing::torus());
  const auto run = runCli("check --json " + testing::quoted((folder / "torus.off").string()));
  EXPECT_EQ(run.exitCode, 1);
  const json r = parsed(run.output)[0];
  EXPECT_EQ(r["genus"], 1);
  EXPECT_EQ(r["euler_characteristic"], 0);
  EXPECT_EQ(r["valid_genus0"], false);
  ASSERT_EQ(r["problems"].size(), 1u);
  EXPECT_EQ(r["problems"][0], "genus 1: the surface has 1 handle; MorphoSphere needs genus 0.");
}

TEST(CliCheck, OpenSurfaceHasNullGenus) {
  const fs::path folder = testing::scratchFolder("open");
  testing::writeOff(folder / "tube.off", testing::openCylinder(16, 4));
  const auto run = runCli("check --json " + testing::quoted((folder / "tube.off").string()));
  EXPECT_EQ(run.exitCode, 1);
  const json r = parsed(run.output)[0];
  EXPECT_TRUE(r["genus"].is_null());
  EXPECT_EQ(r["boundary_edges"], 32);
  EXPECT_EQ(r["boundary_loops"], 2);
}

TEST(CliCheck, UnreadableFileExitsTwoAndTheOthersAreStillReported) {
  const fs::path folder = testing::scratchFolder("mixed");
  testing::writeOff(folder / "sphere.off", testing::icosphere(2));
  testing::writeOff(folder / "torus.off", testing::torus());
  std::ofstream(folder / "broken.off") << "OFF\n3 1 0\n0 0 0\n1 0 0\n";  // vertices and the face missing
  const auto run = runCli("check --json " + testing::quoted((folder / "sphere.off").string()) + " " +
                          testing::quoted((folder / "torus.off").string()) + " " +
                          testing::quoted((folder / "broken.off").string()) + " " +
                          testing::quoted((folder / "missing.ply").string()));
  EXPECT_EQ(run.exitCode, 2);
  const json j = parsed(run.output);
  ASSERT_EQ(j.size(), 4u);
  EXPECT_EQ(j[0]["valid_genus0"], true);
  EXPECT_EQ(j[1]["genus"], 1);
  for (int i : {2, 3}) {
    EXPECT_TRUE(j[i].contains("error")) << j[i].dump();
    EXPECT_FALSE(j[i]["error"].get<std::string>().empty());
    EXPECT_FALSE(j[i].contains("faces"));
  }
  EXPECT_EQ(j[3]["file"], (folder / "missing.ply").string());
}

TEST(CliCheck, StlCountsReferToTheWeldedMesh) {
  const fs::path folder = testing::scratchFolder("stl");
  testing::writeBinaryStl(folder / "sphere.stl", testing::icosphere(2));
  const auto run = runCli("check --json " + testing::quoted((folder / "sphere.stl").string()));
  EXPECT_EQ(run.exitCode, 0) << run.output;
  const json r = parsed(run.output)[0];
  EXPECT_EQ(r["vertices"], 162);
  EXPECT_EQ(r["faces"], 320);
  EXPECT_EQ(r["welded_vertices"], 3 * 320 - 162);
}

TEST(CliCheck, SelfIntersectionsOnRequest) {
  const fs::path folder = testing::scratchFolder("selfintersect");
  testing::writeOff(folder / "spindle.off", testing::torus(32, 16, 1.0, 1.3));
  const auto run = runCli("check --json --self-intersections " + testing::quoted((folder / "spindle.off").string()));
  EXPECT_EQ(run.exitCode, 1);
  const json r = parsed(run.output)[0];
  ASSERT_TRUE(r["self_intersecting_faces"].is_number());
  EXPECT_GT(r["self_intersecting_faces"].get<int>(), 0);
}

TEST(CliCheck, TextReportNamesTheProblemAndTheTime) {
  const fs::path folder = testing::scratchFolder("text");
  TriangleMesh mesh = testing::icosphere(2);
  testing::flipFace(mesh, 4);
  testing::writeOff(folder / "flipped.off", mesh);
  const auto run = runCli("check " + testing::quoted((folder / "flipped.off").string()));
  EXPECT_EQ(run.exitCode, 1);
  EXPECT_NE(run.output.find("NOT VALID"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("check 0."), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("problem: 1 face is oriented against its neighbours"), std::string::npos) << run.output;
}

TEST(CliCheck, NoFileIsAUsageError) { EXPECT_EQ(runCli("check --json").exitCode, 2); }

TEST(CliRepair, OrientsAndDropsAndTheResultChecksValid) {
  const fs::path folder = testing::scratchFolder("repair");
  TriangleMesh mesh = testing::flippedAll(testing::icosphere(3));
  mesh.vertices.push_back(Vec3(5, 5, 5));
  testing::writeOff(folder / "in.off", mesh);
  const auto run = runCli("repair " + testing::quoted((folder / "in.off").string()) + " --out " +
                          testing::quoted((folder / "out.ply").string()) + " --orient --drop-unreferenced");
  EXPECT_EQ(run.exitCode, 0) << run.output;
  EXPECT_NE(run.output.find("orient: reversed 1 closed patch (1,280 faces)"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("drop-unreferenced: removed 1 unreferenced vertex"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("valid: one closed"), std::string::npos) << run.output;
  const auto check = runCli("check --json " + testing::quoted((folder / "out.ply").string()));
  EXPECT_EQ(check.exitCode, 0);
  const json r = parsed(check.output)[0];
  EXPECT_EQ(r["vertices"], 642);
  EXPECT_EQ(r["outward_oriented"], true);
}

TEST(CliRepair, RefusesToOverwriteItsInput) {
  const fs::path folder = testing::scratchFolder("overwrite");
  testing::writeOff(folder / "in.off", testing::icosphere(1));
  testing::writeOff(folder / "in.ply", testing::icosphere(1));  // OFF text under a .ply name
  const auto before = fs::file_size(folder / "in.ply");
  const auto run = runCli("repair " + testing::quoted((folder / "in.ply").string()) + " --out " +
                          testing::quoted((folder / "." / "in.ply").string()) + " --all");
  EXPECT_EQ(run.exitCode, 2);
  EXPECT_EQ(fs::file_size(folder / "in.ply"), before);
  EXPECT_EQ(runCli("repair " + testing::quoted((folder / "in.off").string()) + " --out " +
                   testing::quoted((folder / "out.off").string()) + " --all")
                .exitCode,
            2);  // only PLY is written
  EXPECT_EQ(runCli("repair " + testing::quoted((folder / "in.off").string()) + " --out " +
                   testing::quoted((folder / "out.ply").string()))
                .exitCode,
            2);  // no repair chosen
  EXPECT_FALSE(fs::exists(folder / "out.ply"));
}

TEST(CliRepair, HandlesAreReportedNotFixed) {
  const fs::path folder = testing::scratchFolder("handles");
  testing::writeOff(folder / "torus.off", testing::torus());
  const auto run = runCli("repair " + testing::quoted((folder / "torus.off").string()) + " --out " +
                          testing::quoted((folder / "torus.ply").string()) + " --all");
  EXPECT_EQ(run.exitCode, 1) << run.output;
  EXPECT_NE(run.output.find("genus 1: the surface has 1 handle; MorphoSphere needs genus 0."), std::string::npos)
      << run.output;
  EXPECT_EQ(run.output.find("fixed"), std::string::npos);
}

}  // namespace
}  // namespace ms
