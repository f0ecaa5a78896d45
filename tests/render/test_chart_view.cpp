// ChartView: markers are drawn where the chart's axes put their data points (marker centroids
// measured in the image), hit-testing finds them, the arrow and the triangle markers of the
// overlay land on their points, and the SVG export keeps the axis titles as text.
#include <gtest/gtest.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "core/common/errors.h"
#include "tests/render/image_compare.h"
#include "tests/render/require_display.h"
#include "viz/render/chart_view.h"

namespace {

using ms::Vec2;
using ms::viz::ChartView;
using ms::viz::RgbImage;
using ms::viz::ScatterChart;
using ms::viz::ScatterSeries;

ScatterChart sampleChart() {
  ScatterChart chart;
  chart.title = "Shape space";
  chart.xTitle = "PC 1 (41.5 %)";
  chart.yTitle = "PC 2 (17.2 %)";
  ScatterSeries red;
  red.name = "Group A";
  red.color = {0.85, 0.1, 0.1};
  red.marker = ScatterSeries::Marker::Circle;
  red.points = {Vec2(-2, -1), Vec2(0, 1), Vec2(2, -1)};
  red.labels = {"a1", "a2", "a3"};
  ScatterSeries blue;
  blue.name = "Group B";
  blue.color = {0.1, 0.2, 0.85};
  blue.marker = ScatterSeries::Marker::Triangle;
  blue.points = {Vec2(-1, 2), Vec2(1.5, 2.5)};
  chart.series = {red, blue};
  chart.arrows = {{Vec2(-2, -2), Vec2(2, -2)}};
  chart.showLabels = true;
  return chart;
}

// Centroid of the pixels matching `test` within `radius` of (cx, cy) (image rows from the top).
template <typename Test>
std::optional<Vec2> centroidNear(const RgbImage& image, double cx, double cy, int radius, Test test) {
  double sx = 0, sy = 0;
  int n = 0;
  for (int y = static_cast<int>(cy) - radius; y <= static_cast<int>(cy) + radius; ++y) {
    for (int x = static_cast<int>(cx) - radius; x <= static_cast<int>(cx) + radius; ++x) {
      if (x < 0 || y < 0 || x >= image.width || y >= image.height) continue;
      if (!test(image.at(x, y))) continue;
      sx += x + 0.5;
      sy += y + 0.5;
      ++n;
    }
  }
  if (n < 5) return std::nullopt;
  return Vec2(sx / n, sy / n);
}

bool reddish(const std::array<std::uint8_t, 3>& c) { return c[0] > 150 && c[1] < 90 && c[2] < 90; }
bool bluish(const std::array<std::uint8_t, 3>& c) { return c[2] > 150 && c[0] < 90 && c[1] < 110; }
bool dark(const std::array<std::uint8_t, 3>& c) { return c[0] < 80 && c[1] < 80 && c[2] < 80; }

TEST(ChartView, MarkersSitAtTheirDataPointsAndAreHitTested) {
  REQUIRE_DISPLAY();
  ChartView view;
  view.setChart(sampleChart());
  view.setViewportSize(640, 480);
  const RgbImage image = view.renderImage(640, 480);
  ms::test::writePngImage(image, std::filesystem::path(MORPHOSPHERE_BINARY_DIR) / "render-actual" / "chart.png");
  const ScatterChart chart = sampleChart();
  for (int s = 0; s < 2; ++s) {
    for (std::size_t i = 0; i < chart.series[s].points.size(); ++i) {
      const auto predicted = view.dataToDisplay(chart.series[s].points[i]);
      ASSERT_TRUE(predicted);
      const auto found = centroidNear(image, predicted->x(), predicted->y(), 7, s == 0 ? reddish : bluish);
      ASSERT_TRUE(found) << "no marker of series " << s << " near point " << i;
      EXPECT_NEAR(found->x(), predicted->x(), 1.5) << "series " << s << " point " << i;
      // A triangle's centroid is below its circumcentre (the marker's anchor) by r/4 at most.
      EXPECT_NEAR(found->y(), predicted->y(), s == 0 ? 1.5 : 2.5) << "series " << s << " point " << i;
      const auto hit = view.pointAt(predicted->x() + 1, predicted->y() - 1);
      ASSERT_TRUE(hit);
      EXPECT_EQ(hit->first, s);
      EXPECT_EQ(hit->second, static_cast<int>(i));
    }
  }
  // The data points map linearly: equal data steps give equal pixel steps.
  const Vec2 a = *view.dataToDisplay(Vec2(-2, -1));
  const Vec2 b = *view.dataToDisplay(Vec2(0, -1));
  const Vec2 c = *view.dataToDisplay(Vec2(2, -1));
  EXPECT_NEAR((b - a).x(), (c - b).x(), 1e-3);
  EXPECT_GT((b - a).x(), 50.0);
  EXPECT_FALSE(view.pointAt(5, 5));
  // The arrow's shaft runs through its midpoint.
  const Vec2 middle = *view.dataToDisplay(Vec2(0, -2));
  EXPECT_TRUE(centroidNear(image, middle.x(), middle.y(), 3, dark));
}

TEST(ChartView, DevicePixelRatioScalesHitTesting) {
  REQUIRE_DISPLAY();
  ChartView view;
  view.setChart(sampleChart());
  view.setViewportSize(1280, 960);
  view.setDevicePixelRatio(2.0);
  const auto p = view.dataToDisplay(Vec2(0, 1));
  ASSERT_TRUE(p);
  EXPECT_LT(p->x(), 640.0);
  const auto hit = view.pointAt(p->x(), p->y());
  ASSERT_TRUE(hit);
  EXPECT_EQ(*hit, (std::pair<int, int>{0, 1}));
}

TEST(ChartView, SvgExportKeepsTitlesAndLabelsAsText) {
  REQUIRE_DISPLAY();
  ChartView view;
  view.setChart(sampleChart());
  const auto path = std::filesystem::temp_directory_path() / ("morphosphere_chart_" + std::to_string(::getpid()) + ".svg");
  ms::viz::FigureOutput out;
  out.path = path;
  out.width = 800;
  out.height = 600;
  out.format = ms::viz::FigureOutput::Format::Svg;
  ms::viz::exportFigure(view, out);
  std::ifstream in(path);
  std::stringstream content;
  content << in.rdbuf();
  const std::string svg = content.str();
  for (const char* text : {"PC 1 (41.5 %)", "PC 2 (17.2 %)", "Shape space", "a2"}) {
    EXPECT_NE(svg.find(text), std::string::npos) << text;
  }
  EXPECT_NE(svg.find("<text"), std::string::npos);
  std::filesystem::remove(path);
  // A transparent PNG: alpha 0 in the background corner, opaque on a marker.
  const auto png = std::filesystem::temp_directory_path() / ("morphosphere_chart_" + std::to_string(::getpid()) + ".png");
  out.path = png;
  out.format = ms::viz::FigureOutput::Format::Png;
  out.transparentBackground = true;
  ms::viz::exportFigure(view, out);
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(png.string().c_str());
  reader->Update();
  vtkImageData* rgba = reader->GetOutput();
  ASSERT_EQ(rgba->GetNumberOfScalarComponents(), 4);
  int dims[3];
  rgba->GetDimensions(dims);
  EXPECT_EQ(dims[0], 800);
  EXPECT_EQ(dims[1], 600);
  EXPECT_EQ(rgba->GetScalarComponentAsDouble(1, 1, 0, 3), 0.0);  // VTK rows from the bottom
  view.setViewportSize(800, 600);
  const Vec2 marker = *view.dataToDisplay(Vec2(0, 1));
  EXPECT_EQ(rgba->GetScalarComponentAsDouble(static_cast<int>(marker.x()), 599 - static_cast<int>(marker.y()), 0, 3), 255.0);
  std::filesystem::remove(png);
  ScatterChart bad = sampleChart();
  bad.series[0].labels.pop_back();
  EXPECT_THROW(view.setChart(bad), ms::InvalidInputError);
}

}  // namespace
