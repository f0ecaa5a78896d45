#include "core/pipeline/specimen_stages.h"

#include <chrono>

#include "core/common/errors.h"
#include "core/correspondence/sphere_geometry.h"
#include "core/correspondence/spherical_procrustes.h"
#include "core/correspondence/sphere_resampling.h"
#include "core/project/specimen_landmarks.h"
#include "core/topology/topology_check.h"

namespace ms::pipeline {
namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

}  // namespace

void loadAndCheckSpecimen(SpecimenWork& work, const LandmarkTemplate& landmarkTemplate, const MeshLoader& loader,
                          const Progress& progress) {
  const SpecimenEntry& entry = *work.entry;
  auto start = Clock::now();
  progress.step(0.0, "loading " + entry.id);
  try {
    work.surface = loader ? loader(entry.mesh) : readMesh(entry.mesh);
  } catch (const Error& e) {
    work.problems.push_back(std::string("its mesh cannot be read: ") + e.what());
    return;
  }
  work.seconds.emplace_back("load", since(start));

  start = Clock::now();
  progress.step(0.3, "checking " + entry.id);
  const TopologyReport topology = checkTopology(work.surface);
  work.seconds.emplace_back("check", since(start));
  if (!topology.validGenus0) {
    for (const std::string& p : topology.problems) work.problems.push_back("mesh " + entry.mesh.string() + ": " + p);
    if (topology.problems.empty()) work.problems.push_back("mesh " + entry.mesh.string() + " is not a closed genus-0 surface.");
  }

  start = Clock::now();
  progress.step(0.7, "landmarks of " + entry.id);
  try {
    const LandmarkList list = loadSpecimenLandmarkList(entry, landmarkTemplate);
    const LandmarkProjectionResult projected =
        projectLandmarks(work.surface, list, landmarkTemplate, {}, "specimen '" + entry.id + "'");
    work.warnings = projected.warnings;
    work.landmarkProjectionMaxDistance = projected.maxDistance;
    std::vector<Vec3> present;
    std::vector<std::string> presentNames;
    for (int j = 0; j < projected.landmarks.size(); ++j) {
      const auto& placed = projected.landmarks.entries[j];
      work.landmarkPoints.push_back(placed ? std::optional<SurfacePoint>(placed->surface) : std::nullopt);
      work.landmarkPositions.push_back(placed ? std::optional<Vec3>(placed->position) : std::nullopt);
      if (placed) {
        present.push_back(placed->position);
        presentNames.push_back(landmarkTemplate.names[j]);
      }
    }
    if (present.size() < 2)
      work.problems.push_back("only " + std::to_string(present.size()) +
                              " of its landmarks are present; at least two are needed to align it.");
    // Coinciding landmarks (relative to the mesh size) cannot be separated by any diffeomorphism.
    const double scale = std::max(boundingBox(work.surface).diagonal(), 1e-300);
    for (Vec3& p : present) p /= scale;
    requireDistinctLandmarks(present, presentNames, "specimen '" + entry.id + "'");
  } catch (const Error& e) {
    work.problems.push_back(std::string("its landmarks cannot be used: ") + e.what());
  }
  work.seconds.emplace_back("landmarks", since(start));
  progress.step(1.0, "checked " + entry.id);
}

void isolateSpecimenFailure(SpecimenWork& work, const std::function<void()>& job) {
  try {
    job();
  } catch (const CancelledError&) {
    throw;
  } catch (const FileError&) {
    throw;
  } catch (const InvalidInputError& e) {
    work.failure = FailedSpecimen{work.entry->id, work.stage, e.what(), false};
  } catch (const NumericalError& e) {
    work.failure = FailedSpecimen{work.entry->id, work.stage, e.what(), true};
  }
}

void mapSpecimenToSphere(SpecimenWork& work, const std::vector<std::string>& landmarkNames,
                         const SphericalConformalMapOptions& options, const Progress& progress) {
  const auto start = Clock::now();
  work.stage = "conformal_map";
  SphericalMapResult map;
  try {
    map = computeSphericalConformalMap(work.surface, options, progress.sub(0.0, 0.95));
  } catch (const NumericalError& e) {
    throw NumericalError("Specimen '" + work.entry->id + "': " + e.what());
  } catch (const InvalidInputError& e) {
    throw InvalidInputError("Specimen '" + work.entry->id + "': " + e.what());
  }
  work.sphere = std::move(map.sphere.vertices);
  work.conformalQuality = map.quality;
  work.conformalNotes = map.notes;
  // f_i(l_ij): the landmark's barycentric weights applied to the sphere images of its triangle's
  // corners, pushed radially onto S^2 (the inverse of the point location used for resampling).
  work.stage = "landmark_images";
  std::vector<Vec3> images;
  std::vector<std::string> imageNames;
  for (size_t j = 0; j < work.landmarkPoints.size(); ++j) {
    const auto& point = work.landmarkPoints[j];
    if (!point) {
      work.sphereLandmarks.push_back(std::nullopt);
      continue;
    }
    const Vec3 sum = evaluateSurfacePoint(work.surface, work.sphere, *point);
    if (!sum.allFinite() || !(sum.norm() > 1e-300))
      throw NumericalError("Specimen '" + work.entry->id + "': the conformal map sends landmark '" +
                           landmarkNames[j] + "' to no point of the sphere (the images of its triangle's corners " +
                           "cancel or are not finite).");
    work.sphereLandmarks.push_back(sum.normalized());
    images.push_back(*work.sphereLandmarks.back());
    imageNames.push_back(landmarkNames[j]);
  }
  // Two landmarks that the map sends to one point of the sphere cannot be separated by d_i (and
  // would leave the specimen's rotation undetermined): this specimen fails, the others go on.
  requireDistinctLandmarks(images, imageNames,
                           "specimen '" + work.entry->id + "' (their images under the conformal map)");
  // The spherical Procrustes needs two images that are neither equal nor antipodal; checked here,
  // with its own rule, so that only this specimen fails.
  if (!hasTwoIndependentLandmarks(work.sphereLandmarks))
    throw InvalidInputError("Specimen '" + work.entry->id +
                            "': the conformal map sends all its landmarks to one point or its antipode "
                            "(|l_0 x l_k| <= 1e-6), so its rotation cannot be fitted.");
  work.seconds.emplace_back("conformal_map", since(start));
  progress.step(1.0, "mapped " + work.entry->id);
}

void correspondSpecimen(SpecimenWork& work, const Eigen::Matrix3d& rotation, const std::vector<Vec3>& consensus,
                        const std::vector<std::string>& landmarkNames, const SphereLddmmOptions& lddmmOptions,
                        const TriangleMesh& samplingSphere, const std::filesystem::path& stagingDir,
                        const Progress& progress) {
  const std::string& id = work.entry->id;
  auto start = Clock::now();
  work.stage = "lddmm";
  // Present landmarks only: a missing landmark is neither a source nor a target of d_i.
  std::vector<Vec3> sources, targets;
  std::vector<std::string> names;
  for (size_t j = 0; j < consensus.size(); ++j) {
    if (!work.sphereLandmarks[j]) continue;
    sources.push_back((rotation * *work.sphereLandmarks[j]).normalized());
    targets.push_back(consensus[j]);
    names.push_back(landmarkNames[j]);
  }
  SphereLddmmOptions options = lddmmOptions;
  options.landmarkNames = names;
  options.context = "specimen '" + id + "'";
  work.lddmm = shootSphereLandmarks(sources, targets, options, progress.sub(0.0, 0.1));
  work.seconds.emplace_back("lddmm_shooting", since(start));

  start = Clock::now();
  std::vector<Vec3> rotated(work.sphere.size());
  for (size_t v = 0; v < rotated.size(); ++v) rotated[v] = (rotation * work.sphere[v]).normalized();
  std::vector<Vec3> mapped = rotated;
  flowOnSphere(work.lddmm.flow, mapped, progress.sub(0.1, 0.6));
  work.lddmm.flow = {};  // the recorded field is no longer needed
  for (size_t v = 0; v < mapped.size(); ++v)
    if (!mapped[v].allFinite())
      throw NumericalError("The landmark-matching map of specimen '" + id + "' sends vertex " + std::to_string(v) +
                           " to a point that is not finite.");
  work.stage = "folds";
  work.folds = measureSphereFolds(work.surface.triangles, rotated, mapped);
  work.seconds.emplace_back("lddmm_flow", since(start));
  if (work.folds.foldedTriangles > 0)
    throw NumericalError("The landmark-matching map of specimen '" + id + "' folds " +
                         std::to_string(work.folds.foldedTriangles) +
                         " triangles (smallest signed area ratio " + std::to_string(work.folds.minAreaRatio) +
                         "); try a larger kernel_width.");
  for (size_t j = 0, k = 0; j < consensus.size(); ++j) {
    if (!work.landmarkPoints[j]) continue;
    const Vec3 image = evaluateSurfacePoint(work.surface, mapped, *work.landmarkPoints[j]).normalized();
    work.meshLandmarkResidual = std::max(work.meshLandmarkResidual, sphere::geodesicDistance(image, targets[k++]));
  }

  start = Clock::now();
  progress.step(0.6, "writing the sphere of " + id);
  TriangleMesh sphereMesh;
  sphereMesh.triangles = work.surface.triangles;
  sphereMesh.vertices = mapped;
  writePly(stagingDir / "spheres" / (id + ".ply"), sphereMesh);
  work.seconds.emplace_back("write_sphere", since(start));

  start = Clock::now();
  work.stage = "resampling";
  SphereResamplingResult resampled = resampleOnSphere(work.surface, mapped, samplingSphere, {}, progress.sub(0.65, 0.9));
  work.resamplingFallbacks = resampled.fallbackPoints;
  work.resamplingMaxFallbackDistance = resampled.maxFallbackDistance;
  work.resamplingSkippedTriangles = resampled.skippedTriangles;
  work.remesh = std::move(resampled.remesh);
  work.seconds.emplace_back("resampling", since(start));

  start = Clock::now();
  progress.step(0.9, "writing the remesh of " + id);
  writePly(stagingDir / "remesh" / (id + ".ply"), work.remesh);
  work.seconds.emplace_back("write_remesh", since(start));
  // The surface and its sphere are no longer needed: keep the memory bounded on large samples.
  work.surface = {};
  work.sphere = {};
  progress.step(1.0, "done " + id);
}

}  // namespace ms::pipeline
