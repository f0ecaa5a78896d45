#pragma once
// The base of every menu action, ParaView style: one small object per QAction that does the
// action's work on the AppContext (document, selection, view, tasks), never on the main window.
#include <QObject>

#include "app/gui/app_context.h"

class QAction;

namespace ms::gui {

class ContextAction : public QObject {
  Q_OBJECT
public:
  ContextAction(QAction* action, AppContext& context);  // owned by the action

protected:
  virtual void onTriggered() = 0;
  QAction* action() const { return action_; }
  AppContext& context() const { return context_; }
  // The current specimen's row when it has a surface, else -1.
  int currentSurfaceRow() const;

private:
  QAction* action_;
  AppContext& context_;
};

}  // namespace ms::gui
