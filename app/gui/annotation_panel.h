#pragma once
// The annotation panel: the "next to place" cue and every template landmark of the current
// specimen (placed, proposed or missing, with its description). Selecting a row makes that
// landmark current (highlighted in 3D; the next click places or moves it).
#include <QWidget>

#include "app/gui/app_context.h"
#include "app/gui/landmark_list_model.h"

class QLabel;
class QTableView;

namespace ms::gui {

class AnnotationPanel : public QWidget {
  Q_OBJECT
public:
  explicit AnnotationPanel(AppContext& context, QWidget* parent = nullptr);
  LandmarkListModel& model() { return model_; }
  QTableView& table() { return *table_; }
  // The cue's text, e.g. "Next: click the surface to place 3. vertex — Highest point…".
  QString cueText() const;
  QSize sizeHint() const override { return {330, 420}; }  // a side panel: the 3D view gets the width

private:
  void updateCue();

  AppContext& context_;
  LandmarkListModel model_;
  QLabel* cue_ = nullptr;
  QTableView* table_ = nullptr;
};

}  // namespace ms::gui
