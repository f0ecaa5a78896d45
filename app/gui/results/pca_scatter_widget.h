#pragma once
// The PCA scatter panel: two components chosen in combo boxes, one colour and marker per group
// with a legend, hovering a point names its specimen, clicking it shows that specimen.
// Positions and hit tests come from PcaScatterModel; this widget only paints.
#include <QWidget>
#include <memory>
#include <optional>

#include "app/gui/results/pca_scatter_model.h"

class QComboBox;

namespace ms::gui {

class PcaScatterPlot : public QWidget {
  Q_OBJECT
public:
  explicit PcaScatterPlot(QWidget* parent = nullptr);
  void setModel(PcaScatterModel* model);
  void setSelected(std::optional<int> specimen);
  PlotFrame frame() const;
  QSize sizeHint() const override { return {360, 300}; }

signals:
  void specimenClicked(int specimen);

protected:
  void paintEvent(QPaintEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;

private:
  PcaScatterModel* model_ = nullptr;
  std::optional<int> hovered_, selected_;
};

class PcaScatterPanel : public QWidget {
  Q_OBJECT
public:
  explicit PcaScatterPanel(QWidget* parent = nullptr);
  void setScores(const PcaScores& scores);
  PcaScatterPlot& plot() { return *plot_; }
  PcaScatterModel* model() { return model_.get(); }

signals:
  void specimenClicked(const QString& id);

private:
  std::unique_ptr<PcaScatterModel> model_;
  QComboBox* xCombo_ = nullptr;
  QComboBox* yCombo_ = nullptr;
  PcaScatterPlot* plot_ = nullptr;
};

}  // namespace ms::gui
