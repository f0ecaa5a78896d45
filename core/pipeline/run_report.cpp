#include "core/pipeline/run_report.h"

#include <algorithm>

#include "core/landmarks/landmark_template_io.h"

namespace ms::pipeline {
namespace {

nlohmann::json secondsObject(const std::vector<std::pair<std::string, double>>& seconds) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [name, value] : seconds) out[name] = value;
  return out;
}

}  // namespace

nlohmann::json buildRunReport(const RunFacts& facts, const std::vector<SpecimenWork>& specimens,
                              const std::vector<SkippedSpecimen>& skipped, const std::vector<FailedSpecimen>& failed) {
  using nlohmann::json;
  json report;
  report["format"] = "morphosphere-run-report";
  report["version"] = 1;
  report["project"] = facts.project->file.string();
  // "complete": every specimen of the project is in the output; "partial": some were skipped as
  // invalid or failed (listed under "skipped" and "failed").
  report["status"] = skipped.empty() && failed.empty() ? "complete" : "partial";
  report["landmarks"] = facts.landmarkNames;
  // The template in full (descriptions, midplane flags, directions), so a results folder alone is
  // enough to label and orient its views.
  report["landmark_template"] = {{"landmarks", landmarkEntriesToJson(facts.project->landmarks)},
                                 {"directions", landmarkDirectionsToJson(facts.project->landmarks)}};
  report["sampling_level"] = facts.samplingLevel;
  report["remesh_vertices"] = facts.samplingVertices;
  report["kernel"] = {{"type", "Wendland phi_3,2 of the chordal distance"},
                      {"width", facts.kernelWidth},
                      {"width_source", facts.kernelWidthFromSettings
                                           ? "settings.kernel_width"
                                           : "default: 2 x median nearest-neighbour chordal distance of the consensus"}};
  const SphericalProcrustesResult& gpa = *facts.gpa;
  report["gpa"] = {{"residual_mean_rad", gpa.residual},
                   {"residual_max_rad", gpa.maxResidual},
                   {"iterations", gpa.iterations},
                   {"specimens", facts.gpaSpecimens},
                   {"canonical_orientation",
                    {{"to_plus_z", facts.landmarkNames[gpa.canonicalFirst]},
                     {"to_xz_half_plane_x_positive",
                      gpa.canonicalSecond >= 0 ? json(facts.landmarkNames[gpa.canonicalSecond]) : json(nullptr)}}}};

  json list = json::array();
  double maxResidual = 0.0, maxMeshResidual = 0.0, minAreaRatio = 1.0;
  int folded = 0, fallbacks = 0;
  for (size_t i = 0; i < specimens.size(); ++i) {
    const SpecimenWork& s = specimens[i];
    int present = 0;
    for (const auto& p : s.landmarkPositions) present += p.has_value();
    const ConformalQuality& q = s.conformalQuality;
    json entry = {
        {"id", s.entry->id},
        {"group", s.entry->group},
        {"landmarks_present", present},
        {"landmark_projection_max_distance", s.landmarkProjectionMaxDistance},
        {"warnings", s.warnings},
        {"conformal",
         {{"angle_distortion_mean_deg", q.angleDistortionMeanDeg},
          {"angle_distortion_sd_deg", q.angleDistortionSdDeg},
          {"angle_distortion_max_deg", q.angleDistortionMaxDeg},
          {"area_distortion", q.areaDistortion},
          {"folded_triangles", q.foldedTriangles},
          {"mass_centre_norm", q.massCentreNorm},
          {"notes", s.conformalNotes}}},
        {"gpa_residual_rad", s.gpaResidual},
        {"lddmm",
         {{"energy", s.lddmm.energy},
          {"landmark_residual_rad", s.lddmm.landmarkResidual},
          {"mesh_landmark_residual_rad", s.meshLandmarkResidual},
          {"steps", s.lddmm.steps},
          {"shooting_iterations", s.lddmm.shootingIterations},
          {"max_step_deformation", s.lddmm.maxStepDeformation}}},
        {"folds",
         {{"folded_triangles", s.folds.foldedTriangles},
          {"min_area_ratio", s.folds.minAreaRatio},
          {"non_positive_before", s.folds.nonPositiveBefore}}},
        {"resampling",
         {{"fallback_points", s.resamplingFallbacks},
          {"max_fallback_distance_rad", s.resamplingMaxFallbackDistance},
          {"skipped_sphere_triangles", s.resamplingSkippedTriangles}}},
        {"seconds", secondsObject(s.seconds)}};
    list.push_back(entry);
    maxResidual = std::max(maxResidual, s.lddmm.landmarkResidual);
    maxMeshResidual = std::max(maxMeshResidual, s.meshLandmarkResidual);
    minAreaRatio = std::min(minAreaRatio, s.folds.minAreaRatio);
    folded += s.folds.foldedTriangles;
    fallbacks += s.resamplingFallbacks;
  }
  report["specimens"] = list;
  json skippedList = json::array();
  for (const SkippedSpecimen& s : skipped) skippedList.push_back({{"id", s.id}, {"reasons", s.reasons}});
  report["skipped"] = skippedList;
  json failedList = json::array();
  for (const FailedSpecimen& f : failed)
    failedList.push_back({{"id", f.id}, {"stage", f.stage}, {"message", f.message}});
  report["failed"] = failedList;
  report["totals"] = {{"specimens", specimens.size()},
                      {"skipped", skipped.size()},
                      {"failed", failed.size()},
                      {"max_landmark_residual_rad", maxResidual},
                      {"max_mesh_landmark_residual_rad", maxMeshResidual},
                      {"min_area_ratio", minAreaRatio},
                      {"folded_triangles", folded},
                      {"resampling_fallback_points", fallbacks},
                      {"workers", facts.workers},
                      {"seconds", secondsObject(facts.stageSeconds)}};
  return report;
}

}  // namespace ms::pipeline
