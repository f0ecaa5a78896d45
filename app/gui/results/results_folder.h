#pragma once
// A results folder written by `run` (docs/correspondence.md, docs/analysis.md), read for the GUI:
// the report, the group comparison's meshes and fields, the PCA scores and PC shapes. Meshes are
// read on demand (they are 160k vertices at level 7). Qt-free.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/mesh/triangle_mesh.h"
#include "core/results/results_folder.h"

namespace ms::gui {

struct PcaScores {
  std::vector<std::string> ids;
  std::vector<std::string> groups;
  std::vector<std::vector<double>> scores;  // [specimen][component]
  std::vector<double> percent;              // explained variance of each component
  int componentCount() const { return static_cast<int>(percent.size()); }
};

struct ResultsFolder {
  std::filesystem::path folder;
  ms::ResultsFolder core;  // core/results' reading of the folder, as viz/views takes it
  nlohmann::json report;
  std::vector<std::string> specimenIds;  // the analysed ones (remesh/<id>.ply)
  std::optional<std::string> compareFrom, compareTo;  // the group comparison, when the run made one
  PcaScores pca;
  double pcShapeStandardDeviations = 0.0;  // pca/PCk_plus.ply = mean + K·sd·v_k

  std::filesystem::path meanMesh(const std::string& group) const;     // means/<group>.ply ("all": grand mean)
  std::filesystem::path comparisonMesh() const;                        // compare/<from>_to_<to>.ply (with fields)
  std::filesystem::path tpsMesh() const;                               // compare/<from>_to_<to>_tps.ply
  std::filesystem::path remesh(const std::string& id) const;           // remesh/<id>.ply (the specimen's own coordinates)
  std::filesystem::path semilandmarks() const;                         // semilandmarks.csv (aligned, unit volume)
  std::filesystem::path sphere(const std::string& id) const;           // spheres/<id>.ply
  std::filesystem::path pcShape(int component, bool plus) const;       // component from 0
};

// Through core's openResultsFolder: InvalidInputError naming the folder and what is missing when
// it is not a finished run.
ResultsFolder openResultsFolder(const std::filesystem::path& folder);

// A results mesh (PLY); FileError / InvalidInputError naming the file.
TriangleMesh readResultsMesh(const std::filesystem::path& path);
// One specimen's row of semilandmarks.csv: its remesh vertices in the aligned unit-volume space of
// the means and landmarks_aligned.csv (docs/analysis.md). FileError when unreadable,
// InvalidInputError naming the file when the specimen has no row or a row is malformed.
std::vector<Vec3> readAlignedSemilandmarks(const std::filesystem::path& csv, const std::string& id);
// A vertex field of a results mesh (e.g. compare/*.ply's "normal_displacement"); InvalidInputError if absent.
std::vector<double> readResultsField(const std::filesystem::path& path, const std::string& field);

}  // namespace ms::gui
