// SceneView's layers: in-place updates change the image where geometry predicts (the camera and
// picking: test_scene_camera.cpp).
#include <gtest/gtest.h>
#include <vtkActor.h>
#include <vtkActorCollection.h>
#include <vtkLookupTable.h>
#include <vtkMapper.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/common/errors.h"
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

using ms::test::kBackground;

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

// The view's message is a line of light text (on the dark background) in the middle of the view,
// at any size; setting it empty or clearing the view removes it.
TEST(SceneLayers, AMessageIsDrawnInTheMiddleOfTheViewUntilClearedOrEmptied) {
  REQUIRE_DISPLAY();
  ms::viz::SceneView view;
  view.setBackground(Rgb{0.1, 0.1, 0.12});
  // Light pixels, and how far their box's centre lies from the image's centre (in pixels).
  const auto lightText = [&](int width, int height, double* offCentre) {
    const RgbImage image = view.renderImage(width, height);
    int count = 0, left = width, right = -1, bottom = height, top = -1;
    for (int y = 0; y < height; ++y) {
      for (int x = 0; x < width; ++x) {
        const auto p = image.at(x, y);
        if (p[0] + p[1] + p[2] < 3 * 160) continue;
        ++count;
        left = std::min(left, x), right = std::max(right, x), bottom = std::min(bottom, y), top = std::max(top, y);
      }
    }
    if (offCentre != nullptr && count > 0)
      *offCentre = std::hypot(0.5 * (left + right) - 0.5 * width, 0.5 * (bottom + top) - 0.5 * height);
    return count;
  };
  EXPECT_EQ(lightText(320, 200, nullptr), 0);
  view.setMessage("Preparing the view of A01\u2026");
  double offSmall = 1e9, offLarge = 1e9;
  const int small = lightText(320, 200, &offSmall);
  const int large = lightText(1600, 1000, &offLarge);
  EXPECT_GT(small, 50);
  EXPECT_LT(offSmall, 6.0);
  EXPECT_LT(offLarge, 20.0);
  EXPECT_GT(large, 2 * small) << "its font follows the view's height";
  view.setMessage("");
  EXPECT_EQ(lightText(320, 200, nullptr), 0);
  view.setMessage("Preparing");
  ASSERT_GT(lightText(320, 200, nullptr), 0);
  view.clear();
  EXPECT_EQ(lightText(320, 200, nullptr), 0) << "clear() removes the message";
}

// The scalar bar title's fitted font is kept between frames: a new title, or the view at another
// size, is fitted anew and drawn as a fresh view draws it (a long title in a narrow view shrinks to
// fit rather than being cut at the left edge).
TEST(SceneLayers, ARetitledOrResizedScalarBarIsDrawnAsInAFreshView) {
  REQUIRE_DISPLAY();
  const ms::TriangleMesh sphere = ms::makeIcosphere(3);
  struct Scene {
    SceneView view;
    SceneView::SurfaceId id = 0;
  };
  const auto setTitle = [&](Scene& scene, const std::string& title) {
    ms::viz::ScalarColoring coloring;
    coloring.name = title;
    for (const Vec3& v : sphere.vertices) coloring.values.push_back(v.z());
    scene.view.setScalars(scene.id, coloring);
  };
  const auto makeScene = [&](const std::string& title) {
    auto scene = std::make_unique<Scene>();
    scene->view.setBackground(kBackground);
    scene->view.setOrientationAxesVisible(false);
    scene->id = scene->view.addSurface(sphere);
    setTitle(*scene, title);
    scene->view.setCamera({Vec3(0, 0, 5), Vec3::Zero(), Vec3(0, 1, 0), 30.0});
    return scene;
  };
  const auto image = [](Scene& scene, int width, int height) {
    scene.view.setViewportSize(width, height);
    return scene.view.renderImage(width, height);
  };
  const std::string longTitle = "Normal displacement of the left hemisphere (mm)";
  auto scene = makeScene("z");
  image(*scene, 240, 400);
  setTitle(*scene, longTitle);
  const RgbImage retitled = image(*scene, 240, 400);
  const RgbImage resized = image(*scene, 480, 800);
  const RgbImage expected = image(*makeScene(longTitle), 240, 400);
  const RgbImage expectedLarge = image(*makeScene(longTitle), 480, 800);
  EXPECT_LT(ms::test::compareImages(retitled, expected, 24).fractionDifferent, 0.0005);
  EXPECT_LT(ms::test::compareImages(resized, expectedLarge, 24).fractionDifferent, 0.0005);
  EXPECT_GT(ms::test::compareImages(image(*makeScene("z"), 240, 400), expected, 24).fractionDifferent, 0.005)
      << "the titles are drawn differently";
}

// Landmarks that only move (a morph frame, a drag step) keep their props and are moved by their
// actors; a change of label, state or highlight rebuilds them. Either way a view draws what a fresh
// view given the same landmarks draws.
TEST(SceneLayers, MovedLandmarksAreDrawnAsAFreshViewDrawsThem) {
  REQUIRE_DISPLAY();
  const auto makeView = [] {
    auto view = std::make_unique<SceneView>();
    view->setBackground(kBackground);
    view->addSurface(ms::makeIcosphere(3));
    view->setCamera({Vec3(0, 0, 5), Vec3::Zero(), Vec3(0, 1, 0), 30.0});
    view->setViewportSize(400, 300);
    return view;
  };
  using ms::viz::Landmark;
  using ms::viz::LandmarkState;
  ms::viz::LandmarkStyle style;
  style.radiusRelative = 0.03;  // discs of about 11 pixels' radius: a state left undrawn is seen
  const std::vector<std::vector<Landmark>> steps{
      {{"nasion", Vec3(-0.5, 0.1, 0.87)}, {"inion", Vec3(0.5, -0.2, 0.86)}},
      {{"nasion", Vec3(-0.2, 0.4, 0.92)}, {"inion", Vec3(0.6, 0.3, 0.78)}},  // moved
      {{"nasion", Vec3(-0.2, 0.4, 0.92)}, {"inion", Vec3(0.6, 0.3, 0.78), LandmarkState::Proposed, false}},
      {{"nasion", Vec3(-0.3, 0.4, 0.88), LandmarkState::Placed, true}, {"inion", Vec3(0.6, 0.2, 0.8)}},
      {{"glabella", Vec3(-0.3, 0.4, 0.88)}, {"inion", Vec3(0.0, -0.5, 0.87)}},  // renamed and moved
  };
  auto view = makeView();
  RgbImage previous;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    view->setLandmarks(steps[i], style);
    const RgbImage image = view->renderImage(400, 300);
    auto fresh = makeView();
    fresh->setLandmarks(steps[i], style);
    const RgbImage expected = fresh->renderImage(400, 300);
    const ms::test::ImageDifference d = ms::test::compareImages(image, expected, 24);
    EXPECT_LT(d.fractionDifferent, 0.0005) << "step " << i << " (largest difference " << d.maxDifference << ")";
    if (i > 0) {
      EXPECT_GT(ms::test::compareImages(image, previous, 24).fractionDifferent, 0.002) << "step " << i << " changed the image";
    }
    previous = image;
  }
}

// The props themselves: moved landmarks keep every actor, whose matrix carries the new position.
TEST(SceneLayers, MovedLandmarksKeepTheirActors) {
  ms::viz::detail::SceneContent content;
  content.landmarks = {{"a", Vec3(0, 0, 1)}, {"b", Vec3(1, 0, 0)}};
  vtkNew<vtkRenderer> renderer;
  ms::viz::detail::RendererProps props(*renderer);
  props.sync(content);
  auto actors = [&renderer] {
    std::vector<vtkActor*> result;
    vtkActorCollection* collection = renderer->GetActors();
    collection->InitTraversal();
    while (vtkActor* actor = collection->GetNextActor()) result.push_back(actor);
    return result;
  };
  const auto before = actors();
  ASSERT_EQ(before.size(), 2u);
  content.landmarks[1].position = Vec3(0.2, 0.7, -0.4);
  ++content.landmarkPositionsVersion;
  props.sync(content);
  ASSERT_EQ(actors(), before);
  const double* moved = before[1]->GetPosition();
  EXPECT_EQ(Vec3(moved[0], moved[1], moved[2]), content.landmarks[1].position);
  ++content.landmarkVersion;
  props.sync(content);
  EXPECT_NE(actors().front(), before.front()) << "a structural change rebuilds";
}

// Label extents are kept between frames: a label renamed in the same view, or drawn at another
// size, is placed by its new extent, as in a view that never drew it before.
TEST(SceneLayers, ARenamedOrResizedLabelIsPlacedByItsNewExtent) {
  REQUIRE_DISPLAY();
  ms::viz::LandmarkStyle style;
  style.radiusRelative = 0.002;
  const Vec3 nearRightEdge(3.9, 0, 0);
  const auto makeView = [] {
    auto view = std::make_unique<SceneView>();
    view->setBackground(kBackground);
    view->setCamera({Vec3(0, 0, 10), Vec3::Zero(), Vec3(0, 1, 0), 30.0});
    return view;
  };
  // Pixels the label changes against the bare view, and how many of them lie on the image's edge.
  const auto labelPixels = [&](SceneView& view, int width, int height, int* atEdge) {
    view.setViewportSize(width, height);
    const RgbImage labelled = view.renderImage(width, height);
    auto bareView = makeView();
    bareView->setViewportSize(width, height);
    const RgbImage bare = bareView->renderImage(width, height);
    int changed = 0;
    *atEdge = 0;
    for (int y = 0; y < height; ++y) {
      for (int x = 0; x < width; ++x) {
        const bool differs = difference(pixel(bare, x, y), pixel(labelled, x, y)) > 10;
        changed += differs;
        if (differs && (x == 0 || x == width - 1 || y == 0 || y == height - 1)) ++*atEdge;
      }
    }
    return changed;
  };
  const std::string longName = "occipital_pole_left";
  auto fresh = makeView();
  fresh->setLandmarks({{longName, nearRightEdge}}, style);
  int freshEdge = 0, renamedEdge = 0, freshLargeEdge = 0, resizedEdge = 0;
  const int freshPixels = labelPixels(*fresh, 300, 200, &freshEdge);
  auto large = makeView();
  large->setLandmarks({{longName, nearRightEdge}}, style);
  const int freshLargePixels = labelPixels(*large, 1500, 1000, &freshLargeEdge);

  auto view = makeView();
  view->setLandmarks({{"a", nearRightEdge}}, style);
  int shortEdge = 0;
  const int shortPixels = labelPixels(*view, 300, 200, &shortEdge);
  view->setLandmarks({{longName, nearRightEdge}}, style);
  const int renamedPixels = labelPixels(*view, 300, 200, &renamedEdge);
  const int resizedPixels = labelPixels(*view, 1500, 1000, &resizedEdge);

  EXPECT_GT(freshPixels, 2 * shortPixels) << "the long label is drawn longer";
  EXPECT_EQ(freshEdge + freshLargeEdge + shortEdge, 0);
  EXPECT_EQ(renamedEdge, 0) << "the renamed label is placed by its own width, not the short one's";
  EXPECT_NEAR(renamedPixels, freshPixels, 0.1 * freshPixels);
  EXPECT_EQ(resizedEdge, 0) << "at a larger font the label is placed by its larger extent";
  EXPECT_NEAR(resizedPixels, freshLargePixels, 0.1 * freshLargePixels);
  EXPECT_GT(freshLargePixels, 1.5 * freshPixels) << "the font grows with the image";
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
