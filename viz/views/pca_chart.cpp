#include "viz/views/pca_chart.h"

#include <algorithm>
#include <cstdio>
#include <string>

#include "core/common/errors.h"

namespace ms::viz {
namespace {

// Okabe & Ito (2008), "Color Universal Design": distinguishable with every common colour-vision deficiency.
const Rgb kGroupColors[] = {{0.0, 0.447, 0.698}, {0.835, 0.369, 0.0}, {0.0, 0.620, 0.451},
                            {0.800, 0.475, 0.655}, {0.902, 0.624, 0.0}, {0.337, 0.706, 0.914}};
// The paper's squares and circles first.
const ScatterSeries::Marker kGroupMarkers[] = {ScatterSeries::Marker::Square, ScatterSeries::Marker::Circle,
                                               ScatterSeries::Marker::Triangle, ScatterSeries::Marker::Diamond,
                                               ScatterSeries::Marker::Cross, ScatterSeries::Marker::Plus};

std::string percentTitle(int pc, double percent) {
  char text[64];
  std::snprintf(text, sizeof text, "PC%d (%.1f %% of variance)", pc, percent);
  return text;
}

}  // namespace

ScatterChart pcaChartFor(const ResultsFolder& results, std::pair<int, int> pcs, bool showLabels) {
  const PcaTable pca = readPcaTable(results);
  for (int pc : {pcs.first, pcs.second}) {
    if (pc < 1 || pc > pca.componentCount()) {
      throw InvalidInputError("PC" + std::to_string(pc) + " does not exist: the PCA has " + std::to_string(pca.componentCount()) +
                              " components.");
    }
  }
  ScatterChart chart;
  chart.title = "PCA of the semilandmarks";
  chart.xTitle = percentTitle(pcs.first, pca.percent[pcs.first - 1]);
  chart.yTitle = percentTitle(pcs.second, pca.percent[pcs.second - 1]);
  chart.showLabels = showLabels;
  std::vector<std::string> groups;
  for (const std::string& g : pca.groups) {
    if (std::find(groups.begin(), groups.end(), g) == groups.end()) groups.push_back(g);
  }
  std::vector<Vec2> means;
  for (std::size_t gi = 0; gi < groups.size(); ++gi) {
    ScatterSeries series;
    series.name = groups[gi].empty() ? "(no group)" : groups[gi];
    series.color = kGroupColors[gi % std::size(kGroupColors)];
    series.marker = kGroupMarkers[gi % std::size(kGroupMarkers)];
    Vec2 sum = Vec2::Zero();
    for (std::size_t i = 0; i < pca.ids.size(); ++i) {
      if (pca.groups[i] != groups[gi]) continue;
      const Vec2 p(pca.scores(static_cast<Eigen::Index>(i), pcs.first - 1), pca.scores(static_cast<Eigen::Index>(i), pcs.second - 1));
      series.points.push_back(p);
      series.labels.push_back(pca.ids[i]);
      sum += p;
    }
    means.push_back(sum / static_cast<double>(std::max<std::size_t>(1, series.points.size())));
    chart.series.push_back(std::move(series));
  }
  if (results.comparison) {
    const auto at = [&](const std::string& g) { return std::find(groups.begin(), groups.end(), g) - groups.begin(); };
    const auto a = at(results.comparison->first), b = at(results.comparison->second);
    if (a < static_cast<long>(groups.size()) && b < static_cast<long>(groups.size())) {
      chart.arrows.emplace_back(means[static_cast<std::size_t>(a)], means[static_cast<std::size_t>(b)]);
    }
  }
  return chart;
}

void exportPcaChart(const ScatterChart& chart, const FigureOutput& out) {
  ChartView view;
  view.setViewportSize(out.width, out.height);
  view.setChart(chart);
  view.exportFigure(out);
}

}  // namespace ms::viz
