// Numerical edge cases of the run pipeline (issue 7): every case must give correct results (every
// landmark exactly on its consensus point, 1e-9 rad; no folded triangle; conformal mass centre
// < 1e-9; finite numbers everywhere) or a specific typed error, never a crash, a hang, NaN or
// silent garbage.
//   * slivers (angles ~1e-6 rad) inserted into the bundled sample's surfaces, one of them in the
//     triangle that holds a landmark;
//   * one specimen given unscaled, scaled by 1e6 and by 1e-6 in the same project: the remeshes are
//     equal up to the scale (relative tolerance stated below);
//   * three landmarks on one triangle;
//   * a specimen whose landmarks are all within 1e-6 of one great circle of the sphere.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>
#include <limits>

#include "core/common/errors.h"
#include "core/conformal/spherical_conformal_map.h"
#include "core/correspondence/sphere_lddmm.h"
#include "core/mesh/sphere_folds.h"
#include "core/correspondence/spherical_procrustes.h"
#include "core/io/mesh_io.h"
#include "core/landmarks/closest_point.h"
#include "core/landmarks/landmark_io.h"
#include "core/mesh/icosphere.h"
#include "core/pipeline/correspondence_pipeline.h"
#include "core/project/project.h"
#include "core/sample/sample_project.h"
#include "tests/common/process_scratch.h"
#include "tests/conformal/conformal_test_meshes.h"

namespace ms {
namespace {
namespace fs = std::filesystem;

constexpr double kLandmarkTolerance = 1e-9;   // rad, the pipeline's requiredTolerance
constexpr double kMassCentreTolerance = 1e-9;

const test::ProcessScratch kScratch("ms_robustness_");

fs::path freshFolder(const std::string& name) { return kScratch.fresh(name); }

struct Specimen {
  std::string id;
  std::string group;
  TriangleMesh mesh;
  LandmarkList landmarks;
};

// The bundled sample at mesh level 4 (2,562 vertices): 2 + 2 specimens, loaded into memory.
std::vector<Specimen> sampleSpecimens(const fs::path& dir, std::vector<std::string>& names) {
  SampleOptions options;
  options.specimensPerGroup = 2;
  options.meshLevel = 4;
  const Project project = loadProject(writeSampleProject(dir / "sample", options).projectFile);
  names = project.landmarks.names;
  std::vector<Specimen> out;
  for (const SpecimenEntry& s : project.specimens)
    out.push_back({s.id, s.group, readMesh(s.mesh), readLandmarks(s.landmarks)});
  return out;
}

// Writes the specimens' files under `dir` and returns a project over them, resampled at level 3.
Project projectOf(const std::vector<Specimen>& specimens, const std::vector<std::string>& names, const fs::path& dir) {
  fs::create_directories(dir);
  Project project;
  project.file = dir / "project.json";
  project.landmarks.names = names;
  project.settings.samplingLevel = 3;
  for (const Specimen& s : specimens) {
    SpecimenEntry entry{s.id, dir / (s.id + ".ply"), s.group, dir / (s.id + ".csv")};
    writePly(entry.mesh, s.mesh);
    writeLandmarksCsv(entry.landmarks, s.landmarks);
    project.specimens.push_back(entry);
  }
  return project;
}

// Every number of the report is finite (nlohmann writes NaN and infinity as null: none may hide).
void expectFiniteNumbers(const nlohmann::json& j, const std::string& path) {
  if (j.is_number_float()) {
    EXPECT_TRUE(std::isfinite(j.get<double>())) << path;
  } else if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) expectFiniteNumbers(it.value(), path + "." + it.key());
  } else if (j.is_array()) {
    for (size_t i = 0; i < j.size(); ++i) expectFiniteNumbers(j[i], path + "[" + std::to_string(i) + "]");
  }
}

// The properties every successful run must have (see the file comment).
void expectCorrect(const CorrespondenceRun& run, size_t specimens, bool allowConformalFolds = false) {
  EXPECT_TRUE(run.failed.empty()) << run.failed.front().id << ": " << run.failed.front().message;
  ASSERT_EQ(run.specimens.size(), specimens);
  expectFiniteNumbers(run.report, "report");
  for (const nlohmann::json& s : run.report["specimens"]) {
    const std::string id = s["id"];
    EXPECT_LE(s["lddmm"]["landmark_residual_rad"].get<double>(), kLandmarkTolerance) << id;
    EXPECT_EQ(s["folds"]["folded_triangles"].get<int>(), 0) << id;
    EXPECT_GT(s["folds"]["min_area_ratio"].get<double>(), 0.0) << id;
    if (!allowConformalFolds) {
      EXPECT_EQ(s["conformal"]["folded_triangles"].get<int>(), 0) << id;
    }
    EXPECT_LT(s["conformal"]["mass_centre_norm"].get<double>(), kMassCentreTolerance) << id;
    EXPECT_EQ(s["resampling"]["fallback_points"].get<int>(), 0) << id;
  }
  for (const SpecimenCorrespondence& s : run.specimens)
    for (const Vec3& p : s.remesh.vertices) ASSERT_TRUE(p.allFinite()) << s.id;
}

using test::insertCapSliver;
using test::insertNeedle;

double smallestAngleOf(const TriangleMesh& mesh, int t) {
  const Triangle& f = mesh.triangles[t];
  double smallest = M_PI;
  for (int k = 0; k < 3; ++k) {
    const Vec3 u = mesh.vertices[f[(k + 1) % 3]] - mesh.vertices[f[k]];
    const Vec3 v = mesh.vertices[f[(k + 2) % 3]] - mesh.vertices[f[k]];
    smallest = std::min(smallest, std::atan2(u.cross(v).norm(), u.dot(v)));
  }
  return smallest;
}

double smallestAngle(const TriangleMesh& mesh) {
  double smallest = M_PI;
  for (int t = 0; t < mesh.triangleCount(); ++t) smallest = std::min(smallest, smallestAngleOf(mesh, t));
  return smallest;
}

TEST(PipelineEdgeCases, SliversWithAnglesOfAMicroradianMatchEveryLandmarkAndReportEveryFold) {
  const fs::path root = freshFolder("slivers");
  std::vector<std::string> names;
  std::vector<Specimen> specimens = sampleSpecimens(root, names);
  for (Specimen& s : specimens) {
    // 12 slivers and 12 needles spread over the surface, plus one of each in the triangle that
    // holds the first landmark (found before any split, then split first).
    const int landmarkTriangle = closestSurfacePoint(TriangleBvh(s.mesh), *s.landmarks[0].position).surface.triangle;
    insertCapSliver(s.mesh, landmarkTriangle, 1e-6);
    const int n = s.mesh.triangleCount();
    for (int k = 1; k <= 12; ++k) insertCapSliver(s.mesh, (k * n) / 13, 1e-6);
    for (int k = 1; k <= 12; ++k) insertNeedle(s.mesh, (k * n) / 13 + 7, 1e-6);
    insertNeedle(s.mesh, n, 1e-6);  // the second half of the landmark's split triangle
    ASSERT_LT(smallestAngle(s.mesh), 5e-6) << s.id;
    ASSERT_GT(smallestAngle(s.mesh), 1e-7) << s.id;
  }
  const Project project = projectOf(specimens, names, root / "project");
  const fs::path out = root / "out";
  const CorrespondenceRun run = runCorrespondencePipeline(project, out);
  // The conformal map untangles the slivers' images (core/conformal/fold_untangling.h), so no
  // specimen's map folds. The landmark flow may still flip one such triangle next to a landmark
  // (seen: 1 triangle in 1 of the 4 specimens, whatever the kernel width): that specimen must then
  // be reported as failed at the fold check with the count, and every other one must be correct.
  ASSERT_GE(run.specimens.size(), 2u);
  EXPECT_EQ(run.specimens.size() + run.failed.size(), specimens.size());
  for (const FailedSpecimen& f : run.failed) {
    EXPECT_EQ(f.stage, "folds") << f.id << ": " << f.message;
    EXPECT_NE(f.message.find("folds 1 triangles"), std::string::npos) << f.id << ": " << f.message;
    EXPECT_FALSE(fs::exists(out / "spheres" / (f.id + ".ply"))) << f.id;
  }
  expectFiniteNumbers(run.report, "report");
  for (const nlohmann::json& s : run.report["specimens"]) {
    const std::string id = s["id"];
    EXPECT_LE(s["lddmm"]["landmark_residual_rad"].get<double>(), kLandmarkTolerance) << id;
    EXPECT_EQ(s["conformal"]["folded_triangles"].get<int>(), 0) << id;
    EXPECT_EQ(s["folds"]["folded_triangles"].get<int>(), 0) << id;
    EXPECT_EQ(s["folds"]["non_positive_before"].get<int>(), 0) << id;
    EXPECT_GT(s["folds"]["min_area_ratio"].get<double>(), 0.0) << id;
    EXPECT_LT(s["conformal"]["mass_centre_norm"].get<double>(), kMassCentreTolerance) << id;
    EXPECT_EQ(s["resampling"]["fallback_points"].get<int>(), 0) << id;
    const TriangleMesh sphere = readPly(out / "spheres" / (id + ".ply"));
    for (const Triangle& f : sphere.triangles)
      EXPECT_GT(sphere.vertices[f[0]].dot(sphere.vertices[f[1]].cross(sphere.vertices[f[2]])), 0.0) << id;
  }
}

TEST(PipelineEdgeCases, CoordinatesScaledByAMillionAndAMillionthGiveTheSameRemeshUpToScale) {
  const fs::path root = freshFolder("scale");
  std::vector<std::string> names;
  std::vector<Specimen> sample = sampleSpecimens(root, names);
  std::vector<Specimen> specimens = {sample[0], sample[2], sample[1], sample[1], sample[1]};
  const double scales[3] = {1.0, 1e6, 1e-6};
  for (int k = 0; k < 3; ++k) {
    Specimen& s = specimens[2 + k];
    s.id = "scaled" + std::to_string(k);
    for (Vec3& v : s.mesh.vertices) v *= scales[k];
    for (NamedLandmark& l : s.landmarks)
      if (l.position) *l.position *= scales[k];
  }
  const Project project = projectOf(specimens, names, root / "project");
  const CorrespondenceRun run = runCorrespondencePipeline(project, root / "out");
  expectCorrect(run, specimens.size());
  const std::vector<Vec3>& reference = run.specimens[2].remesh.vertices;
  const double diagonal = boundingBox(run.specimens[2].remesh).diagonal();
  for (int k = 1; k < 3; ++k) {
    const std::vector<Vec3>& scaled = run.specimens[2 + k].remesh.vertices;
    ASSERT_EQ(scaled.size(), reference.size());
    double worst = 0.0;
    for (size_t v = 0; v < reference.size(); ++v)
      worst = std::max(worst, (scaled[v] / scales[k] - reference[v]).norm() / diagonal);
    RecordProperty("worst_relative_difference_scale_" + std::to_string(k), std::to_string(worst));
    std::printf("scale %g: worst relative remesh difference %.3g\n", scales[k], worst);
    EXPECT_LE(worst, 1e-9) << "scale " << scales[k];
  }
}

TEST(PipelineEdgeCases, ThreeLandmarksOnOneTriangle) {
  const fs::path root = freshFolder("same_triangle");
  std::vector<std::string> names;
  std::vector<Specimen> specimens = sampleSpecimens(root, names);
  names.push_back("near_first_b");
  names.push_back("near_first_c");
  for (Specimen& s : specimens) {
    const ClosestPointResult first = closestSurfacePoint(TriangleBvh(s.mesh), *s.landmarks[0].position);
    const Triangle& t = s.mesh.triangles[first.surface.triangle];
    // Two more points of the same triangle, away from the first landmark and from its edges.
    const Vec3 b0 = first.surface.barycentric;
    std::vector<Vec3> candidates = {{0.7, 0.15, 0.15}, {0.15, 0.7, 0.15}, {0.15, 0.15, 0.7}};
    std::sort(candidates.begin(), candidates.end(),
              [&](const Vec3& x, const Vec3& y) { return (x - b0).norm() > (y - b0).norm(); });
    for (int k = 0; k < 2; ++k) {
      const Vec3& b = candidates[k];
      s.landmarks.push_back({names[names.size() - 2 + k],
                             b[0] * s.mesh.vertices[t[0]] + b[1] * s.mesh.vertices[t[1]] + b[2] * s.mesh.vertices[t[2]]});
    }
  }
  // The default kernel (2 x the median nearest-neighbour distance of the consensus, here about
  // 1.3) is far wider than the cluster: no specimen can be matched, and the error says why and
  // which kernel width would do.
  // (At most 256 RK4 steps instead of 4,096 keeps the failing attempt quick; with 4,096 the outcome
  // and the message are the same, only 30x slower.)
  Project project = projectOf(specimens, names, root / "project");
  // The former fixed rule, whose too-wide kernel and its advice are what is tested (the selection
  // from the data would try narrower widths itself).
  project.settings.kernelSelection = ProjectSettings::KernelSelection::NearestNeighbourRule;
  double suggested = std::numeric_limits<double>::infinity();
  try {
    CorrespondencePipelineOptions quick;
    quick.lddmm.maxSteps = 256;
    runCorrespondencePipeline(project, root / "default", quick);
    FAIL() << "the default kernel was expected to be too wide for three landmarks on one triangle";
  } catch (const NumericalError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("0 of 4 specimens could be mapped"), std::string::npos) << message;
    const std::string advice = "A kernel_width of about ";
    size_t count = 0;
    for (size_t at = message.find(advice); at != std::string::npos; at = message.find(advice, at + 1), ++count)
      suggested = std::min(suggested, std::stod(message.substr(at + advice.size())));
    EXPECT_EQ(count, specimens.size()) << message;
    EXPECT_NE(message.find("'near_first_b'"), std::string::npos) << message;
  }
  EXPECT_FALSE(fs::exists(root / "default"));
  // With the suggested width every landmark is matched exactly, without folds.
  ASSERT_TRUE(std::isfinite(suggested));
  RecordProperty("suggested_kernel_width", std::to_string(suggested));
  project.settings.kernelWidth = suggested;
  const CorrespondenceRun run = runCorrespondencePipeline(project, root / "out");
  expectCorrect(run, specimens.size());
}

// A specimen whose landmark images on the sphere lie within 1e-7 of one great circle: landmarks
// placed through its own conformal map f (deterministic: the pipeline computes the same bits).
// For points q_j near the equator of the image sphere, the triangle of f(M) whose cone holds q_j
// gives barycentric weights b (the inverse of the pipeline's rule f(l) = normalize(sum b_k f(v_k)),
// docs/correspondence.md section 1), and the landmark is sum b_k v_k on the surface.
TEST(PipelineEdgeCases, ASpecimenWithItsLandmarksOnOneGreatCircle) {
  const fs::path root = freshFolder("great_circle");
  std::vector<std::string> names;
  std::vector<Specimen> specimens = sampleSpecimens(root, names);
  Specimen odd = specimens[1];
  odd.id = "collinear";
  const SphericalMapResult map = computeSphericalConformalMap(odd.mesh);
  const std::vector<Vec3>& f = map.sphere.vertices;
  std::vector<Vec3> wanted;
  for (size_t j = 0; j < names.size(); ++j) {
    const double angle = 2.0 * M_PI * (j + 0.3) / names.size();
    wanted.push_back(Vec3(std::cos(angle), std::sin(angle), j % 2 ? 1e-7 : -1e-7).normalized());
    bool placed = false;
    for (const Triangle& t : odd.mesh.triangles) {
      const Vec3 lambda(f[t[1]].cross(f[t[2]]).dot(wanted[j]), f[t[2]].cross(f[t[0]]).dot(wanted[j]),
                        f[t[0]].cross(f[t[1]]).dot(wanted[j]));
      if (lambda.minCoeff() < 0.0 || !(lambda.sum() > 0.0)) continue;
      const Vec3 b = lambda / lambda.sum();
      odd.landmarks[j].position = b[0] * odd.mesh.vertices[t[0]] + b[1] * odd.mesh.vertices[t[1]] +
                                  b[2] * odd.mesh.vertices[t[2]];
      placed = true;
      break;
    }
    ASSERT_TRUE(placed) << names[j];
  }
  // The images as the pipeline computes them: after projecting the landmarks onto the surface.
  const TriangleBvh tree(odd.mesh);
  double offCircle = 0.0, offWanted = 0.0;
  for (size_t j = 0; j < names.size(); ++j) {
    const ClosestPointResult c = closestSurfacePoint(tree, *odd.landmarks[j].position);
    const Triangle& t = odd.mesh.triangles[c.surface.triangle];
    Vec3 image = Vec3::Zero();
    for (int k = 0; k < 3; ++k) image += c.surface.barycentric[k] * f[t[k]];
    image.normalize();
    offCircle = std::max(offCircle, std::abs(image.z()));
    offWanted = std::max(offWanted, (image - wanted[j]).norm());
  }
  RecordProperty("images_off_great_circle", std::to_string(offCircle));
  ASSERT_LE(offCircle, 1e-6);
  ASSERT_LE(offWanted, 1e-9);
  specimens.push_back(odd);
  const Project project = projectOf(specimens, names, root / "project");
  const CorrespondenceRun run = runCorrespondencePipeline(project, root / "out");
  expectCorrect(run, specimens.size());
}

// The same case on the sphere itself, exactly as specified: three specimens whose landmark images
// are all within 1e-6 of the equator (one of them exactly on it), in different orders of angle
// noise. The spherical Procrustes must still find proper rotations (the Kabsch matrix has rank 2)
// and the LDDMM must land every landmark on the consensus, with a fold-free flow of an icosphere.
TEST(SphereEdgeCases, LandmarkImagesOnOneGreatCircleWithin1e6) {
  const int n = 7;
  SphericalLandmarkSets sets(3);
  for (int i = 0; i < 3; ++i) {
    const Eigen::Matrix3d pose = Eigen::AngleAxisd(0.4 * i, Vec3(1, 2, 3).normalized()).toRotationMatrix();
    for (int j = 0; j < n; ++j) {
      const double angle = 2.0 * M_PI * j / n + 0.05 * std::sin(3.0 * i + j);
      const double off = i == 0 ? 0.0 : 1e-6 * std::cos(5.0 * i + 2.0 * j);
      sets[i].push_back((pose * Vec3(std::cos(angle), std::sin(angle), off)).normalized());
    }
  }
  const SphericalProcrustesResult gpa = alignSphericalLandmarks(sets);
  const TriangleMesh sphere = makeIcosphere(4);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(gpa.rotations[i].determinant(), 1.0, 1e-12);
    EXPECT_LE((gpa.rotations[i] * gpa.rotations[i].transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-12);
    std::vector<Vec3> sources;
    for (int j = 0; j < n; ++j) sources.push_back((gpa.rotations[i] * *sets[i][j]).normalized());
    SphereLddmmOptions options;
    options.context = "specimen " + std::to_string(i);
    const SphereLddmmResult lddmm = shootSphereLandmarks(sources, gpa.consensus, options);
    EXPECT_LE(lddmm.landmarkResidual, kLandmarkTolerance) << i;
    EXPECT_TRUE(std::isfinite(lddmm.energy));
    std::vector<Vec3> moved = sphere.vertices;
    flowOnSphere(lddmm.flow, moved);
    const SphereFoldReport folds = measureSphereFolds(sphere.triangles, sphere.vertices, moved);
    EXPECT_EQ(folds.foldedTriangles, 0) << i;
    EXPECT_GT(folds.minAreaRatio, 0.0) << i;
  }
  // The consensus itself is on one great circle within 1e-6: its points' distance from the plane
  // through the first two is that small.
  const Vec3 normal = gpa.consensus[0].cross(gpa.consensus[1]).normalized();
  for (const Vec3& c : gpa.consensus) EXPECT_LE(std::abs(c.dot(normal)), 2e-6);
}

}  // namespace
}  // namespace ms
