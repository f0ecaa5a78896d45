#pragma once
// ChartView: 2D scatter charts (e.g. PC i against PC j, the method paper's Fig. 4) with VTK's
// charts: groups as marker shape and colour, optional point labels, arrows between points (group
// mean to group mean), axis titles. Renders into a native window or offscreen, exports through
// the same FigureOutput as SceneView (PNG, or SVG/PDF/EPS with text as text), and hit-tests
// points for hover and click. No VTK type appears here.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/mesh/triangle_mesh.h"
#include "viz/render/color_map.h"
#include "viz/render/figure_output.h"
#include "viz/render/scene_view.h"

namespace ms::viz {

struct ScatterSeries {
  enum class Marker { Circle, Square, Triangle, Diamond, Cross, Plus };
  std::string name;                 // legend entry
  std::vector<Vec2> points;
  std::vector<std::string> labels;  // empty, or one per point
  Rgb color{0.12, 0.47, 0.71};
  Marker marker = Marker::Circle;
};

struct ScatterChart {
  std::string title;
  std::string xTitle;  // e.g. "PC 1 (42.1 %)"
  std::string yTitle;
  std::vector<ScatterSeries> series;
  std::vector<std::pair<Vec2, Vec2>> arrows;  // from, to (data coordinates)
  Rgb arrowColor{0.1, 0.1, 0.1};
  bool showLabels = false;
  bool showLegend = true;
};

class ChartView {
public:
  ChartView();
  ~ChartView();
  ChartView(const ChartView&) = delete;
  ChartView& operator=(const ChartView&) = delete;

  // Throws InvalidInputError for non-finite points or a label count that is neither 0 nor the
  // point count.
  void setChart(const ScatterChart& chart);
  const ScatterChart& chart() const;

  // Same conventions as SceneView: device-pixel viewport, logical coordinates with origin top-left.
  void setViewportSize(int width, int height);
  void setDevicePixelRatio(double ratio);
  void attachToNativeWindow(std::uintptr_t windowId, int width, int height);
  void resizeWindow(int width, int height);
  void detachFromWindow();
  bool isAttached() const;
  void render();

  // The point (series index, point index) whose marker is under (x, y), nearest first; nullopt
  // when none is within the marker radius (plus 3 pixels).
  std::optional<std::pair<int, int>> pointAt(double x, double y) const;
  // Logical pixel of a data point at the current viewport size.
  std::optional<Vec2> dataToDisplay(const Vec2& point) const;

  RgbImage renderImage(int width, int height) const;
  void exportFigure(const FigureOutput& out) const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The one figure-export entry point of viz for both kinds of view (the GUI dialog and `render`).
inline void exportFigure(const SceneView& view, const FigureOutput& out) { view.exportFigure(out); }
inline void exportFigure(const ChartView& view, const FigureOutput& out) { view.exportFigure(out); }

}  // namespace ms::viz
