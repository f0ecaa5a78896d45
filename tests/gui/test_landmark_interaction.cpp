// The landmark placement interaction model without a display: a fake picker looks at the plane
// z = 0 from above (display = 10 x world), so every pick has a known exact answer.
#include <gtest/gtest.h>

#include "app/gui/annotation/landmark_interaction.h"

namespace {

using ms::gui::AnnotatedPoint;
using ms::gui::LandmarkEdit;
using ms::gui::PointState;
using Kind = ms::gui::LandmarkEdit::Kind;

// Two triangles covering [0, 10] x [0, 10] in z = 0.
ms::TriangleMesh square() {
  ms::TriangleMesh mesh;
  mesh.vertices = {ms::Vec3(0, 0, 0), ms::Vec3(10, 0, 0), ms::Vec3(10, 10, 0), ms::Vec3(0, 10, 0)};
  mesh.triangles = {ms::Triangle{0, 1, 2}, ms::Triangle{0, 2, 3}};
  return mesh;
}

class PlanePicker : public ms::gui::SurfacePicker {
public:
  explicit PlanePicker(const ms::TriangleMesh& mesh) : mesh_(mesh) {}
  std::optional<ms::gui::SurfaceHit> pick(double x, double y) const override {
    const ms::Vec3 p(x / 10.0, y / 10.0, 0.0);
    for (int t = 0; t < mesh_.triangleCount(); ++t) {
      const ms::Triangle& tri = mesh_.triangles[static_cast<size_t>(t)];
      const ms::Vec3 a = mesh_.vertices[static_cast<size_t>(tri[0])], b = mesh_.vertices[static_cast<size_t>(tri[1])],
                     c = mesh_.vertices[static_cast<size_t>(tri[2])];
      const double area = (b - a).cross(c - a).z();
      const double wa = (b - p).cross(c - p).z() / area, wb = (c - p).cross(a - p).z() / area, wc = 1.0 - wa - wb;
      if (wa >= 0 && wb >= 0 && wc >= 0) return ms::gui::SurfaceHit{{t, Eigen::Vector3d(wa, wb, wc)}, p};
    }
    return std::nullopt;
  }
  std::optional<Eigen::Vector2d> toDisplay(const ms::Vec3& world) const override {
    return Eigen::Vector2d(10.0 * world.x(), 10.0 * world.y());
  }

private:
  const ms::TriangleMesh& mesh_;
};

void applyEdit(const LandmarkEdit& edit, ms::gui::SpecimenPoints& points) {
  if (edit.kind == Kind::Place || edit.kind == Kind::Preview || edit.kind == Kind::Move)
    points[static_cast<size_t>(edit.index)] = edit.point;
  if (edit.kind == Kind::Remove) points[static_cast<size_t>(edit.index)] = AnnotatedPoint{};
}

struct Fixture : ::testing::Test {
  ms::TriangleMesh mesh = square();
  PlanePicker picker{mesh};
  ms::gui::LandmarkInteraction interaction{picker};
  ms::gui::SpecimenPoints points = ms::gui::SpecimenPoints(3);
};

TEST_F(Fixture, ClickPlacesTheCurrentLandmarkAtTheExactPointAndAdvances) {
  EXPECT_EQ(interaction.press(73.0, 21.0, points, 0).kind, Kind::Camera);
  const LandmarkEdit edit = interaction.release(73.0, 21.0, points, 0);
  ASSERT_EQ(edit.kind, Kind::Place);
  EXPECT_EQ(edit.index, 0);
  EXPECT_EQ(edit.nextCurrent, 1);
  EXPECT_EQ(edit.point.state, PointState::Placed);
  EXPECT_EQ(edit.point.surface.triangle, 0);  // below the diagonal x = y
  // Not snapped: the barycentric point evaluates to the clicked world point.
  EXPECT_LT((ms::evaluateSurfacePoint(mesh, edit.point.surface) - ms::Vec3(7.3, 2.1, 0)).norm(), 1e-12);
  EXPECT_GT(edit.point.surface.barycentric.minCoeff(), 0.05);
}

TEST_F(Fixture, WithoutACurrentLandmarkTheNextMissingIsPlacedAndAllPlacedClicksGoToTheCamera) {
  points[0] = ms::gui::pointOnSurface(mesh, {0, Eigen::Vector3d(0.5, 0.25, 0.25)});
  interaction.press(20, 80, points, -1);
  const LandmarkEdit edit = interaction.release(20, 80, points, -1);
  ASSERT_EQ(edit.kind, Kind::Place);
  EXPECT_EQ(edit.index, 1);
  EXPECT_EQ(edit.point.surface.triangle, 1);
  EXPECT_EQ(edit.nextCurrent, 2);
  applyEdit(edit, points);
  interaction.press(50, 90, points, -1);
  applyEdit(interaction.release(50, 90, points, -1), points);
  interaction.press(80, 10, points, -1);  // on the surface, away from every landmark
  EXPECT_EQ(interaction.release(80, 10, points, -1).kind, Kind::Camera);
}

TEST_F(Fixture, AClickNeverMovesAPlacedLandmarkItPlacesTheNextMissingOne) {
  points[0] = ms::gui::pointOnSurface(mesh, {0, Eigen::Vector3d(0.2, 0.6, 0.2)});
  interaction.press(30, 70, points, 0);  // landmark 0 is current and placed
  const LandmarkEdit edit = interaction.release(30, 70, points, 0);
  ASSERT_EQ(edit.kind, Kind::Place);
  EXPECT_EQ(edit.index, 1);
}

TEST_F(Fixture, DragRotatesTheCameraAndPlacesNothing) {
  interaction.press(30, 30, points, 0);
  EXPECT_EQ(interaction.move(31, 31, points).kind, Kind::None);  // within the click tolerance
  EXPECT_EQ(interaction.move(60, 40, points).kind, Kind::Camera);
  EXPECT_EQ(interaction.release(60, 40, points, 0).kind, Kind::Camera);
}

TEST_F(Fixture, ClickOffTheSurfaceGoesToTheCamera) {
  interaction.press(150, 30, points, 0);
  EXPECT_EQ(interaction.release(150, 30, points, 0).kind, Kind::Camera);
}

TEST_F(Fixture, DraggingALandmarkMovesItAlongTheSurfaceInOneStep) {
  points[1] = ms::gui::pointOnSurface(mesh, {0, Eigen::Vector3d(0.2, 0.6, 0.2)});  // at (8, 2)
  const LandmarkEdit grab = interaction.press(83, 18, points, 0);  // 5 px away: grabbed
  ASSERT_EQ(grab.kind, Kind::Select);
  EXPECT_EQ(grab.index, 1);
  EXPECT_TRUE(interaction.draggingLandmark());
  const AnnotatedPoint before = points[1];
  LandmarkEdit preview = interaction.move(60, 70, points);
  ASSERT_EQ(preview.kind, Kind::Preview);
  applyEdit(preview, points);
  EXPECT_EQ(interaction.move(300, 300, points).kind, Kind::None);  // off the surface: stays
  preview = interaction.move(25, 75, points);
  applyEdit(preview, points);
  const LandmarkEdit done = interaction.release(25, 75, points, 1);
  ASSERT_EQ(done.kind, Kind::Move);
  EXPECT_EQ(done.index, 1);
  EXPECT_EQ(done.original, before);
  EXPECT_EQ(done.point.surface.triangle, 1);
  EXPECT_LT((done.point.position - ms::Vec3(2.5, 7.5, 0)).norm(), 1e-12);
}

TEST_F(Fixture, PressOnALandmarkWithoutMovingChangesNothing) {
  points[0] = ms::gui::pointOnSurface(mesh, {0, Eigen::Vector3d(0.2, 0.6, 0.2)});
  EXPECT_EQ(interaction.press(80, 20, points, 2).kind, Kind::Select);
  EXPECT_EQ(interaction.release(80, 20, points, 0).kind, Kind::None);
}

TEST_F(Fixture, EscapeDuringADragPutsTheLandmarkBack) {
  points[0] = ms::gui::pointOnSurface(mesh, {0, Eigen::Vector3d(0.2, 0.6, 0.2)});
  const AnnotatedPoint before = points[0];
  interaction.press(80, 20, points, 0);
  applyEdit(interaction.move(50, 50, points), points);
  const LandmarkEdit back = interaction.key(ms::gui::AnnotationKey::Escape, points, 0);
  ASSERT_EQ(back.kind, Kind::Preview);
  EXPECT_EQ(back.point, before);
  EXPECT_FALSE(interaction.draggingLandmark());
}

TEST_F(Fixture, DeleteRemovesThePresentCurrentLandmarkOnly) {
  EXPECT_EQ(interaction.key(ms::gui::AnnotationKey::Delete, points, 0).kind, Kind::None);  // missing
  points[0] = ms::gui::pointOnSurface(mesh, {1, Eigen::Vector3d(0.3, 0.3, 0.4)});
  const LandmarkEdit edit = interaction.key(ms::gui::AnnotationKey::Delete, points, 0);
  EXPECT_EQ(edit.kind, Kind::Remove);
  EXPECT_EQ(edit.index, 0);
  EXPECT_EQ(edit.original, points[0]);
}

TEST_F(Fixture, AcceptTurnsAProposedPointIntoAPlacedOneAndGoesToTheNextUnplaced) {
  points[0] = ms::gui::pointOnSurface(mesh, {1, Eigen::Vector3d(0.3, 0.3, 0.4)}, PointState::Proposed);
  points[1] = ms::gui::pointOnSurface(mesh, {0, Eigen::Vector3d(0.3, 0.3, 0.4)}, PointState::Placed);
  points[2] = ms::gui::pointOnSurface(mesh, {0, Eigen::Vector3d(0.1, 0.3, 0.6)}, PointState::Proposed);
  const LandmarkEdit edit = interaction.key(ms::gui::AnnotationKey::Accept, points, 0);
  ASSERT_EQ(edit.kind, Kind::Place);
  EXPECT_EQ(edit.point.state, PointState::Placed);
  EXPECT_EQ(edit.point.surface.barycentric, points[0].surface.barycentric);
  EXPECT_EQ(edit.nextCurrent, 2);
}

TEST(LandmarkPoints, NextMissingWrapsAround) {
  ms::gui::SpecimenPoints points(4);
  points[0].state = points[2].state = PointState::Placed;
  EXPECT_EQ(ms::gui::nextMissing(points, -1), 1);
  EXPECT_EQ(ms::gui::nextMissing(points, 1), 3);
  EXPECT_EQ(ms::gui::nextMissing(points, 3), 1);
  points[1].state = points[3].state = PointState::Proposed;
  EXPECT_EQ(ms::gui::nextMissing(points, 0), -1);
}

}  // namespace
