// Landmark files: exact round trips for every format, external layouts, missing landmarks, errors.
#include <gtest/gtest.h>

#include <cmath>

#include "core/common/atomic_file.h"
#include "core/common/errors.h"
#include "core/landmarks/landmark_io.h"
#include "tests/landmarks/landmark_test_support.h"

namespace {

using ms::LandmarkList;
using ms::Vec3;

// Awkward values: non-terminating binary fractions, tiny and large magnitudes, negative zero.
LandmarkList awkwardList() {
  return {{"nasion", Vec3(1.0 / 3.0, -2.0 / 7.0, 1e-300)},
          {"bregma", std::nullopt},
          {"lambda", Vec3(12345.678901234567, -0.0, 6.02214076e23)},
          {"opisthion", Vec3(-98.76, 0.1, 3.0)}};
}

void expectSameList(const LandmarkList& expected, const LandmarkList& actual) {
  ASSERT_EQ(expected.size(), actual.size());
  for (size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(expected[i].name, actual[i].name);
    ASSERT_EQ(expected[i].position.has_value(), actual[i].position.has_value()) << expected[i].name;
    if (expected[i].position) {
      for (int k = 0; k < 3; ++k) EXPECT_EQ((*expected[i].position)[k], (*actual[i].position)[k]) << expected[i].name;
    }
  }
}

class RoundTrip : public ::testing::TestWithParam<const char*> {};

TEST_P(RoundTrip, WritesAndReadsBackExactly) {
  const std::filesystem::path file = ms::test::scratchFolder() / (std::string("specimen") + GetParam());
  ms::writeLandmarks(file, awkwardList());
  const LandmarkList read = ms::readLandmarks(file);
  if (ms::landmarkFormatFromPath(file) == ms::LandmarkFormat::Stv) {
    // STV cannot say "missing": the missing landmark is left out.
    LandmarkList expected = awkwardList();
    expected.erase(expected.begin() + 1);
    expectSameList(expected, read);
  } else {
    expectSameList(awkwardList(), read);
  }
  // Writing what was read gives the same bytes (stable formatting).
  const std::filesystem::path again = file.parent_path() / (std::string("again") + GetParam());
  ms::writeLandmarks(again, read);
  EXPECT_EQ(ms::readWholeFile(again), ms::readWholeFile(file));
}

INSTANTIATE_TEST_SUITE_P(AllFormats, RoundTrip, ::testing::Values(".csv", ".fcsv", ".mrk.json", ".pts", ".nts", ".stv"),
                         [](const ::testing::TestParamInfo<const char*>& param) {
                           std::string name = param.param + 1;
                           for (char& c : name) if (c == '.') c = '_';
                           return name;
                         });

TEST(LandmarkFormat, DispatchByExtension) {
  EXPECT_EQ(ms::landmarkFormatFromPath("a/B.MRK.JSON"), ms::LandmarkFormat::MarkupsJson);
  EXPECT_EQ(ms::landmarkFormatFromPath("x.FCSV"), ms::LandmarkFormat::Fcsv);
  EXPECT_EQ(ms::landmarkFormatFromPath("x.csv"), ms::LandmarkFormat::Csv);
  EXPECT_EQ(ms::landmarkFormatFromPath("x.Pts"), ms::LandmarkFormat::Pts);
  EXPECT_EQ(ms::landmarkFormatFromPath("x.nts"), ms::LandmarkFormat::Nts);
  EXPECT_EQ(ms::landmarkFormatFromPath("x.stv"), ms::LandmarkFormat::Stv);
  EXPECT_EQ(ms::landmarkFormatFromPath("x.tps"), ms::LandmarkFormat::Unknown);
  EXPECT_THROW(ms::readLandmarks("x.tps"), ms::FileError);
  EXPECT_THROW(ms::writeLandmarks(ms::test::scratchFolder() / "x.txt", awkwardList()), ms::FileError);
  EXPECT_THROW(ms::readLandmarks(ms::test::scratchFolder() / "absent.csv"), ms::FileError);
}

TEST(LandmarkCsv, HeaderOrderQuotesAndMissing) {
  const auto file = ms::test::writeText(ms::test::scratchFolder() / "l.csv",
                                        "# digitized by hand\r\nX,Y,Z,Name,comment\r\n1,2,3,\"left, euryon\",ok\r\n"
                                        ",,,vertex,not placed\r\nNA,nan,NA,opisthion,\r\n");
  const LandmarkList list = ms::readLandmarksCsv(file);
  ASSERT_EQ(list.size(), 3u);
  EXPECT_EQ(list[0].name, "left, euryon");
  EXPECT_EQ(*list[0].position, Vec3(1, 2, 3));
  EXPECT_FALSE(list[1].position);
  EXPECT_FALSE(list[2].position);
  // Names with commas and quotes survive a round trip.
  const LandmarkList tricky = {{"a \"quoted\", name", Vec3(1, 2, 3)}};
  ms::writeLandmarksCsv(file, tricky);
  expectSameList(tricky, ms::readLandmarksCsv(file));
}

void expectParseError(const std::filesystem::path& file, const std::string& location, const std::string& what) {
  try {
    ms::readLandmarks(file);
    FAIL() << "expected a ParseError for " << file;
  } catch (const ms::ParseError& e) {
    EXPECT_EQ(e.location(), location) << e.what();
    EXPECT_EQ(e.file(), file);
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }
}

TEST(LandmarkCsv, ErrorsNameTheLine) {
  const auto folder = ms::test::scratchFolder();
  expectParseError(ms::test::writeText(folder / "a.csv", "name,x,y,z\nn1,1,2,3\nn2,1,abc,3\n"), "line 3", "'abc'");
  expectParseError(ms::test::writeText(folder / "b.csv", "label,a,b\n"), "line 1", "name,x,y,z");
  expectParseError(ms::test::writeText(folder / "c.csv", "name,x,y,z\nn1,1,2,3\nn1,4,5,6\n"), "line 3", "twice");
  expectParseError(ms::test::writeText(folder / "d.csv", "name,x,y,z\nn1,1,,3\n"), "line 2", "some but not all");
  expectParseError(ms::test::writeText(folder / "e.csv", "name,x,y,z\nn1,1,2\n"), "line 2", "at least 4 fields");
  expectParseError(ms::test::writeText(folder / "f.csv", "name,x,y,z\nn1,1,2,inf\n"), "line 2", "'inf'");
}

TEST(LandmarkFcsv, ReadsSlicer5FilesWithPositionStatus) {
  // As written by Slicer 5.4 (discourse.slicer.org topic 32318): status 3 = missing, 0 = undefined.
  const auto file = ms::test::writeText(ms::test::scratchFolder() / "s.fcsv",
                                        "# Markups fiducial file version = 5.4\n# CoordinateSystem = LPS\n"
                                        "# columns = id,x,y,z,ow,ox,oy,oz,vis,sel,lock,label,desc,associatedNodeID\n"
                                        "1,-322.58,-5.68e-14,-35.99,0,0,0,1,1,1,0,crossed,,,3,0\n"
                                        "2,-517.48,-5.68e-14,122.92,0,0,0,1,1,1,1,locked,,,2,0\n"
                                        "3,-361.62,5.68e-14,44.82,0,0,0,1,1,1,0,editing,,,0,0\n");
  const LandmarkList list = ms::readLandmarks(file);
  ASSERT_EQ(list.size(), 3u);
  EXPECT_EQ(list[0].name, "crossed");
  EXPECT_FALSE(list[0].position);
  EXPECT_EQ(*list[1].position, Vec3(-517.48, -5.68e-14, 122.92));
  EXPECT_FALSE(list[2].position);
}

TEST(LandmarkFcsv, RasFilesAreConvertedToLps) {
  const auto folder = ms::test::scratchFolder();
  // Slicer 4.10 style: numeric coordinate system 0 = RAS, 14 columns, no status.
  const auto ras = ms::test::writeText(folder / "ras.fcsv",
                                       "# Markups fiducial file version = 4.10\n# CoordinateSystem = 0\n"
                                       "# columns = id,x,y,z,ow,ox,oy,oz,vis,sel,lock,label,desc,associatedNodeID\n"
                                       "vtkMRMLMarkupsFiducialNode_0,1.5,-2,3,0,0,0,1,1,1,0,F-1,,vtkMRMLModelNode4\n");
  LandmarkList list = ms::readLandmarks(ras);
  ASSERT_EQ(list.size(), 1u);
  EXPECT_EQ(*list[0].position, Vec3(-1.5, 2, 3));
  // No CoordinateSystem line: RAS before Slicer 4.11, LPS from 4.11 on.
  const auto old = ms::test::writeText(folder / "old.fcsv", "# Markups fiducial file version = 4.6\n"
                                                            "0,1,2,3,0,0,0,1,1,1,0,F-1,,\n");
  EXPECT_EQ(*ms::readLandmarks(old)[0].position, Vec3(-1, -2, 3));
  const auto newer = ms::test::writeText(folder / "new.fcsv", "# Markups fiducial file version = 4.11\n"
                                                              "0,1,2,3,0,0,0,1,1,1,0,F-1,,\n");
  EXPECT_EQ(*ms::readLandmarks(newer)[0].position, Vec3(1, 2, 3));
  expectParseError(ms::test::writeText(folder / "bad.fcsv", "# Markups fiducial file version = 5.0\n"
                                                            "# CoordinateSystem = IJK\n"),
                   "line 2", "IJK");
  expectParseError(ms::test::writeText(folder / "bad2.fcsv", "# Markups fiducial file version = 5.0\n"
                                                             "# CoordinateSystem = LPS\n1,1,x,3,0,0,0,1,1,1,0,F,,\n"),
                   "line 3", "'x'");
}

TEST(LandmarkMarkupsJson, ReadsSlicerFilesRasAndMissing) {
  const auto folder = ms::test::scratchFolder();
  const auto file = ms::test::writeText(folder / "m.mrk.json", R"({
 "@schema": "https://raw.githubusercontent.com/slicer/slicer/master/Modules/Loadable/Markups/Resources/Schema/markups-schema-v1.0.3.json#",
 "markups": [
  {"type": "Line", "controlPoints": []},
  {"type": "Fiducial", "coordinateSystem": "RAS", "controlPoints": [
    {"id": "1", "label": "crossed", "position": "", "positionStatus": "missing"},
    {"id": "2", "label": "locked", "position": [-517.5, 1.0, 122.9], "positionStatus": "defined"},
    {"id": "3", "label": "plain", "position": [1, 2, 3]},
    {"id": "4", "label": "editing", "position": "", "positionStatus": "undefined"}]}]})");
  const LandmarkList list = ms::readLandmarks(file);
  ASSERT_EQ(list.size(), 4u);
  EXPECT_FALSE(list[0].position);
  EXPECT_EQ(*list[1].position, Vec3(517.5, -1.0, 122.9));  // RAS -> LPS
  EXPECT_EQ(*list[2].position, Vec3(-1, -2, 3));
  EXPECT_FALSE(list[3].position);
}

TEST(LandmarkMarkupsJson, ErrorsNameTheElementOrLine) {
  const auto folder = ms::test::scratchFolder();
  expectParseError(ms::test::writeText(folder / "a.mrk.json", "{\n  \"markups\": [\n    {\"type\": \"Fiducial\",,}\n]}"),
                   "line 3, column 25", "invalid JSON");
  expectParseError(ms::test::writeText(folder / "b.mrk.json", R"({"markups": [{"type": "Fiducial", "controlPoints": [
      {"label": "a", "position": [1, 2]}]}]})"),
                   "element /markups/0/controlPoints/0/position", "three numbers");
  expectParseError(ms::test::writeText(folder / "c.mrk.json", R"({"markups": [{"type": "Curve"}]})"),
                   "element /markups", "Fiducial");
  expectParseError(ms::test::writeText(folder / "d.mrk.json", R"({"markups": [{"type": "Fiducial", "controlPoints": [
      {"label": "a", "position": [1, 2, 3]}, {"label": "a", "position": [1, 2, 3]}]}]})"),
                   "element /markups/0/controlPoints/1/label", "twice");
  expectParseError(ms::test::writeText(folder / "e.mrk.json", R"({"markups": [{"type": "Fiducial",
      "coordinateSystem": "IJK"}]})"),
                   "element /markups/0/coordinateSystem", "LPS");
}

TEST(LandmarkPts, ReadsMorphoLayoutWithMissingCode) {
  const auto folder = ms::test::scratchFolder();
  // As written by Morpho's write.pts: default names S0000.., NA.string 9999.
  const auto file = ms::test::writeText(folder / "m.pts", "Version 1.0\n3\nS0000 1.5 2 -3\nS0001 9999 9999 9999\n"
                                                          "S0002 4 5 6\n");
  const LandmarkList list = ms::readLandmarks(file);
  ASSERT_EQ(list.size(), 3u);
  EXPECT_EQ(list[0].name, "S0000");
  EXPECT_EQ(*list[0].position, Vec3(1.5, 2, -3));
  EXPECT_FALSE(list[1].position);
  expectParseError(ms::test::writeText(folder / "a.pts", "Version 1.0\n3\nS0 1 2 3\nS1 1 2 3\n"), "line 4", "announced 3");
  expectParseError(ms::test::writeText(folder / "b.pts", "Version 1.0\n1\nS0 1 2 3\nS1 1 2 3\n"), "line 4", "more landmark");
  expectParseError(ms::test::writeText(folder / "c.pts", "1\nS0 1 2 3\n"), "line 1", "Version 1.0");
  expectParseError(ms::test::writeText(folder / "d.pts", "Version 1.0\n1\nS0 1 2\n"), "line 3", "name x y z");
  EXPECT_THROW(ms::writeLandmarksPts(folder / "w.pts", {{"has space", Vec3::Zero()}}), ms::InvalidInputError);
}

TEST(LandmarkNts, ReadsHeaderVariantsAndBothLayouts) {
  const auto folder = ms::test::scratchFolder();
  // Single-specimen layout with comments, labels over several lines, Checkpoint-style "Dim=3".
  const auto single = ms::test::writeText(folder / "s.nts", "\" exported landmarks\n1 3L 3 1 -999 Dim=3\n"
                                                            "glabella\nopisthocranion basion\n"
                                                            "1 2 3\n-999 -999 -999\n7 8 9\n");
  LandmarkList list = ms::readLandmarks(single);
  ASSERT_EQ(list.size(), 3u);
  EXPECT_EQ(list[1].name, "opisthocranion");
  EXPECT_EQ(*list[0].position, Vec3(1, 2, 3));
  EXPECT_FALSE(list[1].position);
  EXPECT_EQ(*list[2].position, Vec3(7, 8, 9));
  // One specimen in the multi-specimen layout: one row of 3 x p values; landmarks named by index.
  const auto multi = ms::test::writeText(folder / "m.nts", "1 1L 6 0 DIM=3\nspecimen_7\n1 2 3 4 5 NA\n");
  list = ms::readLandmarks(multi);
  ASSERT_EQ(list.size(), 2u);
  EXPECT_EQ(list[0].name, "1");
  EXPECT_EQ(*list[0].position, Vec3(1, 2, 3));
  EXPECT_FALSE(list[1].position);
  expectParseError(ms::test::writeText(folder / "a.nts", "2 3 3 0 DIM=3\n"), "line 1", "start with 1");
  expectParseError(ms::test::writeText(folder / "b.nts", "1 2 3 0 DIM=2\n"), "line 1", "DIM=3");
  expectParseError(ms::test::writeText(folder / "c.nts", "1 2 3 0 DIM=3\n1 2 3\n4 5\n"), "line 3", "ends before");
  expectParseError(ms::test::writeText(folder / "d.nts", "1 1 3 0 DIM=3\n1 2 x\n"), "line 2", "'x'");
  expectParseError(ms::test::writeText(folder / "e.nts", "1 1 3 0 DIM=3\n1 2 3 4\n"), "line 2", "unexpected values");
}

TEST(LandmarkStv, ReadsMorphoDigBlocksSkippingCurves) {
  const auto folder = ms::test::scratchFolder();
  // Layout of MorphoDig's own files: curve nodes (type 2, with a flag), handles (3), normal landmarks (0).
  const auto file = ms::test::writeText(folder / "m.stv", "2 2\nCurveNode1: 0.3 0.2 -0.7 0.3 0.2 0.2 1\n"
                                                          "CurveNode2: 0.1 0.8 -1.1 0.1 0.8 -0.1 0\n"
                                                          "0 2\nLandmark1: 18.7109 -0.205297 0.901824 19.4752 0.0310286 1.50182 \n"
                                                          "Landmark2: 11.371 -0.2593 3.87895 11.86 -0.360548 4.74535 \n"
                                                          "3 1\nCurveHandle1: 0.2 0.4 -0.9 0.2 0.4 0.06 \n");
  const LandmarkList list = ms::readLandmarks(file);
  ASSERT_EQ(list.size(), 2u);
  EXPECT_EQ(list[0].name, "Landmark1");
  EXPECT_EQ(*list[1].position, Vec3(11.371, -0.2593, 3.87895));
  expectParseError(ms::test::writeText(folder / "a.stv", "0 3\nL1: 1 2 3 1 2 4\n"), "line 2", "file ends after 1");
  expectParseError(ms::test::writeText(folder / "b.stv", "2 1\nC: 1 2 3 1 2 4 0\n"), "line 1", "type 0");
  expectParseError(ms::test::writeText(folder / "c.stv", "zero 1\n"), "line 1", "TYPE COUNT");
  expectParseError(ms::test::writeText(folder / "d.stv", "0 1\nL1: 1 y 3 1 2 4\n"), "line 2", "'y'");
}

// Inputs that once got past the readers (found by reading the code for the fuzz targets of
// tests/fuzz): each must now be a ParseError naming the file and the problem.
TEST(LandmarkReaders, RefuseNonFiniteSpellingsOfNumbers) {
  const auto folder = ms::test::scratchFolder();
  // from_chars reads "-nan", "nan(1)", "inf" and "infinity"; a present landmark must be finite.
  expectParseError(ms::test::writeText(folder / "a.csv", "name,x,y,z\nn1,-nan,2,3\n"), "line 2", "'-nan'");
  expectParseError(ms::test::writeText(folder / "b.pts", "Version 1.0\n1\nS0 1 nan(1) 3\n"), "line 3", "'nan(1)'");
  expectParseError(ms::test::writeText(folder / "c.fcsv", "F-1,infinity,2,3,1,1\n"), "line 1", "'infinity'");
  expectParseError(ms::test::writeText(folder / "d.nts", "1 1 3 0 DIM=3\n1 -inf 3\n"), "line 2", "'-inf'");
  expectParseError(ms::test::writeText(folder / "e.stv", "0 1\nL1: 1 2 1e999 1 2 4\n"), "line 2", "'1e999'");
  // "nan" itself stays the missing marker of the formats that have one.
  const LandmarkList list = ms::readLandmarks(ms::test::writeText(folder / "f.csv", "name,x,y,z\nn1,nan,NaN,NA\n"));
  ASSERT_EQ(list.size(), 1u);
  EXPECT_FALSE(list[0].position);
}

TEST(LandmarkNts, RefusesCountsTheFileCannotHoldBeforeAllocating) {
  const auto folder = ms::test::scratchFolder();
  // 10^17 landmarks announced, six values present: refused at once, not after naming 10^17 landmarks.
  expectParseError(ms::test::writeText(folder / "a.nts", "1 1L 300000000000000000 0 DIM=3\nspec\n1 2 3 4 5 6\n"),
                   "line 3", "announces 100000000000000000 landmarks");
  expectParseError(ms::test::writeText(folder / "b.nts", "1 9223372036854775807 3 0 DIM=3\n"), "line 1",
                   "ends before all coordinates");
  // A NaN missing-value code is accepted: NaN tokens are missing anyway.
  const LandmarkList list = ms::readLandmarks(ms::test::writeText(folder / "c.nts", "1 2 3 1 NaN DIM=3\n1 2 3\nNaN 5 6\n"));
  ASSERT_EQ(list.size(), 2u);
  EXPECT_EQ(*list[0].position, Vec3(1, 2, 3));
  EXPECT_FALSE(list[1].position);
}

TEST(LandmarkMarkupsJson, RefusesJsonTheParserAloneDoesNotCatch) {
  const auto folder = ms::test::scratchFolder();
  // A non-string "type" made nlohmann's value() throw type_error instead of a ParseError.
  expectParseError(ms::test::writeText(folder / "a.mrk.json", R"({"markups": [{"type": 5}]})"), "element /markups",
                   "no markup of type");
  // A number too large for a double is nlohmann's out_of_range, not a parse_error.
  expectParseError(ms::test::writeText(folder / "b.mrk.json",
                                       R"({"markups": [{"type": "Fiducial", "controlPoints": [{"label": "a", "position": [1e999, 0, 0]}]}]})"),
                   "", "number overflow");
  // Nesting is bounded, so nothing recurses over hostile depth later.
  expectParseError(ms::test::writeText(folder / "c.mrk.json", std::string(100, '[') + std::string(100, ']')), "",
                   "nested deeper than 64 levels");
}

TEST(LandmarkReaders, TextEntryPointMatchesTheFileReader) {
  const auto folder = ms::test::scratchFolder();
  for (const char* extension : {".csv", ".fcsv", ".mrk.json", ".pts", ".nts", ".stv"}) {
    const std::filesystem::path file = folder / (std::string("s") + extension);
    ms::writeLandmarks(file, awkwardList());
    const LandmarkList fromText =
        ms::readLandmarksFromText(ms::readWholeFile(file), ms::landmarkFormatFromPath(file), file);
    expectSameList(ms::readLandmarks(file), fromText);
  }
  EXPECT_THROW(ms::readLandmarksFromText("name,x,y,z\n", ms::LandmarkFormat::Unknown, "t"), ms::InvalidInputError);
}

}  // namespace
