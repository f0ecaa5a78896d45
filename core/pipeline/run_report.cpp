#include "core/pipeline/run_report.h"

#include <algorithm>
#include <cmath>

#include "core/common/version.h"
#include "core/landmarks/landmark_template_io.h"

namespace ms::pipeline {
namespace {

nlohmann::json secondsObject(const std::vector<std::pair<std::string, double>>& seconds) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [name, value] : seconds) out[name] = value;
  return out;
}

}  // namespace

nlohmann::json buildRunReport(const ProjectResults& results) {
  using nlohmann::json;
  const std::vector<SkippedSpecimen>& skipped = results.skipped;
  const std::vector<FailedSpecimen>& failed = results.failed;
  const std::vector<const SpecimenResults*> specimens = results.corresponded();
  const SampleAlignment& alignment = *results.alignment;
  json report;
  report["format"] = "morphosphere-run-report";
  report["version"] = 1;
  report["morphosphere_version"] = kVersion;
  report["project"] = results.projectFile.string();
  // "complete": every specimen of the project is in the output; "partial": some were skipped as
  // invalid or failed (listed under "skipped" and "failed").
  report["status"] = skipped.empty() && failed.empty() ? "complete" : "partial";
  report["landmarks"] = results.landmarkNames;
  // The template in full (descriptions, midplane flags, directions), so a results folder alone is
  // enough to label and orient its views.
  report["landmark_template"] = {{"landmarks", landmarkEntriesToJson(results.landmarkTemplate)},
                                 {"directions", landmarkDirectionsToJson(results.landmarkTemplate)}};
  report["sampling_level"] = results.samplingLevel;
  report["remesh_vertices"] = results.samplingVertices;
  report["kernel"] = {{"type", "Wendland phi_3,2 of the chordal distance"},
                      {"width", alignment.kernelWidth},
                      {"width_source", alignment.kernelWidthSource}};
  if (const auto& selection = alignment.kernelSelection) {
    json rms = json::array();
    for (double e : selection->rmsError) rms.push_back(std::isfinite(e) ? json(e) : json(nullptr));
    report["kernel"]["selection"] = {{"method", "hold-out prediction of the landmarks on the sphere (K-fold)"},
                                     {"candidate_widths", selection->widths},
                                     {"rms_error_rad", rms},
                                     {"failed_shootings", selection->failedShootings},
                                     {"chosen_index", selection->chosen},
                                     {"best_index", selection->best},
                                     {"rule", "widest within one standard error of the best"},
                                     {"specimens", selection->specimens},
                                     {"folds", selection->folds},
                                     {"predictions_per_width", selection->predictions},
                                     {"shootings", selection->shootings},
                                     {"seconds", selection->seconds}};
  }
  report["refinement"] = results.refinementIterations > 0
                             ? json{{"method", "sliding semilandmarks on the sphere: thin-plate bending energy against the Procrustes mean"},
                                    {"iterations", results.refinementIterations}}
                             : json(nullptr);
  const SphericalProcrustesResult& gpa = alignment.procrustes;
  report["gpa"] = {{"residual_mean_rad", gpa.residual},
                   {"residual_max_rad", gpa.maxResidual},
                   {"iterations", gpa.iterations},
                   {"specimens", alignment.specimenIds},
                   {"canonical_orientation",
                    {{"to_plus_z", results.landmarkNames[gpa.canonicalFirst]},
                     {"to_xz_half_plane_x_positive",
                      gpa.canonicalSecond >= 0 ? json(results.landmarkNames[gpa.canonicalSecond]) : json(nullptr)}}}};

  json list = json::array();
  double maxResidual = 0.0, maxMeshResidual = 0.0, minAreaRatio = 1.0;
  int folded = 0, fallbacks = 0;
  for (size_t i = 0; i < specimens.size(); ++i) {
    const SpecimenResults& s = *specimens[i];
    const SpecimenFlow& flow = *s.flow;
    const SpecimenRemesh& remesh = s.outputRemesh();
    const SphereFoldReport& folds = s.refinement ? s.refinement->folds : flow.folds;
    int present = 0;
    for (const auto& p : s.input.landmarkPositions) present += p.has_value();
    const ConformalQuality& q = s.map->quality;
    json entry = {
        {"id", s.entry.id},
        {"group", s.entry.group},
        {"landmarks_present", present},
        {"landmark_projection_max_distance", s.input.landmarkProjectionMaxDistance},
        {"warnings", s.input.warnings},
        {"conformal",
         {{"angle_distortion_mean_deg", q.angleDistortionMeanDeg},
          {"angle_distortion_sd_deg", q.angleDistortionSdDeg},
          {"angle_distortion_max_deg", q.angleDistortionMaxDeg},
          {"area_distortion", q.areaDistortion},
          {"folded_triangles", q.foldedTriangles},
          {"mass_centre_norm", q.massCentreNorm},
          {"notes", s.map->notes},
          {"from_cache", s.map->fromCache}}},
        {"gpa_residual_rad", s.procrustesResidual},
        {"lddmm",
         {{"energy", flow.lddmm.energy},
          {"landmark_residual_rad", flow.lddmm.landmarkResidual},
          {"mesh_landmark_residual_rad", flow.meshLandmarkResidual},
          {"steps", flow.lddmm.steps},
          {"shooting_iterations", flow.lddmm.shootingIterations},
          {"max_step_deformation", flow.lddmm.maxStepDeformation}}},
        {"folds",
         {{"folded_triangles", flow.folds.foldedTriangles},
          {"min_area_ratio", flow.folds.minAreaRatio},
          {"non_positive_before", flow.folds.nonPositiveBefore}}},
        {"resampling",
         {{"fallback_points", remesh.fallbackPoints},
          {"max_fallback_distance_rad", remesh.maxFallbackDistance},
          {"skipped_sphere_triangles", remesh.skippedSphereTriangles}}},
        {"seconds", secondsObject(s.seconds)}};
    if (const auto& r = s.refinement)
      entry["refinement"] = {{"distance_to_mean", r->distanceToMean},
                             {"distance_to_mean_before", r->distanceToMean.front()},
                             {"distance_to_mean_after", r->distanceToMean.back()},
                             {"bending_energy", r->bendingEnergy},
                             {"accepted_steps", r->acceptedSteps},
                             {"landmark_residual_rad", r->landmarkResidual},
                             {"mesh_landmark_residual_rad", r->meshLandmarkResidual},
                             {"folded_triangles", r->folds.foldedTriangles},
                             {"min_area_ratio", r->folds.minAreaRatio}};
    list.push_back(entry);
    maxResidual = std::max({maxResidual, flow.lddmm.landmarkResidual, s.refinement ? s.refinement->landmarkResidual : 0.0});
    maxMeshResidual = std::max({maxMeshResidual, flow.meshLandmarkResidual,
                                s.refinement ? s.refinement->meshLandmarkResidual : 0.0});
    minAreaRatio = std::min(minAreaRatio, folds.minAreaRatio);
    folded += folds.foldedTriangles;
    fallbacks += remesh.fallbackPoints;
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
                      {"workers", results.workers},
                      {"seconds", secondsObject(results.stageSeconds)}};
  return report;
}

}  // namespace ms::pipeline
