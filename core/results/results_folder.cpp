#include "core/results/results_folder.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/analysis/shape_analysis.h"
#include "core/common/errors.h"
#include "core/io/mesh_io.h"
#include "core/mesh/icosphere.h"

namespace ms {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError(path, "cannot be opened for reading.");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// RFC 4180 lines: fields split at commas outside quotes, "" inside quotes is one quote.
std::vector<std::vector<std::string>> readCsv(const fs::path& path) {
  const std::string text = readText(path);
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> row;
  std::string field;
  bool quoted = false, any = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        field += c;
      }
      continue;
    }
    if (c == '"') {
      quoted = true;
      any = true;
    } else if (c == ',') {
      row.push_back(std::move(field));
      field.clear();
      any = true;
    } else if (c == '\n' || c == '\r') {
      if (any || !field.empty()) {
        row.push_back(std::move(field));
        rows.push_back(std::move(row));
      }
      row.clear();
      field.clear();
      any = false;
    } else {
      field += c;
      any = true;
    }
  }
  if (any || !field.empty()) {
    row.push_back(std::move(field));
    rows.push_back(std::move(row));
  }
  return rows;
}

double parseNumber(const std::string& text, const fs::path& file, std::size_t line) {
  try {
    std::size_t used = 0;
    const double value = std::stod(text, &used);
    if (used == text.size()) return value;
  } catch (const std::exception&) {
  }
  throw ParseError(file, "line " + std::to_string(line + 1), "'" + text + "' is not a number.");
}

json readReport(const fs::path& dir) {
  const fs::path file = dir / "report.json";
  try {
    return json::parse(readText(file));
  } catch (const json::exception& e) {
    throw ParseError(file, "JSON", e.what());
  }
}

fs::path existing(const fs::path& path, const std::string& what) {
  if (!fs::is_regular_file(path)) throw InvalidInputError(what + " is missing from the results folder (" + path.string() + ").");
  return path;
}

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

// The report's template as the run writes it (core/pipeline/run_report.cpp): "landmark_template":
// {"landmarks": [name | {name, description, midplane}], "directions": {"anterior": name, ...}};
// a midplane flag is written only when true. Absent (older runs) = names only, no midplane.
void readTemplate(const json& report, ResultsFolder& results) {
  for (const auto& name : report.value("landmarks", json::array())) {
    ResultsLandmark landmark;
    landmark.name = name.get<std::string>();
    results.landmarks.push_back(landmark);
  }
  auto it = report.find("landmark_template");
  if (it == report.end()) it = report.find("template");
  if (it == report.end() || !it->is_object()) return;
  const json& t = *it;
  auto byName = [&](const std::string& name) -> ResultsLandmark* {
    for (ResultsLandmark& l : results.landmarks) {
      if (l.name == name) return &l;
    }
    results.landmarks.push_back(ResultsLandmark{name, "", false});
    return &results.landmarks.back();
  };
  if (t.contains("landmarks") && t["landmarks"].is_array()) {
    for (const json& entry : t["landmarks"]) {
      if (entry.is_string()) {
        byName(entry.get<std::string>());
        continue;
      }
      if (!entry.is_object() || !entry.contains("name")) continue;
      ResultsLandmark* l = byName(entry["name"].get<std::string>());
      if (entry.contains("description") && entry["description"].is_string()) l->description = entry["description"];
      if (entry.contains("midplane") && entry["midplane"].is_boolean()) {
        l->midplane = entry["midplane"];
        results.templateHasMidplane = results.templateHasMidplane || l->midplane;
      }
    }
  }
  if (t.contains("names") && t["names"].is_array()) {
    const json& names = t["names"];
    for (std::size_t i = 0; i < names.size(); ++i) {
      ResultsLandmark* l = byName(names[i].get<std::string>());
      if (t.contains("descriptions") && t["descriptions"].is_array() && i < t["descriptions"].size() &&
          t["descriptions"][i].is_string()) {
        l->description = t["descriptions"][i];
      }
      if (t.contains("midplane") && t["midplane"].is_array() && i < t["midplane"].size() && t["midplane"][i].is_boolean()) {
        l->midplane = t["midplane"][i];
        results.templateHasMidplane = true;
      }
    }
  }
  for (const char* key : {"anterior", "anterior_landmark"}) {
    if (t.contains(key) && t[key].is_string()) results.anteriorLandmark = t[key];
  }
  for (const char* key : {"superior", "superior_landmark"}) {
    if (t.contains(key) && t[key].is_string()) results.superiorLandmark = t[key];
  }
  if (t.contains("directions") && t["directions"].is_object()) {
    const json& d = t["directions"];
    if (d.contains("anterior") && d["anterior"].is_string()) results.anteriorLandmark = d["anterior"];
    if (d.contains("superior") && d["superior"].is_string()) results.superiorLandmark = d["superior"];
  }
}

std::vector<LabelledPoint> pointsFromJson(const json& landmarks) {
  std::vector<LabelledPoint> out;
  for (auto it = landmarks.begin(); it != landmarks.end(); ++it) {
    if (!it->is_array() || it->size() != 3) continue;  // null: missing in the mean
    out.push_back({it.key(), Vec3((*it)[0].get<double>(), (*it)[1].get<double>(), (*it)[2].get<double>())});
  }
  return out;
}

}  // namespace

bool ResultsFolder::hasSpecimen(const std::string& id) const {
  return std::any_of(specimens.begin(), specimens.end(), [&](const ResultsSpecimen& s) { return s.id == id; });
}

bool ResultsFolder::hasGroup(const std::string& group) const {
  return group == "all" || std::find(groups.begin(), groups.end(), group) != groups.end();
}

ResultsFolder openResultsFolder(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw InvalidInputError("'" + dir.string() + "' is not a folder (expected a results folder written by 'morphosphere-cli run').");
  if (!fs::is_regular_file(dir / "report.json")) {
    throw InvalidInputError("'" + dir.string() + "' is not a results folder: it has no report.json (write one with 'morphosphere-cli run PROJECT --out DIR').");
  }
  const json report = readReport(dir);
  if (!report.is_object() || report.value("format", std::string()) != "morphosphere-run-report") {
    throw InvalidInputError("'" + (dir / "report.json").string() + "' is not a MorphoSphere run report (no \"format\": \"morphosphere-run-report\").");
  }
  if (!report.contains("analysis") || !report["analysis"].is_object()) {
    throw InvalidInputError("The results folder '" + dir.string() + "' has no shape analysis (report.json has no \"analysis\"); rerun 'morphosphere-cli run'.");
  }
  ResultsFolder results;
  results.dir = dir;
  results.samplingLevel = report.value("sampling_level", -1);
  readTemplate(report, results);
  const json& analysis = report["analysis"];
  for (const json& s : analysis.value("specimens", json::array())) {
    results.specimens.push_back({s.value("id", std::string()), s.value("group", std::string())});
  }
  if (analysis.contains("means") && analysis["means"].contains("groups")) {
    for (const json& g : analysis["means"]["groups"]) results.groups.push_back(g.value("group", std::string()));
  }
  if (analysis.contains("comparison") && analysis["comparison"].is_object()) {
    results.comparison = std::make_pair(analysis["comparison"].value("from", std::string()),
                                        analysis["comparison"].value("to", std::string()));
  }
  return results;
}

fs::path remeshPath(const ResultsFolder& results, const std::string& specimen) {
  if (!results.hasSpecimen(specimen)) {
    std::vector<std::string> ids;
    for (const ResultsSpecimen& s : results.specimens) ids.push_back(s.id);
    throw InvalidInputError("The results folder has no specimen '" + specimen + "' (it has " + join(ids) + ").");
  }
  return existing(results.dir / "remesh" / (specimen + ".ply"), "The remesh of specimen '" + specimen + "'");
}

fs::path spherePath(const ResultsFolder& results, const std::string& specimen) {
  remeshPath(results, specimen);
  return existing(results.dir / "spheres" / (specimen + ".ply"), "The sphere of specimen '" + specimen + "'");
}

fs::path meanPath(const ResultsFolder& results, const std::string& group) {
  if (!results.hasGroup(group)) {
    throw InvalidInputError("The results folder has no group '" + group + "' (its means: " + join(results.groups) + ", all).");
  }
  return existing(results.dir / "means" / ((group == "all" ? std::string("all") : groupFileStem(group)) + ".ply"),
                  "The mean of group '" + group + "'");
}

TriangleMesh readRemesh(const ResultsFolder& results, const std::string& specimen) {
  return readPly(remeshPath(results, specimen));
}

TriangleMesh readSpecimenSphere(const ResultsFolder& results, const std::string& specimen) {
  return readPly(spherePath(results, specimen));
}

TriangleMesh readMean(const ResultsFolder& results, const std::string& group) { return readPly(meanPath(results, group)); }

static fs::path comparisonStem(const ResultsFolder& results) {
  if (!results.comparison) throw InvalidInputError("The results folder has no comparison of two group means (report.json: comparison is null).");
  return results.dir / "compare" / (groupFileStem(results.comparison->first) + "_to_" + groupFileStem(results.comparison->second));
}

ComparisonSurface readComparison(const ResultsFolder& results) {
  const fs::path path = existing(comparisonStem(results).string() + ".ply", "The comparison surface");
  ComparisonSurface out;
  out.from = results.comparison->first;
  out.to = results.comparison->second;
  out.toMean = readPly(path);
  const std::vector<ScalarField> fields = readPlyVertexScalars(path);
  auto field = [&](const std::string& name) -> const std::vector<double>& {
    for (const ScalarField& f : fields) {
      if (f.name == name) return f.values;
    }
    throw ParseError(path, "vertex properties", "has no property '" + name + "'.");
  };
  out.normalDisplacement = field("normal_displacement");
  out.logAreaRatio = field("log_area_ratio");
  const std::vector<double>&tx = field("tangential_x"), &ty = field("tangential_y"), &tz = field("tangential_z");
  out.tangentialDisplacement.resize(tx.size());
  for (std::size_t k = 0; k < tx.size(); ++k) out.tangentialDisplacement[k] = Vec3(tx[k], ty[k], tz[k]);
  return out;
}

TriangleMesh readTpsWarp(const ResultsFolder& results) {
  return readPly(existing(comparisonStem(results).string() + "_tps.ply", "The TPS-warped mean"));
}

std::vector<LabelledPoint> meanLandmarks(const ResultsFolder& results, const std::string& group) {
  meanPath(results, group);
  const json report = readReport(results.dir);
  const json& means = report["analysis"]["means"];
  if (group == "all") return pointsFromJson(means["all"].value("landmarks", json::object()));
  for (const json& g : means["groups"]) {
    if (g.value("group", std::string()) == group) return pointsFromJson(g.value("landmarks", json::object()));
  }
  return {};
}

std::vector<LabelledPoint> alignedLandmarks(const ResultsFolder& results, const std::string& specimen) {
  remeshPath(results, specimen);
  const fs::path path = existing(results.dir / "landmarks_aligned.csv", "landmarks_aligned.csv");
  const auto rows = readCsv(path);
  if (rows.empty()) throw ParseError(path, "line 1", "has no header.");
  for (std::size_t r = 1; r < rows.size(); ++r) {
    if (rows[r].empty() || rows[r][0] != specimen) continue;
    std::vector<LabelledPoint> out;
    for (std::size_t c = 1; c + 2 < rows[r].size() && c + 2 < rows[0].size(); c += 3) {
      if (rows[r][c] == "NA") continue;
      std::string name = rows[0][c];
      if (name.size() > 2) name.resize(name.size() - 2);  // "<name>_x"
      out.push_back({name, Vec3(parseNumber(rows[r][c], path, r), parseNumber(rows[r][c + 1], path, r),
                                parseNumber(rows[r][c + 2], path, r))});
    }
    return out;
  }
  throw InvalidInputError("landmarks_aligned.csv has no row for specimen '" + specimen + "'.");
}

std::vector<LabelledPoint> consensusLandmarks(const ResultsFolder& results) {
  const fs::path path = existing(results.dir / "consensus.csv", "consensus.csv");
  const auto rows = readCsv(path);
  std::vector<LabelledPoint> out;
  for (std::size_t r = 1; r < rows.size(); ++r) {
    if (rows[r].size() != 4) throw ParseError(path, "line " + std::to_string(r + 1), "needs name,x,y,z.");
    out.push_back({rows[r][0], Vec3(parseNumber(rows[r][1], path, r), parseNumber(rows[r][2], path, r),
                                    parseNumber(rows[r][3], path, r))});
  }
  return out;
}

PcaTable readPcaTable(const ResultsFolder& results) {
  const fs::path scoresPath = existing(results.dir / "pca" / "scores.csv", "pca/scores.csv");
  const fs::path variancePath = existing(results.dir / "pca" / "variance.csv", "pca/variance.csv");
  PcaTable table;
  const auto variance = readCsv(variancePath);
  for (std::size_t r = 1; r < variance.size(); ++r) {
    if (variance[r].size() < 3) throw ParseError(variancePath, "line " + std::to_string(r + 1), "needs component,eigenvalue,percent.");
    table.percent.push_back(parseNumber(variance[r][2], variancePath, r));
  }
  const auto scores = readCsv(scoresPath);
  const int components = table.componentCount();
  table.scores.resize(static_cast<Eigen::Index>(scores.empty() ? 0 : scores.size() - 1), components);
  for (std::size_t r = 1; r < scores.size(); ++r) {
    if (static_cast<int>(scores[r].size()) != 2 + components) {
      throw ParseError(scoresPath, "line " + std::to_string(r + 1), "has " + std::to_string(scores[r].size()) + " fields, expected " +
                                                                       std::to_string(2 + components) + " (id, group, one score per component).");
    }
    table.ids.push_back(scores[r][0]);
    table.groups.push_back(scores[r][1]);
    for (int c = 0; c < components; ++c) {
      table.scores(static_cast<Eigen::Index>(r - 1), c) = parseNumber(scores[r][2 + static_cast<std::size_t>(c)], scoresPath, r);
    }
  }
  return table;
}

TriangleMesh samplingSphere(const ResultsFolder& results) {
  if (results.samplingLevel < 0 || results.samplingLevel > kMaxIcosphereLevel) {
    throw InvalidInputError("report.json of '" + results.dir.string() + "' has no valid sampling_level.");
  }
  return makeIcosphere(results.samplingLevel);
}

}  // namespace ms
