// Bundled sample: deterministic bytes, valid closed genus-0 surfaces, exact surface landmarks,
// the designed group difference, and a project that loads.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "core/common/atomic_file.h"
#include "core/common/errors.h"
#include "core/io/mesh_io.h"
#include "core/landmarks/landmark_projection.h"
#include "core/project/project.h"
#include "core/project/specimen_landmarks.h"
#include "core/sample/braincase_shape.h"
#include "core/sample/sample_project.h"
#include "core/topology/topology_check.h"

namespace {

namespace fs = std::filesystem;

fs::path freshFolder(const std::string& name) {
  const fs::path folder = fs::path(::testing::TempDir()) / "morphosphere_sample" / name;
  fs::remove_all(folder);
  return folder;
}

// The sample written once per test (ctest runs test cases as parallel processes: no shared folder).
fs::path sampleFolder() {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  static std::map<std::string, fs::path> written;
  const std::string name = std::string(info->test_suite_name()) + "_" + info->name();
  if (!written.count(name)) {
    written[name] = freshFolder(name);
    ms::writeSampleProject(written[name]);
  }
  return written[name];
}

std::map<std::string, std::string> filesBelow(const fs::path& root) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(root))
    if (entry.is_regular_file()) files[fs::relative(entry.path(), root).generic_string()] = ms::readWholeFile(entry.path());
  return files;
}

TEST(SampleProject, TwoRunsAreByteIdentical) {
  const fs::path second = freshFolder("second_run");
  ms::writeSampleProject(second);
  const auto a = filesBelow(sampleFolder());
  const auto b = filesBelow(second);
  EXPECT_EQ(a.size(), 1u + 8u + 8u);
  ASSERT_EQ(a.size(), b.size());
  for (const auto& [name, bytes] : a) {
    ASSERT_TRUE(b.count(name)) << name;
    EXPECT_TRUE(bytes == b.at(name)) << name << " differs between runs";
  }
}

TEST(SampleProject, RefusesAFolderThatIsNotEmpty) {
  const fs::path folder = freshFolder("occupied");
  fs::create_directories(folder);
  std::ofstream(folder / "notes.txt") << "mine";
  EXPECT_THROW(ms::writeSampleProject(folder), ms::InvalidInputError);
  EXPECT_EQ(ms::readWholeFile(folder / "notes.txt"), "mine");
}

TEST(SampleProject, ProjectLoadsWithTwoGroupsAndSevenLandmarks) {
  const ms::Project project = ms::loadProject(sampleFolder() / "project.json");
  EXPECT_EQ(project.landmarks.names, ms::sampleLandmarkNames());
  EXPECT_EQ(project.landmarks.size(), 7);
  ASSERT_EQ(project.specimens.size(), 8u);
  std::map<std::string, int> groups;
  for (const ms::SpecimenEntry& s : project.specimens) ++groups[s.group];
  EXPECT_EQ(groups["A"], 4);
  EXPECT_EQ(groups["B"], 4);
  EXPECT_EQ(project.settings.compareFrom, "A");
  EXPECT_EQ(project.settings.compareTo, "B");
  // One landmark file is Slicer markups, the rest CSV.
  int markups = 0;
  for (const ms::SpecimenEntry& s : project.specimens) markups += s.landmarks.extension() == ".json" ? 1 : 0;
  EXPECT_EQ(markups, 1);
}

TEST(SampleProject, TemplateIsDescribedAndItsMidplaneAndDirectionsMatchTheFrame) {
  const ms::Project project = ms::loadProject(sampleFolder() / "project.json");
  const ms::LandmarkTemplate& t = project.landmarks;
  const std::vector<ms::NamedDirection> frame = ms::braincaseLandmarkDirections();
  ASSERT_EQ(t.size(), static_cast<int>(frame.size()));
  for (int i = 0; i < t.size(); ++i) {
    EXPECT_FALSE(t.description(i).empty()) << t.names[static_cast<size_t>(i)];
    // Midplane = the mid-sagittal plane y = 0 of the braincase frame (+y left).
    EXPECT_EQ(t.isMidplane(i), std::abs(frame[static_cast<size_t>(i)].direction.y()) < 1e-12) << t.names[static_cast<size_t>(i)];
  }
  // Each named direction's landmark is the extreme one along that axis of the frame.
  const std::map<std::string, ms::Vec3> axes{{"anterior", ms::Vec3::UnitX()}, {"posterior", -ms::Vec3::UnitX()},
                                             {"superior", ms::Vec3::UnitZ()}, {"left", ms::Vec3::UnitY()},
                                             {"right", -ms::Vec3::UnitY()}};
  ASSERT_EQ(t.directions.size(), axes.size());
  for (const auto& [direction, axis] : axes) {
    int extreme = 0;
    for (int i = 1; i < t.size(); ++i)
      if (frame[static_cast<size_t>(i)].direction.dot(axis) > frame[static_cast<size_t>(extreme)].direction.dot(axis)) extreme = i;
    EXPECT_EQ(t.directions.at(direction), t.names[static_cast<size_t>(extreme)]) << direction;
  }
}

TEST(SampleProject, EveryMeshIsAClosedEmbeddedGenusZeroSurface) {
  const ms::Project project = ms::loadProject(sampleFolder() / "project.json");
  for (const ms::SpecimenEntry& s : project.specimens) {
    const ms::TriangleMesh mesh = ms::readPly(s.mesh);
    EXPECT_EQ(mesh.vertexCount(), 10242) << s.id;
    // Euler count V - E + F = 2 and every edge shared by exactly two oppositely oriented faces.
    std::map<std::pair<int, int>, int> directed;
    for (const ms::Triangle& t : mesh.triangles)
      for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
    int edges = 0;
    for (const auto& [edge, count] : directed) {
      ASSERT_EQ(count, 1) << s.id;
      ASSERT_EQ(directed.count({edge.second, edge.first}), 1u) << s.id << ": boundary edge";
      if (edge.first < edge.second) ++edges;
    }
    EXPECT_EQ(mesh.vertexCount() - edges + mesh.triangleCount(), 2) << s.id;
    EXPECT_GT(ms::signedVolume(mesh), 0.0) << s.id << ": outward orientation";
    ms::TopologyCheckOptions options;
    options.findSelfIntersections = true;
    const ms::TopologyReport report = ms::checkTopology(mesh, options);
    EXPECT_TRUE(report.validGenus0) << s.id;
    ASSERT_TRUE(report.selfIntersectingFaces.has_value());
    EXPECT_EQ(*report.selfIntersectingFaces, 0) << s.id;
  }
}

TEST(SampleProject, LandmarksLieExactlyOnTheSurface) {
  const ms::Project project = ms::loadProject(sampleFolder() / "project.json");
  for (const ms::SpecimenEntry& s : project.specimens) {
    const ms::TriangleMesh mesh = ms::readPly(s.mesh);
    const ms::LandmarkList list = ms::loadSpecimenLandmarkList(s, project.landmarks);
    const ms::LandmarkProjectionResult projected = ms::projectLandmarks(mesh, list, project.landmarks);
    EXPECT_EQ(projected.landmarks.presentCount(), 7) << s.id;
    EXPECT_LT(projected.maxDistance, 1e-9 * ms::boundingBox(mesh).diagonal()) << s.id;
    EXPECT_TRUE(projected.warnings.empty()) << s.id;
  }
}

TEST(SampleProject, GroupBIsWiderAndMoreProjectingPosteriorly) {
  const ms::Project project = ms::loadProject(sampleFolder() / "project.json");
  const auto& names = project.landmarks;
  std::map<std::string, std::vector<double>> widthRatio, posteriorRatio;
  for (const ms::SpecimenEntry& s : project.specimens) {
    const auto p = ms::loadSpecimenLandmarks(s, names);
    const ms::Vec3 frontal = *p[names.indexOf("frontal_pole")], occipital = *p[names.indexOf("occipital_pole")];
    const ms::Vec3 left = *p[names.indexOf("left_euryon")], right = *p[names.indexOf("right_euryon")];
    const ms::Vec3 middle = 0.5 * (left + right);
    // Scale-free measures: the specimens carry random scale and pose.
    widthRatio[s.group].push_back((left - right).norm() / (frontal - occipital).norm());
    posteriorRatio[s.group].push_back((occipital - middle).norm() / (frontal - middle).norm());
  }
  auto mean = [](const std::vector<double>& v) {
    double sum = 0.0;
    for (double x : v) sum += x;
    return sum / static_cast<double>(v.size());
  };
  EXPECT_GT(mean(widthRatio["B"]), mean(widthRatio["A"]) + 0.03);
  EXPECT_GT(*std::min_element(widthRatio["B"].begin(), widthRatio["B"].end()),
            *std::max_element(widthRatio["A"].begin(), widthRatio["A"].end()));
  EXPECT_GT(mean(posteriorRatio["B"]), mean(posteriorRatio["A"]) + 0.03);
}

TEST(BraincaseShape, RadialSurfacePointIsOnTheRay) {
  const ms::TriangleMesh mesh = ms::makeBraincase(ms::BraincaseParameters{}, 3);
  for (const ms::NamedDirection& d : ms::braincaseLandmarkDirections()) {
    const ms::SurfacePoint point = ms::radialSurfacePoint(mesh, d.direction);
    ASSERT_TRUE(ms::isValidSurfacePoint(mesh, point)) << d.name;
    const ms::Vec3 p = ms::evaluateSurfacePoint(mesh, point);
    EXPECT_NEAR((p.normalized() - d.direction).norm(), 0.0, 1e-12) << d.name;
  }
}

TEST(BraincaseShape, SplitMixIsTheReferenceSequence) {
  // First outputs of splitmix64 seeded with 0 (reference values of the published algorithm).
  ms::SplitMix64 random(0);
  EXPECT_EQ(random.next(), 0xE220A8397B1DCDAFULL);
  EXPECT_EQ(random.next(), 0x6E789E6AA1B965F4ULL);
  EXPECT_EQ(random.next(), 0x06C45D188009454FULL);
}

}  // namespace
