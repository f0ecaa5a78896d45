#pragma once
// One specimen's landmarks as the annotation works on them: per template landmark an exact surface
// point with an explicit state (3D Slicer markups style). Qt-free.
#include <optional>
#include <string>
#include <vector>

#include "core/landmarks/landmark_set.h"
#include "core/mesh/surface_point.h"

namespace ms::gui {

enum class PointState {
  Missing,   // not placed yet
  Proposed,  // suggested (e.g. by alignment to an annotated specimen), not yet accepted by the user
  Placed     // placed or accepted by the user
};

struct AnnotatedPoint {
  PointState state = PointState::Missing;
  SurfacePoint surface;          // triangle + barycentric on the specimen's mesh (when not missing)
  Vec3 position = Vec3::Zero();  // == evaluateSurfacePoint(mesh, surface)

  bool present() const { return state != PointState::Missing; }
  bool operator==(const AnnotatedPoint& other) const;
  bool operator!=(const AnnotatedPoint& other) const { return !(*this == other); }
};

using SpecimenPoints = std::vector<AnnotatedPoint>;

// The first missing landmark after `after` (wrapping around; after = -1 starts at 0); -1 when none is missing.
int nextMissing(const SpecimenPoints& points, int after);
int placedCount(const SpecimenPoints& points);  // present: placed or proposed
int countInState(const SpecimenPoints& points, PointState state);
// "5/7" placed of the template, "+2 proposed" when there are proposals: "5/7 +2 proposed".
std::string landmarkCountText(const SpecimenPoints& points);

// A point on `mesh` at `surface` (its position evaluated), in `state`.
AnnotatedPoint pointOnSurface(const TriangleMesh& mesh, const SurfacePoint& surface, PointState state = PointState::Placed);

// Present points (placed and proposed) as the core's landmark set, e.g. for writing or alignment.
LandmarkSet toLandmarkSet(const SpecimenPoints& points);

}  // namespace ms::gui
