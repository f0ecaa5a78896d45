// shapeAnalysisReport: every number of the shape analysis as JSON (the "analysis" part of report.json).
#include <algorithm>
#include <cmath>

#include "core/analysis/shape_analysis.h"

namespace ms {
namespace {

nlohmann::json vec3(const Vec3& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }

nlohmann::json distances(const DistanceStatistics& d) {
  return {{"points", d.count}, {"mean", d.mean}, {"percentile95", d.percentile95}, {"max", d.max}};
}

nlohmann::json meanShape(const MeanShape& mean, const std::vector<std::string>& ids, const std::vector<std::string>& names) {
  nlohmann::json members = nlohmann::json::array();
  for (int i : mean.members) members.push_back(ids[i]);
  nlohmann::json landmarks = nlohmann::json::object();
  for (std::size_t l = 0; l < names.size() && l < mean.landmarks.size(); ++l) {
    landmarks[names[l]] = mean.landmarks[l] ? vec3(*mean.landmarks[l]) : nlohmann::json(nullptr);
  }
  return {{"group", mean.group}, {"specimens", members}, {"volume", mean.volume}, {"area", mean.area},
          {"landmarks", landmarks}};
}

}  // namespace

nlohmann::json shapeAnalysisReport(const ShapeAnalysisResult& result) {
  nlohmann::json report;
  report["specimen_count"] = result.ids.size();
  report["vertex_count"] = result.procrustes.mean.size();
  report["triangle_count"] = result.triangles.size();

  nlohmann::json specimens = nlohmann::json::array();
  for (std::size_t i = 0; i < result.ids.size(); ++i) {
    const RigidTransform& t = result.procrustes.transforms[i];
    nlohmann::json rotation = nlohmann::json::array();
    for (int r = 0; r < 3; ++r) rotation.push_back({t.rotation(r, 0), t.rotation(r, 1), t.rotation(r, 2)});
    specimens.push_back({{"id", result.ids[i]},
                         {"group", result.groups[i]},
                         {"volume", result.scaling[i].volume},
                         {"scale_factor", result.scaling[i].scale},
                         {"procrustes_rms_residual", result.procrustes.rmsResidual[i]},
                         {"rotation", rotation},
                         {"translation", vec3(t.translation)}});
  }
  report["specimens"] = specimens;

  report["procrustes"] = {{"iterations", result.procrustes.iterations},
                          {"final_rotation_update", result.procrustes.finalRotationUpdate},
                          {"sum_of_squares_per_iteration", result.procrustes.sumOfSquaresPerIteration},
                          {"rms_residuals", result.procrustes.rmsResidual}};

  nlohmann::json components = nlohmann::json::array();
  for (int c = 0; c < result.pca.componentCount(); ++c) {
    components.push_back({{"component", c + 1},
                          {"eigenvalue", result.pca.eigenvalues[c]},
                          {"percent", result.pca.percent[c]},
                          {"cumulative_percent", result.pca.cumulativePercent[c]}});
  }
  report["pca"] = {{"total_variance", result.pca.totalVariance},
                   {"components", components},
                   {"pc_shape_standard_deviations", result.pcShapeStandardDeviations},
                   {"pc_shapes", result.pcShapes.size()}};

  nlohmann::json groups = nlohmann::json::array();
  for (const MeanShape& mean : result.groupMeans) groups.push_back(meanShape(mean, result.ids, result.landmarkNames));
  report["means"] = {{"groups", groups}, {"all", meanShape(result.grandMean, result.ids, result.landmarkNames)}};

  if (result.comparison) {
    const GroupComparison& c = *result.comparison;
    double maxNormal = 0.0;
    double maxTangential = 0.0;
    double minLog = 0.0;
    double maxLog = 0.0;
    for (std::size_t k = 0; k < c.fields.normalDisplacement.size(); ++k) {
      maxNormal = std::max(maxNormal, std::abs(c.fields.normalDisplacement[k]));
      maxTangential = std::max(maxTangential, c.fields.tangentialDisplacement[k].norm());
      minLog = k == 0 ? c.fields.logAreaRatio[k] : std::min(minLog, c.fields.logAreaRatio[k]);
      maxLog = k == 0 ? c.fields.logAreaRatio[k] : std::max(maxLog, c.fields.logAreaRatio[k]);
    }
    report["comparison"] = {
        {"from", c.from},
        {"to", c.to},
        {"max_abs_normal_displacement", maxNormal},
        {"max_tangential_displacement", maxTangential},
        {"log_area_ratio_range", {minLog, maxLog}},
        {"tps", {{"landmarks", c.tpsLandmarks},
                 {"max_landmark_error", c.tpsMaxLandmarkError},
                 {"bending_energy", c.tpsBendingEnergy},
                 {"distance_to_target", distances(c.tpsToTarget)}}},
        {"consistent_morph_t1_distance_to_target", distances(c.morphToTarget)}};
  } else {
    report["comparison"] = nullptr;
    report["comparison_skipped_reason"] = result.comparisonSkippedReason;
  }

  const ShapeAnalysisTimings& t = result.timings;
  report["timings_seconds"] = {{"validation", t.validation}, {"unit_volume", t.scaling}, {"procrustes", t.procrustes},
                               {"pca", t.pca},               {"means", t.means},         {"comparison", t.comparison},
                               {"total", t.total}};
  return report;
}

}  // namespace ms
