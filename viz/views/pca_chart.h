#pragma once
// The PCA scatter of the paper's Fig. 4 (Specht et al. 2007): PC i against PC j, one marker shape
// and colour per group, the arrow from the first compared group's mean to the second's, axis titles
// with the percent of variance. Drawn with VTK's 2D charts (vtkChartXY), offscreen, as PNG or as
// SVG/PDF/EPS with text as text.
#include <string>
#include <utility>
#include <vector>

#include "core/results/results_folder.h"
#include "viz/render/figure_output.h"
#include "viz/render/scene_view.h"

namespace ms::viz {

enum class ScatterMarker { Square, Circle, Diamond, Cross, Plus };

struct ScatterSeries {
  std::string name;
  std::vector<Vec2> points;
  std::vector<std::string> labels;  // one per point (specimen ids)
  Rgb color;
  ScatterMarker marker = ScatterMarker::Circle;
};

struct ScatterChart {
  std::string title, xTitle, yTitle;
  std::vector<ScatterSeries> series;
  std::vector<std::pair<Vec2, Vec2>> arrows;  // from, to (data coordinates)
  bool showLabels = false;                    // point labels beside the markers
};

// The chart of a results folder: groups in the order of pca/scores.csv, markers square, circle,
// diamond, ... and Okabe-Ito colours (colour-blind safe), the arrow between the compared groups'
// mean scores. Throws InvalidInputError for a PC outside 1..components.
ScatterChart pcaChartFor(const ResultsFolder& results, std::pair<int, int> principalComponents, bool showLabels = false);

// Renders the chart offscreen at out's size; PNG or vector as out.format. Atomic.
void exportPcaChart(const ScatterChart& chart, const FigureOutput& out);

// The chart's pixels (RGB, top row first) at this size, for tests and contact sheets.
RgbImage renderPcaChart(const ScatterChart& chart, int width, int height);

}  // namespace ms::viz
