#include "app/gui/results/pca_scatter_model.h"

#include <algorithm>
#include <cstdio>

#include "core/common/errors.h"

namespace ms::gui {

PcaScatterModel::PcaScatterModel(PcaScores scores) : scores_(std::move(scores)) {
  for (const std::string& g : scores_.groups) {
    auto it = std::find(groups_.begin(), groups_.end(), g);
    if (it == groups_.end()) it = groups_.insert(groups_.end(), g);
    groupOfSpecimen_.push_back(static_cast<int>(it - groups_.begin()));
  }
  y_ = scores_.componentCount() > 1 ? 1 : 0;
  updateBounds();
}

void PcaScatterModel::setComponents(int x, int y) {
  const int n = scores_.componentCount();
  if (x < 0 || y < 0 || x >= n || y >= n)
    throw InvalidInputError("The run has " + std::to_string(n) + " principal components; PC" +
                            std::to_string(std::max(x, y) + 1) + " does not exist.");
  x_ = x;
  y_ = y;
  updateBounds();
}

std::string PcaScatterModel::axisTitle(bool xAxis) const {
  const int c = xAxis ? x_ : y_;
  char text[64];
  std::snprintf(text, sizeof text, "PC%d (%.1f %%)", c + 1, c < scores_.componentCount() ? scores_.percent[c] : 0.0);
  return text;
}

void PcaScatterModel::updateBounds() {
  if (scores_.scores.empty() || scores_.componentCount() == 0) return;
  minX_ = maxX_ = scores_.scores[0][x_];
  minY_ = maxY_ = scores_.scores[0][y_];
  for (const auto& row : scores_.scores) {
    minX_ = std::min(minX_, row[x_]);
    maxX_ = std::max(maxX_, row[x_]);
    minY_ = std::min(minY_, row[y_]);
    maxY_ = std::max(maxY_, row[y_]);
  }
  // Keep the origin (the grand mean) in view; pad so no point sits on the frame.
  minX_ = std::min(minX_, 0.0);
  maxX_ = std::max(maxX_, 0.0);
  minY_ = std::min(minY_, 0.0);
  maxY_ = std::max(maxY_, 0.0);
  const double padX = std::max(1e-12, 0.08 * (maxX_ - minX_));
  const double padY = std::max(1e-12, 0.08 * (maxY_ - minY_));
  minX_ -= padX;
  maxX_ += padX;
  minY_ -= padY;
  maxY_ += padY;
}

Vec2 PcaScatterModel::toPixel(int specimen, const PlotFrame& frame) const {
  const auto& row = scores_.scores[specimen];
  return Vec2(frame.left + (row[x_] - minX_) / (maxX_ - minX_) * frame.width,
              frame.top + (maxY_ - row[y_]) / (maxY_ - minY_) * frame.height);
}

std::optional<int> PcaScatterModel::pointAt(double x, double y, const PlotFrame& frame, double radius) const {
  std::optional<int> best;
  double bestDistance = radius;
  for (int i = 0; i < static_cast<int>(scores_.scores.size()); ++i) {
    const double d = (toPixel(i, frame) - Vec2(x, y)).norm();
    if (d <= bestDistance) {
      bestDistance = d;
      best = i;
    }
  }
  return best;
}

}  // namespace ms::gui
