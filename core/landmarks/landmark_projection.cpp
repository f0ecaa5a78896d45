#include "core/landmarks/landmark_projection.h"

#include <algorithm>
#include <cstdio>

#include "core/common/errors.h"
#include "core/landmarks/closest_point.h"

namespace ms {
namespace {

std::string formatShort(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.3g", value);
  return buffer;
}

}  // namespace

LandmarkProjectionResult projectLandmarks(const TriangleMesh& mesh, const LandmarkList& positions,
                                          const LandmarkTemplate& landmarkTemplate,
                                          const ProjectLandmarksOptions& options, const std::string& context,
                                          const Progress& progress) {
  if (!(options.warnRelativeDistance >= 0.0))
    throw InvalidInputError("The landmark warning distance must be zero or positive.");
  const std::vector<std::optional<Vec3>> aligned = alignToTemplate(positions, landmarkTemplate, context);
  const double diagonal = boundingBox(mesh).diagonal();
  const TriangleBvh tree(mesh);

  LandmarkProjectionResult result;
  result.landmarks.entries.resize(aligned.size());
  result.reports.resize(aligned.size());
  for (size_t i = 0; i < aligned.size(); ++i) {
    progress.step(static_cast<double>(i) / static_cast<double>(std::max<size_t>(aligned.size(), 1)),
                  "projecting landmarks");
    LandmarkProjectionReport& report = result.reports[i];
    report.name = landmarkTemplate.names[i];
    if (!aligned[i]) {
      report.missing = true;
      continue;
    }
    const ClosestPointResult closest = closestSurfacePoint(tree, *aligned[i]);
    result.landmarks.entries[i] = PlacedLandmark{closest.surface, closest.position};
    report.distance = closest.distance;
    report.relativeDistance = diagonal > 0.0 ? closest.distance / diagonal : 0.0;
    report.warning = report.relativeDistance > options.warnRelativeDistance;
    result.maxDistance = std::max(result.maxDistance, closest.distance);
    if (report.warning)
      result.warnings.push_back(context + ": landmark '" + report.name + "' lies " + formatShort(closest.distance) +
                                " from the surface (" + formatShort(100.0 * report.relativeDistance) +
                                "% of the bounding-box diagonal, above the " +
                                formatShort(100.0 * options.warnRelativeDistance) + "% tolerance).");
  }
  progress.step(1.0, "projecting landmarks");
  return result;
}

}  // namespace ms
