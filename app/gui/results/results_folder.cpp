#include "app/gui/results/results_folder.h"

#include <fstream>
#include <sstream>

#include "core/analysis/shape_analysis.h"
#include "core/common/errors.h"
#include "core/io/mesh_io.h"

namespace ms::gui {
namespace fs = std::filesystem;
namespace {

std::vector<std::string> splitCsvLine(const std::string& line) {
  // scores.csv quotes fields with commas or quotes (csvField); ids rarely need it, but read it right.
  std::vector<std::string> fields;
  std::string field;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        field += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.push_back(field);
      field.clear();
    } else if (c != '\r') {
      field += c;
    }
  }
  fields.push_back(field);
  return fields;
}

PcaScores readScores(const fs::path& path, const nlohmann::json& components) {
  std::ifstream in(path);
  if (!in) throw FileError(path, "cannot be read.");
  PcaScores scores;
  std::string line;
  std::getline(in, line);
  const std::size_t columns = splitCsvLine(line).size();
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const std::vector<std::string> fields = splitCsvLine(line);
    if (fields.size() != columns || columns < 2)
      throw InvalidInputError(path.string() + ": a row has " + std::to_string(fields.size()) + " fields, the header " +
                              std::to_string(columns) + ".");
    scores.ids.push_back(fields[0]);
    scores.groups.push_back(fields[1]);
    std::vector<double> row;
    for (std::size_t c = 2; c < fields.size(); ++c) row.push_back(std::stod(fields[c]));
    scores.scores.push_back(std::move(row));
  }
  for (const auto& c : components) scores.percent.push_back(c.value("percent", 0.0));
  scores.percent.resize(columns >= 2 ? columns - 2 : 0, 0.0);
  return scores;
}

}  // namespace

ResultsFolder openResultsFolder(const fs::path& folder) {
  const fs::path reportPath = folder / "report.json";
  std::ifstream in(reportPath);
  if (!in)
    throw InvalidInputError(folder.string() + " is not a results folder of MorphoSphere: it has no report.json (a "
                            "finished `run` writes one).");
  ResultsFolder results;
  results.folder = folder;
  try {
    results.report = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InvalidInputError(reportPath.string() + " is not valid JSON: " + e.what());
  }
  if (results.report.value("format", "") != "morphosphere-run-report")
    throw InvalidInputError(reportPath.string() + " is not a run report (\"format\" is not \"morphosphere-run-report\").");
  for (const auto& s : results.report.value("specimens", nlohmann::json::array())) results.specimenIds.push_back(s.value("id", ""));
  const nlohmann::json analysis = results.report.value("analysis", nlohmann::json::object());
  if (analysis.is_null() || analysis.empty())
    throw InvalidInputError(reportPath.string() + " has no shape analysis (\"analysis\"): the run stopped before it.");
  if (const auto c = analysis.find("comparison"); c != analysis.end() && c->is_object()) {
    results.compareFrom = c->value("from", "");
    results.compareTo = c->value("to", "");
  }
  const nlohmann::json pca = analysis.value("pca", nlohmann::json::object());
  results.pcShapeStandardDeviations = pca.value("pc_shape_standard_deviations", 0.0);
  results.pca = readScores(folder / "pca" / "scores.csv", pca.value("components", nlohmann::json::array()));
  return results;
}

fs::path ResultsFolder::meanMesh(const std::string& group) const { return folder / "means" / (groupFileStem(group) + ".ply"); }
fs::path ResultsFolder::comparisonMesh() const {
  return folder / "compare" / (groupFileStem(compareFrom.value_or("")) + "_to_" + groupFileStem(compareTo.value_or("")) + ".ply");
}
fs::path ResultsFolder::tpsMesh() const {
  return folder / "compare" /
         (groupFileStem(compareFrom.value_or("")) + "_to_" + groupFileStem(compareTo.value_or("")) + "_tps.ply");
}
fs::path ResultsFolder::remesh(const std::string& id) const { return folder / "remesh" / (id + ".ply"); }
fs::path ResultsFolder::sphere(const std::string& id) const { return folder / "spheres" / (id + ".ply"); }
fs::path ResultsFolder::pcShape(int component, bool plus) const {
  return folder / "pca" / ("PC" + std::to_string(component + 1) + (plus ? "_plus.ply" : "_minus.ply"));
}

TriangleMesh readResultsMesh(const fs::path& path) { return readMesh(path); }

std::vector<double> readResultsField(const fs::path& path, const std::string& field) {
  for (ScalarField& f : readPlyVertexScalars(path))
    if (f.name == field) return std::move(f.values);
  throw InvalidInputError(path.string() + " has no vertex field \"" + field + "\".");
}

}  // namespace ms::gui
