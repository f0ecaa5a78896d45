#pragma once
// Reading the output folder of `morphosphere-cli run` (docs/analysis.md, "Outputs"): report.json,
// remesh/, spheres/, means/, compare/, pca/ and the landmark tables. Everything the views and the
// figures need, read on demand; no VTK. A folder that is not a results folder, or a specimen / group
// that it does not hold, is an InvalidInputError naming what is wrong.
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "core/mesh/triangle_mesh.h"

namespace ms {

struct ResultsLandmark {
  std::string name;
  std::string description;  // from the report's template when it has one
  bool midplane = false;    // lies on the bilateral symmetry plane (template), false when unknown
};

struct ResultsSpecimen {
  std::string id;
  std::string group;
};

// A named landmark position (missing landmarks are left out).
struct LabelledPoint {
  std::string label;
  Vec3 position = Vec3::Zero();
};

struct ResultsFolder {
  std::filesystem::path dir;
  int samplingLevel = -1;
  std::vector<ResultsLandmark> landmarks;       // template order
  bool templateHasMidplane = false;             // the report names midplane landmarks
  std::vector<ResultsSpecimen> specimens;       // every specimen with a remesh, report order
  std::vector<std::string> groups;              // groups with a mean (order of the report), without "all"
  std::optional<std::pair<std::string, std::string>> comparison;  // (from, to) when compared
  // Template-named extreme landmarks (for camera presets); empty when the template names none.
  std::string anteriorLandmark, superiorLandmark;

  bool hasSpecimen(const std::string& id) const;
  bool hasGroup(const std::string& group) const;  // "all" is always there
};

// Reads <dir>/report.json. Throws InvalidInputError when `dir` is not a results folder of `run`
// (no folder, no report.json, another format, no analysis), FileError/ParseError when it is unreadable.
ResultsFolder openResultsFolder(const std::filesystem::path& dir);

// Files of the folder. Each throws InvalidInputError naming the specimen / group when absent.
std::filesystem::path remeshPath(const ResultsFolder& results, const std::string& specimen);
std::filesystem::path spherePath(const ResultsFolder& results, const std::string& specimen);
std::filesystem::path meanPath(const ResultsFolder& results, const std::string& group);  // group or "all"

TriangleMesh readRemesh(const ResultsFolder& results, const std::string& specimen);
TriangleMesh readSpecimenSphere(const ResultsFolder& results, const std::string& specimen);
TriangleMesh readMean(const ResultsFolder& results, const std::string& group);

// compare/<from>_to_<to>.ply: the to-mean with its fields (per vertex, against the from-mean).
struct ComparisonSurface {
  std::string from, to;
  TriangleMesh toMean;
  std::vector<double> normalDisplacement;
  std::vector<Vec3> tangentialDisplacement;
  std::vector<double> logAreaRatio;
};
// Throws InvalidInputError when the folder has no comparison.
ComparisonSurface readComparison(const ResultsFolder& results);
// compare/<from>_to_<to>_tps.ply: the landmark-only TPS-warped from-mean.
TriangleMesh readTpsWarp(const ResultsFolder& results);

// Landmarks of a mean (report.json, analysis.means) in the aligned unit-volume space.
std::vector<LabelledPoint> meanLandmarks(const ResultsFolder& results, const std::string& group);
// landmarks_aligned.csv row of a specimen (aligned unit-volume space).
std::vector<LabelledPoint> alignedLandmarks(const ResultsFolder& results, const std::string& specimen);
// consensus.csv: the landmarks' consensus positions on the unit sphere.
std::vector<LabelledPoint> consensusLandmarks(const ResultsFolder& results);

// pca/scores.csv + pca/variance.csv.
struct PcaTable {
  std::vector<std::string> ids, groups;
  Eigen::MatrixXd scores;        // specimens x components
  std::vector<double> percent;   // per component
  int componentCount() const { return static_cast<int>(percent.size()); }
};
PcaTable readPcaTable(const ResultsFolder& results);

// The icosphere of the folder's sampling level: the sphere positions of every remesh / mean vertex.
TriangleMesh samplingSphere(const ResultsFolder& results);

}  // namespace ms
