// Refusal of corrupted or inconsistent project files: one defect per file, and the message must name
// the file, the one specific problem and nothing else (issue 7: "refused with a message that names
// the file and the problem").
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/common/errors.h"
#include "core/landmarks/landmark_io.h"
#include "core/project/project.h"
#include "core/project/specimen_landmarks.h"
#include "tests/landmarks/landmark_test_support.h"

namespace {

namespace fs = std::filesystem;

using ms::test::scratchFolder;

void writeFile(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

// A folder with the files a valid project needs: meshes m1.ply, m2.ply and landmarks l1.csv, l2.csv
// (names "a" and "b"), so each test breaks exactly one thing.
fs::path validFolder() {
  const fs::path folder = scratchFolder();
  writeFile(folder / "m1.ply", "x");
  writeFile(folder / "m2.ply", "x");
  ms::writeLandmarksCsv(folder / "l1.csv", {{"a", ms::Vec3(1, 2, 3)}, {"b", ms::Vec3(4, 5, 6)}});
  ms::writeLandmarksCsv(folder / "l2.csv", {{"a", ms::Vec3(1, 2, 3)}});
  return folder;
}

const char* const kSpecimens =
    R"([{"id": "s1", "mesh": "m1.ply", "group": "A", "landmarks": "l1.csv"},
        {"id": "s2", "mesh": "m2.ply", "group": "B", "landmarks": "l2.csv"}])";

std::string projectText(const std::string& landmarks = R"(["a", "b"])", const std::string& specimens = kSpecimens,
                        const std::string& settings = R"({"sampling_level": 5})", const std::string& version = "1") {
  return "{\n  \"format\": \"morphosphere-project\",\n  \"version\": " + version + ",\n  \"landmarks\": " + landmarks +
         ",\n  \"specimens\": " + specimens + ",\n  \"settings\": " + settings + "\n}\n";
}

// Loads `text` as <folder>/project.json and returns the message of the InvalidInputError, after
// checking that it names the file and reports exactly one problem.
std::string refusal(const fs::path& folder, const std::string& text) {
  const fs::path file = folder / "project.json";
  writeFile(file, text);
  try {
    ms::loadProject(file);
  } catch (const ms::InvalidInputError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind(file.string() + ": ", 0), 0u) << "the message must start with the file:\n" << message;
    EXPECT_NE(message.find("the project has 1 problem:"), std::string::npos) << message;
    return message;
  }
  ADD_FAILURE() << "the project was not refused:\n" << text;
  return {};
}

bool has(const std::string& message, const std::string& part) { return message.find(part) != std::string::npos; }

TEST(ProjectRefusal, TheBaseProjectIsValid) {
  const fs::path folder = validFolder();
  writeFile(folder / "project.json", projectText());
  const ms::Project project = ms::loadProject(folder / "project.json");
  EXPECT_EQ(project.specimens.size(), 2u);
  EXPECT_EQ(project.settings.samplingLevel, 5);
}

TEST(ProjectRefusal, BadJsonNamesLineAndColumn) {
  const fs::path folder = validFolder();
  // Line 3 ("version") loses its trailing comma, so the string "landmarks" on line 4 is unexpected;
  // like nlohmann's own message, the column is the token's last character (its closing quote).
  std::string text = projectText();
  text.replace(text.find("\"version\": 1,"), 13, "\"version\": 1");
  const std::string message = refusal(folder, text);
  EXPECT_TRUE(has(message, "invalid JSON at line 4, column 13")) << message;
  EXPECT_TRUE(has(message, "unexpected string literal")) << message;
  // Truncated file: the position is the end of the text.
  EXPECT_TRUE(has(refusal(folder, "{\n  \"format\": \"morphosphere-pro"), "invalid JSON at line 2, column 30"));
}

TEST(ProjectRefusal, JsonOutsideWhatTheParserReportsAsSyntaxErrors) {
  const fs::path folder = validFolder();
  // A number too large for a double (nlohmann's out_of_range, not a parse_error).
  std::string message = refusal(folder, projectText(R"(["a", "b"])", kSpecimens, R"({"kernel_width": 1e999})"));
  EXPECT_TRUE(has(message, "invalid JSON") && has(message, "number overflow")) << message;
  // Hostile nesting in an unknown setting is refused instead of being copied recursively.
  message = refusal(folder, projectText(R"(["a", "b"])", kSpecimens,
                                        "{\"deep\": " + std::string(200, '[') + std::string(200, ']') + "}"));
  EXPECT_TRUE(has(message, "nested deeper than 64 levels")) << message;
}

TEST(ProjectRefusal, MissingMeshFile) {
  const fs::path folder = validFolder();
  const std::string message = refusal(
      folder, projectText(R"(["a", "b"])", R"([{"id": "s1", "mesh": "meshes/absent.ply", "landmarks": "l1.csv"}])"));
  EXPECT_TRUE(has(message, "specimen 1 ('s1'): mesh file " + (folder / "meshes" / "absent.ply").string() +
                               " does not exist"))
      << message;
}

TEST(ProjectRefusal, MissingLandmarkFile) {
  const fs::path folder = validFolder();
  const std::string message =
      refusal(folder, projectText(R"(["a", "b"])", R"([{"id": "s1", "mesh": "m1.ply", "landmarks": "absent.fcsv"}])"));
  EXPECT_TRUE(has(message, "specimen 1 ('s1'): landmark file " + (folder / "absent.fcsv").string() + " does not exist"))
      << message;
}

TEST(ProjectRefusal, LandmarkNamesNotInTheTemplate) {
  // The project file itself is consistent; the names are checked when a specimen's landmark file is
  // read, so that `run` can isolate one bad specimen (skip_invalid) instead of refusing the project.
  const fs::path folder = validFolder();
  ms::writeLandmarksCsv(folder / "l2.csv", {{"a", ms::Vec3(1, 2, 3)}, {"zygion", ms::Vec3(0, 0, 0)},
                                            {"basion", std::nullopt}});
  writeFile(folder / "project.json", projectText());
  const ms::Project project = ms::loadProject(folder / "project.json");
  EXPECT_NO_THROW(ms::loadSpecimenLandmarks(project.specimens[0], project.landmarks));
  try {
    ms::loadSpecimenLandmarks(project.specimens[1], project.landmarks);
    FAIL() << "names outside the template were accepted";
  } catch (const ms::InvalidInputError& e) {
    const std::string message = e.what();
    EXPECT_TRUE(has(message, "specimen 's2' (" + (folder / "l2.csv").string() + ")")) << message;
    EXPECT_TRUE(has(message, "landmarks 'zygion', 'basion' are not in the project's landmark template")) << message;
  }
}

TEST(ProjectRefusal, DuplicateSpecimenIds) {
  const fs::path folder = validFolder();
  const std::string message = refusal(
      folder, projectText(R"(["a", "b"])", R"([{"id": "s1", "mesh": "m1.ply", "landmarks": "l1.csv"},
                                               {"id": "s1", "mesh": "m2.ply", "landmarks": "l2.csv"}])"));
  EXPECT_TRUE(has(message, "specimen id 's1' is used more than once")) << message;
}

TEST(ProjectRefusal, DuplicateTemplateNames) {
  const fs::path folder = validFolder();
  const std::string message = refusal(folder, projectText(R"(["a", "b", "a"])"));
  EXPECT_TRUE(has(message, "landmark name 'a' appears more than once")) << message;
}

TEST(ProjectRefusal, WrongVersion) {
  const fs::path folder = validFolder();
  EXPECT_TRUE(has(refusal(folder, projectText(R"(["a", "b"])", kSpecimens, "{}", "2")),
                  "format version 2 is not supported (this program reads version 1)"));
  EXPECT_TRUE(has(refusal(folder, projectText(R"(["a", "b"])", kSpecimens, "{}", "\"1\"")),
                  "\"version\" must be an integer, found string"));
  EXPECT_TRUE(has(refusal(folder, projectText(R"(["a", "b"])", kSpecimens, "{}", "1.5")),
                  "\"version\" must be an integer, found number"));
  std::string noVersion = projectText();
  noVersion.replace(noVersion.find("\"version\": 1,"), 13, "");
  EXPECT_TRUE(has(refusal(folder, noVersion), "\"version\" is missing (expected 1)"));
  std::string otherFormat = projectText();
  otherFormat.replace(otherFormat.find("morphosphere-project"), 20, "slicer-scene");
  EXPECT_TRUE(has(refusal(folder, otherFormat), "\"format\" is \"slicer-scene\", expected \"morphosphere-project\""));
}

TEST(ProjectRefusal, WrongTypes) {
  const fs::path folder = validFolder();
  struct Case {
    std::string text;
    std::string problem;
  };
  const std::string a = R"(["a", "b"])";
  const Case cases[] = {
      {"[1, 2]\n", "the top level must be a JSON object, found array"},
      {projectText(R"("a, b")"), "\"landmarks\" must be an array of names, found string"},
      {projectText(R"(["a", 7])"), "landmark 2 must be a string, found number"},
      {projectText(a, R"({"id": "s1"})"), "\"specimens\" must be an array, found object"},
      {projectText(a, R"(["s1"])"), "specimen 1 must be an object, found string"},
      {projectText(a, R"([{"id": 1, "mesh": "m1.ply", "landmarks": "l1.csv"}])"),
       "specimen 1: \"id\" must be a string, found number"},
      {projectText(a, R"([{"id": "s1", "mesh": ["m1.ply"], "landmarks": "l1.csv"}])"),
       "specimen 1 ('s1'): \"mesh\" must be a string, found array"},
      {projectText(a, R"([{"id": "s1", "mesh": "m1.ply", "group": 3, "landmarks": "l1.csv"}])"),
       "specimen 1 ('s1'): \"group\" must be a string, found number"},
      {projectText(a, kSpecimens, "[]"), "\"settings\" must be an object, found array"},
      {projectText(a, kSpecimens, R"({"sampling_level": 6.5})"), "setting \"sampling_level\" must be an integer 0..8, found number"},
      // Out-of-range integers are refused before narrowing: 4294967303 is 7 modulo 2^32.
      {projectText(a, kSpecimens, R"({"sampling_level": 4294967303})"), "setting \"sampling_level\" is 4294967303, outside 0..8"},
      {projectText(a, kSpecimens, R"({"sampling_level": -1})"), "setting \"sampling_level\" is -1, outside 0..8"},
      {projectText(a, kSpecimens, R"({"kernel_width": "wide"})"), "setting \"kernel_width\" must be a number, found string"},
      {projectText(a, kSpecimens, R"({"compare": ["A", "B"]})"), "setting \"compare\" must be an object"},
      {projectText(a, kSpecimens, R"({"compare": {"from": "A", "to": 2}})"),
       "setting \"compare\"/\"to\" must be a group name, found number"},
      {projectText(a, kSpecimens, R"({"skip_invalid": 1})"), "setting \"skip_invalid\" must be true or false, found number"},
  };
  for (const Case& c : cases) {
    const std::string message = refusal(folder, c.text);
    EXPECT_TRUE(has(message, c.problem)) << "expected '" << c.problem << "' in:\n" << message;
  }
}

TEST(ProjectRefusal, LongWrongValuesAreShortenedInTheMessage) {
  const fs::path folder = validFolder();
  std::string text = projectText();
  text.replace(text.find("\"morphosphere-project\""), 22, "\"" + std::string(5000, 'x') + "\"");
  const std::string message = refusal(folder, text);
  EXPECT_TRUE(has(message, "\"format\" is \"" + std::string(60, 'x') + "\" (shortened)")) << message;
  EXPECT_LT(message.size(), 400u + folder.string().size());
}

TEST(ProjectRefusal, ParseProjectIsLoadProjectOnText) {
  const fs::path folder = validFolder();
  writeFile(folder / "project.json", projectText());
  const ms::Project loaded = ms::loadProject(folder / "project.json");
  const ms::Project parsed = ms::parseProject(projectText(), folder / "project.json");
  EXPECT_EQ(parsed.file, loaded.file);
  EXPECT_EQ(parsed.landmarks.names, loaded.landmarks.names);
  ASSERT_EQ(parsed.specimens.size(), loaded.specimens.size());
  EXPECT_EQ(parsed.specimens[1].mesh, loaded.specimens[1].mesh);
  // Without the file check, absent files are no problem; with it they are.
  const std::string absent = projectText(R"(["a"])", R"([{"id": "s", "mesh": "nope.ply", "landmarks": "nope.csv"}])");
  EXPECT_NO_THROW(ms::parseProject(absent, folder / "project.json", false));
  EXPECT_THROW(ms::parseProject(absent, folder / "project.json", true), ms::InvalidInputError);
}

}  // namespace
