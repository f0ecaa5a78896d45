#include "core/pipeline/specimen_stages.h"

#include <algorithm>
#include <chrono>
#include <map>
#include <mutex>

#include "core/common/content_hash.h"
#include "core/common/errors.h"
#include "core/correspondence/sphere_geometry.h"
#include "core/correspondence/sphere_resampling.h"
#include "core/correspondence/spherical_procrustes.h"
#include "core/landmarks/landmark_projection.h"
#include "core/project/specimen_landmarks.h"
#include "core/topology/topology_check.h"

namespace ms::pipeline {
namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// The landmarks' own problems: fewer than two present, or two that coincide relative to the mesh
// size (no diffeomorphism can separate them).
std::vector<std::string> landmarkProblems(const SpecimenResults& specimen, const LandmarkTemplate& landmarkTemplate) {
  std::vector<Vec3> present;
  std::vector<std::string> presentNames;
  for (size_t j = 0; j < specimen.input.landmarkPositions.size(); ++j)
    if (specimen.input.landmarkPositions[j]) {
      present.push_back(*specimen.input.landmarkPositions[j]);
      presentNames.push_back(landmarkTemplate.names[j]);
    }
  if (present.size() < 2)
    return {"only " + std::to_string(present.size()) +
            " of its landmarks are present; at least two are needed to align it."};
  const double scale = std::max(boundingBox(specimen.input.surface).diagonal(), 1e-300);
  for (Vec3& p : present) p /= scale;
  try {
    requireDistinctLandmarks(present, presentNames, "specimen '" + specimen.entry.id + "'");
  } catch (const Error& e) {
    return {std::string("its landmarks cannot be used: ") + e.what()};
  }
  return {};
}

void setProblems(SpecimenInput& input, const std::vector<std::string>& landmarks) {
  input.problems = input.meshProblems;
  input.problems.insert(input.problems.end(), landmarks.begin(), landmarks.end());
}

}  // namespace

void loadAndCheckSpecimen(SpecimenResults& specimen, const LandmarkTemplate& landmarkTemplate,
                          const MeshLoader& loader, const Progress& progress) {
  const SpecimenEntry& entry = specimen.entry;
  SpecimenInput& input = specimen.input;
  input = SpecimenInput{};
  specimen.seconds.clear();
  auto start = Clock::now();
  progress.step(0.0, "loading " + entry.id);
  try {
    input.surface = loader ? loader(entry.mesh) : readMesh(entry.mesh);
  } catch (const Error& e) {
    input.meshProblems.push_back(std::string("its mesh cannot be read: ") + e.what());
    setProblems(input, {});
    return;
  }
  input.vertexCount = input.surface.vertexCount();
  specimen.meshHash = meshContentHash(input.surface);
  specimen.seconds.emplace_back("load", since(start));

  start = Clock::now();
  progress.step(0.3, "checking " + entry.id);
  const TopologyReport topology = checkTopology(input.surface);
  specimen.seconds.emplace_back("check", since(start));
  if (!topology.validGenus0) {
    for (const std::string& p : topology.problems) input.meshProblems.push_back("mesh " + entry.mesh.string() + ": " + p);
    if (topology.problems.empty())
      input.meshProblems.push_back("mesh " + entry.mesh.string() + " is not a closed genus-0 surface.");
  }

  start = Clock::now();
  progress.step(0.7, "landmarks of " + entry.id);
  try {
    const LandmarkList list = loadSpecimenLandmarkList(entry, landmarkTemplate);
    const LandmarkProjectionResult projected =
        projectLandmarks(input.surface, list, landmarkTemplate, {}, "specimen '" + entry.id + "'");
    input.warnings = projected.warnings;
    input.landmarkProjectionMaxDistance = projected.maxDistance;
    for (const auto& placed : projected.landmarks.entries) {
      input.landmarkPoints.push_back(placed ? std::optional<SurfacePoint>(placed->surface) : std::nullopt);
      input.landmarkPositions.push_back(placed ? std::optional<Vec3>(placed->position) : std::nullopt);
    }
    setProblems(input, landmarkProblems(specimen, landmarkTemplate));
  } catch (const Error& e) {
    setProblems(input, {std::string("its landmarks cannot be used: ") + e.what()});
  }
  specimen.seconds.emplace_back("landmarks", since(start));
  progress.step(1.0, "checked " + entry.id);
}

void placeLandmarks(SpecimenResults& specimen, const std::vector<std::optional<SurfacePoint>>& points,
                    const LandmarkTemplate& landmarkTemplate) {
  SpecimenInput& input = specimen.input;
  if (static_cast<int>(points.size()) != landmarkTemplate.size())
    throw InvalidInputError("Specimen '" + specimen.entry.id + "': " + std::to_string(points.size()) +
                            " landmarks given, the template has " + std::to_string(landmarkTemplate.size()) + ".");
  std::vector<std::optional<Vec3>> positions;
  for (size_t j = 0; j < points.size(); ++j) {
    if (points[j] && !isValidSurfacePoint(input.surface, *points[j]))
      throw InvalidInputError("Specimen '" + specimen.entry.id + "': landmark '" + landmarkTemplate.names[j] +
                              "' is not a point of its surface (triangle " + std::to_string(points[j]->triangle) +
                              ", barycentric weights outside [0, 1] or not summing to 1).");
    positions.push_back(points[j] ? std::optional<Vec3>(evaluateSurfacePoint(input.surface, *points[j])) : std::nullopt);
  }
  input.landmarkPoints = points;
  input.landmarkPositions = std::move(positions);
  input.warnings.clear();  // the file's projection warnings no longer apply
  input.landmarkProjectionMaxDistance = 0.0;
  setProblems(input, landmarkProblems(specimen, landmarkTemplate));
}

void isolateSpecimenFailure(SpecimenResults& specimen, const std::function<void(std::string& stage)>& job) {
  std::string stage;
  try {
    job(stage);
  } catch (const CancelledError&) {
    throw;
  } catch (const FileError&) {
    throw;
  } catch (const InvalidInputError& e) {
    specimen.failure = FailedSpecimen{specimen.entry.id, stage, e.what(), false};
  } catch (const NumericalError& e) {
    specimen.failure = FailedSpecimen{specimen.entry.id, stage, e.what(), true};
  }
}

struct SharedConnectivityMappers::Pool {
  std::mutex mutex;
  std::map<std::string, int> uses;  // connectivity hash -> surfaces about to be mapped
  std::map<std::string, std::vector<std::unique_ptr<SphericalConformalMapper>>> idle;
};

namespace {

std::string connectivityHash(const TriangleMesh& surface) {
  ContentHasher hasher;
  hasher.addValue(surface.vertexCount());
  hasher.addVector(surface.triangles);
  return hasher.hex();
}

}  // namespace

SharedConnectivityMappers::SharedConnectivityMappers(const std::vector<const TriangleMesh*>& surfaces,
                                                     SphericalConformalMapOptions options)
    : options_(options), pool_(std::make_unique<Pool>()) {
  for (const TriangleMesh* surface : surfaces) ++pool_->uses[connectivityHash(*surface)];
}

SharedConnectivityMappers::~SharedConnectivityMappers() = default;

SphericalMapResult SharedConnectivityMappers::map(const TriangleMesh& surface, const Progress& progress) {
  const std::string key = connectivityHash(surface);
  std::unique_ptr<SphericalConformalMapper> mapper;
  {
    std::lock_guard<std::mutex> lock(pool_->mutex);
    const auto uses = pool_->uses.find(key);
    if (uses == pool_->uses.end() || uses->second < 2) return computeSphericalConformalMap(surface, options_, progress);
    auto& idle = pool_->idle[key];
    if (!idle.empty()) {
      mapper = std::move(idle.back());
      idle.pop_back();
    }
  }
  if (!mapper) {
    mapper = std::make_unique<SphericalConformalMapper>(surface, options_);
    std::lock_guard<std::mutex> lock(pool_->mutex);
    ++made_;
  }
  SphericalMapResult result = mapper->map(surface, progress);
  std::lock_guard<std::mutex> lock(pool_->mutex);
  pool_->idle[key].push_back(std::move(mapper));
  return result;
}

SpecimenConformalMap mapSpecimenToSphere(const SpecimenResults& specimen, const SphericalConformalMapOptions& options,
                                         ConformalMapCache* cache, SharedConnectivityMappers* mappers,
                                         const Progress& progress) {
  const TriangleMesh& surface = specimen.input.surface;
  const std::string key = cache != nullptr ? ConformalMapCache::key(specimen.meshHash, options) : std::string();
  SpecimenConformalMap result;
  if (cache != nullptr) {
    if (std::optional<CachedConformalMap> cached = cache->load(key, surface.vertexCount())) {
      result.sphere = std::move(cached->sphere);
      result.quality = cached->quality;
      result.notes = std::move(cached->notes);
      result.fromCache = true;
      progress.step(1.0, "mapped " + specimen.entry.id + " (cached)");
      return result;
    }
  }
  SphericalMapResult map;
  try {
    map = mappers != nullptr ? mappers->map(surface, progress.sub(0.0, 0.95))
                             : computeSphericalConformalMap(surface, options, progress.sub(0.0, 0.95));
  } catch (const NumericalError& e) {
    throw NumericalError("Specimen '" + specimen.entry.id + "': " + e.what());
  } catch (const InvalidInputError& e) {
    throw InvalidInputError("Specimen '" + specimen.entry.id + "': " + e.what());
  }
  // A folded map would fold the remesh: this specimen fails (the others go on), as in `map`.
  if (map.quality.foldedTriangles > 0)
    throw NumericalError("Specimen '" + specimen.entry.id + "': its spherical conformal map folds " +
                         std::to_string(map.quality.foldedTriangles) +
                         " triangles; remesh it more evenly (morphosphere-cli prepare --edge-length) and run again.");
  result.sphere = std::move(map.sphere.vertices);
  result.quality = map.quality;
  result.notes = std::move(map.notes);
  if (cache != nullptr) cache->store(key, {result.sphere, result.quality, result.notes});
  progress.step(1.0, "mapped " + specimen.entry.id);
  return result;
}

std::vector<std::optional<Vec3>> landmarkImagesOnSphere(const SpecimenResults& specimen,
                                                        const std::vector<std::string>& landmarkNames) {
  // f_i(l_ij): the landmark's barycentric weights applied to the sphere images of its triangle's
  // corners, pushed radially onto S^2 (the inverse of the point location used for resampling).
  const std::string& id = specimen.entry.id;
  const std::vector<Vec3>& sphere = specimen.map->sphere;
  std::vector<std::optional<Vec3>> result;
  std::vector<Vec3> images;
  std::vector<std::string> imageNames;
  for (size_t j = 0; j < specimen.input.landmarkPoints.size(); ++j) {
    const auto& point = specimen.input.landmarkPoints[j];
    if (!point) {
      result.push_back(std::nullopt);
      continue;
    }
    const Vec3 sum = evaluateSurfacePoint(specimen.input.surface, sphere, *point);
    if (!sum.allFinite() || !(sum.norm() > 1e-300))
      throw NumericalError("Specimen '" + id + "': the conformal map sends landmark '" + landmarkNames[j] +
                           "' to no point of the sphere (the images of its triangle's corners cancel or are not finite).");
    result.push_back(sum.normalized());
    images.push_back(*result.back());
    imageNames.push_back(landmarkNames[j]);
  }
  // Two landmarks that the map sends to one point of the sphere cannot be separated by d_i (and
  // would leave the specimen's rotation undetermined): this specimen fails, the others go on.
  requireDistinctLandmarks(images, imageNames, "specimen '" + id + "' (their images under the conformal map)");
  // The spherical Procrustes needs two images that are neither equal nor antipodal; checked here,
  // with its own rule, so that only this specimen fails.
  if (!hasTwoIndependentLandmarks(result))
    throw InvalidInputError("Specimen '" + id +
                            "': the conformal map sends all its landmarks to one point or its antipode "
                            "(|l_0 x l_k| <= 1e-6), so its rotation cannot be fitted.");
  return result;
}

SpecimenFlow flowInputs(const SpecimenResults& specimen, const Eigen::Matrix3d& rotation,
                        const std::vector<Vec3>& consensus, double kernelWidth) {
  // Present landmarks only: a missing landmark is neither a source nor a target of d_i.
  SpecimenFlow flow;
  flow.rotation = rotation;
  flow.kernelWidth = kernelWidth;
  for (size_t j = 0; j < consensus.size(); ++j) {
    if (!specimen.sphereLandmarks[j]) continue;
    flow.sources.push_back((rotation * *specimen.sphereLandmarks[j]).normalized());
    flow.targets.push_back(consensus[j]);
  }
  return flow;
}

void flowSpecimen(const SpecimenResults& specimen, SpecimenFlow& flow, const std::vector<std::string>& landmarkNames,
                  const SphereLddmmOptions& lddmmOptions, StageSeconds& seconds, std::string& stage,
                  const Progress& progress) {
  const std::string& id = specimen.entry.id;
  const TriangleMesh& surface = specimen.input.surface;
  auto start = Clock::now();
  stage = "lddmm";
  SphereLddmmOptions options = lddmmOptions;
  options.kernelWidth = flow.kernelWidth;
  options.landmarkNames.clear();
  for (size_t j = 0; j < landmarkNames.size(); ++j)
    if (specimen.sphereLandmarks[j]) options.landmarkNames.push_back(landmarkNames[j]);
  options.context = "specimen '" + id + "'";
  flow.lddmm = shootSphereLandmarks(flow.sources, flow.targets, options, progress.sub(0.0, 0.15));
  seconds.emplace_back("lddmm_shooting", since(start));

  start = Clock::now();
  const std::vector<Vec3>& sphere = specimen.map->sphere;
  std::vector<Vec3> rotated(sphere.size());
  for (size_t v = 0; v < rotated.size(); ++v) rotated[v] = (flow.rotation * sphere[v]).normalized();
  flow.mapped = rotated;
  flowOnSphere(flow.lddmm.flow, flow.mapped, progress.sub(0.15, 0.9));
  flow.lddmm.flow = {};  // the recorded field is no longer needed
  for (size_t v = 0; v < flow.mapped.size(); ++v)
    if (!flow.mapped[v].allFinite())
      throw NumericalError("The landmark-matching map of specimen '" + id + "' sends vertex " + std::to_string(v) +
                           " to a point that is not finite.");
  stage = "folds";
  flow.folds = measureSphereFolds(surface.triangles, rotated, flow.mapped);
  seconds.emplace_back("lddmm_flow", since(start));
  if (flow.folds.foldedTriangles > 0)
    throw NumericalError("The landmark-matching map of specimen '" + id + "' folds " +
                         std::to_string(flow.folds.foldedTriangles) + " triangles (smallest signed area ratio " +
                         std::to_string(flow.folds.minAreaRatio) + "); try a larger kernel_width.");
  flow.meshLandmarkResidual = 0.0;
  for (size_t j = 0, k = 0; j < specimen.input.landmarkPoints.size(); ++j) {
    const auto& point = specimen.input.landmarkPoints[j];
    if (!point) continue;
    const Vec3 image = evaluateSurfacePoint(surface, flow.mapped, *point).normalized();
    flow.meshLandmarkResidual = std::max(flow.meshLandmarkResidual, sphere::geodesicDistance(image, flow.targets[k++]));
  }
  progress.step(1.0, "flowed " + id);
}

SpecimenRemesh remeshSpecimen(const SpecimenResults& specimen, const TriangleMesh& samplingSphere,
                              const Progress& progress) {
  SphereResamplingResult resampled =
      resampleOnSphere(specimen.input.surface, specimen.flow->mapped, samplingSphere, {}, progress);
  SpecimenRemesh result;
  result.fallbackPoints = resampled.fallbackPoints;
  result.maxFallbackDistance = resampled.maxFallbackDistance;
  result.skippedSphereTriangles = resampled.skippedTriangles;
  result.remesh = std::move(resampled.remesh);
  return result;
}

std::size_t estimatedSpecimenBytes(int vertexCount) {
  // 2.2 x the measured peak of `map` on a 1M-vertex mesh (1.36 GB; docs/analysis-object.md), for
  // the flow and the remesh beside it: two 1M-vertex specimens fit in the default 8 GB budget.
  constexpr std::size_t kBytesPerVertex = 3000;
  return static_cast<std::size_t>(std::max(vertexCount, 0)) * kBytesPerVertex;
}

}  // namespace ms::pipeline
