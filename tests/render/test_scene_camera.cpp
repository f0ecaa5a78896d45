// SceneView's camera and picking: picking returns the triangle the renderer drew under the pixel
// (decoded from a colour per triangle) with barycentrics reproducing the world point, at device
// pixel ratio 2 and with the window centre off the middle; fits keep the scalar bar's side free;
// a large surface is drawn as its stand-in while the camera moves.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/common/errors.h"
#include "core/mesh/icosphere.h"
#include "core/mesh/surface_point.h"
#include "tests/render/image_compare.h"
#include "tests/render/pixel_checks.h"
#include "tests/render/require_display.h"
#include "tests/render/test_meshes.h"
#include "viz/render/color_map.h"
#include "viz/render/scene_view.h"

namespace {

using ms::Vec2;
using ms::Vec3;
using ms::test::bytes;
using ms::test::kBackground;
using ms::test::pixel;
using ms::viz::ColorMap;
using ms::viz::Rgb;
using ms::viz::RgbImage;
using ms::viz::SceneView;
constexpr auto difference = ms::test::maxChannelDifference;

// Every triangle with its own three vertices, so a per-vertex scalar can be constant per triangle.
ms::TriangleMesh separateTriangles(const ms::TriangleMesh& mesh) {
  ms::TriangleMesh result;
  for (const ms::Triangle& t : mesh.triangles) {
    const int base = result.vertexCount();
    for (int k = 0; k < 3; ++k) result.vertices.push_back(mesh.vertices[t[k]]);
    result.triangles.push_back({base, base + 1, base + 2});
  }
  return result;
}

// A sphere of 80 triangles, triangle t drawn unlit in the viridis colour of t / 79.
struct TriangleColouredSphere {
  SceneView view;
  ms::TriangleMesh mesh = separateTriangles(ms::makeIcosphere(1));
  SceneView::SurfaceId id = 0;
  std::vector<std::array<int, 3>> colours;

  TriangleColouredSphere() {
    view.setBackground(kBackground);
    ms::viz::SurfaceStyle style;
    style.lit = false;
    id = view.addSurface(mesh, style);
    ms::viz::ScalarColoring coloring;
    coloring.showScalarBar = false;
    const int n = mesh.triangleCount();
    for (int t = 0; t < n; ++t) coloring.values.insert(coloring.values.end(), 3, static_cast<double>(t));
    coloring.minimum = 0.0;
    coloring.maximum = n - 1.0;
    view.setScalars(id, coloring);
    for (int t = 0; t < n; ++t) colours.push_back(bytes(ms::viz::colorMapAt(ColorMap::Viridis, t / (n - 1.0))));
    view.setCameraFitting(Vec3(0.3, 0.5, 1.0), Vec3(0, 1, 0));
  }
  // The triangle whose colour is nearest to the pixel's, or -1 when no colour is within 2.
  int decode(const std::array<int, 3>& c) const {
    int best = -1;
    int bestDifference = 3;
    for (int t = 0; t < static_cast<int>(colours.size()); ++t) {
      const int d = difference(colours[t], c);
      if (d < bestDifference) {
        bestDifference = d;
        best = t;
      }
    }
    return best;
  }
};

bool uniformNeighbourhood(const RgbImage& image, int x, int y) {
  if (x < 1 || y < 1 || x + 1 >= image.width || y + 1 >= image.height) return false;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx)
      if (difference(pixel(image, x + dx, y + dy), pixel(image, x, y)) > 0) return false;
  return true;
}

void expectPickingMatchesTheImage(double pixelRatio, const Vec2& windowCentre = Vec2::Zero()) {
  TriangleColouredSphere scene;
  const int width = 240;
  const int height = 180;
  scene.view.setDevicePixelRatio(pixelRatio);
  scene.view.setViewportSize(width, height);  // device pixels
  ms::viz::CameraPose pose = scene.view.camera();
  pose.windowCentre = windowCentre;
  scene.view.setCamera(pose);
  const RgbImage image = scene.view.renderImage(width, height);
  int checked = 0;
  int background = 0;
  for (int y = 2; y < height - 2; y += 3) {
    for (int x = 2; x < width - 2; x += 3) {
      if (!uniformNeighbourhood(image, x, y)) continue;  // edges: rasterization may go either way
      const double logicalX = (x + 0.5) / pixelRatio;
      const double logicalY = (y + 0.5) / pixelRatio;
      const auto picked = scene.view.pick(logicalX, logicalY);
      if (difference(pixel(image, x, y), bytes(kBackground)) <= 1) {
        EXPECT_FALSE(picked) << "background at (" << x << ", " << y << ") picked triangle " << picked->point.triangle;
        ++background;
        continue;
      }
      const int drawn = scene.decode(pixel(image, x, y));
      ASSERT_GE(drawn, 0) << "pixel (" << x << ", " << y << ") has no triangle colour";
      ASSERT_TRUE(picked) << "nothing picked at (" << x << ", " << y << ")";
      EXPECT_EQ(picked->point.triangle, drawn) << "at (" << x << ", " << y << ")";
      EXPECT_EQ(picked->surface, scene.id);
      // The barycentrics reproduce the world point, which projects back onto the clicked position.
      const Vec3 fromWeights = ms::evaluateSurfacePoint(scene.mesh, picked->point);
      EXPECT_LT((fromWeights - picked->position).norm(), 1e-6);
      EXPECT_GE(picked->point.barycentric.minCoeff(), 0.0);
      EXPECT_NEAR(picked->point.barycentric.sum(), 1.0, 1e-12);
      const auto back = scene.view.worldToDisplay(picked->position);
      ASSERT_TRUE(back);
      EXPECT_NEAR(back->x(), logicalX, 1e-6);
      EXPECT_NEAR(back->y(), logicalY, 1e-6);
      ++checked;
    }
  }
  EXPECT_GT(checked, 300);
  EXPECT_GT(background, 100);
}

TEST(ScenePicking, PickedTriangleIsTheOneDrawnUnderThePixel) {
  REQUIRE_DISPLAY();
  expectPickingMatchesTheImage(1.0);
}

TEST(ScenePicking, LogicalPixelsAreScaledByTheDevicePixelRatio) {
  REQUIRE_DISPLAY();
  expectPickingMatchesTheImage(2.0);
}

// A fit that keeps the scalar bar's side free draws the focal point off the middle: picking and
// worldToDisplay follow the shifted frustum.
TEST(ScenePicking, FollowsAWindowCentreOffTheMiddle) {
  REQUIRE_DISPLAY();
  expectPickingMatchesTheImage(1.0, Vec2(0.3, -0.15));
}

TEST(ScenePicking, FrontMostSurfaceWinsAndRaysAreUnit) {
  SceneView view;  // no display needed: picking is geometry only
  ms::TriangleMesh back = ms::test::twoPanels();
  ms::TriangleMesh front = ms::test::twoPanels();
  for (Vec3& v : front.vertices) v.z() += 0.5;  // nearer to the +z camera
  const auto backId = view.addSurface(back);
  const auto frontId = view.addSurface(front);
  view.setCameraFitting(Vec3(0, 0, 1), Vec3(0, 1, 0));
  view.setViewportSize(400, 300);
  const auto hit = view.pick(100, 150);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->surface, frontId);
  EXPECT_NEAR(hit->position.z(), 0.5, 1e-12);
  view.setVisible(frontId, false);
  const auto behind = view.pick(100, 150);
  ASSERT_TRUE(behind);
  EXPECT_EQ(behind->surface, backId);
  EXPECT_FALSE(view.pick(200, 150));  // the gap between the panels
  const auto [origin, direction] = view.displayToWorldRay(200, 150);
  EXPECT_NEAR(direction.norm(), 1.0, 1e-12);
  EXPECT_NEAR(direction.z(), -1.0, 1e-12);  // the centre ray looks along -z
  // Moving the surface is seen by the next pick (the tree is refreshed lazily).
  std::vector<Vec3> moved = back.vertices;
  for (Vec3& v : moved) v.z() -= 2.0;
  view.setSurfacePositions(backId, moved);
  const Vec2 target = *view.worldToDisplay(Vec3(-1.1, 0.1, -2.0));
  const auto movedHit = view.pick(target.x(), target.y());
  ASSERT_TRUE(movedHit);
  EXPECT_LT((movedHit->position - Vec3(-1.1, 0.1, -2.0)).norm(), 1e-9);
}

TEST(SceneCamera, FittingPresetsAndRotationAxes) {
  SceneView view;
  view.addSurface(ms::makeIcosphere(2));
  view.setCameraFitting(Vec3(2, 0, 0), Vec3(0.3, 0, 1));
  const Eigen::Matrix3d r = view.cameraRotation();
  EXPECT_LT((r.row(2).transpose() - Vec3(1, 0, 0)).norm(), 1e-12);  // back: towards the camera
  EXPECT_LT((r.row(1).transpose() - Vec3(0, 0, 1)).norm(), 1e-12);  // up, made orthogonal
  EXPECT_LT((r.row(0).transpose() - Vec3(0, 1, 0)).norm(), 1e-12);  // right = up x back
  const ms::viz::CameraPose pose = view.camera();
  EXPECT_LT((pose.focalPoint - Vec3::Zero()).norm(), 1e-9);
  EXPECT_GT(pose.position.x(), 3.0);
  ms::viz::CameraPose other = pose;
  other.position = Vec3(0, -7, 0);
  other.viewUp = Vec3(0, 0, 1);
  view.setCamera(other);
  EXPECT_LT((view.camera().position - other.position).norm(), 1e-12);
  EXPECT_THROW(view.setCameraFitting(Vec3(0, 0, 1), Vec3(0, 0, 2)), ms::InvalidInputError);
  EXPECT_THROW(view.setDevicePixelRatio(0.0), ms::InvalidInputError);
}

// Columns [first, last] where `a` differs from `b` (an image, or a colour everywhere) by more than
// `threshold`, over rows [top, bottom).
template <typename Reference>
std::pair<int, int> differingColumns(const RgbImage& a, const Reference& b, int top, int bottom, int threshold) {
  int first = a.width, last = -1;
  for (int y = top; y < bottom; ++y) {
    for (int x = 0; x < a.width; ++x) {
      std::array<int, 3> other{};
      if constexpr (std::is_same_v<Reference, RgbImage>) {
        other = pixel(b, x, y);
      } else {
        other = b;
      }
      if (difference(pixel(a, x, y), other) > threshold) {
        first = std::min(first, x);
        last = std::max(last, x);
      }
    }
  }
  return {first, last};
}

// A fitted camera leaves the scalar bar's side free where the centred scene would reach under the
// bar (narrow, square and small views), and keeps the scene centred where it would not (a wide
// view: figures keep their layout).
TEST(SceneCamera, AFitKeepsTheScalarBarsSideFreeWhereTheSceneWouldReachUnderIt) {
  REQUIRE_DISPLAY();
  const Rgb green{0.0, 1.0, 0.0};  // far from every viridis colour, lit or not
  for (const auto& [width, height] : std::vector<std::pair<int, int>>{{360, 640}, {600, 600}, {240, 180}, {1600, 900}}) {
    SCOPED_TRACE(std::to_string(width) + " x " + std::to_string(height));
    SceneView view;
    view.setBackground(green);
    view.setOrientationAxesVisible(false);
    view.setViewportSize(width, height);
    const ms::TriangleMesh sphere = ms::makeIcosphere(3);
    const auto id = view.addSurface(sphere);
    ms::viz::ScalarColoring coloring;
    coloring.name = "height";
    for (const Vec3& v : sphere.vertices) coloring.values.push_back(v.z());
    view.setScalars(id, coloring);
    view.setCameraFitting(Vec3(1, 0, 0), Vec3(0, 0, 1));
    const RgbImage withBar = view.renderImage(width, height);
    coloring.showScalarBar = false;
    view.setScalars(id, coloring);  // the camera stays
    const RgbImage plain = view.renderImage(width, height);
    const auto [surfaceLeft, surfaceRight] = differingColumns(plain, bytes(green), 0, height, 40);
    // The bar and its tick labels, below its title (the bar's box spans 14-80 % of the height from the bottom).
    const auto [barLeft, barRight] = differingColumns(withBar, plain, height * 22 / 100, height * 84 / 100, 40);
    ASSERT_GE(surfaceRight, 0);
    ASSERT_GE(barRight, 0);
    EXPECT_LT(surfaceRight, barLeft) << "the surface reaches under the scalar bar";
    EXPECT_GT(surfaceRight - surfaceLeft, std::min(width, height) / 3) << "the surface is not shrunk away";
    const bool wide = width == 1600;
    EXPECT_EQ(view.camera().windowCentre.x() == 0.0, wide) << "centred only where it already cleared the bar";
  }
}

RgbImage rgbFromRgba(const std::vector<std::uint8_t>& rgba, int width, int height) {
  RgbImage image;
  image.width = width;
  image.height = height;
  image.pixels.resize(static_cast<std::size_t>(3) * width * height);
  for (std::size_t k = 0; k < static_cast<std::size_t>(width) * height; ++k)
    for (int c = 0; c < 3; ++c) image.pixels[3 * k + c] = rgba[4 * k + c];
  return image;
}

// While the camera moves, a large surface is drawn as its vertex-clustered stand-in; the frame after
// the motion draws it whole again, pixel for pixel as before; picking and figures always use the
// whole surface; small surfaces and morphs are never replaced.
// A surface prepared away from the view (as the loading job does) is drawn, picked and stood in
// for exactly as the same mesh added to a view; its stand-in follows the view's stand-in size.
TEST(SceneInteraction, APreparedSurfaceIsDrawnPickedAndStoodInForAsTheMeshAddedToTheView) {
  REQUIRE_DISPLAY();
  ms::TriangleMesh mesh = ms::makeIcosphere(7);  // two spheres of 327,680 triangles: above the stand-in threshold
  const ms::TriangleMesh second = mesh;
  for (Vec3& v : mesh.vertices) v = v.cwiseProduct(Vec3(1.2, 0.9, 1.0));
  const int offset = mesh.vertexCount();
  for (const Vec3& v : second.vertices) mesh.vertices.push_back(0.5 * v + Vec3(1.6, 0.2, 0.0));
  for (const ms::Triangle& t : second.triangles) mesh.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});

  ms::viz::PreparedSurface prepared(mesh);
  SceneView fromPrepared, direct;
  for (SceneView* view : {&fromPrepared, &direct}) {
    view->setViewportSize(320, 240);
    view->setInteractionStandIns(400000, 5000);  // before the prepared surface arrives with its own
  }
  const auto preparedId = fromPrepared.addSurface(std::move(prepared));
  EXPECT_TRUE(prepared.empty());
  EXPECT_THROW(fromPrepared.addSurface(std::move(prepared)), ms::InvalidInputError);
  const auto directId = direct.addSurface(mesh);
  for (SceneView* view : {&fromPrepared, &direct}) view->setCameraFitting(Vec3(0.3, -1.0, 0.4), Vec3(0, 0, 1));

  const RgbImage image = fromPrepared.renderImage(320, 240);
  EXPECT_EQ(ms::test::compareImages(image, direct.renderImage(320, 240), 0).maxDifference, 0);
  int hits = 0;
  for (int y = 10; y < 240; y += 10) {
    for (int x = 10; x < 320; x += 10) {
      const auto a = fromPrepared.pick(x, y);
      const auto b = direct.pick(x, y);
      ASSERT_EQ(a.has_value(), b.has_value()) << x << ", " << y;
      if (!a) continue;
      ++hits;
      EXPECT_EQ(a->surface, preparedId);
      EXPECT_EQ(b->surface, directId);
      EXPECT_EQ(a->point.triangle, b->point.triangle) << x << ", " << y;
      EXPECT_EQ(a->point.barycentric, b->point.barycentric) << x << ", " << y;
    }
  }
  EXPECT_GT(hits, 100);

  for (SceneView* view : {&fromPrepared, &direct}) view->setInteracting(true);
  const RgbImage moving = fromPrepared.renderImage(320, 240);
  EXPECT_LT(fromPrepared.lastDrawnSurfaceTriangles(), 10000u) << "the view's stand-in size, not the prepared default";
  EXPECT_EQ(ms::test::compareImages(moving, direct.renderImage(320, 240), 0).maxDifference, 0);
  EXPECT_EQ(fromPrepared.lastDrawnSurfaceTriangles(), direct.lastDrawnSurfaceTriangles());

  // A surface without triangles (no pick tree) is prepared and added as addSurface takes it.
  ms::TriangleMesh points;
  points.vertices = {Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY()};
  SceneView empty;
  empty.setViewportSize(64, 48);
  empty.addSurface(ms::viz::PreparedSurface(points));
  EXPECT_EQ(empty.surfaceCount(), 1);
  EXPECT_FALSE(empty.pick(32, 24));
}

// A surface taken out of a view (to come back to later without preparing it anew) is drawn and
// picked, in that view again or in another, as it was, with its colouring.
TEST(SceneInteraction, ATakenSurfaceIsDrawnAndPickedAgainAsBefore) {
  REQUIRE_DISPLAY();
  ms::TriangleMesh mesh = ms::makeIcosphere(5);
  for (Vec3& v : mesh.vertices) v = v.cwiseProduct(Vec3(1.3, 0.8, 1.0));
  ms::viz::ScalarColoring coloring;
  coloring.name = "height";
  coloring.showScalarBar = false;
  for (const Vec3& v : mesh.vertices) coloring.values.push_back(v.z());
  SceneView first, second;
  for (SceneView* view : {&first, &second}) view->setViewportSize(320, 240);
  const auto id = first.addSurface(mesh);
  first.setScalars(id, coloring);
  first.setCameraFitting(Vec3(0.3, -1.0, 0.4), Vec3(0, 0, 1));
  const RgbImage before = first.renderImage(320, 240);
  std::vector<std::optional<SceneView::SurfacePick>> picks;
  for (int y = 10; y < 240; y += 20)
    for (int x = 10; x < 320; x += 20) picks.push_back(first.pick(x, y));

  ms::viz::PreparedSurface taken = first.takeSurface(id);
  EXPECT_FALSE(taken.empty());
  EXPECT_FALSE(first.hasSurface(id));
  EXPECT_EQ(first.surfaceCount(), 0);
  EXPECT_THROW(first.takeSurface(id), ms::InvalidInputError);
  EXPECT_FALSE(first.pick(160, 120)) << "nothing left to pick";

  const auto secondId = second.addSurface(std::move(taken));
  EXPECT_TRUE(taken.empty());
  second.setCameraFitting(Vec3(0.3, -1.0, 0.4), Vec3(0, 0, 1));
  EXPECT_EQ(ms::test::compareImages(second.renderImage(320, 240), before, 0).maxDifference, 0) << "colours kept";
  std::size_t k = 0, hits = 0;
  for (int y = 10; y < 240; y += 20) {
    for (int x = 10; x < 320; x += 20, ++k) {
      const auto again = second.pick(x, y);
      ASSERT_EQ(again.has_value(), picks[k].has_value()) << x << ", " << y;
      if (!again) continue;
      ++hits;
      EXPECT_EQ(again->surface, secondId);
      EXPECT_EQ(again->point.triangle, picks[k]->point.triangle);
      EXPECT_EQ(again->point.barycentric, picks[k]->point.barycentric);
    }
  }
  EXPECT_GT(hits, 20u);

  // Back into the view it came from (what the annotation window does on returning to a specimen).
  first.addSurface(second.takeSurface(secondId));
  EXPECT_EQ(ms::test::compareImages(first.renderImage(320, 240), before, 0).maxDifference, 0);
}

TEST(SceneInteraction, ALargeSurfaceIsDrawnAsItsStandInWhileTheCameraMovesAndWholeAfter) {
  REQUIRE_DISPLAY();
  SceneView view;
  view.setViewportSize(320, 240);
  const ms::TriangleMesh sphere = ms::makeIcosphere(5);  // 20,480 triangles
  const auto id = view.addSurface(sphere);
  ms::viz::ScalarColoring coloring;
  coloring.name = "height";
  coloring.showScalarBar = false;
  for (const Vec3& v : sphere.vertices) coloring.values.push_back(v.z());
  view.setScalars(id, coloring);
  ms::TriangleMesh small = ms::makeIcosphere(2);  // 320 triangles, beside it
  for (Vec3& p : small.vertices) p = 0.3 * p + Vec3(1.3, 0.0, 0.0);
  view.addSurface(small);
  view.setInteractionStandIns(10000, 2000);
  view.setCameraFitting(Vec3(0.3, -1.0, 0.4), Vec3(0, 0, 1));
  const RgbImage whole = view.renderImage(320, 240);
  EXPECT_EQ(view.lastDrawnSurfaceTriangles(), 20480u + 320u);

  view.mousePress(ms::viz::MouseButton::Left, 160, 120, {});
  EXPECT_TRUE(view.interacting());
  const RgbImage coarse = view.renderImage(320, 240);
  const std::size_t moving = view.lastDrawnSurfaceTriangles();
  EXPECT_GT(moving, 320u + 1000u);
  EXPECT_LT(moving, 320u + 4000u) << "the large surface is drawn as a stand-in of about 2,000 triangles";
  const std::filesystem::path artifacts = std::filesystem::path(MORPHOSPHERE_BINARY_DIR) / "test-artifacts" / "render";
  std::filesystem::create_directories(artifacts);
  ms::test::writePngImage(whole, artifacts / "stand_in_whole.png");
  ms::test::writePngImage(coarse, artifacts / "stand_in_moving.png");
  const ms::test::ImageDifference d = ms::test::compareImages(coarse, whole, 40);
  EXPECT_LT(d.fractionDifferent, 0.03) << "the stand-in looks like the surface (largest difference " << d.maxDifference << ")";
  EXPECT_LT(d.meanDifference, 3.0);
  // Picking is on the whole surface: the picked point lies on one of its triangles.
  const auto picked = view.pick(160, 120);
  ASSERT_TRUE(picked);
  EXPECT_EQ(picked->surface, id);
  EXPECT_LT((ms::evaluateSurfacePoint(sphere, picked->point) - picked->position).norm(), 1e-9);
  // A figure exported meanwhile is whole.
  const std::vector<std::uint8_t> figure = view.renderRgba(320, 240, false, 0);
  EXPECT_EQ(view.lastDrawnSurfaceTriangles(), 20480u + 320u);
  EXPECT_EQ(ms::test::compareImages(rgbFromRgba(figure, 320, 240), whole, 0).maxDifference, 0);

  view.mouseRelease(ms::viz::MouseButton::Left, 160, 120);
  EXPECT_FALSE(view.interacting());
  EXPECT_EQ(ms::test::compareImages(view.renderImage(320, 240), whole, 0).maxDifference, 0) << "whole again";
  EXPECT_EQ(view.lastDrawnSurfaceTriangles(), 20480u + 320u);

  // The mesh's edges are not drawn on its stand-in, whose triangles are not the mesh's.
  ms::viz::SurfaceStyle edged;
  edged.showEdges = true;
  view.setStyle(id, edged);
  const RgbImage withEdges = view.renderImage(320, 240);
  EXPECT_GT(ms::test::compareImages(withEdges, whole, 40).fractionDifferent, 0.05) << "edges drawn on the whole surface";
  view.mousePress(ms::viz::MouseButton::Left, 160, 120, {});
  EXPECT_LT(ms::test::compareImages(view.renderImage(320, 240), whole, 40).fractionDifferent, 0.03);
  view.mouseRelease(ms::viz::MouseButton::Left, 160, 120);
  view.setStyle(id, {});

  // A wheel burst, bracketed by setInteracting. The icosphere's stand-in is its level 3 on its own
  // vertices (1,280 triangles), so it follows a GPU morph.
  view.setInteracting(true);
  view.renderImage(320, 240);
  EXPECT_EQ(view.lastDrawnSurfaceTriangles(), 320u + 1280u);
  std::vector<Vec3> end = sphere.vertices;
  for (Vec3& p : end) p *= 1.1;
  view.setSurfaceMorph(id, end);
  view.setSurfaceMorphT(id, 1.0);
  const RgbImage morphedCoarse = view.renderImage(320, 240);
  EXPECT_EQ(view.lastDrawnSurfaceTriangles(), 320u + 1280u);
  view.setInteracting(false);
  const RgbImage morphedWhole = view.renderImage(320, 240);
  EXPECT_EQ(view.lastDrawnSurfaceTriangles(), 20480u + 320u);
  EXPECT_LT(ms::test::compareImages(morphedCoarse, morphedWhole, 40).fractionDifferent, 0.03);
  EXPECT_GT(ms::test::compareImages(morphedWhole, whole, 40).fractionDifferent, 0.01) << "the morph moved the surface";
  EXPECT_THROW(view.setInteractionStandIns(0, 100), ms::InvalidInputError);

  // The same sphere with its triangles in another order is no subdivision: clustered while the
  // camera moves, and drawn whole while it morphs.
  ms::TriangleMesh reordered = sphere;
  std::reverse(reordered.triangles.begin(), reordered.triangles.end());
  SceneView other;
  other.setViewportSize(320, 240);
  other.setInteractionStandIns(10000, 2000);
  const auto otherId = other.addSurface(reordered);
  other.setInteracting(true);
  other.renderImage(320, 240);
  EXPECT_GT(other.lastDrawnSurfaceTriangles(), 1000u);
  EXPECT_LT(other.lastDrawnSurfaceTriangles(), 4000u);
  EXPECT_NE(other.lastDrawnSurfaceTriangles(), 1280u) << "clustered, not a subdivision level";
  other.setSurfaceMorph(otherId, end);
  other.renderImage(320, 240);
  EXPECT_EQ(other.lastDrawnSurfaceTriangles(), 20480u);
}

}  // namespace

namespace {

// A level-7 remesh while its morph animates: drawn as its level 6 on its own vertices (81,920
// triangles), which follows the GPU morph, a colour map set meanwhile and a spherical texture, and
// looks as the whole surface does at the same t; whole again on the frame after, and in figures.
TEST(SceneInteraction, ALevel7RemeshAnimatesAsItsLevel6AndIsWholeWhenTheMorphStops) {
  REQUIRE_DISPLAY();
  ms::TriangleMesh remesh = ms::makeIcosphere(7);
  const std::vector<Vec3> directions = remesh.vertices;
  for (Vec3& v : remesh.vertices) v *= 1.0 + 0.15 * std::sin(3 * v.x()) * std::cos(2 * v.y());
  std::vector<Vec3> end = remesh.vertices;
  for (Vec3& p : end) p = p.cwiseProduct(Vec3(1.3, 0.8, 1.0));
  SceneView view;
  view.setViewportSize(400, 300);
  const auto id = view.addSurface(remesh);
  view.setSurfaceMorph(id, end);
  view.setSurfaceMorphT(id, 0.5);
  view.setCameraFitting(Vec3(0.3, -1.0, 0.4), Vec3(0, 0, 1));
  int frames = 0;
  const auto compareAnimatedToWhole = [&](const char* what) {
    view.setAnimating(true);
    EXPECT_TRUE(view.interacting());
    const RgbImage animated = view.renderImage(400, 300);
    EXPECT_EQ(view.lastDrawnSurfaceTriangles(), 81920u) << what;
    // A figure meanwhile is whole.
    view.renderRgba(400, 300, false, 0);
    EXPECT_EQ(view.lastDrawnSurfaceTriangles(), 327680u) << what;
    view.setAnimating(false);
    const RgbImage whole = view.renderImage(400, 300);
    EXPECT_EQ(view.lastDrawnSurfaceTriangles(), 327680u) << what;
    const ms::test::ImageDifference d = ms::test::compareImages(animated, whole, 40);
    EXPECT_LT(d.fractionDifferent, 0.01) << what << " (largest difference " << d.maxDifference << ")";
    EXPECT_LT(d.meanDifference, 1.5) << what;
    const std::filesystem::path artifacts = std::filesystem::path(MORPHOSPHERE_BINARY_DIR) / "test-artifacts" / "render";
    std::filesystem::create_directories(artifacts);
    const std::string name = std::string("level7_animated_") + std::to_string(++frames);
    ms::test::writePngImage(animated, artifacts / (name + "_level6.png"));
    ms::test::writePngImage(whole, artifacts / (name + "_whole.png"));
    return whole;
  };
  const RgbImage half = compareAnimatedToWhole("grey, t = 0.5");
  view.setSurfaceMorphT(id, 1.0);
  const RgbImage full = compareAnimatedToWhole("grey, t = 1");
  EXPECT_GT(ms::test::compareImages(full, half, 40).fractionDifferent, 0.01) << "the morph moved the surface";

  ms::viz::ScalarColoring coloring;
  coloring.name = "x";
  coloring.showScalarBar = false;
  for (const Vec3& v : remesh.vertices) coloring.values.push_back(v.x());
  view.setScalars(id, coloring);
  const RgbImage coloured = compareAnimatedToWhole("coloured, t = 1");
  EXPECT_GT(ms::test::compareImages(coloured, full, 40).fractionDifferent, 0.1) << "the colour map is drawn (the surface covers a quarter of the image)";

  ms::viz::TextureImage checker;
  checker.width = checker.height = 64;
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) {
      const std::uint8_t value = ((x / 8 + y / 8) % 2) ? 230 : 30;
      checker.rgba.insert(checker.rgba.end(), {value, value, value, 255});
    }
  }
  view.setSphericalTexture(id, checker, directions, Eigen::Matrix3d::Identity());
  const RgbImage textured = compareAnimatedToWhole("textured, t = 1");
  EXPECT_GT(ms::test::compareImages(textured, coloured, 40).fractionDifferent, 0.1) << "the texture is drawn";
}

}  // namespace
