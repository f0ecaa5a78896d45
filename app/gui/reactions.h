#pragma once
// Menu actions, ParaView style: each action owns one small reaction object that does its work.
#include <QObject>
#include <string>

#include "viz/render/scene_view.h"

class QAction;

namespace ms::gui {

class MainWindow;

// Base: connects the action's triggered() to onTriggered().
class Reaction : public QObject {
  Q_OBJECT
public:
  Reaction(QAction* action, MainWindow& window);

protected:
  virtual void onTriggered() = 0;
  QAction* action() const { return action_; }
  MainWindow& window() const { return window_; }

private:
  QAction* action_;
  MainWindow& window_;
};

// File > Add Meshes...: any supported surface format, several files at once, added to the project.
class OpenMeshReaction : public Reaction {
public:
  using Reaction::Reaction;

protected:
  void onTriggered() override;
};

// File > Open...: a MorphoSphere project (.json) replaces the document; meshes are added to it.
class OpenProjectReaction : public Reaction {
public:
  using Reaction::Reaction;

protected:
  void onTriggered() override;
};

// File > Export Figure...: the 3D view offscreen at twice its on-screen size, as PNG.
class ExportFigureReaction : public Reaction {
public:
  using Reaction::Reaction;

protected:
  void onTriggered() override;
};

// View > Reset Camera.
class ResetCameraReaction : public Reaction {
public:
  using Reaction::Reaction;

protected:
  void onTriggered() override;
};

// View > Standard Views > ...
class StandardViewReaction : public Reaction {
public:
  StandardViewReaction(QAction* action, MainWindow& window, viz::StandardView view);

protected:
  void onTriggered() override;

private:
  viz::StandardView view_;
};

// View > Show Triangle Edges (checkable).
class ShowEdgesReaction : public Reaction {
public:
  using Reaction::Reaction;

protected:
  void onTriggered() override;
};

// View > Show Orientation Axes (checkable).
class OrientationAxesReaction : public Reaction {
public:
  using Reaction::Reaction;

protected:
  void onTriggered() override;
};

// View > Colour By > (solid colour | one entry per vertex field of the current specimen).
class ColorByReaction : public Reaction {
public:
  ColorByReaction(QAction* action, MainWindow& window, std::string field);  // "" = solid colour

protected:
  void onTriggered() override;

private:
  std::string field_;
};

// Edit > Remove Specimen: undoable; enabled while a specimen is selected.
class RemoveSpecimenReaction : public Reaction {
public:
  RemoveSpecimenReaction(QAction* action, MainWindow& window);

protected:
  void onTriggered() override;
};

}  // namespace ms::gui
