// The landmark template's details (descriptions, midplane, directions): editing keeps them with
// their landmark, template files round-trip, bad files are refused with the element named.
#include <gtest/gtest.h>

#include "core/common/errors.h"
#include "core/landmarks/landmark_template_io.h"
#include "tests/landmarks/landmark_test_support.h"

namespace {

ms::LandmarkTemplate threeLandmarks() {
  ms::LandmarkTemplate t;
  t.insert(0, "nasion", "Midpoint of the frontonasal suture.", true);
  t.insert(1, "left_porion", "Top of the left ear canal, \"porion\", l.");
  t.insert(2, "inion", "", true);
  t.directions = {{"anterior", "nasion"}, {"left", "left_porion"}};
  return t;
}

TEST(LandmarkTemplate, EditingKeepsDetailsWithTheirLandmark) {
  ms::LandmarkTemplate t = threeLandmarks();
  t.move(0, 2);
  EXPECT_EQ(t.names, (std::vector<std::string>{"left_porion", "inion", "nasion"}));
  EXPECT_EQ(t.description(2), "Midpoint of the frontonasal suture.");
  EXPECT_TRUE(t.isMidplane(2));
  EXPECT_FALSE(t.isMidplane(0));
  EXPECT_EQ(t.directions.at("anterior"), "nasion");
  t.rename(2, "n");
  EXPECT_EQ(t.directions.at("anterior"), "n");
  t.erase(0);
  EXPECT_EQ(t.names, (std::vector<std::string>{"inion", "n"}));
  EXPECT_EQ(t.directions.count("left"), 0u);  // its landmark is gone
  EXPECT_TRUE(ms::landmarkTemplateProblems(t).empty());
}

TEST(LandmarkTemplate, NamesOnlyTemplateHasNoDetails) {
  const ms::LandmarkTemplate t{{"a", "b"}, {}, {}, {}};
  EXPECT_EQ(t.description(1), "");
  EXPECT_FALSE(t.isMidplane(1));
  EXPECT_EQ(ms::landmarkEntriesToJson(t), nlohmann::json::parse(R"(["a", "b"])"));  // as before details existed
}

TEST(LandmarkTemplate, ProblemsNameBadDirections) {
  ms::LandmarkTemplate t = threeLandmarks();
  t.directions["sideways"] = "nasion";
  t.directions["superior"] = "bregma";
  const std::vector<std::string> problems = ms::landmarkTemplateProblems(t);
  ASSERT_EQ(problems.size(), 2u);
  const std::string all = problems[0] + " | " + problems[1];
  EXPECT_NE(all.find("direction 'superior' names the landmark 'bregma', which is not in the template"), std::string::npos);
  EXPECT_NE(all.find("direction 'sideways' is not one of 'anterior'"), std::string::npos);
}

TEST(LandmarkTemplateFile, JsonAndCsvRoundTrip) {
  const auto folder = ms::test::scratchFolder();
  const ms::LandmarkTemplate t = threeLandmarks();
  ms::writeLandmarkTemplateFile(folder / "t.json", t);
  const ms::LandmarkTemplate json = ms::readLandmarkTemplateFile(folder / "t.json");
  EXPECT_EQ(json.names, t.names);
  EXPECT_EQ(json.descriptions, t.descriptions);
  EXPECT_EQ(json.midplane, t.midplane);
  EXPECT_EQ(json.directions, t.directions);
  ms::writeLandmarkTemplateFile(folder / "t.csv", t);
  const ms::LandmarkTemplate csv = ms::readLandmarkTemplateFile(folder / "t.csv");
  EXPECT_EQ(csv.names, t.names);
  EXPECT_EQ(csv.descriptions, t.descriptions);  // the quote and comma survive CSV quoting
  EXPECT_EQ(csv.midplane, t.midplane);
  EXPECT_TRUE(csv.directions.empty());
}

TEST(LandmarkTemplateFile, CsvWithOnlyNamesAndYesNoFlags) {
  const auto folder = ms::test::scratchFolder();
  const ms::LandmarkTemplate t =
      ms::readLandmarkTemplateFile(ms::test::writeText(folder / "t.csv", "# exported\nName,Midplane\nbregma,yes\nasterion,\n"));
  EXPECT_EQ(t.names, (std::vector<std::string>{"bregma", "asterion"}));
  EXPECT_EQ(t.midplane, (std::vector<bool>{true, false}));
}

TEST(LandmarkTemplateFile, RefusesBadFilesNamingTheProblem) {
  const auto folder = ms::test::scratchFolder();
  const auto message = [&](const std::string& file, const std::string& text) -> std::string {
    try {
      ms::readLandmarkTemplateFile(ms::test::writeText(folder / file, text));
    } catch (const ms::Error& e) {
      return e.what();
    }
    return "accepted";
  };
  EXPECT_NE(message("a.csv", "name,midplane\nx,maybe\n").find("line 2"), std::string::npos);
  EXPECT_NE(message("b.csv", "name\nx\nx\n").find("'x' appears more than once"), std::string::npos);
  EXPECT_NE(message("c.json", R"({"format": "morphosphere-landmark-template", "landmarks": [{"name": "x", "midplane": 1}]})")
                .find("\"midplane\" must be true or false"),
            std::string::npos);
  EXPECT_NE(message("d.json", R"({"format": "other"})").find("not a landmark template"), std::string::npos);
  EXPECT_NE(message("e.txt", "").find(".json or .csv"), std::string::npos);
  ms::LandmarkTemplate multiline = threeLandmarks();
  multiline.descriptions[0] = "two\nlines";
  EXPECT_THROW(ms::writeLandmarkTemplateFile(folder / "m.csv", multiline), ms::InvalidInputError);
}

}  // namespace
