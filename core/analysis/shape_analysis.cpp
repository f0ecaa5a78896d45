#include "core/analysis/shape_analysis.h"

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>

#include "core/analysis/group_means.h"
#include "core/analysis/morph.h"
#include "core/analysis/shared_connectivity.h"
#include "core/analysis/unit_volume.h"
#include <Eigen/Geometry>

#include "core/common/errors.h"
#include "core/common/parallel_for.h"
#include "core/io/mesh_io.h"
#include "core/mesh/triangle_bvh.h"

namespace ms {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::string specimenLabel(const ShapeAnalysisInput& input, std::size_t i) {
  return "specimen " + std::to_string(i + 1) + " ('" + input.ids[i] + "')";
}

void validateRemeshesInMemory(const ShapeAnalysisInput& input) {
  const std::size_t n = input.remeshes.size();
  if (input.ids.size() != n || input.groups.size() != n) {
    throw InvalidInputError("Shape analysis: " + std::to_string(n) + " remeshes but " + std::to_string(input.ids.size()) +
                            " ids and " + std::to_string(input.groups.size()) + " groups.");
  }
  const TriangleMesh& first = input.remeshes.front();
  for (std::size_t i = 0; i < n; ++i) {
    const TriangleMesh& mesh = input.remeshes[i];
    if (mesh.vertexCount() != first.vertexCount()) {
      throw InvalidInputError("Shape analysis: " + specimenLabel(input, i) + " has " + std::to_string(mesh.vertexCount()) +
                              " vertices, " + specimenLabel(input, 0) + " has " + std::to_string(first.vertexCount()) +
                              "; all remeshes must share one connectivity.");
    }
    if (i > 0 && !mesh.triangles.empty() && mesh.triangles != first.triangles) {
      throw InvalidInputError("Shape analysis: the triangles of " + specimenLabel(input, i) + " differ from those of " +
                              specimenLabel(input, 0) + "; all remeshes must share one connectivity.");
    }
  }
}

void validateStreamedRemeshes(const ShapeAnalysisInput& input) {
  if (!input.remeshes.empty())
    throw InvalidInputError("Shape analysis: the input has both remeshes in memory and streamed remeshes; give one.");
  if (input.groups.size() != input.ids.size()) {
    throw InvalidInputError("Shape analysis: " + std::to_string(input.ids.size()) + " ids but " +
                            std::to_string(input.groups.size()) + " groups.");
  }
  if (!input.streamed->positions) throw InvalidInputError("Shape analysis: the streamed remeshes have no reader.");
}

void validate(const ShapeAnalysisInput& input) {
  if (input.specimenCount() == 0 && input.remeshes.empty())
    throw InvalidInputError("Shape analysis needs at least one specimen.");
  if (input.streamed) {
    validateStreamedRemeshes(input);
  } else {
    validateRemeshesInMemory(input);
  }
  const std::size_t n = input.specimenCount();
  requireClosedOrientedConnectivity(input.sharedTriangles(), input.sharedVertexCount(), "The shared remesh connectivity");
  if (!input.landmarks.empty()) {
    if (input.landmarks.size() != n) {
      throw InvalidInputError("Shape analysis: landmarks are given for " + std::to_string(input.landmarks.size()) +
                              " specimens but there are " + std::to_string(n) + ".");
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (input.landmarks[i].size() != input.landmarkNames.size()) {
        throw InvalidInputError("Shape analysis: " + specimenLabel(input, i) + " has " +
                                std::to_string(input.landmarks[i].size()) + " landmark entries, the template names " +
                                std::to_string(input.landmarkNames.size()) + ".");
      }
    }
  }
}

std::vector<Vec3> readStreamedPositions(const ShapeAnalysisInput& input, std::size_t i) {
  std::vector<Vec3> positions = input.streamed->positions(i);
  if (static_cast<int>(positions.size()) != input.streamed->vertexCount) {
    throw InvalidInputError("Shape analysis: " + specimenLabel(input, i) + " has " + std::to_string(positions.size()) +
                            " vertices, the shared connectivity " + std::to_string(input.streamed->vertexCount) +
                            "; all remeshes must share one connectivity.");
  }
  return positions;
}

MeanShape makeMean(const std::string& name, const std::vector<int>& members, const ShapeAnalysisResult& result) {
  MeanShape mean;
  mean.group = name;
  mean.members = members;
  mean.positions = meanOfMembers(result.procrustes.aligned, members);
  if (!result.alignedLandmarks.empty()) mean.landmarks = meanLandmarksOfMembers(result.alignedLandmarks, members);
  mean.volume = enclosedVolume(mean.positions, result.triangles);
  for (const Triangle& t : result.triangles) {
    mean.area += 0.5 * (mean.positions[t[1]] - mean.positions[t[0]]).cross(mean.positions[t[2]] - mean.positions[t[0]]).norm();
  }
  return mean;
}

const MeanShape& meanOfGroup(const ShapeAnalysisResult& result, const std::string& group) {
  for (const MeanShape& mean : result.groupMeans) {
    if (mean.group == group) return mean;
  }
  std::string known;
  for (const MeanShape& mean : result.groupMeans) known += (known.empty() ? "'" : ", '") + mean.group + "'";
  throw InvalidInputError("Shape analysis: the comparison names group '" + group + "', which no specimen has (groups: " +
                          (known.empty() ? std::string("none") : known) + ").");
}

GroupComparison compareGroups(const ComparePair& pair, const ShapeAnalysisResult& result,
                              const ShapeAnalysisOptions& options, const Progress& progress) {
  if (pair.from == pair.to) throw InvalidInputError("Shape analysis: the comparison needs two different groups, got '" + pair.from + "' twice.");
  const MeanShape& from = meanOfGroup(result, pair.from);
  const MeanShape& to = meanOfGroup(result, pair.to);
  GroupComparison comparison;
  comparison.from = pair.from;
  comparison.to = pair.to;
  comparison.fields = compareSurfaces(to.positions, from.positions, result.triangles);
  progress.step(0.1, "Comparison: displacement fields");

  std::vector<Vec3> source;
  std::vector<Vec3> target;
  for (std::size_t l = 0; l < result.landmarkNames.size(); ++l) {
    if (l < from.landmarks.size() && l < to.landmarks.size() && from.landmarks[l] && to.landmarks[l]) {
      source.push_back(*from.landmarks[l]);
      target.push_back(*to.landmarks[l]);
      comparison.tpsLandmarks.push_back(result.landmarkNames[l]);
    }
  }
  const ThinPlateSpline spline = fitThinPlateSpline(source, target, comparison.tpsLandmarks, options.thinPlateSpline);
  comparison.tpsMaxLandmarkError = spline.maxLandmarkError;
  comparison.tpsBendingEnergy = spline.bendingEnergy;
  comparison.tpsWarped = warpPoints(spline, from.positions, progress.sub(0.1, 0.2));

  // One tree over the to-mean serves both distance passes.
  const TriangleBvh targetTree(to.positions, result.triangles);
  const std::vector<int> hints = firstIncidentTriangles(result.triangles, static_cast<int>(to.positions.size()));
  comparison.tpsToTarget = summarizeDistances(distancesToSurface(comparison.tpsWarped, targetTree, hints, progress.sub(0.2, 0.9), options.threads));
  const std::vector<Vec3> morphEnd = morphPositions(from.positions, to.positions, 1.0);
  comparison.morphToTarget = summarizeDistances(distancesToSurface(morphEnd, targetTree, hints, progress.sub(0.9, 1.0), options.threads));
  return comparison;
}

}  // namespace

const std::vector<Triangle>& ShapeAnalysisInput::sharedTriangles() const {
  if (streamed) return streamed->triangles;
  if (remeshes.empty()) throw InvalidInputError("Shape analysis needs at least one specimen.");
  return remeshes.front().triangles;
}

int ShapeAnalysisInput::sharedVertexCount() const {
  if (streamed) return streamed->vertexCount;
  if (remeshes.empty()) throw InvalidInputError("Shape analysis needs at least one specimen.");
  return remeshes.front().vertexCount();
}

StreamedRemeshes streamRemeshFiles(std::vector<std::filesystem::path> files) {
  if (files.empty()) throw InvalidInputError("Shape analysis needs at least one remesh file.");
  TriangleMesh first = readPly(files.front());
  auto shared = std::make_shared<const std::vector<Triangle>>(first.triangles);
  StreamedRemeshes streamed;
  streamed.triangles = std::move(first.triangles);
  streamed.vertexCount = first.vertexCount();
  const int vertexCount = streamed.vertexCount;
  const std::string firstName = files.front().string();
  streamed.positions = [files = std::move(files), shared, vertexCount, firstName](std::size_t i) {
    const std::filesystem::path& file = files.at(i);
    TriangleMesh mesh = readPly(file);
    if (mesh.vertexCount() != vertexCount || mesh.triangles != *shared) {
      throw InvalidInputError("Shape analysis: " + file.string() + " has " + std::to_string(mesh.vertexCount()) +
                              " vertices and " + std::to_string(mesh.triangleCount()) + " triangles, not the " +
                              std::to_string(vertexCount) + " vertices and " + std::to_string(shared->size()) +
                              " triangles of " + firstName + "; all remeshes must share one connectivity.");
    }
    return std::move(mesh.vertices);
  };
  return streamed;
}

ShapeAnalysisResult analyzeShapes(const ShapeAnalysisInput& input, const ShapeAnalysisOptions& options,
                                  const Progress& progress) {
  const Clock::time_point start = Clock::now();
  Clock::time_point stageStart = start;
  progress.step(0.0, "Shape analysis: checking input");
  validate(input);
  ShapeAnalysisResult result;
  result.ids = input.ids;
  result.groups = input.groups;
  result.landmarkNames = input.landmarkNames;
  result.triangles = input.sharedTriangles();
  result.pcShapeStandardDeviations = options.pcShapeStandardDeviations;
  result.timings.validation = secondsSince(stageStart);
  const std::size_t n = input.specimenCount();

  // 1. Unit volume (streamed remeshes are read here, once each, and only the scaled copy is kept).
  stageStart = Clock::now();
  std::vector<std::vector<Vec3>> configurations(n);
  result.scaling.resize(n);
  progress.step(0.0, "Shape analysis: unit volume");
  parallelFor(static_cast<std::int64_t>(n), options.threads, [&](std::int64_t i) {
    progress.throwIfCancelled();
    std::vector<Vec3> streamed;
    if (input.streamed) streamed = readStreamedPositions(input, i);
    const std::vector<Vec3>& positions = input.streamed ? streamed : input.remeshes[i].vertices;
    const UnitVolumeScaling s = unitVolumeScaling(positions, result.triangles, specimenLabel(input, i));
    result.scaling[i] = {s.volume, s.scale};
    if (input.streamed) {
      for (Vec3& p : streamed) p *= s.scale;
      configurations[i] = std::move(streamed);
    } else {
      configurations[i] = scaled(positions, s.scale);
    }
  }, 1);
  result.timings.scaling = secondsSince(stageStart);

  // 2. Rigid GPA; landmarks follow each specimen's scale and rigid transform.
  stageStart = Clock::now();
  ProcrustesOptions procrustesOptions = options.procrustes;
  procrustesOptions.threads = options.threads;
  result.procrustes = generalizedProcrustes(std::move(configurations), procrustesOptions, progress.sub(0.05, 0.3));
  if (!input.landmarks.empty()) {
    result.alignedLandmarks.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      for (const std::optional<Vec3>& landmark : input.landmarks[i]) {
        result.alignedLandmarks[i].push_back(
            landmark ? std::optional<Vec3>(result.procrustes.transforms[i].apply(result.scaling[i].scale * *landmark))
                     : std::nullopt);
      }
    }
  }
  result.timings.procrustes = secondsSince(stageStart);

  // 3. PCA and PC shapes.
  stageStart = Clock::now();
  PcaOptions pcaOptions;
  pcaOptions.relativeEigenvalueTolerance = options.pcaRelativeEigenvalueTolerance;
  pcaOptions.directionCount = options.pcShapeCount;
  pcaOptions.threads = options.threads;
  result.pca = shapePca(result.procrustes.aligned, pcaOptions, progress.sub(0.3, 0.6));
  for (int c = 0; c < static_cast<int>(result.pca.directions.size()); ++c) {
    result.pcShapes.push_back({c, principalComponentShape(result.pca, c, options.pcShapeStandardDeviations),
                               principalComponentShape(result.pca, c, -options.pcShapeStandardDeviations)});
  }
  result.timings.pca = secondsSince(stageStart);

  // 4. Means.
  stageStart = Clock::now();
  progress.step(0.6, "Shape analysis: means");
  for (const GroupMembers& group : groupsInOrder(input.groups)) result.groupMeans.push_back(makeMean(group.group, group.members, result));
  std::vector<int> everyone(n);
  for (std::size_t i = 0; i < n; ++i) everyone[i] = static_cast<int>(i);
  result.grandMean = makeMean("all", everyone, result);
  result.timings.means = secondsSince(stageStart);

  // 5. Comparison of two group means.
  stageStart = Clock::now();
  std::optional<ComparePair> pair = input.compare;
  if (!pair && result.groupMeans.size() >= 2) pair = ComparePair{result.groupMeans[0].group, result.groupMeans[1].group};
  if (pair) {
    result.comparison = compareGroups(*pair, result, options, progress.sub(0.65, 1.0));
  } else {
    result.comparisonSkippedReason = "The specimens name " + std::to_string(result.groupMeans.size()) +
                                     " group(s) and no comparison was requested; a comparison needs two groups.";
  }
  result.timings.comparison = secondsSince(stageStart);
  result.timings.total = secondsSince(start);
  progress.step(1.0, "Shape analysis");
  return result;
}

}  // namespace ms
