#include "app/gui/annotation/landmark_points.h"

#include <algorithm>

namespace ms::gui {

bool AnnotatedPoint::operator==(const AnnotatedPoint& other) const {
  if (state != other.state) return false;
  if (state == PointState::Missing) return true;
  return surface.triangle == other.surface.triangle && surface.barycentric == other.surface.barycentric &&
         position == other.position;
}

int nextMissing(const SpecimenPoints& points, int after) {
  const int n = static_cast<int>(points.size());
  for (int step = 1; step <= n; ++step) {
    const int i = ((after + step) % n + n) % n;
    if (!points[static_cast<size_t>(i)].present()) return i;
  }
  return -1;
}

int countInState(const SpecimenPoints& points, PointState state) {
  return static_cast<int>(std::count_if(points.begin(), points.end(), [state](const AnnotatedPoint& p) { return p.state == state; }));
}

std::string landmarkCountText(const SpecimenPoints& points) {
  const int proposed = countInState(points, PointState::Proposed);
  return std::to_string(countInState(points, PointState::Placed)) + "/" + std::to_string(points.size()) +
         (proposed > 0 ? " +" + std::to_string(proposed) + " proposed" : "");
}

int placedCount(const SpecimenPoints& points) {
  return static_cast<int>(std::count_if(points.begin(), points.end(), [](const AnnotatedPoint& p) { return p.present(); }));
}

AnnotatedPoint pointOnSurface(const TriangleMesh& mesh, const SurfacePoint& surface, PointState state) {
  return {state, surface, evaluateSurfacePoint(mesh, surface)};
}

LandmarkSet toLandmarkSet(const SpecimenPoints& points) {
  LandmarkSet set;
  for (const AnnotatedPoint& p : points) {
    if (p.present()) set.entries.push_back(PlacedLandmark{p.surface, p.position});
    else set.entries.push_back(std::nullopt);
  }
  return set;
}

}  // namespace ms::gui
