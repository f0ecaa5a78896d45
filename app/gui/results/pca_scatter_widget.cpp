#include "app/gui/results/pca_scatter_widget.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QMouseEvent>
#include <QToolTip>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "core/common/errors.h"
#include "viz/views/pca_chart.h"

namespace ms::gui {

PcaChartWidget::PcaChartWidget(QWidget* parent) : QWidget(parent) {
  setAttribute(Qt::WA_NativeWindow);
  setAttribute(Qt::WA_PaintOnScreen);
  setAttribute(Qt::WA_NoSystemBackground);
  setAttribute(Qt::WA_OpaquePaintEvent);
  setMouseTracking(true);
  setMinimumSize(240, 200);
}

PcaChartWidget::~PcaChartWidget() { view_.detachFromWindow(); }  // before Qt destroys the native window

QSize PcaChartWidget::devicePixels() const {
  const qreal ratio = devicePixelRatioF();
  return {static_cast<int>(std::lround(width() * ratio)), static_cast<int>(std::lround(height() * ratio))};
}

void PcaChartWidget::setChart(const viz::ScatterChart& chart) {
  chart_ = chart;
  selected_.reset();
  showChart();
}

void PcaChartWidget::setSelected(const std::optional<std::string>& id) {
  if (id == selected_) return;
  selected_ = id;
  showChart();
}

void PcaChartWidget::showChart() {
  viz::ScatterChart shown = chart_;
  if (selected_) {
    for (const viz::ScatterSeries& s : chart_.series) {
      for (std::size_t i = 0; i < s.labels.size(); ++i) {
        if (s.labels[i] != *selected_) continue;
        viz::ScatterSeries mark;
        mark.name = "shown: " + *selected_;
        mark.points = {s.points[i]};
        mark.labels = {*selected_};
        mark.color = {0.05, 0.05, 0.05};
        mark.marker = viz::ScatterSeries::Marker::Plus;
        shown.series.push_back(std::move(mark));
      }
    }
  }
  view_.setChart(shown);
  refresh();
}

void PcaChartWidget::refresh() {
  if (!view_.isAttached()) {
    if (attachFailed_ || !isVisible()) return;
    try {
      const QSize size = devicePixels();
      view_.attachToNativeWindow(static_cast<std::uintptr_t>(winId()), size.width(), size.height());
    } catch (const ms::Error& e) {
      attachFailed_ = true;
      qWarning("PCA chart: %s", e.what());
      return;
    }
  }
  const QSize size = devicePixels();
  view_.setDevicePixelRatio(devicePixelRatioF());
  view_.resizeWindow(size.width(), size.height());
  view_.render();
}

void PcaChartWidget::paintEvent(QPaintEvent* /*event*/) { refresh(); }

void PcaChartWidget::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  refresh();
}

std::optional<std::string> PcaChartWidget::specimenAt(QPointF at) const {
  const auto hit = view_.pointAt(at.x(), at.y());
  if (!hit) return std::nullopt;
  const viz::ScatterSeries& s = view_.chart().series.at(static_cast<std::size_t>(hit->first));
  if (static_cast<std::size_t>(hit->second) >= s.labels.size()) return std::nullopt;
  return s.labels[static_cast<std::size_t>(hit->second)];
}

std::optional<QPointF> PcaChartWidget::pixelOf(const std::string& id) const {
  for (const viz::ScatterSeries& s : chart_.series) {
    for (std::size_t i = 0; i < s.labels.size(); ++i) {
      if (s.labels[i] != id) continue;
      if (const auto at = view_.dataToDisplay(s.points[i])) return QPointF(at->x(), at->y());
    }
  }
  return std::nullopt;
}

void PcaChartWidget::mouseMoveEvent(QMouseEvent* event) {
  const auto hit = view_.pointAt(event->position().x(), event->position().y());
  if (!hit) {
    QToolTip::hideText();
    return;
  }
  const viz::ScatterChart& chart = view_.chart();
  const viz::ScatterSeries& s = chart.series.at(static_cast<std::size_t>(hit->first));
  const auto i = static_cast<std::size_t>(hit->second);
  if (i >= s.labels.size()) return;
  // "B2 (young)  PC1 = 0.0123, PC2 = −0.0045" (the axis titles start with the component's name).
  const QString x = QString::fromStdString(chart.xTitle).section(QLatin1Char(' '), 0, 1);
  const QString y = QString::fromStdString(chart.yTitle).section(QLatin1Char(' '), 0, 1);
  QToolTip::showText(event->globalPosition().toPoint(),
                     tr("%1 (%2)\n%3 = %4, %5 = %6")
                         .arg(QString::fromStdString(s.labels[i]), QString::fromStdString(s.name), x)
                         .arg(s.points[i].x(), 0, 'g', 3)
                         .arg(y)
                         .arg(s.points[i].y(), 0, 'g', 3),
                     this);
}

void PcaChartWidget::mouseReleaseEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return;
  const auto id = specimenAt(event->position());
  if (!id) return;
  setSelected(id);
  emit specimenClicked(QString::fromStdString(*id));
}

PcaScatterPanel::PcaScatterPanel(QWidget* parent) : QWidget(parent) {
  xCombo_ = new QComboBox;
  yCombo_ = new QComboBox;
  xCombo_->setObjectName(QStringLiteral("pcaX"));
  yCombo_->setObjectName(QStringLiteral("pcaY"));
  plot_ = new PcaChartWidget;
  plot_->setObjectName(QStringLiteral("pcaPlot"));
  auto* row = new QHBoxLayout;
  row->addWidget(new QLabel(tr("x:")));
  row->addWidget(xCombo_, 1);
  row->addWidget(new QLabel(tr("y:")));
  row->addWidget(yCombo_, 1);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(row);
  layout->addWidget(plot_, 1);
  connect(xCombo_, &QComboBox::currentIndexChanged, this, &PcaScatterPanel::showComponents);
  connect(yCombo_, &QComboBox::currentIndexChanged, this, &PcaScatterPanel::showComponents);
  connect(plot_, &PcaChartWidget::specimenClicked, this, &PcaScatterPanel::specimenClicked);
}

void PcaScatterPanel::setResults(const ResultsFolder& results) {
  results_ = results.core;
  const PcaScores& scores = results.pca;
  const QSignalBlocker bx(xCombo_), by(yCombo_);
  xCombo_->clear();
  yCombo_->clear();
  for (int c = 0; c < scores.componentCount(); ++c) {
    const QString label = QStringLiteral("PC%1 (%2 %)").arg(c + 1).arg(scores.percent[c], 0, 'f', 1);
    xCombo_->addItem(label);
    yCombo_->addItem(label);
  }
  xCombo_->setCurrentIndex(0);
  yCombo_->setCurrentIndex(scores.componentCount() > 1 ? 1 : 0);
  showComponents();
}

std::pair<int, int> PcaScatterPanel::components() const {
  return {std::max(0, xCombo_->currentIndex()) + 1, std::max(0, yCombo_->currentIndex()) + 1};
}

void PcaScatterPanel::showComponents() {
  if (!results_ || xCombo_->currentIndex() < 0 || yCombo_->currentIndex() < 0) return;
  plot_->setChart(viz::pcaChartFor(*results_, {xCombo_->currentIndex() + 1, yCombo_->currentIndex() + 1}));
}

}  // namespace ms::gui
