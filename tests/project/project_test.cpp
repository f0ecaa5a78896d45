// Project file: round trip with relative paths, unknown settings preserved, every problem reported.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/common/atomic_file.h"
#include "core/common/errors.h"
#include "core/landmarks/landmark_io.h"
#include "core/project/project.h"
#include "core/project/specimen_landmarks.h"
#include "tests/landmarks/landmark_test_support.h"

namespace {

namespace fs = std::filesystem;

using ms::test::scratchFolder;

void touch(const fs::path& path, const std::string& text = "x") {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

// A valid project on disk: two specimens in groups A and B, files in subfolders.
fs::path writeValidProject(const fs::path& folder) {
  touch(folder / "meshes" / "s1.ply");
  touch(folder / "meshes" / "s2.ply");
  fs::create_directories(folder / "landmarks");
  ms::writeLandmarksCsv(folder / "landmarks" / "s1.csv", {{"nasion", ms::Vec3(1, 2, 3)}, {"inion", std::nullopt}});
  ms::writeLandmarksCsv(folder / "landmarks" / "s2.csv", {{"inion", ms::Vec3(4, 5, 6)}, {"zygion", ms::Vec3(0, 0, 0)}});
  const fs::path file = folder / "project.json";
  touch(file, R"({
  "format": "morphosphere-project",
  "version": 1,
  "landmarks": ["nasion", "inion"],
  "specimens": [
    {"id": "s1", "mesh": "meshes/s1.ply", "group": "A", "landmarks": "landmarks/s1.csv"},
    {"id": "s2", "mesh": "meshes/../meshes/s2.ply", "group": "B", "landmarks": "landmarks/s2.csv"}
  ],
  "settings": {"sampling_level": 6, "kernel_width": 2.5, "compare": {"from": "A", "to": "B"},
               "skip_invalid": true, "colour_map": {"name": "viridis", "steps": [1, 2]}, "zeta": null}
})");
  return file;
}

TEST(Project, LoadResolvesPathsAndParsesSettings) {
  const fs::path folder = scratchFolder();
  const ms::Project project = ms::loadProject(writeValidProject(folder));
  EXPECT_TRUE(project.file.is_absolute());
  EXPECT_EQ(project.landmarks.names, (std::vector<std::string>{"nasion", "inion"}));
  ASSERT_EQ(project.specimens.size(), 2u);
  EXPECT_EQ(project.specimens[0].id, "s1");
  EXPECT_EQ(project.specimens[0].group, "A");
  EXPECT_TRUE(project.specimens[0].mesh.is_absolute());
  EXPECT_TRUE(fs::equivalent(project.specimens[0].mesh, folder / "meshes" / "s1.ply"));
  EXPECT_EQ(project.specimens[1].mesh, (fs::absolute(folder) / "meshes" / "s2.ply").lexically_normal());
  EXPECT_EQ(project.settings.samplingLevel, 6);
  EXPECT_EQ(project.settings.kernelWidth, 2.5);
  EXPECT_EQ(project.settings.compareFrom, "A");
  EXPECT_EQ(project.settings.compareTo, "B");
  EXPECT_TRUE(project.settings.skipInvalid);
  EXPECT_EQ(project.extraSettings["colour_map"]["steps"][1], 2);
  EXPECT_TRUE(project.extraSettings["zeta"].is_null());
}

TEST(Project, TemplateDetailsRoundTripAndNamesOnlyFilesStayAsTheyWere) {
  const fs::path folder = scratchFolder();
  ms::Project project = ms::loadProject(writeValidProject(folder));  // "landmarks": plain names
  EXPECT_TRUE(project.landmarks.descriptions.empty() || project.landmarks.description(0).empty());
  const fs::path plain = folder / "plain.json";
  ms::saveProject(project, plain);
  EXPECT_EQ(nlohmann::json::parse(ms::readWholeFile(plain))["landmarks"], nlohmann::json::parse(R"(["nasion", "inion"])"));
  EXPECT_FALSE(nlohmann::json::parse(ms::readWholeFile(plain)).contains("landmark_directions"));

  project.landmarks.padDetails();
  project.landmarks.descriptions[0] = "Midpoint of the frontonasal suture.";
  project.landmarks.midplane[1] = true;
  project.landmarks.directions["anterior"] = "nasion";
  const fs::path detailed = folder / "detailed.json";
  ms::saveProject(project, detailed);
  const nlohmann::json written = nlohmann::json::parse(ms::readWholeFile(detailed));
  EXPECT_EQ(written["landmarks"][0]["description"], "Midpoint of the frontonasal suture.");
  EXPECT_EQ(written["landmarks"][1], nlohmann::json::parse(R"({"name": "inion", "midplane": true})"));
  EXPECT_EQ(written["landmark_directions"]["anterior"], "nasion");
  const ms::Project reloaded = ms::loadProject(detailed);
  EXPECT_EQ(reloaded.landmarks.names, project.landmarks.names);
  EXPECT_EQ(reloaded.landmarks.description(0), "Midpoint of the frontonasal suture.");
  EXPECT_FALSE(reloaded.landmarks.isMidplane(0));
  EXPECT_TRUE(reloaded.landmarks.isMidplane(1));
  EXPECT_EQ(reloaded.landmarks.directions, project.landmarks.directions);

  project.landmarks.directions["superior"] = "vertex";  // not a template landmark
  try {
    ms::saveProject(project, folder / "bad.json");
    FAIL() << "saved a direction naming no landmark";
  } catch (const ms::InvalidInputError& e) {
    EXPECT_NE(std::string(e.what()).find("'vertex', which is not in the template"), std::string::npos) << e.what();
  }
}

TEST(Project, SaveWritesRelativePathsAndRoundTrips) {
  const fs::path folder = scratchFolder();
  const ms::Project loaded = ms::loadProject(writeValidProject(folder));
  // Save into a subfolder: paths become relative to it ("../meshes/...").
  const fs::path copy = folder / "copies" / "project.json";
  fs::create_directories(copy.parent_path());
  ms::saveProject(loaded, copy);
  const nlohmann::json written = nlohmann::json::parse(ms::readWholeFile(copy));
  EXPECT_EQ(written["specimens"][0]["mesh"], "../meshes/s1.ply");
  EXPECT_EQ(written["specimens"][1]["landmarks"], "../landmarks/s2.csv");
  EXPECT_EQ(written["settings"]["colour_map"]["name"], "viridis");
  EXPECT_TRUE(written["settings"].contains("zeta"));
  const ms::Project reloaded = ms::loadProject(copy);
  EXPECT_EQ(reloaded.landmarks.names, loaded.landmarks.names);
  ASSERT_EQ(reloaded.specimens.size(), loaded.specimens.size());
  for (size_t i = 0; i < loaded.specimens.size(); ++i) {
    EXPECT_EQ(reloaded.specimens[i].id, loaded.specimens[i].id);
    EXPECT_EQ(reloaded.specimens[i].mesh, loaded.specimens[i].mesh);
    EXPECT_EQ(reloaded.specimens[i].group, loaded.specimens[i].group);
    EXPECT_EQ(reloaded.specimens[i].landmarks, loaded.specimens[i].landmarks);
  }
  EXPECT_EQ(reloaded.settings.kernelWidth, loaded.settings.kernelWidth);
  EXPECT_EQ(reloaded.extraSettings, loaded.extraSettings);
  // Saving again gives the same bytes.
  const fs::path second = folder / "copies" / "again.json";
  ms::saveProject(reloaded, second);
  EXPECT_EQ(ms::readWholeFile(second), ms::readWholeFile(copy));
}

TEST(Project, EveryProblemIsReportedInOneError) {
  const fs::path folder = scratchFolder();
  touch(folder / "m.ply");
  const fs::path file = folder / "bad.json";
  touch(file, R"({
  "format": "morphosphere-projekt",
  "version": 2,
  "landmarks": ["a", "b", "a", ""],
  "specimens": [
    {"id": "x", "mesh": "m.ply", "group": "A", "landmarks": "x.csv"},
    {"id": "x", "mesh": "absent.ply", "group": "B", "landmarks": "x.csv"},
    {"id": "", "mesh": "m.ply", "landmarks": 5}
  ],
  "settings": {"sampling_level": 12, "kernel_width": -1, "skip_invalid": "yes", "compare": {"from": "A", "to": "Z"}}
})");
  try {
    ms::loadProject(file);
    FAIL() << "expected InvalidInputError";
  } catch (const ms::InvalidInputError& e) {
    const std::string message = e.what();
    for (const char* expected :
         {"bad.json", "\"format\" is \"morphosphere-projekt\"", "format version 2 is not supported",
          "landmark name 'a' appears more than once", "landmark 4 has an empty name",
          "specimen id 'x' is used more than once", "specimen 3 has an empty id", "absent.ply does not exist",
          "x.csv does not exist", "\"landmarks\" must be a string", "\"sampling_level\" is 12",
          "\"kernel_width\" must be a positive number", "\"skip_invalid\" must be true or false",
          "names the group 'Z'"})
      EXPECT_NE(message.find(expected), std::string::npos) << "missing '" << expected << "' in:\n" << message;
  }
}

// The correspondence settings of issue 17: absent = the defaults of earlier projects' files (the
// width chosen from the data, no refinement); set ones round-trip; bad ones are named.
TEST(Project, KernelSelectionAndRefinementSettingsRoundTripAndAreChecked) {
  const fs::path folder = scratchFolder();
  const ms::Project defaults = ms::loadProject(writeValidProject(folder));
  EXPECT_EQ(defaults.settings.kernelSelection, ms::ProjectSettings::KernelSelection::CrossValidation);
  EXPECT_EQ(defaults.settings.refinementIterations, 0);
  const nlohmann::json plain = ms::projectToJson(defaults, folder);
  EXPECT_FALSE(plain["settings"].contains("kernel_selection"));
  EXPECT_FALSE(plain["settings"].contains("refinement"));

  nlohmann::json json = plain;
  json["settings"]["kernel_selection"] = "nearest_neighbour_rule";
  json["settings"]["refinement"] = {{"iterations", 5}};
  const ms::Project set = ms::parseProject(json.dump(), folder / "project.json", false);
  EXPECT_EQ(set.settings.kernelSelection, ms::ProjectSettings::KernelSelection::NearestNeighbourRule);
  EXPECT_EQ(set.settings.refinementIterations, 5);
  const nlohmann::json written = ms::projectToJson(set, folder);
  EXPECT_EQ(written["settings"]["kernel_selection"], "nearest_neighbour_rule");
  EXPECT_EQ(written["settings"]["refinement"]["iterations"], 5);
  json["settings"]["refinement"] = true;
  EXPECT_EQ(ms::parseProject(json.dump(), folder / "project.json", false).settings.refinementIterations, 3);

  json["settings"]["kernel_selection"] = "widest";
  json["settings"]["refinement"] = {{"iterations", 99}, {"speed", 1}};
  try {
    ms::parseProject(json.dump(), folder / "project.json", false);
    FAIL() << "expected InvalidInputError";
  } catch (const ms::InvalidInputError& e) {
    const std::string message = e.what();
    for (const char* expected : {"\"kernel_selection\" must be \"cross_validation\" or \"nearest_neighbour_rule\"",
                                 "\"refinement\"/\"iterations\" must be an integer 0..20",
                                 "\"refinement\" has the unknown key \"speed\""})
      EXPECT_NE(message.find(expected), std::string::npos) << "missing '" << expected << "' in:\n" << message;
  }
}

TEST(Project, BadJsonNamesLineAndColumn) {
  const fs::path folder = scratchFolder();
  const fs::path file = folder / "broken.json";
  touch(file, "{\n  \"format\": \"morphosphere-project\",\n  \"version\": 1,,\n}");
  try {
    ms::loadProject(file);
    FAIL();
  } catch (const ms::InvalidInputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("broken.json"), std::string::npos);
    EXPECT_NE(message.find("line 3, column 16"), std::string::npos) << message;
  }
  EXPECT_THROW(ms::loadProject(folder / "absent.json"), ms::FileError);
}

TEST(Project, SaveRefusesAnInvalidProject) {
  ms::Project project;
  project.landmarks.names = {"a", "a"};
  project.specimens.push_back({"s", "/m.ply", "", "/l.csv"});
  project.settings.samplingLevel = 9;
  EXPECT_THROW(ms::saveProject(project, scratchFolder() / "p.json"), ms::InvalidInputError);
  EXPECT_EQ(ms::validateProject(project, false).size(), 2u);
}

TEST(SpecimenLandmarks, ChecksNamesAgainstTheTemplate) {
  const fs::path folder = scratchFolder();
  const ms::Project project = ms::loadProject(writeValidProject(folder));
  const auto first = ms::loadSpecimenLandmarks(project.specimens[0], project.landmarks);
  ASSERT_EQ(first.size(), 2u);
  EXPECT_EQ(*first[0], ms::Vec3(1, 2, 3));
  EXPECT_FALSE(first[1].has_value());
  try {
    ms::loadSpecimenLandmarks(project.specimens[1], project.landmarks);
    FAIL();
  } catch (const ms::InvalidInputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("specimen 's2'"), std::string::npos);
    EXPECT_NE(message.find("s2.csv"), std::string::npos);
    EXPECT_NE(message.find("'zygion'"), std::string::npos);
  }
}

}  // namespace
