#pragma once
// Landmark placement as an interaction model (ITK-SNAP style): the 3D view hands it pointer and key
// events with the current specimen's points, and it decides what they mean: place the current
// (or next missing) landmark at the exact picked surface point, grab and drag a landmark along the surface, delete
// or accept it, or leave the event to the camera. No Qt, no rendering: tested with a fake picker.
#include <optional>

#include "app/gui/annotation/landmark_points.h"

namespace ms::gui {

// A hit on the specimen's surface at a window position.
struct SurfaceHit {
  SurfacePoint surface;  // exact triangle + barycentric, never snapped to a vertex
  Vec3 position = Vec3::Zero();
};

// What the interaction needs from the 3D view. Coordinates are logical window pixels, origin top-left.
class SurfacePicker {
public:
  virtual ~SurfacePicker() = default;
  virtual std::optional<SurfaceHit> pick(double x, double y) const = 0;
  virtual std::optional<Eigen::Vector2d> toDisplay(const Vec3& world) const = 0;
};

enum class AnnotationKey { Delete, Accept, Escape };

// The decision for one event.
struct LandmarkEdit {
  enum class Kind {
    None,     // nothing to do
    Camera,   // give the event to the camera (rotate / pan / zoom)
    Select,   // make `index` the current landmark
    Place,    // put landmark `index` at `point` (one undoable step); then make `nextCurrent` current
    Preview,  // while dragging: show landmark `index` at `point` (not an undo step)
    Move,     // drag finished: landmark `index` from `original` to `point` (one undoable step)
    Remove    // delete landmark `index` (one undoable step)
  };
  Kind kind = Kind::None;
  int index = -1;
  AnnotatedPoint point;
  AnnotatedPoint original;
  int nextCurrent = -1;  // Place: the next missing landmark after it (-1: none left)
};

struct LandmarkInteractionOptions {
  double grabRadius = 9.0;      // pixels: a press this close to a landmark's image grabs it
  double clickTolerance = 4.0;  // pixels: a press and release this close is a click, not a camera drag
};

class LandmarkInteraction {
public:
  explicit LandmarkInteraction(const SurfacePicker& picker, LandmarkInteractionOptions options = {});

  // Left button. `current`: the current landmark (-1 none) of `points`.
  LandmarkEdit press(double x, double y, const SpecimenPoints& points, int current);
  LandmarkEdit move(double x, double y, const SpecimenPoints& points);
  LandmarkEdit release(double x, double y, const SpecimenPoints& points, int current);
  LandmarkEdit key(AnnotationKey key, const SpecimenPoints& points, int current);

  bool draggingLandmark() const { return mode_ == Mode::DraggingLandmark; }
  // The present landmark whose image is nearest (x, y) within the grab radius, or -1.
  int landmarkAt(double x, double y, const SpecimenPoints& points) const;

private:
  enum class Mode { Idle, PendingClick, CameraDrag, DraggingLandmark };

  const SurfacePicker& picker_;
  LandmarkInteractionOptions options_;
  Mode mode_ = Mode::Idle;
  double pressX_ = 0.0, pressY_ = 0.0;
  int dragIndex_ = -1;
  AnnotatedPoint dragOriginal_;
  std::optional<AnnotatedPoint> dragLatest_;
};

}  // namespace ms::gui
