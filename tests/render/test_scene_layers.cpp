// SceneView's layers and picking: in-place updates change the image where geometry predicts,
// picking returns the triangle the renderer drew under the pixel (decoded from a colour per
// triangle) with barycentrics reproducing the world point, also at device pixel ratio 2.
#include <gtest/gtest.h>
#include <vtkActor.h>
#include <vtkActorCollection.h>
#include <vtkLookupTable.h>
#include <vtkMapper.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/common/errors.h"
#include "core/mesh/surface_point.h"
#include "core/mesh/icosphere.h"
#include "tests/render/image_compare.h"
#include "tests/render/pixel_checks.h"
#include "tests/render/require_display.h"
#include "tests/render/test_meshes.h"
#include "viz/render/color_map.h"
#include "viz/render/scene_props.h"
#include "viz/render/scene_view.h"

namespace {

using ms::Vec2;
using ms::Vec3;
using ms::viz::ColorMap;
using ms::viz::Rgb;
using ms::viz::RgbImage;
using ms::viz::SceneView;

const Rgb kBackground{0.2, 0.4, 0.6};

using ms::test::bytes;
using ms::test::pixel;
constexpr auto difference = ms::test::maxChannelDifference;

// Two unlit panels (test_meshes.h) on the test background.
SceneView::SurfaceId addUnlitPanels(SceneView& view) {
  view.setBackground(kBackground);
  ms::viz::SurfaceStyle style;
  style.lit = false;
  return view.addSurface(ms::test::twoPanels(), style);
}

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

  // A wheel burst, bracketed by setInteracting; a morphing surface is always drawn whole.
  view.setInteracting(true);
  view.renderImage(320, 240);
  EXPECT_LT(view.lastDrawnSurfaceTriangles(), 320u + 4000u);
  std::vector<Vec3> end = sphere.vertices;
  for (Vec3& p : end) p *= 1.1;
  view.setSurfaceMorph(id, end);
  view.renderImage(320, 240);
  EXPECT_EQ(view.lastDrawnSurfaceTriangles(), 20480u + 320u);
  view.setInteracting(false);
  EXPECT_THROW(view.setInteractionStandIns(0, 100), ms::InvalidInputError);
}

int leftEdge(const RgbImage& image, int row) {
  for (int x = 0; x < image.width; ++x) {
    if (difference(pixel(image, x, row), bytes(kBackground)) > 3) return x;
  }
  return -1;
}

// Which side of a surface the renderer culls (SurfaceLayer::closedOrientation): +1 closed and
// outward, -1 closed and inward, 0 for anything that is not a closed, consistently oriented
// surface, whose both sides must be drawn.
TEST(SceneLayers, ClosedOrientationTellsOutwardInwardAndNotClosed) {
  const auto orientation = [](const ms::TriangleMesh& mesh) {
    ms::viz::detail::SurfaceLayer layer;
    ms::viz::detail::initializeSurface(layer, mesh);
    return layer.closedOrientation;
  };
  const ms::TriangleMesh outward = ms::makeIcosphere(2);
  ms::TriangleMesh inward = outward;
  for (ms::Triangle& t : inward.triangles) std::swap(t[1], t[2]);
  ms::TriangleMesh open = outward;
  open.triangles.pop_back();
  ms::TriangleMesh oneFlipped = outward;
  std::swap(oneFlipped.triangles[7][1], oneFlipped.triangles[7][2]);
  ms::TriangleMesh duplicated = outward;
  duplicated.triangles.push_back(outward.triangles[3]);
  ms::TriangleMesh twice = outward;  // the same sphere twice over the same vertices: every edge used four times
  twice.triangles.insert(twice.triangles.end(), outward.triangles.begin(), outward.triangles.end());
  ms::TriangleMesh twoSpheres = outward;  // two separate closed spheres
  const int offset = outward.vertexCount();
  for (const ms::Vec3& v : outward.vertices) twoSpheres.vertices.push_back(v + ms::Vec3(3, 0, 0));
  for (const ms::Triangle& t : outward.triangles) twoSpheres.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  ms::TriangleMesh degenerate = outward;
  degenerate.triangles[0][1] = degenerate.triangles[0][0];
  EXPECT_EQ(orientation(outward), 1);
  EXPECT_EQ(orientation(inward), -1);
  EXPECT_EQ(orientation(twoSpheres), 1);
  EXPECT_EQ(orientation(open), 0);
  EXPECT_EQ(orientation(oneFlipped), 0);
  EXPECT_EQ(orientation(duplicated), 0);
  EXPECT_EQ(orientation(twice), 0);
  EXPECT_EQ(orientation(degenerate), 0);
}

TEST(SceneLayers, NewPositionsMoveTheSilhouetteByTheProjectedShift) {
  REQUIRE_DISPLAY();
  SceneView view;
  view.setBackground(kBackground);
  const ms::TriangleMesh sphere = ms::makeIcosphere(3);
  const auto id = view.addSurface(sphere);
  view.setViewportSize(320, 240);
  const int before = leftEdge(view.renderImage(320, 240), 120);
  std::vector<Vec3> moved = sphere.vertices;
  for (Vec3& v : moved) v.x() += 0.3;
  view.setSurfacePositions(id, moved);
  const int after = leftEdge(view.renderImage(320, 240), 120);
  // Camera fitted to the unit sphere's box: distance 1.08 sqrt(3) / sin 15 deg; at the focal plane
  // one world unit spans 240 / (2 d tan 15 deg) pixels (the silhouette lies slightly nearer).
  const double distance = 1.08 * std::sqrt(3.0) / std::sin(15.0 * M_PI / 180.0);
  const double pixelsPerUnit = 240.0 / (2.0 * distance * std::tan(15.0 * M_PI / 180.0));
  EXPECT_NEAR(after - before, 0.3 * pixelsPerUnit, 2.0);
  EXPECT_THROW(view.setSurfacePositions(id, std::vector<Vec3>(3)), ms::InvalidInputError);
}

TEST(SceneLayers, ScalarRangeChangeRecoloursInPlace) {
  REQUIRE_DISPLAY();
  SceneView view;
  const auto id = addUnlitPanels(view);
  ms::viz::ScalarColoring coloring;
  coloring.values = {-5, -5, -5, -5, 3, 3, 3, 3};
  coloring.showScalarBar = false;
  view.setScalars(id, coloring);
  const RgbImage first = view.renderImage(400, 300);
  EXPECT_LE(difference(pixel(first, 140, 150), bytes(ms::viz::colorMapAt(ColorMap::Viridis, 0.0))), 2);
  view.setScalarRange(id, -10.0, 10.0);
  const RgbImage second = view.renderImage(400, 300);
  EXPECT_LE(difference(pixel(second, 140, 150), bytes(ms::viz::colorMapAt(ColorMap::Viridis, 0.25))), 2);
  EXPECT_LE(difference(pixel(second, 260, 150), bytes(ms::viz::colorMapAt(ColorMap::Viridis, 0.65))), 2);
  // New values of the same count are written into the same array.
  coloring.values = {3, 3, 3, 3, -5, -5, -5, -5};
  view.setScalars(id, coloring);
  const RgbImage third = view.renderImage(400, 300);
  EXPECT_LE(difference(pixel(third, 260, 150), bytes(ms::viz::colorMapAt(ColorMap::Viridis, 0.0))), 2);
  EXPECT_THROW(view.setScalarRange(id, 1.0, 1.0), ms::InvalidInputError);
}

// Red pixels (and all pixels) on the image row from a's to b's projection (same row), ends excluded.
std::pair<int, int> redPixelsBetween(const SceneView& view, const RgbImage& image, const Vec3& a, const Vec3& b) {
  int red = 0;
  int total = 0;
  const Vec2 pa = *view.worldToDisplay(a);
  const Vec2 pb = *view.worldToDisplay(b);
  for (int x = static_cast<int>(pa.x()) + 3; x < static_cast<int>(pb.x()) - 3; ++x, ++total) {
    const auto p = pixel(image, x, static_cast<int>(pa.y()));
    red += p[0] > p[1] + 80 && p[0] > p[2] + 80;
  }
  return {red, total};
}

TEST(SceneLayers, LinesOnASurfaceAreDrawnWholeAndFollowNewPoints) {
  REQUIRE_DISPLAY();
  SceneView view;
  view.setBackground(kBackground);
  view.addSurface(ms::test::twoPanels());
  // A line lying exactly in the left panel's plane, through its middle row.
  ms::viz::LineSet lines;
  for (int i = 0; i <= 20; ++i) lines.points.push_back(Vec3(-1.9 + 1.55 * i / 20.0, 0.0, 0.0));
  lines.polylines.push_back({});
  for (int i = 0; i <= 20; ++i) lines.polylines.back().push_back(i);
  ms::viz::LineStyle style;
  style.color = {0.9, 0.05, 0.05};
  style.width = 3.0;
  const auto layer = view.addLines(lines, style);
  view.setViewportSize(400, 300);
  const RgbImage image = view.renderImage(400, 300);
  const auto [red, total] = redPixelsBetween(view, image, lines.points.front(), lines.points.back());
  EXPECT_GT(total, 50);
  EXPECT_EQ(red, total) << "the line is hidden by the surface it lies on in places";
  std::vector<Vec3> moved = lines.points;
  for (Vec3& p : moved) p.y() = 0.5;
  view.setLinePoints(layer, moved);
  const RgbImage after = view.renderImage(400, 300);
  const auto [movedRed, movedTotal] = redPixelsBetween(view, after, moved.front(), moved.back());
  EXPECT_EQ(movedRed, movedTotal);
  const auto [oldRed, oldTotal] = redPixelsBetween(view, after, lines.points.front(), lines.points.back());
  EXPECT_EQ(oldRed, 0);
  view.setLayerVisible(layer, false);
  const auto [hiddenRed, hiddenTotal] = redPixelsBetween(view, view.renderImage(400, 300), moved.front(), moved.back());
  EXPECT_EQ(hiddenRed, 0);
  lines.polylines.push_back({0, 99});
  EXPECT_THROW(view.addLines(lines), ms::InvalidInputError);
}

TEST(SceneLayers, ArrowsStandOutInFrontOfTheSurfaceAndFollowNewVectors) {
  REQUIRE_DISPLAY();
  SceneView view;
  view.setBackground(kBackground);
  view.addSurface(ms::makeIcosphere(3));
  view.setViewportSize(400, 300);
  ms::viz::ArrowStyle style;
  style.color = {0.05, 0.05, 0.9};
  style.shaftRadiusRelative = 0.08;
  const std::vector<Vec3> origins{Vec3(0, 0, 1.01)};
  const auto layer = view.addArrows(origins, {Vec3(0.6, 0, 0)}, style);
  auto blueAt = [&view](const RgbImage& image, const Vec3& p) {
    const Vec2 d = *view.worldToDisplay(p);
    const auto c = pixel(image, static_cast<int>(d.x()), static_cast<int>(d.y()));
    return c[2] > 120 && c[0] < 60 && c[1] < 60;
  };
  const RgbImage image = view.renderImage(400, 300);
  EXPECT_TRUE(blueAt(image, Vec3(0.2, 0, 1.01)));  // the shaft
  EXPECT_TRUE(blueAt(image, Vec3(0.5, 0, 1.01)));  // the head
  EXPECT_FALSE(blueAt(image, Vec3(-0.2, 0, 1.01)));
  view.setArrows(layer, origins, {Vec3(-0.6, 0, 0)});
  const RgbImage flipped = view.renderImage(400, 300);
  EXPECT_FALSE(blueAt(flipped, Vec3(0.3, 0, 1.01)));
  EXPECT_TRUE(blueAt(flipped, Vec3(-0.3, 0, 1.01)));
  EXPECT_THROW(view.setArrows(layer, origins, {}), ms::InvalidInputError);
}

TEST(SceneLayers, TextureShowsItsTexelsAndNewCoordinatesMoveThem) {
  REQUIRE_DISPLAY();
  SceneView view;
  const auto id = addUnlitPanels(view);
  ms::viz::TextureImage texture;
  texture.width = 2;
  texture.height = 1;
  texture.rgba = {230, 20, 20, 255, 20, 20, 230, 255};  // red texel, blue texel
  std::vector<Vec2> uv(8, Vec2(0.25, 0.5));              // left panel: the red texel's centre
  for (int v = 4; v < 8; ++v) uv[v] = Vec2(0.75, 0.5);    // right panel: the blue one
  view.setTexture(id, texture, uv);
  const RgbImage image = view.renderImage(400, 300);
  EXPECT_LE(difference(pixel(image, 140, 150), {230, 20, 20}), 2);
  EXPECT_LE(difference(pixel(image, 260, 150), {20, 20, 230}), 2);
  std::swap_ranges(uv.begin(), uv.begin() + 4, uv.begin() + 4);
  view.setTextureCoordinates(id, uv);
  const RgbImage swapped = view.renderImage(400, 300);
  EXPECT_LE(difference(pixel(swapped, 140, 150), {20, 20, 230}), 2);
  view.clearTexture(id);
  const RgbImage plain = view.renderImage(400, 300);
  EXPECT_GT(difference(pixel(plain, 140, 150), {20, 20, 230}), 40);
  EXPECT_THROW(view.setTextureCoordinates(id, std::vector<Vec2>(2)), ms::InvalidInputError);
}

TEST(SceneLayers, LabelsOfLandmarksBehindTheSurfaceAreHidden) {
  REQUIRE_DISPLAY();
  SceneView view;
  view.setBackground(kBackground);
  view.addSurface(ms::makeIcosphere(3));
  view.setCameraFitting(Vec3(0, 0, 1), Vec3(0, 1, 0));
  view.setViewportSize(400, 300);
  const RgbImage bare = view.renderImage(400, 300);
  const Vec3 front(-0.5, 0, 0.866);
  const Vec3 back(0.5, 0, -0.866);
  view.setLandmarks({{"Front", front}, {"Back", back}});
  const RgbImage labelled = view.renderImage(400, 300);
  // Changed pixels in the box up and right of each landmark's projection, where its label goes.
  auto changedBeside = [&](const Vec3& p) {
    const Vec2 d = *view.worldToDisplay(p);
    int changed = 0;
    for (int y = static_cast<int>(d.y()) - 30; y < static_cast<int>(d.y()) - 8; ++y)
      for (int x = static_cast<int>(d.x()) + 10; x < static_cast<int>(d.x()) + 50; ++x)
        changed += difference(pixel(bare, x, y), pixel(labelled, x, y)) > 10;
    return changed;
  };
  EXPECT_GT(changedBeside(front), 100);
  EXPECT_EQ(changedBeside(back), 0);
}

// A label that would cross the image edge goes to the other side of its landmark: the whole label
// box is drawn (as many changed pixels as for the same label in the middle), none at the edge.
TEST(SceneLayers, LabelsAtTheImageEdgeAreNotClipped) {
  REQUIRE_DISPLAY();
  auto labelPixels = [](const Vec3& position, int* atEdge) {
    SceneView view;
    view.setBackground(kBackground);
    view.setCamera({Vec3(0, 0, 10), Vec3::Zero(), Vec3(0, 1, 0), 30.0});
    view.setViewportSize(300, 200);
    const RgbImage bare = view.renderImage(300, 200);
    ms::viz::LandmarkStyle style;
    style.radiusRelative = 0.002;
    view.setLandmarks({{"occipital_pole", position}}, style);
    const RgbImage labelled = view.renderImage(300, 200);
    int changed = 0;
    *atEdge = 0;
    for (int y = 0; y < 200; ++y) {
      for (int x = 0; x < 300; ++x) {
        const bool differs = difference(pixel(bare, x, y), pixel(labelled, x, y)) > 10;
        changed += differs;
        if (differs && (x == 0 || x == 299 || y == 0 || y == 199)) ++*atEdge;
      }
    }
    return changed;
  };
  int edgeMiddle = 0, edgeRight = 0, edgeTop = 0;
  const int middle = labelPixels(Vec3(0, 0, 0), &edgeMiddle);
  // Near the top-right corner of the view (the half-height at the origin is 10 tan 15° = 2.68).
  const int right = labelPixels(Vec3(3.9, 0, 0), &edgeRight);
  const int top = labelPixels(Vec3(0, 2.6, 0), &edgeTop);
  EXPECT_GT(middle, 200);
  EXPECT_NEAR(right, middle, 0.1 * middle);
  EXPECT_NEAR(top, middle, 0.1 * middle);
  EXPECT_EQ(edgeRight + edgeTop, 0);
}

TEST(SceneLayers, LandmarkStatesAreDrawnInTheirColoursAndTheCurrentOneLarger) {
  REQUIRE_DISPLAY();
  SceneView view;
  view.setBackground(kBackground);
  view.addSurface(ms::makeIcosphere(3));
  view.setCameraFitting(Vec3(0, 0, 1), Vec3(0, 1, 0));
  view.setViewportSize(400, 300);
  const Vec3 placed(-0.5, 0, 0.87);
  const Vec3 proposed(0.5, 0, 0.87);
  const Vec3 current(0, 0.5, 0.87);
  ms::viz::LandmarkStyle style;
  style.showLabels = false;
  view.setLandmarks({{"", placed, ms::viz::LandmarkState::Placed, false},
                     {"", proposed, ms::viz::LandmarkState::Proposed, false},
                     {"", current, ms::viz::LandmarkState::Placed, true}},
                    style);
  const RgbImage image = view.renderImage(400, 300);
  auto at = [&](const Vec3& p) {
    const Vec2 d = *view.worldToDisplay(p);
    return pixel(image, static_cast<int>(d.x()), static_cast<int>(d.y()));
  };
  const auto red = at(placed);
  EXPECT_GT(red[0], red[1] + 60);
  EXPECT_GT(red[0], red[2] + 60);
  // The proposed one is a blue cage: blue on its outline (its centre may show the surface).
  const Vec2 centre = *view.worldToDisplay(proposed);
  int blue = 0;
  for (int y = static_cast<int>(centre.y()) - 6; y <= static_cast<int>(centre.y()) + 6; ++y)
    for (int x = static_cast<int>(centre.x()) - 6; x <= static_cast<int>(centre.x()) + 6; ++x) {
      const auto c = pixel(image, x, y);
      blue += c[2] > c[0] + 60;
    }
  EXPECT_GT(blue, 5);
  const auto yellow = at(current);
  EXPECT_GT(yellow[0], yellow[2] + 80);
  EXPECT_GT(yellow[1], yellow[2] + 80);
  // The current one is drawn larger: its disc covers more pixels of its colour than the placed one's.
  auto discPixels = [&](const Vec3& p, auto test) {
    const Vec2 d = *view.worldToDisplay(p);
    int n = 0;
    for (int y = static_cast<int>(d.y()) - 15; y <= static_cast<int>(d.y()) + 15; ++y)
      for (int x = static_cast<int>(d.x()) - 15; x <= static_cast<int>(d.x()) + 15; ++x) n += test(pixel(image, x, y));
    return n;
  };
  const int redDisc = discPixels(placed, [](const std::array<int, 3>& c) { return c[0] > c[1] + 60 && c[0] > c[2] + 60; });
  const int yellowDisc = discPixels(current, [](const std::array<int, 3>& c) { return c[0] > c[2] + 80 && c[1] > c[2] + 80; });
  EXPECT_GT(yellowDisc, 2 * redDisc);  // radius x 1.6: area x 2.56
}

TEST(SceneLayers, TubeLinesAreDrawnOverTheSurface) {
  REQUIRE_DISPLAY();
  SceneView view;
  view.setBackground(kBackground);
  view.addSurface(ms::test::twoPanels());
  ms::viz::LineSet lines;
  lines.points = {Vec3(-1.9, 0, 0), Vec3(-0.35, 0, 0)};
  lines.polylines = {{0, 1}};
  ms::viz::LineStyle style;
  style.color = {0.9, 0.05, 0.05};
  style.width = 6.0;
  style.renderAsTubes = true;
  view.addLines(lines, style);
  view.setViewportSize(400, 300);
  const RgbImage image = view.renderImage(400, 300);
  const auto [red, total] = redPixelsBetween(view, image, lines.points[0], lines.points[1]);
  EXPECT_GT(total, 50);
  EXPECT_EQ(red, total);
}

// The in-place contract, checked on the props themselves (no display needed): new positions,
// scalars of the same count and a new colour range keep every actor and mapper and the data
// object; only a structural change (a new style) rebuilds the one layer it concerns.
TEST(SceneLayers, InPlaceUpdatesKeepActorsMappersAndData) {
  ms::viz::detail::SceneContent content;
  ms::viz::detail::initializeSurface(content.surfaces[1], ms::makeIcosphere(2));
  ms::viz::LineSet lines;
  lines.points = {Vec3(0, 0, 1), Vec3(1, 0, 0)};
  lines.polylines = {{0, 1}};
  ms::viz::detail::initializeLines(content.lines[2], lines);
  vtkNew<vtkRenderer> renderer;
  ms::viz::detail::RendererProps props(*renderer);
  props.sync(content);
  auto actors = [&renderer] {
    std::vector<std::pair<vtkActor*, vtkMapper*>> result;
    vtkActorCollection* collection = renderer->GetActors();
    collection->InitTraversal();
    while (vtkActor* actor = collection->GetNextActor()) result.emplace_back(actor, actor->GetMapper());
    return result;
  };
  const auto before = actors();
  ASSERT_EQ(before.size(), 2u);
  ms::viz::detail::SurfaceLayer& surface = content.surfaces[1];
  const vtkPolyData* data = surface.polyData;
  const double* storage = surface.mesh.vertices.front().data();
  std::vector<Vec3> moved = surface.mesh.vertices;
  for (Vec3& v : moved) v *= 1.5;
  const vtkMTimeType stamp = surface.polyData->GetMTime();
  ms::viz::detail::updateSurfacePositions(surface, moved);
  EXPECT_GT(surface.polyData->GetMTime(), stamp);  // the mapper will upload
  surface.lookup->SetTableRange(-3, 3);
  props.sync(content);
  EXPECT_EQ(actors(), before);
  EXPECT_EQ(surface.polyData.Get(), data);
  EXPECT_EQ(surface.mesh.vertices.front().data(), storage);  // same storage, still wrapped by VTK
  double point[3];
  surface.polyData->GetPoint(0, point);
  EXPECT_EQ(Vec3(point[0], point[1], point[2]), moved[0]);
  // A style change rebuilds the surface's actor only.
  ++surface.version;
  props.sync(content);
  const auto after = actors();
  ASSERT_EQ(after.size(), 2u);
  int kept = 0;
  for (const auto& entry : after) kept += std::count(before.begin(), before.end(), entry) > 0;
  EXPECT_EQ(kept, 1);
}

}  // namespace
