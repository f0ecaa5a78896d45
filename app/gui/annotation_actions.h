#pragma once
// The annotation's menu actions: one small object per action, working on the AppContext
// (document, selection, view), never on the main window.
#include <functional>

#include "app/gui/context_action.h"

namespace ms::gui {

class AnnotationController;

// Landmarks > Next / Previous Specimen (step = +1 / -1); the landmark to place there becomes current.
class StepSpecimenAction : public ContextAction {
public:
  StepSpecimenAction(QAction* action, AppContext& context, int step);

protected:
  void onTriggered() override;

private:
  int step_;
};

// Landmarks > Next / Previous Landmark.
class StepLandmarkAction : public ContextAction {
public:
  StepLandmarkAction(QAction* action, AppContext& context, int step);

protected:
  void onTriggered() override;

private:
  int step_;
};

// Landmarks > Delete Landmark, Accept Proposal, Show Labels: through the annotation controller.
class DeleteLandmarkAction : public ContextAction {
public:
  DeleteLandmarkAction(QAction* action, AppContext& context, AnnotationController& controller);

protected:
  void onTriggered() override;

private:
  AnnotationController& controller_;
};

class AcceptProposalAction : public ContextAction {
public:
  AcceptProposalAction(QAction* action, AppContext& context, AnnotationController& controller);

protected:
  void onTriggered() override;

private:
  AnnotationController& controller_;
};

class ShowLabelsAction : public ContextAction {
public:
  ShowLabelsAction(QAction* action, AppContext& context, AnnotationController& controller);

protected:
  void onTriggered() override;

private:
  AnnotationController& controller_;
};

// Landmarks > Import Landmarks…: any supported landmark file onto the current specimen; names
// matched to the template, the others and the template names the file lacks reported.
class ImportLandmarksAction : public ContextAction {
public:
  using ContextAction::ContextAction;
  void importFile(const QString& file);

protected:
  void onTriggered() override;
};

// Landmarks > Save Landmarks As…: the current specimen's placed landmarks in any supported format.
class SaveLandmarksAsAction : public ContextAction {
public:
  using ContextAction::ContextAction;
  void saveFile(const QString& file);

protected:
  void onTriggered() override;
};

// Landmarks > Propose Landmarks: aligns the most completely annotated other specimen to the
// current one (worker thread) and proposes its landmarks where the current lacks them; after a
// finished run, those guesses are refined through the run's consistent parameterization (the
// consensus pulled back through the current specimen's conformal map, landmark_proposal.h).
class ProposeLandmarksAction : public ContextAction {
public:
  using ContextAction::ContextAction;

protected:
  void onTriggered() override;
};

}  // namespace ms::gui
