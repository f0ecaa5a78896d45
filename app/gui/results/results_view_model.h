#pragma once
// Which results shape the window shows and how: a Qt-free model the results panel edits and the
// 3D view follows, tested without a display. The group morph and its TPS counterpart are drawn by
// viz::MorphView (ResultsScene); for the other shapes the geometry comes from core (morphPositions)
// and the model only chooses the inputs:
//   group morph   (1 − t)·mean(from) + t·mean(to)            (compare/, t in [0, 1])
//   PC shape      mean + k·sd·v_c = morph(minus, plus, (k/K + 1)/2), K = the files' multiple of sd
//   specimen      its row of semilandmarks.csv on the remesh's connectivity, or its sphere spheres/<id>.ply
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "app/gui/results/results_folder.h"
#include "core/mesh/triangle_mesh.h"
#include "viz/render/color_map.h"

namespace ms::gui {

enum class ResultsShape { GroupMorph, PcShape, Specimen, SpecimenSphere };
enum class ResultsField { None, NormalDisplacement, TangentialDisplacement, LogAreaRatio };

struct ResultsViewOptions {
  ResultsShape shape = ResultsShape::GroupMorph;
  double t = 1.0;              // morph parameter
  int component = 0;           // PC, from 0
  double standardDeviations = 2.0;  // k, signed
  std::string specimen;
  ResultsField field = ResultsField::NormalDisplacement;
  std::optional<double> rangeLow, rangeHigh;  // colour range; default: the field's own (symmetric for signed ones)
  std::optional<viz::ColorMap> colorMap;      // default: the field's automaticMap
};

// A field as the view colours it.
struct ResultsFieldValues {
  std::string title;
  std::string units;
  std::vector<double> values;
  bool signedField = false;  // diverging map centred on zero
  viz::ColorMap automaticMap = viz::ColorMap::Viridis;  // the map `render` uses for it
};

class ResultsViewModel {
public:
  explicit ResultsViewModel(ResultsFolder folder);

  const ResultsFolder& folder() const { return folder_; }
  const ResultsViewOptions& options() const { return options_; }
  void setOptions(const ResultsViewOptions& options);
  bool hasComparison() const { return folder_.compareFrom.has_value(); }
  // False when the shown mesh (connectivity) changes with the options: the view must rebuild it.
  bool sameMeshAs(const ResultsViewOptions& other) const;

  // The shown surface: connectivity and current positions.
  const TriangleMesh& mesh();
  std::vector<Vec3> positions();
  // The colour field on the shown surface, nullopt for None or where it is undefined (PC shapes,
  // specimens have no comparison field).
  std::optional<ResultsFieldValues> field();
  // A short caption of what is shown ("Morph young → adult, t = 0.50").
  std::string caption() const;

private:
  const TriangleMesh& cached(const std::filesystem::path& path);
  const std::vector<Vec3>& cachedPositions(const std::filesystem::path& path) { return cached(path).vertices; }

  ResultsFolder folder_;
  ResultsViewOptions options_;
  std::map<std::filesystem::path, TriangleMesh> meshes_;
  std::map<ResultsField, std::vector<double>> fields_;
  std::map<std::string, std::vector<Vec3>> aligned_;  // specimens' semilandmarks (aligned space)
};

const char* resultsFieldName(ResultsField field);  // for menus and settings

}  // namespace ms::gui
