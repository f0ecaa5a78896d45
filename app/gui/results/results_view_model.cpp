#include "app/gui/results/results_view_model.h"

#include <cmath>
#include <cstdio>

#include "core/analysis/morph.h"
#include "core/common/errors.h"

namespace ms::gui {

const char* resultsFieldName(ResultsField field) {
  switch (field) {
    case ResultsField::NormalDisplacement: return "Normal displacement";
    case ResultsField::TangentialDisplacement: return "Tangential displacement";
    case ResultsField::LogAreaRatio: return "Growth (log area ratio)";
    case ResultsField::None: break;
  }
  return "None";
}

ResultsViewModel::ResultsViewModel(ResultsFolder folder) : folder_(std::move(folder)) {
  if (!hasComparison()) options_.shape = folder_.pca.componentCount() > 0 ? ResultsShape::PcShape : ResultsShape::Specimen;
  if (!folder_.specimenIds.empty()) options_.specimen = folder_.specimenIds.front();
}

void ResultsViewModel::setOptions(const ResultsViewOptions& options) {
  if ((options.shape == ResultsShape::GroupMorph) && !hasComparison())
    throw InvalidInputError("This run has no group comparison (report.json: analysis.comparison is null).");
  if (options.shape == ResultsShape::PcShape &&
      (options.component < 0 || options.component >= folder_.pca.componentCount()))
    throw InvalidInputError("There is no principal component " + std::to_string(options.component + 1) + ".");
  options_ = options;
}

bool ResultsViewModel::sameMeshAs(const ResultsViewOptions& other) const {
  // Every shape of one run shares the icosphere connectivity, except a specimen's sphere (its own mesh).
  const bool sphereA = options_.shape == ResultsShape::SpecimenSphere;
  const bool sphereB = other.shape == ResultsShape::SpecimenSphere;
  return sphereA == sphereB && (!sphereA || options_.specimen == other.specimen);
}

const TriangleMesh& ResultsViewModel::cached(const std::filesystem::path& path) {
  auto it = meshes_.find(path);
  if (it == meshes_.end()) it = meshes_.emplace(path, readResultsMesh(path)).first;
  return it->second;
}

const TriangleMesh& ResultsViewModel::mesh() {
  switch (options_.shape) {
    case ResultsShape::GroupMorph: return cached(folder_.meanMesh(*folder_.compareFrom));
    case ResultsShape::PcShape: return cached(folder_.pcShape(options_.component, true));
    case ResultsShape::Specimen: return cached(folder_.remesh(options_.specimen));
    case ResultsShape::SpecimenSphere: return cached(folder_.sphere(options_.specimen));
  }
  throw InvalidInputError("unknown results shape");
}

std::vector<Vec3> ResultsViewModel::positions() {
  switch (options_.shape) {
    case ResultsShape::GroupMorph:
      return morphPositions(cachedPositions(folder_.meanMesh(*folder_.compareFrom)),
                            cachedPositions(folder_.meanMesh(*folder_.compareTo)), options_.t);
    case ResultsShape::PcShape: {
      const double k = folder_.pcShapeStandardDeviations;
      if (!(k > 0.0)) throw InvalidInputError("report.json gives no pc_shape_standard_deviations.");
      // plus/minus = mean ± K·sd·v: linear in the multiple, so k·sd is the morph at (k/K + 1)/2.
      return morphPositions(cachedPositions(folder_.pcShape(options_.component, false)),
                            cachedPositions(folder_.pcShape(options_.component, true)),
                            (options_.standardDeviations / k + 1.0) / 2.0);
    }
    case ResultsShape::Specimen: {
      // In the aligned space of the means and the landmarks (the remesh file is in the specimen's own).
      auto it = aligned_.find(options_.specimen);
      if (it == aligned_.end())
        it = aligned_.emplace(options_.specimen, readAlignedSemilandmarks(folder_.semilandmarks(), options_.specimen)).first;
      if (it->second.size() != mesh().vertices.size())
        throw InvalidInputError(folder_.semilandmarks().string() + " has " + std::to_string(it->second.size()) +
                                " semilandmarks for " + options_.specimen + ", its remesh " +
                                std::to_string(mesh().vertices.size()) + " vertices.");
      return it->second;
    }
    case ResultsShape::SpecimenSphere: return mesh().vertices;
  }
  return {};
}

std::optional<ResultsFieldValues> ResultsViewModel::field() {
  if (options_.field == ResultsField::None || options_.shape != ResultsShape::GroupMorph) return std::nullopt;
  auto it = fields_.find(options_.field);
  if (it == fields_.end()) {
    const auto path = folder_.comparisonMesh();
    std::vector<double> values;
    if (options_.field == ResultsField::TangentialDisplacement) {
      const auto x = readResultsField(path, "tangential_x");
      const auto y = readResultsField(path, "tangential_y");
      const auto z = readResultsField(path, "tangential_z");
      values.resize(x.size());
      for (std::size_t i = 0; i < x.size(); ++i) values[i] = std::sqrt(x[i] * x[i] + y[i] * y[i] + z[i] * z[i]);
    } else {
      values = readResultsField(path, options_.field == ResultsField::NormalDisplacement ? "normal_displacement"
                                                                                      : "log_area_ratio");
    }
    it = fields_.emplace(options_.field, std::move(values)).first;
  }
  ResultsFieldValues out;
  out.values = it->second;
  // The meshes are unit-volume Procrustes shapes (docs/analysis.md): lengths are in units of the
  // cube root of the volume, not millimetres.
  const char* units = "unit vol.";
  switch (options_.field) {
    case ResultsField::NormalDisplacement:
      out.title = "Normal displacement";  // short: the bar sits beside the surface; the caption says the rest
      out.units = units;
      out.signedField = true;
      out.automaticMap = viz::ColorMap::GreenRed;  // red outward, as the paper's Fig. 6 and render
      break;
    case ResultsField::TangentialDisplacement:
      out.title = "Tangential displacement";
      out.units = units;
      break;
    default:
      out.title = "Growth, log area ratio";
      out.signedField = true;
      out.automaticMap = viz::ColorMap::PurpleYellow;
      break;
  }
  return out;
}

std::string ResultsViewModel::caption() const {
  char text[256];
  switch (options_.shape) {
    case ResultsShape::GroupMorph:
      std::snprintf(text, sizeof text, "Morph %s \u2192 %s, t = %.2f", folder_.compareFrom->c_str(),
                    folder_.compareTo->c_str(), options_.t);
      break;
    case ResultsShape::PcShape:
      std::snprintf(text, sizeof text, "PC%d at %+.1f SD", options_.component + 1, options_.standardDeviations);
      break;
    case ResultsShape::Specimen: std::snprintf(text, sizeof text, "Specimen %s (remesh, aligned)", options_.specimen.c_str()); break;
    case ResultsShape::SpecimenSphere:
      std::snprintf(text, sizeof text, "Specimen %s on the sphere", options_.specimen.c_str());
      break;
  }
  return text;
}

}  // namespace ms::gui
