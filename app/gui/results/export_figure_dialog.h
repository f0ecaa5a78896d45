#pragma once
// File > Export Figure… of the results window: which view (the main 3D view, the TPS view beside
// it, the PCA scatter plot), the size in pixels, the format and a transparent background. The figure
// itself is written by the viz export the CLI's `render` uses.
#include <QDialog>
#include <QString>

class QCheckBox;
class QComboBox;
class QLineEdit;
class QSpinBox;

namespace ms::gui {

struct FigureRequest {
  enum class View { Main, Tps, Pca } view = View::Main;  // Pca: the components the PCA panel shows
  QString path;
  int width = 1600;
  int height = 1200;
  QString format = QStringLiteral("png");  // png, svg, pdf
  bool transparentBackground = false;
};

class ExportFigureDialog : public QDialog {
  Q_OBJECT
public:
  // The TPS view is offered while it is shown, the PCA plot when the results have a PCA.
  ExportFigureDialog(const FigureRequest& initial, bool tpsAvailable, bool pcaAvailable, QWidget* parent = nullptr);
  FigureRequest request() const;

private:
  QComboBox* view_ = nullptr;
  QLineEdit* path_ = nullptr;
  QSpinBox* width_ = nullptr;
  QSpinBox* height_ = nullptr;
  QComboBox* format_ = nullptr;
  QCheckBox* transparent_ = nullptr;
};

}  // namespace ms::gui
