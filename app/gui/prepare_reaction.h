#pragma once
// Specimen > Prepare…, Keep Prepared Surface, Save Prepared Surface As…: prepareSurface on the
// selected specimen that fails the check, in the background; the result is shown (report and
// distance to the original surface) until it is kept (undoable) or another specimen is selected.
#include <QObject>
#include <memory>
#include <vector>

#include "app/gui/context_action.h"
#include "app/gui/specimen.h"

namespace ms::gui {

// The preparation on show, shared by the three reactions below.
class PreparationSession : public QObject {
  Q_OBJECT
public:
  struct Pending {
    int row = -1;
    std::shared_ptr<const TriangleMesh> source;  // the specimen's mesh it was prepared from
    Specimen prepared;                            // the specimen as it would be kept
  };
  using QObject::QObject;

  const Pending* pending() const { return pending_.get(); }
  void set(std::unique_ptr<Pending> pending);
  void clear();

signals:
  void changed();

private:
  std::unique_ptr<Pending> pending_;
};

// The name of the per-vertex field with the distance of a prepared surface to the original.
inline constexpr const char* kDistanceToOriginal = "distance_to_original";

class PrepareReaction : public ContextAction {
public:
  PrepareReaction(QAction* action, AppContext& context, PreparationSession& session);

protected:
  void onTriggered() override;

private:
  void updateEnabled();
  PreparationSession& session_;
};

class KeepPreparedReaction : public ContextAction {
public:
  KeepPreparedReaction(QAction* action, AppContext& context, PreparationSession& session);

protected:
  void onTriggered() override;

private:
  PreparationSession& session_;
};

// Writes the prepared surface (pending, or the current specimen once kept) as PLY with the
// distance as a vertex property; refuses the specimen's own mesh file.
class SavePreparedReaction : public ContextAction {
public:
  SavePreparedReaction(QAction* action, AppContext& context, PreparationSession& session);

protected:
  void onTriggered() override;

private:
  void updateEnabled();
  const Specimen* target() const;
  PreparationSession& session_;
};

}  // namespace ms::gui
