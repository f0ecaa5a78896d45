#pragma once
// The File, Edit and View menus' actions: one small object per action (context_action.h).
#include <string>

#include "app/gui/context_action.h"
#include "viz/render/scene_view.h"

class QActionGroup;
class QMenu;

namespace ms::gui {

// File > Add Meshes...: any supported surface format, several files at once, added to the project.
class OpenMeshReaction : public ContextAction {
public:
  using ContextAction::ContextAction;

protected:
  void onTriggered() override;
};

// File > Open...: a MorphoSphere project (.json) replaces the document; meshes are added to it.
class OpenProjectReaction : public ContextAction {
public:
  using ContextAction::ContextAction;

protected:
  void onTriggered() override;
};

// File > Export Figure...: the 3D view offscreen at twice its on-screen size, as PNG.
class ExportFigureReaction : public ContextAction {
public:
  using ContextAction::ContextAction;

protected:
  void onTriggered() override;
};

// View > Reset Camera: the current specimen's canonical lateral view.
class ResetCameraReaction : public ContextAction {
public:
  using ContextAction::ContextAction;

protected:
  void onTriggered() override;
};

// View > Standard Views > ...
class StandardViewReaction : public ContextAction {
public:
  StandardViewReaction(QAction* action, AppContext& context, viz::StandardView view);

protected:
  void onTriggered() override;

private:
  viz::StandardView view_;
};

// View > Show Triangle Edges (checkable).
class ShowEdgesReaction : public ContextAction {
public:
  ShowEdgesReaction(QAction* action, AppContext& context);

protected:
  void onTriggered() override;
};

// View > Show Orientation Axes (checkable).
class OrientationAxesReaction : public ContextAction {
public:
  using ContextAction::ContextAction;

protected:
  void onTriggered() override;
};

// One entry of View > Colour By (solid colour or one vertex field).
class ColorByReaction : public ContextAction {
public:
  ColorByReaction(QAction* action, AppContext& context, std::string field);  // "" = solid colour

protected:
  void onTriggered() override;

private:
  std::string field_;
};

// View > Colour By: rebuilt, whenever a specimen is shown, with one entry per vertex field it has.
class ColorByMenu : public QObject {
public:
  ColorByMenu(QMenu* menu, AppContext& context);

private:
  void rebuild();
  QMenu* menu_;
  AppContext& context_;
  QActionGroup* group_ = nullptr;
};

// Edit > Remove Specimen: undoable; enabled while a specimen is selected.
class RemoveSpecimenReaction : public ContextAction {
public:
  RemoveSpecimenReaction(QAction* action, AppContext& context);

protected:
  void onTriggered() override;
};

}  // namespace ms::gui
