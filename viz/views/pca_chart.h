#pragma once
// The PCA scatter of the paper's Fig. 4 (Specht et al. 2007) from a results folder: PC i against
// PC j, one marker shape and colour per group, the arrow from the first compared group's mean score
// to the second's, axis titles with the percent of variance. Drawn by the engine's ChartView
// (viz/render/chart_view.h, VTK 2D charts), so the CLI and the GUI show the same chart.
#include <utility>

#include "core/results/results_folder.h"
#include "viz/render/chart_view.h"

namespace ms::viz {

// Groups in the order of pca/scores.csv, markers square, circle, triangle, diamond, ... and
// Okabe-Ito colours (colour-blind safe); specimen ids as point labels (shown when showLabels).
// Throws InvalidInputError for a PC outside 1..components.
ScatterChart pcaChartFor(const ResultsFolder& results, std::pair<int, int> principalComponents, bool showLabels = false);

// Renders the chart at out's size and format (PNG exact size, SVG/PDF/EPS with text as text).
void exportPcaChart(const ScatterChart& chart, const FigureOutput& out);

}  // namespace ms::viz
