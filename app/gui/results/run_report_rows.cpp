#include "app/gui/results/run_report_rows.h"

#include <cstdio>

#include "core/common/errors.h"

namespace ms::gui {
namespace {

template <typename T>
std::optional<T> numberAt(const nlohmann::json& object, const char* key, const char* inner) {
  const auto outer = object.find(key);
  if (outer == object.end() || !outer->is_object()) return std::nullopt;
  const auto value = outer->find(inner);
  if (value == outer->end() || !value->is_number()) return std::nullopt;
  return value->get<T>();
}

std::string joined(const nlohmann::json& sentences) {
  std::string out;
  if (!sentences.is_array()) return out;
  for (const auto& s : sentences) {
    if (!s.is_string()) continue;
    if (!out.empty()) out += " ";
    out += s.get<std::string>();
  }
  return out;
}

}  // namespace

std::vector<RunReportRow> runReportRows(const nlohmann::json& report) {
  if (!report.is_object() || report.value("format", "") != "morphosphere-run-report" || !report.contains("specimens"))
    throw InvalidInputError("not a MorphoSphere run report (report.json of morphosphere-cli run).");
  std::vector<RunReportRow> rows;
  for (const auto& s : report["specimens"]) {
    RunReportRow row;
    row.id = s.value("id", "");
    row.group = s.value("group", "");
    row.status = "analysed";
    row.landmarkErrorRad = numberAt<double>(s, "lddmm", "mesh_landmark_residual_rad");
    row.foldedTriangles = numberAt<int>(s, "folds", "folded_triangles");
    row.angleDistortionDeg = numberAt<double>(s, "conformal", "angle_distortion_mean_deg");
    row.areaDistortion = numberAt<double>(s, "conformal", "area_distortion");
    if (const auto seconds = s.find("seconds"); seconds != s.end() && seconds->is_object()) {
      double total = 0.0;
      for (const auto& [stage, value] : seconds->items())
        if (value.is_number()) total += value.get<double>();
      row.seconds = total;
    }
    row.message = joined(s.value("warnings", nlohmann::json::array()));
    rows.push_back(std::move(row));
  }
  for (const auto& f : report.value("failed", nlohmann::json::array())) {
    RunReportRow row;
    row.id = f.value("id", "");
    row.status = "failed (" + f.value("stage", "") + ")";
    row.message = f.value("message", "");
    rows.push_back(std::move(row));
  }
  for (const auto& s : report.value("skipped", nlohmann::json::array())) {
    RunReportRow row;
    row.id = s.value("id", "");
    row.status = "skipped";
    row.message = joined(s.value("reasons", nlohmann::json::array()));
    rows.push_back(std::move(row));
  }
  return rows;
}

std::string runReportSummary(const nlohmann::json& report) {
  const nlohmann::json totals = report.value("totals", nlohmann::json::object());
  const int analysed = totals.value("specimens", 0);
  const int all = analysed + totals.value("failed", 0) + totals.value("skipped", 0);
  double seconds = 0.0;
  if (const auto s = totals.find("seconds"); s != totals.end() && s->is_object()) seconds = s->value("wall", 0.0);
  char text[256];
  std::snprintf(text, sizeof text, "%d of %d specimens analysed, max landmark error %.2g rad, %d folded triangles, %.1f s",
                analysed, all, totals.value("max_mesh_landmark_residual_rad", 0.0), totals.value("folded_triangles", 0),
                seconds);
  return text;
}

}  // namespace ms::gui
