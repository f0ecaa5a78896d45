#include "app/gui/annotation/landmark_interaction.h"

#include <cmath>

namespace ms::gui {

LandmarkInteraction::LandmarkInteraction(const SurfacePicker& picker, LandmarkInteractionOptions options)
    : picker_(picker), options_(options) {}

int LandmarkInteraction::landmarkAt(double x, double y, const SpecimenPoints& points) const {
  int best = -1;
  double bestDistance = options_.grabRadius;
  for (size_t i = 0; i < points.size(); ++i) {
    if (!points[i].present()) continue;
    const std::optional<Eigen::Vector2d> image = picker_.toDisplay(points[i].position);
    if (!image) continue;
    const double distance = std::hypot(image->x() - x, image->y() - y);
    if (distance <= bestDistance) {
      bestDistance = distance;
      best = static_cast<int>(i);
    }
  }
  return best;
}

LandmarkEdit LandmarkInteraction::press(double x, double y, const SpecimenPoints& points, int /*current*/) {
  pressX_ = x;
  pressY_ = y;
  dragLatest_.reset();
  const int grabbed = landmarkAt(x, y, points);
  if (grabbed >= 0) {
    mode_ = Mode::DraggingLandmark;
    dragIndex_ = grabbed;
    dragOriginal_ = points[static_cast<size_t>(grabbed)];
    LandmarkEdit edit;
    edit.kind = LandmarkEdit::Kind::Select;
    edit.index = grabbed;
    return edit;
  }
  // Not on a landmark: a click places, a drag turns the camera. The camera gets the press now so
  // that a drag rotates from where it started.
  mode_ = Mode::PendingClick;
  return {LandmarkEdit::Kind::Camera};
}

LandmarkEdit LandmarkInteraction::move(double x, double y, const SpecimenPoints& points) {
  switch (mode_) {
    case Mode::Idle:
      return {LandmarkEdit::Kind::Camera};
    case Mode::PendingClick:
      if (std::hypot(x - pressX_, y - pressY_) <= options_.clickTolerance) return {};
      mode_ = Mode::CameraDrag;
      return {LandmarkEdit::Kind::Camera};
    case Mode::CameraDrag:
      return {LandmarkEdit::Kind::Camera};
    case Mode::DraggingLandmark: {
      if (dragIndex_ < 0 || dragIndex_ >= static_cast<int>(points.size())) return {};
      const std::optional<SurfaceHit> hit = picker_.pick(x, y);
      if (!hit) return {};  // off the surface: the landmark stays where it was last on it
      LandmarkEdit edit;
      edit.kind = LandmarkEdit::Kind::Preview;
      edit.index = dragIndex_;
      edit.point = {PointState::Placed, hit->surface, hit->position};
      dragLatest_ = edit.point;
      return edit;
    }
  }
  return {};
}

LandmarkEdit LandmarkInteraction::release(double x, double y, const SpecimenPoints& points, int current) {
  const Mode mode = mode_;
  mode_ = Mode::Idle;
  if (mode == Mode::CameraDrag) return {LandmarkEdit::Kind::Camera};
  if (mode == Mode::DraggingLandmark) {
    if (!dragLatest_ || *dragLatest_ == dragOriginal_) return {};
    LandmarkEdit edit;
    edit.kind = LandmarkEdit::Kind::Move;
    edit.index = dragIndex_;
    edit.point = *dragLatest_;
    edit.original = dragOriginal_;
    return edit;
  }
  if (mode != Mode::PendingClick) return {};
  // A click places the current landmark when it is missing or proposed, else the next missing one;
  // a placed landmark moves only by dragging (a stray click must not move it).
  LandmarkEdit camera{LandmarkEdit::Kind::Camera};
  const bool currentOpen = current >= 0 && current < static_cast<int>(points.size()) &&
                           points[static_cast<size_t>(current)].state != PointState::Placed;
  const int target = currentOpen ? current : nextMissing(points, current);
  if (target < 0) return camera;  // every landmark placed and none selected
  const std::optional<SurfaceHit> hit = picker_.pick(x, y);
  if (!hit) return camera;
  LandmarkEdit edit;
  edit.kind = LandmarkEdit::Kind::Place;
  edit.index = target;
  edit.original = points[static_cast<size_t>(target)];
  edit.point = {PointState::Placed, hit->surface, hit->position};
  SpecimenPoints after = points;
  after[static_cast<size_t>(target)] = edit.point;
  edit.nextCurrent = nextMissing(after, target);
  return edit;
}

LandmarkEdit LandmarkInteraction::key(AnnotationKey key, const SpecimenPoints& points, int current) {
  if (key == AnnotationKey::Escape) {
    if (mode_ == Mode::DraggingLandmark && dragIndex_ >= 0) {
      mode_ = Mode::Idle;  // drop the drag: the landmark goes back where it was
      LandmarkEdit edit;
      edit.kind = LandmarkEdit::Kind::Preview;
      edit.index = dragIndex_;
      edit.point = dragOriginal_;
      return edit;
    }
    return {};
  }
  if (current < 0 || current >= static_cast<int>(points.size())) return {};
  const AnnotatedPoint& point = points[static_cast<size_t>(current)];
  LandmarkEdit edit;
  edit.index = current;
  edit.original = point;
  if (key == AnnotationKey::Delete && point.present()) {
    edit.kind = LandmarkEdit::Kind::Remove;
    return edit;
  }
  if (key == AnnotationKey::Accept && point.state == PointState::Proposed) {
    edit.kind = LandmarkEdit::Kind::Place;
    edit.point = point;
    edit.point.state = PointState::Placed;
    // The next landmark to review: the next one not yet placed (missing or proposed).
    SpecimenPoints after = points;
    after[static_cast<size_t>(current)] = edit.point;
    for (int step = 1; step < static_cast<int>(points.size()) && edit.nextCurrent < 0; ++step) {
      const int i = (current + step) % static_cast<int>(points.size());
      if (after[static_cast<size_t>(i)].state != PointState::Placed) edit.nextCurrent = i;
    }
    return edit;
  }
  return {};
}

}  // namespace ms::gui
