#include "viz/render/chart_view.h"

#include <vtkAxis.h>
#include <vtkBrush.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContext2D.h>
#include <vtkContextActor.h>
#include <vtkContextItem.h>
#include <vtkContextScene.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPen.h>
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
#include <cstring>
#include <limits>

#include "core/common/errors.h"
#include "viz/render/figure_writer.h"
#include "viz/render/x_display.h"

namespace ms::viz {
namespace {

unsigned char byte(double v) { return static_cast<unsigned char>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); }

// Sizes follow the image height (stated for 1000 rows), never below legible.
struct ChartSizes {
  int titleFont, axisTitleFont, tickFont, labelFont;
  float markerSize, lineWidth;
  explicit ChartSizes(int height)
      : titleFont(std::max(14, static_cast<int>(std::lround(0.034 * height)))),
        axisTitleFont(std::max(12, static_cast<int>(std::lround(0.028 * height)))),
        tickFont(std::max(10, static_cast<int>(std::lround(0.022 * height)))),
        labelFont(std::max(10, static_cast<int>(std::lround(0.020 * height)))),
        markerSize(static_cast<float>(std::max(9.0, 0.018 * height))),
        lineWidth(static_cast<float>(std::max(1.5, 0.0025 * height))) {}
};

// Data -> scene pixels (origin bottom-left) through the chart's laid-out bottom and left axes.
// Ticks at multiples of a 1-2-5 step giving 4 to 8 ticks over [low, high] (VTK's own choice put
// a tick at every 0.5 on a PCA axis: 21 crowded labels), labelled with the step's decimals.
void placeNiceTicks(vtkAxis& axis, double low, double high) {
  const double span = high - low;
  if (!(span > 0.0) || !std::isfinite(span)) return;
  const double raw = span / 6.0;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = 10.0 * magnitude;
  for (double factor : {1.0, 2.0, 5.0}) {
    if (factor * magnitude >= raw) {
      step = factor * magnitude;
      break;
    }
  }
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  vtkNew<vtkDoubleArray> positions;
  vtkNew<vtkStringArray> labels;
  char text[64];
  for (double k = std::ceil(low / step - 1e-9); k * step <= high + 1e-9 * span; k += 1.0) {
    const double value = k * step == 0.0 ? 0.0 : k * step;  // no "-0"
    positions->InsertNextValue(value);
    std::snprintf(text, sizeof text, "%.*f", decimals, value);
    labels->InsertNextValue(text);
  }
  axis.SetCustomTickPositions(positions, labels);
}

struct AxisMapping {
  double x0 = 0, x1 = 1, px0 = 0, px1 = 1, y0 = 0, y1 = 1, py0 = 0, py1 = 1;
  explicit AxisMapping(vtkChartXY& chart) {
    vtkAxis* bottom = chart.GetAxis(vtkAxis::BOTTOM);
    vtkAxis* left = chart.GetAxis(vtkAxis::LEFT);
    x0 = bottom->GetMinimum();
    x1 = bottom->GetMaximum();
    px0 = bottom->GetPoint1()[0];
    px1 = bottom->GetPoint2()[0];
    y0 = left->GetMinimum();
    y1 = left->GetMaximum();
    py0 = left->GetPoint1()[1];
    py1 = left->GetPoint2()[1];
  }
  Vec2 operator()(const Vec2& p) const {
    return {px0 + (p.x() - x0) / (x1 - x0) * (px1 - px0), py0 + (p.y() - y0) / (y1 - y0) * (py1 - py0)};
  }
};

// Drawn after the chart, in scene pixels: arrows with heads, triangle markers (VTK's point plot
// has none) and point labels.
class ScatterOverlay : public vtkContextItem {
public:
  static ScatterOverlay* New();
  vtkTypeMacro(ScatterOverlay, vtkContextItem)
  vtkChartXY* chart = nullptr;
  const ScatterChart* data = nullptr;
  int height = 1000;

  bool Paint(vtkContext2D* painter) override {
    if (chart == nullptr || data == nullptr) return true;
    const AxisMapping map(*chart);
    const ChartSizes sizes(height);
    for (const ScatterSeries& series : data->series) {
      if (series.marker != ScatterSeries::Marker::Triangle) continue;
      painter->GetBrush()->SetColor(byte(series.color.r), byte(series.color.g), byte(series.color.b), 255);
      painter->GetPen()->SetColor(byte(series.color.r), byte(series.color.g), byte(series.color.b), 255);
      painter->GetPen()->SetWidth(1.0f);
      const float r = 0.75f * sizes.markerSize;
      for (const Vec2& p : series.points) {
        const Vec2 c = map(p);
        float x[3] = {static_cast<float>(c.x()), static_cast<float>(c.x() - 0.866 * r), static_cast<float>(c.x() + 0.866 * r)};
        float y[3] = {static_cast<float>(c.y() + r), static_cast<float>(c.y() - 0.5 * r), static_cast<float>(c.y() - 0.5 * r)};
        painter->DrawPolygon(x, y, 3);
      }
    }
    const Rgb& a = data->arrowColor;
    painter->GetPen()->SetColor(byte(a.r), byte(a.g), byte(a.b), 255);
    painter->GetPen()->SetWidth(sizes.lineWidth);
    painter->GetBrush()->SetColor(byte(a.r), byte(a.g), byte(a.b), 255);
    for (const auto& [from, to] : data->arrows) {
      const Vec2 p = map(from);
      const Vec2 q = map(to);
      const double length = (q - p).norm();
      if (!(length > 1.0)) continue;
      const Vec2 along = (q - p) / length;
      const Vec2 across(-along.y(), along.x());
      const double head = std::min(2.4 * sizes.markerSize, 0.5 * length);
      const Vec2 base = q - head * along;
      painter->DrawLine(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(base.x()),
                        static_cast<float>(base.y()));
      const Vec2 l = base + 0.4 * head * across;
      const Vec2 r = base - 0.4 * head * across;
      float x[3] = {static_cast<float>(q.x()), static_cast<float>(l.x()), static_cast<float>(r.x())};
      float y[3] = {static_cast<float>(q.y()), static_cast<float>(l.y()), static_cast<float>(r.y())};
      painter->DrawPolygon(x, y, 3);
    }
    if (data->showLabels) {
      vtkTextProperty* text = painter->GetTextProp();
      text->SetFontSize(sizes.labelFont);
      text->SetColor(0.1, 0.1, 0.1);
      text->SetFontFamilyToArial();
      text->SetJustificationToLeft();
      text->SetVerticalJustificationToBottom();
      for (const ScatterSeries& series : data->series) {
        for (std::size_t i = 0; i < series.labels.size(); ++i) {
          const Vec2 c = map(series.points[i]);
          const float offset = 0.6f * sizes.markerSize;
          painter->DrawString(static_cast<float>(c.x()) + offset, static_cast<float>(c.y()) + offset, series.labels[i]);
        }
      }
    }
    return true;
  }
};
vtkStandardNewMacro(ScatterOverlay)

int vtkMarker(ScatterSeries::Marker marker) {
  switch (marker) {
    case ScatterSeries::Marker::Circle: return vtkPlotPoints::CIRCLE;
    case ScatterSeries::Marker::Square: return vtkPlotPoints::SQUARE;
    case ScatterSeries::Marker::Diamond: return vtkPlotPoints::DIAMOND;
    case ScatterSeries::Marker::Cross: return vtkPlotPoints::CROSS;
    case ScatterSeries::Marker::Plus: return vtkPlotPoints::PLUS;
    case ScatterSeries::Marker::Triangle: return vtkPlotPoints::NONE;  // drawn by the overlay
  }
  return vtkPlotPoints::CIRCLE;
}

// A point plot of `points` (a two-column table: x, `name`).
vtkPlotPoints* addPointPlot(vtkChartXY& chart, const std::vector<Vec2>& points, const std::string& name) {
  vtkNew<vtkTable> table;
  vtkNew<vtkDoubleArray> x;
  x->SetName("x");
  vtkNew<vtkDoubleArray> y;
  y->SetName(name.c_str());
  for (const Vec2& p : points) {
    x->InsertNextValue(p.x());
    y->InsertNextValue(p.y());
  }
  table->AddColumn(x);
  table->AddColumn(y);
  auto* plot = vtkPlotPoints::SafeDownCast(chart.AddPlot(vtkChart::POINTS));
  plot->SetInputData(table, 0, 1);
  return plot;
}

void styleText(vtkTextProperty* text, int size, bool bold) {
  text->SetFontSize(size);
  text->SetBold(bold);
  text->SetFontFamilyToArial();
  text->SetColor(0.08, 0.08, 0.10);
}

// One render window with a context scene holding the chart and the overlay.
struct ChartTarget {
  vtkSmartPointer<vtkRenderWindow> window;
  vtkSmartPointer<vtkRenderer> renderer;
  vtkSmartPointer<vtkContextActor> actor;
  vtkSmartPointer<vtkChartXY> chart;
  vtkSmartPointer<ScatterOverlay> overlay;
  std::vector<vtkSmartPointer<vtkPlotPoints>> plots;
  unsigned version = 0;
  int renderedWidth = 0;
  int renderedHeight = 0;

  void create(void* display) {
    window = vtkSmartPointer<vtkRenderWindow>::New();
    window->SetDisplayId(display);
    renderer = vtkSmartPointer<vtkRenderer>::New();
    renderer->SetBackground(1.0, 1.0, 1.0);
    window->AddRenderer(renderer);
    actor = vtkSmartPointer<vtkContextActor>::New();
    renderer->AddActor(actor);
  }
  void release() {
    if (!window) return;
    window->Finalize();
    *this = ChartTarget{};
  }
  void build(const ScatterChart& data, unsigned newVersion) {
    vtkContextScene* scene = actor->GetScene();
    scene->ClearItems();
    chart = vtkSmartPointer<vtkChartXY>::New();
    overlay = vtkSmartPointer<ScatterOverlay>::New();
    scene->AddItem(chart);
    scene->AddItem(overlay);
    overlay->chart = chart;
    overlay->data = &data;
    plots.clear();
    chart->SetTitle(data.title);
    chart->GetAxis(vtkAxis::BOTTOM)->SetTitle(data.xTitle);
    chart->GetAxis(vtkAxis::LEFT)->SetTitle(data.yTitle);
    chart->SetShowLegend(data.showLegend && !data.series.empty());
    for (const ScatterSeries& series : data.series) {
      vtkPlotPoints* plot = addPointPlot(*chart, series.points, series.name.empty() ? "y" : series.name);
      plot->SetColor(byte(series.color.r), byte(series.color.g), byte(series.color.b), 255);
      plot->SetMarkerStyle(vtkMarker(series.marker));
      plot->SetLabel(series.name);
      plots.emplace_back(plot);
    }
    if (!data.arrows.empty()) {  // the arrows' ends inside the axes' range: an unmarked, unlisted plot
      std::vector<Vec2> ends;
      for (const auto& [from, to] : data.arrows) ends.insert(ends.end(), {from, to});
      vtkPlotPoints* plot = addPointPlot(*chart, ends, "arrow ends");
      plot->SetMarkerStyle(vtkPlotPoints::NONE);
      plot->SetLegendVisibility(false);
    }
    // Fixed ranges with a margin, so that no marker, label or arrow head is cut by the frame.
    Vec2 lo = Vec2::Constant(std::numeric_limits<double>::infinity());
    Vec2 hi = -lo;
    auto include = [&](const Vec2& p) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    };
    for (const ScatterSeries& series : data.series)
      for (const Vec2& p : series.points) include(p);
    for (const auto& [from, to] : data.arrows) {
      include(from);
      include(to);
    }
    if (lo.allFinite()) {
      for (int axis = 0; axis < 2; ++axis) {
        const double span = hi[axis] - lo[axis];
        const double margin = span > 0.0 ? 0.08 * span : std::max(1.0, 0.1 * std::abs(lo[axis]));
        vtkAxis* target = chart->GetAxis(axis == 0 ? vtkAxis::BOTTOM : vtkAxis::LEFT);
        target->SetBehavior(vtkAxis::FIXED);
        target->SetRange(lo[axis] - margin, hi[axis] + margin);
        placeNiceTicks(*target, lo[axis] - margin, hi[axis] + margin);
      }
    }
    version = newVersion;
  }
  void adapt(const ScatterChart& data, int height) {
    const ChartSizes sizes(height);
    styleText(chart->GetTitleProperties(), sizes.titleFont, true);
    for (int axis : {vtkAxis::BOTTOM, vtkAxis::LEFT}) {
      styleText(chart->GetAxis(axis)->GetTitleProperties(), sizes.axisTitleFont, true);
      styleText(chart->GetAxis(axis)->GetLabelProperties(), sizes.tickFont, false);
      chart->GetAxis(axis)->GetPen()->SetWidth(sizes.lineWidth * 0.7f);
    }
    styleText(chart->GetLegend()->GetLabelProperties(), sizes.tickFont, false);
    for (std::size_t i = 0; i < plots.size(); ++i) {
      plots[i]->SetMarkerSize(sizes.markerSize);
      plots[i]->SetWidth(sizes.lineWidth);
      (void)data;
    }
    overlay->height = height;
  }
};

}  // namespace

struct ChartView::Impl {
  ScatterChart data;
  unsigned version = 1;
  std::shared_ptr<void> display;
  ChartTarget attached;
  ChartTarget offscreen;
  int width = 1;
  int height = 1;
  double pixelRatio = 1.0;

  void* requireDisplay() { return detail::requireXDisplay(display); }
  void draw(ChartTarget& target, int w, int h) {
    if (target.version != version) target.build(data, version);
    target.adapt(data, h);
    target.window->SetSize(w, h);
    target.actor->GetScene()->SetDirty(true);
    target.window->Render();
    target.renderedWidth = w;
    target.renderedHeight = h;
  }
  ChartTarget& offscreenAt(int w, int h) {
    detail::requireFigureSize(w, h);
    if (!offscreen.window) {
      offscreen.create(requireDisplay());
      offscreen.window->SetOffScreenRendering(1);
      offscreen.window->SetMultiSamples(0);
      offscreen.window->SetAlphaBitPlanes(1);  // before the context exists: transparent PNGs
    }
    draw(offscreen, w, h);
    return offscreen;
  }
  // A chart laid out at the viewport size (the attached one when it is current).
  ChartTarget& laidOut() {
    if (attached.window && attached.version == version && attached.renderedWidth == width &&
        attached.renderedHeight == height) {
      return attached;
    }
    if (offscreen.window && offscreen.version == version && offscreen.renderedWidth == width &&
        offscreen.renderedHeight == height) {
      return offscreen;
    }
    return offscreenAt(width, height);
  }
};

ChartView::ChartView() : impl_(std::make_unique<Impl>()) {}

ChartView::~ChartView() {
  impl_->attached.release();
  impl_->offscreen.release();
}

void ChartView::setChart(const ScatterChart& chart) {
  for (std::size_t s = 0; s < chart.series.size(); ++s) {
    const ScatterSeries& series = chart.series[s];
    if (!series.labels.empty() && series.labels.size() != series.points.size()) {
      throw InvalidInputError("Series '" + series.name + "' has " + std::to_string(series.points.size()) +
                              " points but " + std::to_string(series.labels.size()) + " labels.");
    }
    for (const Vec2& p : series.points) {
      if (!p.allFinite()) throw InvalidInputError("Series '" + series.name + "' has a non-finite point.");
    }
  }
  for (const auto& [from, to] : chart.arrows) {
    if (!from.allFinite() || !to.allFinite()) throw InvalidInputError("A chart arrow has a non-finite end.");
  }
  impl_->data = chart;
  ++impl_->version;
}

const ScatterChart& ChartView::chart() const { return impl_->data; }

void ChartView::setViewportSize(int width, int height) {
  impl_->width = std::max(width, 1);
  impl_->height = std::max(height, 1);
}

void ChartView::setDevicePixelRatio(double ratio) {
  if (!(ratio > 0.0) || !std::isfinite(ratio)) {
    throw InvalidInputError("The device pixel ratio must be positive; got " + std::to_string(ratio) + ".");
  }
  impl_->pixelRatio = ratio;
}

void ChartView::attachToNativeWindow(std::uintptr_t windowId, int width, int height) {
  detachFromWindow();
  impl_->attached.create(impl_->requireDisplay());
  impl_->attached.window->SetWindowId(reinterpret_cast<void*>(windowId));
  resizeWindow(width, height);
}

void ChartView::resizeWindow(int width, int height) { setViewportSize(width, height); }

void ChartView::detachFromWindow() { impl_->attached.release(); }

bool ChartView::isAttached() const { return impl_->attached.window != nullptr; }

void ChartView::render() {
  if (!impl_->attached.window) return;
  impl_->draw(impl_->attached, impl_->width, impl_->height);
  detail::syncXDisplay(impl_->display.get());
}

std::optional<Vec2> ChartView::dataToDisplay(const Vec2& point) const {
  ChartTarget& target = impl_->laidOut();
  const Vec2 scene = AxisMapping(*target.chart)(point);
  if (!scene.allFinite()) return std::nullopt;
  return Vec2(scene.x() / impl_->pixelRatio, (impl_->height - scene.y()) / impl_->pixelRatio);
}

std::optional<std::pair<int, int>> ChartView::pointAt(double x, double y) const {
  ChartTarget& target = impl_->laidOut();
  const AxisMapping map(*target.chart);
  const Vec2 device(x * impl_->pixelRatio, impl_->height - y * impl_->pixelRatio);
  const double reach = 0.5 * ChartSizes(impl_->height).markerSize + 3.0;
  std::optional<std::pair<int, int>> best;
  double bestDistance = std::numeric_limits<double>::infinity();
  for (std::size_t s = 0; s < impl_->data.series.size(); ++s) {
    const auto& points = impl_->data.series[s].points;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const double d = (map(points[i]) - device).norm();
      if (d <= reach && d < bestDistance) {
        bestDistance = d;
        best = std::pair{static_cast<int>(s), static_cast<int>(i)};
      }
    }
  }
  return best;
}

RgbImage ChartView::renderImage(int width, int height) const {
  ChartTarget& target = impl_->offscreenAt(width, height);
  vtkNew<vtkUnsignedCharArray> pixels;
  target.window->GetPixelData(0, 0, width - 1, height - 1, 0, pixels);
  RgbImage image;
  image.width = width;
  image.height = height;
  image.pixels.resize(3 * static_cast<std::size_t>(width) * height);
  const std::size_t row = 3 * static_cast<std::size_t>(width);
  for (int y = 0; y < height; ++y) {
    std::memcpy(image.pixels.data() + row * y, pixels->GetPointer(0) + row * (height - 1 - y), row);
  }
  return image;
}

void ChartView::exportFigure(const FigureOutput& out) const {
  detail::requireFigureSize(out.width, out.height);
  if (out.format != FigureOutput::Format::Png) {
    ChartTarget& target = impl_->offscreenAt(out.width, out.height);
    detail::writeVectorFigure(out, *target.window);
    return;
  }
  // Charts are drawn in one piece (their layout depends on the whole image); the transparent
  // option clears the background alpha.
  ChartTarget& target = impl_->offscreenAt(out.width, out.height);
  if (out.transparentBackground) {
    target.renderer->SetBackgroundAlpha(0.0);
    target.actor->GetScene()->SetDirty(true);
    target.window->Render();
  }
  vtkNew<vtkUnsignedCharArray> pixels;
  const int channels = out.transparentBackground ? 4 : 3;
  if (out.transparentBackground) {
    target.window->GetRGBACharPixelData(0, 0, out.width - 1, out.height - 1, 0, pixels);
  } else {
    target.window->GetPixelData(0, 0, out.width - 1, out.height - 1, 0, pixels);
  }
  target.renderer->SetBackgroundAlpha(1.0);
  std::vector<std::uint8_t> bytes(pixels->GetPointer(0), pixels->GetPointer(0) + pixels->GetNumberOfValues());
  detail::writePng(out, bytes, channels, /*bottomRowFirst=*/true);
}

}  // namespace ms::viz
