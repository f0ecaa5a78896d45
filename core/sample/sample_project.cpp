#include "core/sample/sample_project.h"

#include <algorithm>
#include <cstdio>
#include <iterator>
#include <system_error>

#include <Eigen/Geometry>

#include "core/common/errors.h"
#include "core/io/mesh_io.h"
#include "core/landmarks/landmark_io.h"
#include "core/mesh/icosphere.h"
#include "core/project/project.h"
#include "core/sample/braincase_shape.h"

namespace ms {
namespace {

namespace fs = std::filesystem;

// Group means. B is wider laterally and projects more posteriorly (occipital bulge) than A.
BraincaseParameters groupMean(char group) {
  BraincaseParameters p;
  if (group == 'B') {
    p.halfWidth = 72.0;
    p.occipitalProjection = 0.12;
  }
  return p;
}

// Individual variation: small relative changes of the axes and low-order smooth terms.
BraincaseParameters individual(char group, SplitMix64& random) {
  BraincaseParameters p = groupMean(group);
  p.halfLength *= 1.0 + random.uniform(-0.03, 0.03);
  p.halfWidth *= 1.0 + random.uniform(-0.03, 0.03);
  p.vaultHeight *= 1.0 + random.uniform(-0.04, 0.04);
  p.baseDepth *= 1.0 + random.uniform(-0.04, 0.04);
  p.occipitalProjection += random.uniform(-0.01, 0.01);
  for (double& term : p.variation) term = random.uniform(-0.02, 0.02);
  return p;
}

struct Pose {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Vec3 translation = Vec3::Zero();
  double scale = 1.0;
};

// A rigid rotation (up to ~23 degrees), translation (up to 25 mm) and scale (0.9..1.1): the specimens
// are not aligned, as scans are not.
Pose randomPose(SplitMix64& random) {
  Vec3 axis = Vec3::Zero();
  while (axis.norm() < 0.1) axis = Vec3(random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1));
  Pose pose;
  pose.rotation = Eigen::AngleAxisd(random.uniform(-0.4, 0.4), axis.normalized()).toRotationMatrix();
  pose.translation = Vec3(random.uniform(-25, 25), random.uniform(-25, 25), random.uniform(-25, 25));
  pose.scale = random.uniform(0.9, 1.1);
  return pose;
}

// Every triangle must face away from the origin (positive triple product): then the radial projection
// to the sphere is one-to-one and the surface is embedded (no self-intersection).
void requireStarShaped(const TriangleMesh& mesh, const std::string& id) {
  for (int t = 0; t < mesh.triangleCount(); ++t) {
    const Triangle& tri = mesh.triangles[static_cast<size_t>(t)];
    const Vec3& a = mesh.vertices[static_cast<size_t>(tri[0])];
    if (a.dot(Vec3(mesh.vertices[static_cast<size_t>(tri[1])]).cross(Vec3(mesh.vertices[static_cast<size_t>(tri[2])]))) <= 0.0)
      throw NumericalError("Sample specimen " + id + ": triangle " + std::to_string(t) +
                           " does not face away from the centre; the shape parameters are too extreme.");
  }
}

void requireEmptyFolder(const fs::path& dir) {
  std::error_code error;
  if (!fs::exists(dir, error)) return;
  if (!fs::is_directory(dir, error))
    throw InvalidInputError(dir.string() + " exists and is not a folder; the sample needs a new or empty folder.");
  if (!fs::is_empty(dir, error))
    throw InvalidInputError(dir.string() + " is not empty; the sample is only written into a new or empty folder.");
}

std::string specimenId(char group, int index) {
  char id[16];
  std::snprintf(id, sizeof(id), "%c%02d", group, index + 1);
  return id;
}

}  // namespace

std::vector<std::string> sampleLandmarkNames() {
  std::vector<std::string> names;
  for (const NamedDirection& d : braincaseLandmarkDirections()) names.push_back(d.name);
  return names;
}

LandmarkTemplate sampleLandmarkTemplate() {
  struct Detail {
    const char* name;
    const char* description;
    bool midplane;
  };
  static const Detail details[] = {
      {"frontal_pole", "Most anterior point of the frontal lobes, on the midline.", true},
      {"occipital_pole", "Most posterior point of the occipital lobes, on the midline.", true},
      {"vertex", "Highest point of the vault on the midline (with the skull in its frame).", true},
      {"left_euryon", "Most lateral point of the left side of the vault (maximum breadth).", false},
      {"right_euryon", "Most lateral point of the right side of the vault (maximum breadth).", false},
      {"left_temporal", "Anterior tip of the left temporal lobe, below and behind the frontal lobe.", false},
      {"right_temporal", "Anterior tip of the right temporal lobe, below and behind the frontal lobe.", false}};
  LandmarkTemplate result;
  for (const std::string& name : sampleLandmarkNames()) {
    const auto* detail = std::find_if(std::begin(details), std::end(details), [&](const Detail& d) { return name == d.name; });
    if (detail == std::end(details)) throw InvalidInputError("Sample landmark '" + name + "' has no description.");
    result.insert(result.size(), name, detail->description, detail->midplane);
  }
  result.directions = {{"anterior", "frontal_pole"},
                       {"posterior", "occipital_pole"},
                       {"superior", "vertex"},
                       {"left", "left_euryon"},
                       {"right", "right_euryon"}};
  return result;
}

SampleResult writeSampleProject(const fs::path& dir, const SampleOptions& options, const Progress& progress) {
  if (options.specimensPerGroup < 1 || options.specimensPerGroup > 99)
    throw InvalidInputError("The sample needs 1 to 99 specimens per group.");
  icosphereVertexCount(options.meshLevel);  // validates the level
  requireEmptyFolder(dir);
  const fs::path root = fs::absolute(dir).lexically_normal();
  std::error_code error;
  fs::create_directories(root / "meshes", error);
  if (!error) fs::create_directories(root / "landmarks", error);
  if (error) throw FileError(root, "cannot create the sample folders (" + error.message() + ").");

  Project project;
  project.landmarks = sampleLandmarkTemplate();
  project.settings.compareFrom = "A";
  project.settings.compareTo = "B";
  const std::vector<NamedDirection> directions = braincaseLandmarkDirections();
  const int total = 2 * options.specimensPerGroup;
  SampleResult result;
  int done = 0;
  for (char group : {'A', 'B'}) {
    for (int j = 0; j < options.specimensPerGroup; ++j, ++done) {
      progress.step(static_cast<double>(done) / total, "writing sample specimens");
      const std::string id = specimenId(group, j);
      SplitMix64 random(options.seed + 0x632BE59BD9B4E019ULL * static_cast<std::uint64_t>(done + 1));
      const BraincaseParameters parameters = individual(group, random);
      TriangleMesh mesh = makeBraincase(parameters, options.meshLevel);
      requireStarShaped(mesh, id);
      std::vector<SurfacePoint> surfacePoints;
      for (const NamedDirection& d : directions) surfacePoints.push_back(radialSurfacePoint(mesh, d.direction));
      const Pose pose = randomPose(random);
      for (Vec3& v : mesh.vertices) v = pose.scale * (pose.rotation * v) + pose.translation;
      LandmarkList landmarks;
      for (size_t k = 0; k < directions.size(); ++k)
        landmarks.push_back({directions[k].name, evaluateSurfacePoint(mesh, surfacePoints[k])});

      const fs::path meshFile = root / "meshes" / (id + ".ply");
      // The last B specimen's landmarks come as Slicer markups, to exercise a second reader.
      const bool markups = group == 'B' && j == options.specimensPerGroup - 1;
      const fs::path landmarkFile = root / "landmarks" / (id + (markups ? ".mrk.json" : ".csv"));
      writePly(meshFile, mesh);
      writeLandmarks(landmarkFile, landmarks);
      project.specimens.push_back({id, meshFile, std::string(1, group), landmarkFile});
      result.meshes.push_back(meshFile);
      result.landmarkFiles.push_back(landmarkFile);
    }
  }
  result.projectFile = root / "project.json";
  saveProject(project, result.projectFile);
  progress.step(1.0, "writing sample specimens");
  return result;
}

}  // namespace ms
