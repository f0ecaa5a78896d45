#include "viz/views/pca_chart.h"

#include <vtkAxis.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkPlotPoints.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "core/common/errors.h"
#include "viz/render/figure_writer.h"
#include "viz/render/x_display.h"

namespace ms::viz {
namespace {

// Okabe & Ito (2008), "Color Universal Design": distinguishable with every common colour-vision deficiency.
const Rgb kGroupColors[] = {{0.0, 0.447, 0.698}, {0.835, 0.369, 0.0}, {0.0, 0.620, 0.451},
                            {0.800, 0.475, 0.655}, {0.902, 0.624, 0.0}, {0.337, 0.706, 0.914}};
const ScatterMarker kGroupMarkers[] = {ScatterMarker::Square, ScatterMarker::Circle, ScatterMarker::Diamond,
                                       ScatterMarker::Cross, ScatterMarker::Plus};

int vtkMarker(ScatterMarker marker) {
  switch (marker) {
    case ScatterMarker::Square:
      return vtkPlotPoints::SQUARE;
    case ScatterMarker::Circle:
      return vtkPlotPoints::CIRCLE;
    case ScatterMarker::Diamond:
      return vtkPlotPoints::DIAMOND;
    case ScatterMarker::Cross:
      return vtkPlotPoints::CROSS;
    case ScatterMarker::Plus:
      return vtkPlotPoints::PLUS;
  }
  return vtkPlotPoints::CIRCLE;
}

unsigned char byte(double v) { return static_cast<unsigned char>(std::clamp(v, 0.0, 1.0) * 255.0 + 0.5); }

std::string percentTitle(int pc, double percent) {
  char text[64];
  std::snprintf(text, sizeof text, "PC%d (%.1f %% of variance)", pc, percent);
  return text;
}

// A two-column table (x, y) for one plot.
vtkSmartPointer<vtkTable> pointTable(const std::vector<Vec2>& points, const std::string& name) {
  auto table = vtkSmartPointer<vtkTable>::New();
  vtkNew<vtkFloatArray> x, y;
  x->SetName("x");
  y->SetName(name.empty() ? " " : name.c_str());
  for (const Vec2& p : points) {
    x->InsertNextValue(static_cast<float>(p.x()));
    y->InsertNextValue(static_cast<float>(p.y()));
  }
  table->AddColumn(x);
  table->AddColumn(y);
  return table;
}

struct ChartScene {
  // An X connection owned for the chart's lifetime (as SceneView does, x_display.h): Xvfb resets
  // when its last client leaves, and a window opening its own connection then may find none.
  std::shared_ptr<void> display;
  vtkNew<vtkContextView> view;
  vtkNew<vtkChartXY> chart;
  std::vector<vtkSmartPointer<vtkTable>> tables;
};

void build(ChartScene& s, const ScatterChart& c, int width, int height) {
  std::string whyNot;
  s.display = detail::openXDisplay(&whyNot);
  if (!s.display) throw Error("The PCA chart needs an X display: " + whyNot);
  s.view->GetRenderWindow()->SetDisplayId(s.display.get());
  // No interactor: offscreen charts take no input.
  s.view->SetInteractor(nullptr);
  s.view->GetRenderWindow()->SetInteractor(nullptr);
  s.view->GetRenderWindow()->SetOffScreenRendering(1);
  s.view->GetRenderWindow()->SetSize(width, height);
  s.view->GetRenderer()->SetBackground(1.0, 1.0, 1.0);
  s.view->GetScene()->AddItem(s.chart);
  // Text sizes follow the image: readable in a 600 px preview and a 4000 px print alike.
  const int base = std::max(12, height / 40);
  s.chart->SetTitle(c.title);
  s.chart->GetTitleProperties()->SetFontSize(base + base / 3);
  s.chart->GetTitleProperties()->SetColor(0.1, 0.1, 0.1);
  for (int a : {vtkAxis::BOTTOM, vtkAxis::LEFT}) {
    vtkAxis* axis = s.chart->GetAxis(a);
    axis->SetTitle(a == vtkAxis::BOTTOM ? c.xTitle : c.yTitle);
    axis->GetTitleProperties()->SetFontSize(base);
    axis->GetTitleProperties()->SetColor(0.1, 0.1, 0.1);
    axis->GetTitleProperties()->BoldOff();
    axis->GetLabelProperties()->SetFontSize(base * 4 / 5);
    axis->GetLabelProperties()->SetColor(0.15, 0.15, 0.15);
    axis->GetGridPen()->SetColor(220, 220, 220);
  }
  const double markerSize = std::max(6.0, height / 70.0);
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
  for (const ScatterSeries& series : c.series) {
    auto table = pointTable(series.points, series.name);
    s.tables.push_back(table);
    vtkPlot* plot = s.chart->AddPlot(vtkChart::POINTS);
    plot->SetInputData(table, 0, 1);
    plot->SetColor(byte(series.color.r), byte(series.color.g), byte(series.color.b), 255);
    plot->SetLabel(series.name);
    auto* points = vtkPlotPoints::SafeDownCast(plot);
    points->SetMarkerStyle(vtkMarker(series.marker));
    points->SetMarkerSize(static_cast<float>(markerSize));
    plot->SetWidth(static_cast<float>(std::max(1.5, height / 500.0)));
    if (!series.labels.empty()) {
      vtkNew<vtkStringArray> labels;
      for (const std::string& l : series.labels) labels->InsertNextValue(l);
      plot->SetIndexedLabels(labels);
      plot->SetTooltipLabelFormat("{i}: ({x}, {y})");
    }
    for (const Vec2& p : series.points) {
      for (int k = 0; k < 2; ++k) {
        lo[k] = std::min(lo[k], p[k]);
        hi[k] = std::max(hi[k], p[k]);
      }
    }
  }
  // Arrows: a shaft and a two-stroke head sized in screen proportions of the data range.
  for (const auto& [from, to] : c.arrows) {
    const Vec2 d = to - from;
    const double spanX = std::max(hi[0] - lo[0], 1e-12), spanY = std::max(hi[1] - lo[1], 1e-12);
    const Vec2 dn(d.x() / spanX, d.y() / spanY);  // direction in normalized chart units
    const double length = dn.norm();
    if (!(length > 0.0)) continue;
    const Vec2 u = dn / length, n(-u.y(), u.x());
    const double head = 0.05;
    auto back = [&](double side) {
      const Vec2 q = Vec2(to.x() / spanX, to.y() / spanY) - head * u + side * 0.5 * head * n;
      return Vec2(q.x() * spanX, q.y() * spanY);
    };
    auto table = pointTable({from, to, back(1.0), to, back(-1.0)}, "arrow");
    s.tables.push_back(table);
    vtkPlot* line = s.chart->AddPlot(vtkChart::LINE);
    line->SetInputData(table, 0, 1);
    line->SetColor(30, 30, 30, 255);
    line->SetWidth(static_cast<float>(std::max(2.0, height / 350.0)));
    line->SetLegendVisibility(false);
  }
  // Axis ranges with a margin, so no marker sits on the frame.
  for (int k = 0; k < 2; ++k) {
    if (lo[k] > hi[k]) lo[k] = -1, hi[k] = 1;
    const double pad = 0.08 * std::max(hi[k] - lo[k], 1e-9);
    vtkAxis* axis = s.chart->GetAxis(k == 0 ? vtkAxis::BOTTOM : vtkAxis::LEFT);
    axis->SetBehavior(vtkAxis::FIXED);
    axis->SetRange(lo[k] - pad, hi[k] + pad);
  }
  s.chart->SetShowLegend(true);
  s.chart->GetLegend()->GetLabelProperties()->SetFontSize(base * 4 / 5);
  s.chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::RIGHT);
  s.chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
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

RgbImage renderPcaChart(const ScatterChart& chart, int width, int height) {
  ChartScene scene;
  build(scene, chart, width, height);
  vtkRenderWindow* window = scene.view->GetRenderWindow();
  window->Render();
  vtkNew<vtkUnsignedCharArray> pixels;
  window->GetPixelData(0, 0, width - 1, height - 1, 0, pixels);
  RgbImage image{width, height, std::vector<std::uint8_t>(3 * static_cast<std::size_t>(width) * height)};
  for (int y = 0; y < height; ++y) {
    std::copy_n(pixels->GetPointer(3 * static_cast<vtkIdType>(height - 1 - y) * width), 3 * width,
                image.pixels.begin() + 3 * static_cast<std::ptrdiff_t>(y) * width);
  }
  return image;
}

void exportPcaChart(const ScatterChart& chart, const FigureOutput& out) {
  if (out.width < 1 || out.height < 1 || out.width > kMaxFigureSide || out.height > kMaxFigureSide) {
    throw InvalidInputError("The figure size must be 1 to " + std::to_string(kMaxFigureSide) + " pixels on each side.");
  }
  if (out.format != FigureOutput::Format::Png) {
    ChartScene scene;
    build(scene, chart, out.width, out.height);
    scene.view->GetRenderWindow()->Render();
    detail::writeVectorFigure(out, *scene.view->GetRenderWindow());
    return;
  }
  RgbImage image = renderPcaChart(chart, out.width, out.height);
  detail::writePng(out, image.pixels, 3, false);
}

}  // namespace ms::viz
