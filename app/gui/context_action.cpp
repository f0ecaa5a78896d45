#include "app/gui/context_action.h"

#include <QAction>

#include "app/gui/annotation_selection.h"
#include "app/gui/project_document.h"

namespace ms::gui {

ContextAction::ContextAction(QAction* action, AppContext& context) : QObject(action), action_(action), context_(context) {
  connect(action, &QAction::triggered, this, [this] { onTriggered(); });
}

int ContextAction::currentSurfaceRow() const {
  const int row = context_.selection.specimen();
  const bool ok = row >= 0 && row < context_.document.specimens().count() && context_.document.specimens().specimen(row).mesh;
  return ok ? row : -1;
}

}  // namespace ms::gui
