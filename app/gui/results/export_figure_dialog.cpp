#include "app/gui/results/export_figure_dialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>

namespace ms::gui {

ExportFigureDialog::ExportFigureDialog(const FigureRequest& initial, bool tpsAvailable, bool pcaAvailable,
                                       QWidget* parent)
    : QDialog(parent) {
  setWindowTitle(tr("Export Figure"));
  view_ = new QComboBox;
  view_->setObjectName(QStringLiteral("figureView"));
  view_->addItem(tr("Consistent morph (main view)"), static_cast<int>(FigureRequest::View::Main));
  if (tpsAvailable) view_->addItem(tr("TPS morph (second view)"), static_cast<int>(FigureRequest::View::Tps));
  if (pcaAvailable) view_->addItem(tr("PCA scatter plot"), static_cast<int>(FigureRequest::View::Pca));
  view_->setCurrentIndex(std::max(0, view_->findData(static_cast<int>(initial.view))));
  path_ = new QLineEdit(initial.path);
  path_->setObjectName(QStringLiteral("figurePath"));
  path_->setMinimumWidth(360);  // room for a folder and the file name, not just the name's tail
  auto* browse = new QPushButton(tr("Browse…"));
  auto* pathRow = new QHBoxLayout;
  pathRow->addWidget(path_, 1);
  pathRow->addWidget(browse);
  width_ = new QSpinBox;
  height_ = new QSpinBox;
  for (QSpinBox* s : {width_, height_}) {
    s->setRange(16, 8000);
    s->setSuffix(tr(" px"));
  }
  width_->setValue(initial.width);
  height_->setValue(initial.height);
  format_ = new QComboBox;
  format_->setObjectName(QStringLiteral("figureFormat"));
  format_->addItem(tr("PNG (raster)"), QStringLiteral("png"));
  format_->addItem(tr("SVG (vector, text as text)"), QStringLiteral("svg"));
  format_->addItem(tr("PDF (vector)"), QStringLiteral("pdf"));
  format_->setCurrentIndex(std::max(0, format_->findData(initial.format)));
  transparent_ = new QCheckBox(tr("Transparent background"));
  transparent_->setChecked(initial.transparentBackground);
  // The suffix follows the format, so that the file says what it holds.
  connect(format_, &QComboBox::currentIndexChanged, this, [this] {
    const QFileInfo info(path_->text());
    if (!path_->text().isEmpty())
      path_->setText(info.path() + QLatin1Char('/') + info.completeBaseName() + QLatin1Char('.') + format_->currentData().toString());
  });
  connect(browse, &QPushButton::clicked, this, [this] {
    const QString format = format_->currentData().toString();
    const QString file = QFileDialog::getSaveFileName(this, tr("Export Figure"), path_->text(),
                                                      tr("%1 files (*.%2)").arg(format.toUpper(), format));
    if (!file.isEmpty()) path_->setText(file);
  });
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
  buttons->button(QDialogButtonBox::Ok)->setText(tr("Export"));
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* form = new QFormLayout(this);
  form->addRow(tr("View:"), view_);
  form->addRow(tr("File:"), pathRow);
  form->addRow(tr("Width:"), width_);
  form->addRow(tr("Height:"), height_);
  form->addRow(tr("Format:"), format_);
  form->addRow(QString(), transparent_);
  form->addRow(buttons);
}

FigureRequest ExportFigureDialog::request() const {
  FigureRequest r;
  r.view = static_cast<FigureRequest::View>(view_->currentData().toInt());
  r.path = path_->text();
  r.width = width_->value();
  r.height = height_->value();
  r.format = format_->currentData().toString();
  r.transparentBackground = transparent_->isChecked();
  return r;
}

}  // namespace ms::gui
