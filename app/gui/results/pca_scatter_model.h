#pragma once
// The PCA scatter of a run (pca/scores.csv): which two components are plotted, where each
// specimen lands in the plot's pixel frame, and which point is under the pointer. Qt-free, so the
// hit test that a click or hover relies on is tested without a display.
#include <optional>
#include <string>
#include <vector>

#include "app/gui/results/results_folder.h"
#include "core/mesh/triangle_mesh.h"

namespace ms::gui {

struct PlotFrame {  // the data area in widget pixels (origin top-left)
  double left = 0, top = 0, width = 1, height = 1;
};

class PcaScatterModel {
public:
  explicit PcaScatterModel(PcaScores scores);

  // Components from 0; throws InvalidInputError for one the run does not have.
  void setComponents(int x, int y);
  int xComponent() const { return x_; }
  int yComponent() const { return y_; }
  const PcaScores& scores() const { return scores_; }
  const std::vector<std::string>& groups() const { return groups_; }  // distinct, in first-seen order
  int groupIndex(int specimen) const { return groupOfSpecimen_[specimen]; }
  std::string axisTitle(bool xAxis) const;  // "PC1 (42.0 %)"

  // Data bounds with a 8 % margin, and the zero lines inside them.
  double minX() const { return minX_; }
  double maxX() const { return maxX_; }
  double minY() const { return minY_; }
  double maxY() const { return maxY_; }
  Vec2 toPixel(int specimen, const PlotFrame& frame) const;
  // The specimen whose point is nearest (x, y) within `radius` pixels.
  std::optional<int> pointAt(double x, double y, const PlotFrame& frame, double radius) const;

private:
  void updateBounds();
  PcaScores scores_;
  std::vector<std::string> groups_;
  std::vector<int> groupOfSpecimen_;
  int x_ = 0, y_ = 1;
  double minX_ = -1, maxX_ = 1, minY_ = -1, maxY_ = 1;
};

}  // namespace ms::gui
