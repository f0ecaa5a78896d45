#include "app/gui/results/results_folder.h"

#include <cstdlib>
#include <fstream>

#include "core/analysis/shape_analysis.h"
#include "core/common/errors.h"
#include "core/io/mesh_io.h"
#include "core/results/results_folder.h"

namespace ms::gui {
namespace fs = std::filesystem;
namespace {

// The scores through core/results (the one reader of a results folder's tables).
PcaScores readScores(const ms::ResultsFolder& folder) {
  const PcaTable table = readPcaTable(folder);
  PcaScores scores;
  scores.ids = table.ids;
  scores.groups = table.groups;
  scores.percent = table.percent;
  for (Eigen::Index i = 0; i < table.scores.rows(); ++i) {
    std::vector<double> row(static_cast<std::size_t>(table.scores.cols()));
    for (Eigen::Index c = 0; c < table.scores.cols(); ++c) row[static_cast<std::size_t>(c)] = table.scores(i, c);
    scores.scores.push_back(std::move(row));
  }
  return scores;
}

}  // namespace

ResultsFolder openResultsFolder(const fs::path& folder) {
  // core/results is the one reader of a results folder: it checks the folder and the report.
  const ms::ResultsFolder core = ms::openResultsFolder(folder);
  ResultsFolder results;
  results.folder = folder;
  results.core = core;
  std::ifstream in(folder / "report.json");
  results.report = nlohmann::json::parse(in);  // parsed once already by openResultsFolder
  for (const ResultsSpecimen& specimen : core.specimens) results.specimenIds.push_back(specimen.id);
  if (core.comparison) {
    results.compareFrom = core.comparison->first;
    results.compareTo = core.comparison->second;
  }
  const nlohmann::json pca = results.report.at("analysis").value("pca", nlohmann::json::object());
  results.pcShapeStandardDeviations = pca.value("pc_shape_standard_deviations", 0.0);
  results.pca = readScores(core);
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
fs::path ResultsFolder::semilandmarks() const { return folder / "semilandmarks.csv"; }
fs::path ResultsFolder::sphere(const std::string& id) const { return folder / "spheres" / (id + ".ply"); }
fs::path ResultsFolder::pcShape(int component, bool plus) const {
  return folder / "pca" / ("PC" + std::to_string(component + 1) + (plus ? "_plus.ply" : "_minus.ply"));
}

TriangleMesh readResultsMesh(const fs::path& path) { return readMesh(path); }

std::vector<Vec3> readAlignedSemilandmarks(const fs::path& csv, const std::string& id) {
  std::ifstream in(csv);
  if (!in) throw FileError(csv, "cannot be read.");
  std::string line;
  std::getline(in, line);  // header id,x1,y1,z1,...
  while (std::getline(in, line)) {
    const std::size_t comma = line.find(',');
    if (line.compare(0, comma, id) != 0 || comma != id.size()) continue;
    std::vector<double> values;
    const char* at = line.c_str() + comma + 1;
    while (*at != '\0') {
      char* end = nullptr;
      values.push_back(std::strtod(at, &end));
      if (end == at || (*end != ',' && *end != '\0' && *end != '\r'))
        throw InvalidInputError(csv.string() + ": the row of " + id + " has a value that is not a number.");
      at = *end == ',' ? end + 1 : end + (*end == '\r' ? 1 : 0);
      if (*end == '\r') break;
    }
    if (values.empty() || values.size() % 3 != 0)
      throw InvalidInputError(csv.string() + ": the row of " + id + " has " + std::to_string(values.size()) +
                              " values, not x, y, z per semilandmark.");
    std::vector<Vec3> points(values.size() / 3);
    for (std::size_t i = 0; i < points.size(); ++i) points[i] = Vec3(values[3 * i], values[3 * i + 1], values[3 * i + 2]);
    return points;
  }
  throw InvalidInputError(csv.string() + " has no row for the specimen " + id + ".");
}

std::vector<double> readResultsField(const fs::path& path, const std::string& field) {
  for (ScalarField& f : readPlyVertexScalars(path))
    if (f.name == field) return std::move(f.values);
  throw InvalidInputError(path.string() + " has no vertex field \"" + field + "\".");
}

}  // namespace ms::gui
