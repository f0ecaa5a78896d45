#pragma once
// The PCA scatter panel of the results window: two components chosen in combo boxes, and the chart
// `render --view pca` draws (viz/views/pca_chart.h: one colour and marker per group with a legend,
// the arrow between the compared groups' means) on viz::ChartView, rendered into a native child
// window as the 3D views are. Hovering a point names its specimen, clicking it shows that specimen.
// No VTK type.
#include <QWidget>
#include <optional>
#include <string>
#include <utility>

#include "app/gui/results/results_folder.h"
#include "viz/render/chart_view.h"

class QComboBox;

namespace ms::gui {

class PcaChartWidget : public QWidget {
  Q_OBJECT
public:
  explicit PcaChartWidget(QWidget* parent = nullptr);
  ~PcaChartWidget() override;

  // The chart; each point's label is its specimen id (as pcaChartFor gives them).
  void setChart(const viz::ScatterChart& chart);
  // The shown specimen, marked by a point of its own ("shown") over its group's marker.
  void setSelected(const std::optional<std::string>& id);
  // The specimen whose point is under a logical pixel, and a specimen's pixel (nullopt: none).
  std::optional<std::string> specimenAt(QPointF at) const;
  std::optional<QPointF> pixelOf(const std::string& id) const;
  void refresh();
  QPaintEngine* paintEngine() const override { return nullptr; }  // VTK paints, Qt must not
  QSize sizeHint() const override { return {360, 320}; }

signals:
  void specimenClicked(const QString& id);

protected:
  void paintEvent(QPaintEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;

private:
  void showChart();
  QSize devicePixels() const;

  viz::ScatterChart chart_;  // as given, without the selection's series
  std::optional<std::string> selected_;
  viz::ChartView view_;
  bool attachFailed_ = false;
};

class PcaScatterPanel : public QWidget {
  Q_OBJECT
public:
  explicit PcaScatterPanel(QWidget* parent = nullptr);
  void setResults(const ResultsFolder& results);
  PcaChartWidget& plot() { return *plot_; }
  bool hasScores() const { return results_.has_value(); }
  // The components shown, 1-based (x, y), as viz::FigureSpec::principalComponents takes them.
  std::pair<int, int> components() const;

signals:
  void specimenClicked(const QString& id);

private:
  void showComponents();

  std::optional<ms::ResultsFolder> results_;
  QComboBox* xCombo_ = nullptr;
  QComboBox* yCombo_ = nullptr;
  PcaChartWidget* plot_ = nullptr;
};

}  // namespace ms::gui
