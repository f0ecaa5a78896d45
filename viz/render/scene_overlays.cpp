#include "viz/render/scene_props.h"

// The parts of RendererProps that follow the image: sizes scaled with its height, the scalar bar
// and its title placed (per tile), the landmark labels placed beside their anchors.
#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkCoordinate.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>
#include <vtkTextMapper.h>
#include <vtkTextProperty.h>
#include <vtkTextRenderer.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "viz/render/gpu_shaders.h"

namespace ms::viz::detail {
namespace {

// The scalar bar's box in normalized image coordinates; its title ends at kTitleRight.
constexpr double kBarBottom = 0.14;
constexpr double kBarHeight = 0.66;
constexpr double kTitleRight = 0.975;

int tickFontSizeFor(int height) { return std::max(11, static_cast<int>(std::lround(0.025 * height))); }

// The colour bar's own width and its box's (the bar and the tick labels left of it), sized from
// the font so that nothing is clipped at the image edge: labels like "-0.500" are about 3.6 em wide.
double barPixelsFor(int height) { return std::max(12.0, 0.032 * height); }
double barBoxPixelsFor(int height) { return barPixelsFor(height) + 4.2 * tickFontSizeFor(height); }

}  // namespace

double scalarBarLeftPixels(int width, int height) { return kTitleRight * width - barBoxPixelsFor(height); }

double scalarBarReservedPixels(const SceneContent& content, int width, int height) {
  if (!showsScalarBar(content) || width < 1 || height < 1) return 0.0;
  // The bar's box and a gap of 2 % of the width between the scene and the bar's labels.
  return width - (scalarBarLeftPixels(width, height) - 0.02 * width);
}

double scalarBarReservation(const SceneContent& content, int width, int height) {
  const double reserved = scalarBarReservedPixels(content, width, height);
  if (!(reserved > 0.0)) return 0.0;
  const double freeRight = width - reserved;
  // A fit puts the scene's bounding sphere within the smaller of the two half-extents.
  const double centredRight = 0.5 * width + 0.5 * std::min(width, height);
  if (centredRight <= freeRight) return 0.0;
  return std::clamp(1.0 - freeRight / width, 0.0, 0.5);
}

void RendererProps::adaptToImage(const SceneContent& content, int width, int height) {
  // Sizes are stated for a 1000-pixel-high image and scale with the height, never below legible.
  const double scale = std::max(1.0, height / 1000.0);
  ribbonWidths_.clear();
  for (auto& [id, built] : lines_) {
    const auto layer = content.lines.find(id);
    if (layer == content.lines.end()) continue;
    const double lineWidth = layer->second.style.width * scale;
    for (const auto& prop : built.props) {
      if (auto* actor = vtkActor::SafeDownCast(prop)) {
        actor->GetProperty()->SetLineWidth(static_cast<float>(lineWidth));
        if (!layer->second.style.renderAsTubes) ribbonWidths_.emplace_back(actor, lineWidth);
      }
    }
  }
  const int labelSize = std::max(12, static_cast<int>(std::lround(content.landmarkStyle.labelHeightRelative * height)));
  for (const auto& prop : landmarks_.props) {
    if (vtkTextMapper* text = landmarkLabel(prop)) text->GetTextProperty()->SetFontSize(labelSize);
  }
  labelOffset_ = labelSize / 2;
  for (const auto& prop : message_.props) {
    if (auto* text = vtkTextActor::SafeDownCast(prop)) text->GetTextProperty()->SetFontSize(std::max(14, static_cast<int>(std::lround(0.025 * height))));
  }
  const int titleSize = std::max(13, static_cast<int>(std::lround(0.03 * height)));
  const int tickSize = tickFontSizeFor(height);
  for (const auto& prop : scalarBar_.props) {
    if (auto* bar = vtkScalarBarActor::SafeDownCast(prop)) {
      bar->GetLabelTextProperty()->SetFontSize(tickSize);
    } else if (auto* title = vtkTextActor::SafeDownCast(prop)) {
      // A long title in a narrow view (a split window) gets a smaller font rather than being cut at
      // the left edge: it must fit in 95 % of the width (measured at the height's size).
      title->GetTextProperty()->SetFontSize(titleSize);
      const double textWidth = textExtent(*title).first;
      const double available = 0.95 * width;
      if (textWidth > available && textWidth > 0.0) {
        title->GetTextProperty()->SetFontSize(std::max(9, static_cast<int>(titleSize * available / textWidth)));
      }
    }
  }
}

std::pair<double, double> RendererProps::textExtent(vtkTextActor& text) {
  vtkTextProperty& font = *text.GetTextProperty();
  const int dpi = renderer_.GetRenderWindow() ? renderer_.GetRenderWindow()->GetDPI() : 72;
  std::string key = std::to_string(font.GetFontSize()) + '/' + std::to_string(dpi) + '/' +
                    std::to_string(font.GetFontFamily()) + '/' + std::to_string(font.GetBold()) +
                    std::to_string(font.GetItalic()) + '/' + (font.GetFontFile() ? font.GetFontFile() : "") + '/' +
                    (text.GetInput() ? text.GetInput() : "");
  const auto known = textExtents_.find(key);
  if (known != textExtents_.end()) return known->second;
  double box[4] = {0, 0, 0, 0};  // at the text's position: only the extent is kept
  text.GetBoundingBox(&renderer_, box);
  if (textExtents_.size() >= 256) textExtents_.clear();  // a title changed many times over
  return textExtents_[std::move(key)] = {box[1] - box[0], box[3] - box[2]};
}

std::pair<double, double> RendererProps::labelExtent(vtkTextMapper& text) const {
  int box[4] = {0, 0, 0, 0};  // the text with its background box, at its current font
  vtkTextRenderer* renderer = vtkTextRenderer::GetInstance();
  const int dpi = renderer_.GetRenderWindow() ? renderer_.GetRenderWindow()->GetDPI() : 72;
  if (!renderer || !renderer->GetBoundingBox(text.GetTextProperty(), text.GetInput() ? text.GetInput() : "", box, dpi)) {
    return {0.0, 0.0};
  }
  return {box[1] - box[0], box[3] - box[2]};
}

std::size_t RendererProps::labelCount(vtkProp* label) const {
  std::size_t index = 0;
  for (const auto& prop : landmarks_.props) {
    if (prop.Get() == label) return index;
    if (landmarkLabel(prop)) ++index;
  }
  return index;
}

void RendererProps::placeLabels(const SceneContent& content, const std::vector<std::optional<Vec2>>& anchors, int fullWidth,
                                int fullHeight, int x0, int y0) {
  labelShown_.clear();
  std::size_t next = 0;  // label actors follow the landmarks with labels, in order
  std::vector<vtkProp*> labels;
  for (const auto& prop : landmarks_.props) {
    if (landmarkLabel(prop)) labels.push_back(prop);
  }
  std::vector<std::pair<Vec2, Vec2>> placed;  // boxes (lower left, upper right) of the labels so far
  if (barBox_) placed.push_back(*barBox_);     // and the scalar bar with its tick labels
  for (std::size_t i = 0; i < content.landmarks.size() && i < anchors.size(); ++i) {
    if (!content.landmarkStyle.showLabels || content.landmarks[i].label.empty()) continue;
    if (next >= labels.size()) break;
    auto* label = static_cast<vtkActor2D*>(labels[next++]);
    const bool shown = anchors[i].has_value();
    labelShown_.push_back(shown);
    label->SetVisibility(shown);
    if (!shown) continue;
    const auto [w, h] = labelExtent(*landmarkLabel(label));
    // Above right, above left, below right, below left of the anchor: the first that lies inside the
    // image and over no label placed before; else the one overlapping least (clamped into the image).
    const double margin = 2.0;
    const Vec2 a = *anchors[i];
    const double o = labelOffset_;
    const std::array<Vec2, 4> candidates{Vec2(a.x() + o, a.y() + o), Vec2(a.x() - o - w, a.y() + o),
                                         Vec2(a.x() + o, a.y() - o - h), Vec2(a.x() - o - w, a.y() - o - h)};
    double bestCost = std::numeric_limits<double>::infinity();
    Vec2 best = candidates[0];
    for (const Vec2& c : candidates) {
      const Vec2 lo(std::clamp(c.x(), margin, std::max(margin, fullWidth - margin - w)),
                    std::clamp(c.y(), margin, std::max(margin, fullHeight - margin - h)));
      double cost = (lo - c).norm() * h;  // moved by the clamp: would sit off its anchor
      for (const auto& [pLo, pHi] : placed) {
        const double ox = std::min(lo.x() + w, pHi.x()) - std::max(lo.x(), pLo.x());
        const double oy = std::min(lo.y() + h, pHi.y()) - std::max(lo.y(), pLo.y());
        if (ox > 0 && oy > 0) cost += ox * oy;
      }
      if (cost < bestCost - 1e-9) {
        bestCost = cost;
        best = lo;
      }
    }
    placed.emplace_back(best, best + Vec2(w, h));
    label->SetPosition(best.x() - x0, best.y() - y0);
  }
}

void RendererProps::setTextVisible(bool visible) {
  for (const auto& prop : landmarks_.props) {
    if (landmarkLabel(prop)) prop->SetVisibility(visible && labelShown_[labelCount(prop)]);
  }
  for (const auto& prop : scalarBar_.props) {
    if (auto* bar = vtkScalarBarActor::SafeDownCast(prop)) {
      bar->SetDrawTickLabels(visible);
    } else {
      prop->SetVisibility(visible);
    }
  }
}

void RendererProps::placeOverlays(int fullWidth, int fullHeight, int x0, int y0, int tileWidth, int tileHeight) {
  // Normalized positions of the full image, re-expressed in the tile's normalized viewport.
  const auto toTileX = [&](double u) { return (u * fullWidth - x0) / tileWidth; };
  const auto toTileY = [&](double v) { return (v * fullHeight - y0) / tileHeight; };
  for (const auto& [actor, lineWidth] : ribbonWidths_) setRibbonGeometry(*actor, tileWidth, tileHeight, lineWidth);
  barBox_.reset();
  for (const auto& prop : scalarBar_.props) {
    if (auto* bar = vtkScalarBarActor::SafeDownCast(prop)) {
      const double barPixels = barPixelsFor(fullHeight);
      const double boxPixels = barBoxPixelsFor(fullHeight);
      const double left = scalarBarLeftPixels(fullWidth, fullHeight) / fullWidth;
      bar->GetPositionCoordinate()->SetValue(toTileX(left), toTileY(kBarBottom));
      bar->SetWidth(boxPixels / tileWidth);
      bar->SetHeight(kBarHeight * fullHeight / tileHeight);
      bar->SetBarRatio(barPixels / boxPixels);
      barBox_ = std::make_pair(Vec2(left * fullWidth, kBarBottom * fullHeight),
                               Vec2(kTitleRight * fullWidth, (kBarBottom + kBarHeight) * fullHeight));
    } else if (auto* title = vtkTextActor::SafeDownCast(prop)) {
      title->GetPositionCoordinate()->SetValue(toTileX(kTitleRight), toTileY(kBarBottom + kBarHeight + 0.02));
    }
  }
}

}  // namespace ms::viz::detail
