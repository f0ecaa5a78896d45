#pragma once
// File > Export Figure… of the results window: which view, the size in pixels, the format and a
// transparent background. The figure itself is written by the viz export the CLI's `render` uses.
#include <QDialog>
#include <QString>

class QCheckBox;
class QComboBox;
class QLineEdit;
class QSpinBox;

namespace ms::gui {

struct FigureRequest {
  enum class View { Main, Tps } view = View::Main;
  QString path;
  int width = 1600;
  int height = 1200;
  QString format = QStringLiteral("png");  // png, svg, pdf
  bool transparentBackground = false;
};

class ExportFigureDialog : public QDialog {
  Q_OBJECT
public:
  ExportFigureDialog(const FigureRequest& initial, bool tpsAvailable, QWidget* parent = nullptr);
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
