#pragma once
// The run report (report.json of `run`, docs/correspondence.md) as table rows: one per specimen of
// the project, analysed, failed or skipped. Qt-free, so that it is tested without a display.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace ms::gui {

struct RunReportRow {
  std::string id;
  std::string group;
  std::string status;                          // "analysed", "failed (<stage>)" or "skipped"
  std::optional<double> landmarkErrorRad;      // lddmm.mesh_landmark_residual_rad: on the remeshed surface
  std::optional<int> foldedTriangles;          // folds.folded_triangles of the sphere map (0 for an accepted map)
  std::optional<double> angleDistortionDeg;    // conformal.angle_distortion_mean_deg
  std::optional<double> areaDistortion;        // conformal.area_distortion
  std::optional<double> seconds;               // the sum of the specimen's stage times
  std::string message;                         // why it failed or was skipped; warnings otherwise
};

// Throws InvalidInputError when `report` is not a run report.
std::vector<RunReportRow> runReportRows(const nlohmann::json& report);

// One line for a status bar: "6 of 6 specimens analysed, max landmark error 2.1e-03 rad, 0 folds, 12.3 s".
std::string runReportSummary(const nlohmann::json& report);

}  // namespace ms::gui
