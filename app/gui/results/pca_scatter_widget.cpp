#include "app/gui/results/pca_scatter_widget.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QToolTip>
#include <QVBoxLayout>

namespace ms::gui {
namespace {

constexpr double kPointRadius = 5.0;
constexpr double kHitRadius = 8.0;

// Colour-blind-safe group colours (Okabe & Ito 2008) and one marker shape per group, so groups
// stay apart in grey-scale print too.
const QColor kGroupColors[] = {QColor(0, 114, 178), QColor(213, 94, 0), QColor(0, 158, 115),
                               QColor(204, 121, 167), QColor(230, 159, 0), QColor(86, 180, 233)};

QPainterPath marker(int group, QPointF centre, double r) {
  QPainterPath path;
  switch (group % 4) {
    case 0: path.addEllipse(centre, r, r); break;
    case 1: path.addRect(QRectF(centre.x() - r, centre.y() - r, 2 * r, 2 * r)); break;
    case 2:
      path.moveTo(centre + QPointF(0, -1.2 * r));
      path.lineTo(centre + QPointF(1.1 * r, 0.8 * r));
      path.lineTo(centre + QPointF(-1.1 * r, 0.8 * r));
      path.closeSubpath();
      break;
    default:
      path.moveTo(centre + QPointF(0, -1.3 * r));
      path.lineTo(centre + QPointF(1.3 * r, 0));
      path.lineTo(centre + QPointF(0, 1.3 * r));
      path.lineTo(centre + QPointF(-1.3 * r, 0));
      path.closeSubpath();
  }
  return path;
}

}  // namespace

PcaScatterPlot::PcaScatterPlot(QWidget* parent) : QWidget(parent) {
  setMouseTracking(true);
  setMinimumSize(240, 200);
  setBackgroundRole(QPalette::Base);
  setAutoFillBackground(true);
}

void PcaScatterPlot::setModel(PcaScatterModel* model) {
  model_ = model;
  hovered_.reset();
  selected_.reset();
  update();
}

void PcaScatterPlot::setSelected(std::optional<int> specimen) {
  selected_ = specimen;
  update();
}

PlotFrame PcaScatterPlot::frame() const {
  const int text = fontMetrics().height();
  PlotFrame f;
  f.left = 2.5 * text + 30;
  f.top = 1.8 * text;  // the legend row above the data area, so that it never covers a point
  f.width = std::max(10.0, width() - f.left - text);
  f.height = std::max(10.0, height() - f.top - 3.0 * text);
  return f;
}

void PcaScatterPlot::paintEvent(QPaintEvent* /*event*/) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  if (model_ == nullptr || model_->scores().ids.empty()) {
    p.drawText(rect(), Qt::AlignCenter, tr("No PCA scores."));
    return;
  }
  const PlotFrame f = frame();
  const QRectF area(f.left, f.top, f.width, f.height);
  const QColor ink = palette().color(QPalette::Text);
  // Zero lines (the grand mean), frame, axis titles and range labels.
  auto px = [&](double x) { return f.left + (x - model_->minX()) / (model_->maxX() - model_->minX()) * f.width; };
  auto py = [&](double y) { return f.top + (model_->maxY() - y) / (model_->maxY() - model_->minY()) * f.height; };
  p.setPen(QPen(QColor(180, 180, 180), 1, Qt::DashLine));
  p.drawLine(QPointF(px(0), f.top), QPointF(px(0), f.top + f.height));
  p.drawLine(QPointF(f.left, py(0)), QPointF(f.left + f.width, py(0)));
  p.setPen(QPen(ink, 1));
  p.drawRect(area);
  const int text = fontMetrics().height();
  p.drawText(QRectF(f.left, f.top + f.height + 0.2 * text, f.width, text), Qt::AlignLeft,
             QString::number(model_->minX(), 'g', 2));
  p.drawText(QRectF(f.left, f.top + f.height + 0.2 * text, f.width, text), Qt::AlignRight,
             QString::number(model_->maxX(), 'g', 2));
  p.drawText(QRectF(f.left, f.top + f.height + 1.2 * text, f.width, text), Qt::AlignHCenter,
             QString::fromStdString(model_->axisTitle(true)));
  p.drawText(QRectF(0, f.top, f.left - 4, text), Qt::AlignRight, QString::number(model_->maxY(), 'g', 2));
  p.drawText(QRectF(0, f.top + f.height - text, f.left - 4, text), Qt::AlignRight, QString::number(model_->minY(), 'g', 2));
  p.save();
  p.translate(0.6 * text, f.top + f.height / 2);
  p.rotate(-90);
  p.drawText(QRectF(-f.height / 2, -0.5 * text, f.height, 1.5 * text), Qt::AlignCenter,
             QString::fromStdString(model_->axisTitle(false)));
  p.restore();
  // Points, then the legend.
  const int n = static_cast<int>(model_->scores().ids.size());
  for (int i = 0; i < n; ++i) {
    const Vec2 at = model_->toPixel(i, f);
    const int g = model_->groupIndex(i);
    const QColor color = kGroupColors[g % std::size(kGroupColors)];
    const bool emphasised = i == hovered_ || i == selected_;
    p.setPen(QPen(emphasised ? ink : color.darker(130), emphasised ? 2.0 : 1.0));
    p.setBrush(color);
    p.drawPath(marker(g, QPointF(at.x(), at.y()), emphasised ? 1.4 * kPointRadius : kPointRadius));
  }
  double x = f.left + 6;
  const double y = 0.8 * text;
  for (int g = 0; g < static_cast<int>(model_->groups().size()); ++g) {
    const QColor color = kGroupColors[g % std::size(kGroupColors)];
    p.setPen(QPen(color.darker(130), 1));
    p.setBrush(color);
    p.drawPath(marker(g, QPointF(x, y), kPointRadius));
    p.setPen(ink);
    const QString name = QString::fromStdString(model_->groups()[g]);
    p.drawText(QPointF(x + 10, y + 0.35 * text), name);
    x += 10 + fontMetrics().horizontalAdvance(name) + 18;
  }
}

void PcaScatterPlot::mouseMoveEvent(QMouseEvent* event) {
  if (model_ == nullptr) return;
  const QPointF at = event->position();
  const std::optional<int> hit = model_->pointAt(at.x(), at.y(), frame(), kHitRadius);
  if (hit != hovered_) {
    hovered_ = hit;
    update();
  }
  if (hit) {
    const PcaScores& s = model_->scores();
    QToolTip::showText(event->globalPosition().toPoint(),
                       tr("%1 (group %2)\n%3 = %4, %5 = %6")
                           .arg(QString::fromStdString(s.ids[*hit]), QString::fromStdString(s.groups[*hit]))
                           .arg(QString::fromStdString(model_->axisTitle(true)).section(QLatin1Char(' '), 0, 0))
                           .arg(s.scores[*hit][model_->xComponent()], 0, 'g', 3)
                           .arg(QString::fromStdString(model_->axisTitle(false)).section(QLatin1Char(' '), 0, 0))
                           .arg(s.scores[*hit][model_->yComponent()], 0, 'g', 3),
                       this);
  } else {
    QToolTip::hideText();
  }
}

void PcaScatterPlot::mousePressEvent(QMouseEvent* event) {
  if (model_ == nullptr || event->button() != Qt::LeftButton) return;
  const std::optional<int> hit = model_->pointAt(event->position().x(), event->position().y(), frame(), kHitRadius);
  if (!hit) return;
  setSelected(hit);
  emit specimenClicked(*hit);
}

PcaScatterPanel::PcaScatterPanel(QWidget* parent) : QWidget(parent) {
  xCombo_ = new QComboBox;
  yCombo_ = new QComboBox;
  xCombo_->setObjectName(QStringLiteral("pcaX"));
  yCombo_->setObjectName(QStringLiteral("pcaY"));
  plot_ = new PcaScatterPlot;
  plot_->setObjectName(QStringLiteral("pcaPlot"));
  auto* row = new QHBoxLayout;
  row->addWidget(new QLabel(tr("x:")));
  row->addWidget(xCombo_, 1);
  row->addWidget(new QLabel(tr("y:")));
  row->addWidget(yCombo_, 1);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(row);
  layout->addWidget(plot_, 1);
  auto changed = [this] {
    if (!model_ || xCombo_->currentIndex() < 0 || yCombo_->currentIndex() < 0) return;
    model_->setComponents(xCombo_->currentIndex(), yCombo_->currentIndex());
    plot_->update();
  };
  connect(xCombo_, &QComboBox::currentIndexChanged, this, changed);
  connect(yCombo_, &QComboBox::currentIndexChanged, this, changed);
  connect(plot_, &PcaScatterPlot::specimenClicked, this, [this](int specimen) {
    emit specimenClicked(QString::fromStdString(model_->scores().ids[specimen]));
  });
}

void PcaScatterPanel::setScores(const PcaScores& scores) {
  model_ = std::make_unique<PcaScatterModel>(scores);
  const QSignalBlocker bx(xCombo_), by(yCombo_);
  xCombo_->clear();
  yCombo_->clear();
  for (int c = 0; c < scores.componentCount(); ++c) {
    const QString label = QStringLiteral("PC%1 (%2 %)").arg(c + 1).arg(scores.percent[c], 0, 'f', 1);
    xCombo_->addItem(label);
    yCombo_->addItem(label);
  }
  xCombo_->setCurrentIndex(model_->xComponent());
  yCombo_->setCurrentIndex(model_->yComponent());
  plot_->setModel(model_.get());
}

}  // namespace ms::gui
