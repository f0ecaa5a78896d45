// Rendered views, checked for what they must show: the outward colour where a bump is and the
// neutral colour elsewhere, one growth colour for a uniform scaling, grid lines through the projected
// θ/φ points of a sphere, the camera-fixed pole at the top after a rotation, no smeared band at the
// texture seam, the TPS morph at t = 1 on the target; `render` bad input exits 2 and writes nothing;
// small baselines of the figures of a sample results folder (tolerant metric).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/analysis/surface_comparison.h"
#include "core/analysis/surface_distance.h"
#include "core/mesh/icosphere.h"
#include "core/results/results_folder.h"
#include "tests/cli_check/cli_runner.h"
#include "tests/common/process_scratch.h"
#include "tests/render/image_compare.h"
#include "tests/render/require_display.h"
#ifdef MORPHOSPHERE_HAVE_THEORA_DECODER
#include "tests/views/theora_decoder.h"
#endif
#include "viz/views/figure.h"
#include "viz/views/pca_chart.h"
#include "viz/views/surface_views.h"

namespace {

namespace fs = std::filesystem;
using ms::Vec2;
using ms::Vec3;
using namespace ms::viz;
constexpr double kPi = 3.14159265358979323846;

const ms::test::ProcessScratch scratch("morphosphere-views-");

std::array<int, 3> pixel(const RgbImage& image, const Vec2& at) {
  const auto p = image.at(static_cast<int>(at.x()), static_cast<int>(at.y()));
  return {p[0], p[1], p[2]};
}

int distance(const std::array<int, 3>& a, const Rgb& b) {
  return std::max({std::abs(a[0] - static_cast<int>(b.r * 255 + 0.5)), std::abs(a[1] - static_cast<int>(b.g * 255 + 0.5)),
                   std::abs(a[2] - static_cast<int>(b.b * 255 + 0.5))});
}

SurfaceStyle unlit() {
  SurfaceStyle style;
  style.lit = false;
  return style;
}

// A results folder of the bundled sample at sampling level 4, made once per test program.
const fs::path& sampleResults() {
  static const fs::path dir = [] {
    const fs::path root = scratch.fresh("sample");
    const auto sample = ms::testing::runCli("sample --out " + ms::testing::quoted((root / "project").string()));
    EXPECT_EQ(sample.exitCode, 0);
    const fs::path project = root / "project" / "project.json";
    nlohmann::json projectJson = nlohmann::json::parse(std::ifstream(project));
    projectJson["settings"]["sampling_level"] = 4;
    std::ofstream(project) << projectJson.dump(2);
    const auto run = ms::testing::runCli("run " + ms::testing::quoted(project.string()) + " --out " +
                                         ms::testing::quoted((root / "results").string()) + " --quiet");
    EXPECT_EQ(run.exitCode, 0);
    return root / "results";
  }();
  return dir;
}

TEST(ViewsRender, OutwardBumpShowsTheOutwardColourOnlyWhereItIs) {
  REQUIRE_DISPLAY();
  const ms::TriangleMesh from = ms::makeIcosphere(5);
  ms::TriangleMesh to = from;
  const Vec3 bump = Vec3(0.3, 0.2, 1.0).normalized();
  for (Vec3& v : to.vertices) v *= 1.0 + 0.15 * std::exp(-(v - bump).squaredNorm() / 0.02);
  // The field from the core's comparison (not from the view): > 0 outward.
  const ms::SurfaceComparison field = ms::compareSurfaces(to.vertices, from.vertices, from.triangles);
  SceneView view;
  view.setViewportSize(400, 400);
  addDivergingField(view, from, field.normalDisplacement, normalDisplacementColoring(), unlit());
  view.setCameraFitting(Vec3::UnitZ(), Vec3::UnitY());
  const RgbImage image = view.renderImage(400, 400);
  const auto atBump = view.worldToDisplay(bump);
  const auto away = view.worldToDisplay(Vec3(-0.5, -0.4, 0.77).normalized());
  ASSERT_TRUE(atBump && away);
  EXPECT_LE(distance(pixel(image, *atBump), colorMapAt(ColorMap::GreenRed, 1.0)), 12) << "outward = red at the bump";
  EXPECT_LE(distance(pixel(image, *away), colorMapAt(ColorMap::GreenRed, 0.5)), 12) << "neutral elsewhere";
}

TEST(ViewsRender, UniformScalingGivesOneGrowthColour) {
  REQUIRE_DISPLAY();
  const ms::TriangleMesh from = ms::makeIcosphere(4);
  std::vector<Vec3> scaled = from.vertices;
  for (Vec3& v : scaled) v *= 1.2;
  const ms::SurfaceComparison field = ms::compareSurfaces(scaled, from.vertices, from.triangles);
  SceneView view;
  view.setViewportSize(300, 300);
  DivergingFieldOptions options = growthColoring();
  options.maxAbs = 0.5;  // 2 log 1.2 = 0.365: a mid yellow
  addDivergingField(view, from, field.logAreaRatio, options, unlit());
  view.setCameraFitting(Vec3(1, 1, 1), Vec3::UnitZ());
  const RgbImage image = view.renderImage(300, 300);
  const Rgb expected = colorMapAt(ColorMap::PurpleYellow, 0.5 + 0.5 * 2.0 * std::log(1.2) / 0.5);
  int checked = 0;
  for (double a = 0.0; a < 2 * kPi; a += 0.4) {
    const Vec3 p = (Vec3(1, 1, 1).normalized() * 0.8 + 0.55 * Vec3(std::cos(a), -std::cos(a), std::sin(a)).normalized()).normalized();
    const auto at = view.worldToDisplay(p);
    ASSERT_TRUE(at);
    EXPECT_LE(distance(pixel(image, *at), expected), 10) << "at angle " << a;
    ++checked;
  }
  EXPECT_GT(checked, 10);
}

TEST(ViewsRender, GridOnASphereRunsThroughTheProjectedThetaPhiPoints) {
  REQUIRE_DISPLAY();
  const ms::TriangleMesh sphere = ms::makeIcosphere(5);
  SceneView view;
  view.setViewportSize(600, 600);
  view.addSurface(sphere, unlit());
  GridViewOptions options;
  options.spacingDegrees = 30.0;
  options.color = {0.0, 0.0, 0.0};
  options.width = 3.0;
  SphericalGridView grid(sphere, sphere.vertices, Eigen::Matrix3d::Identity(), options);
  grid.apply(view);
  view.setBackground({1, 1, 1});
  view.setCameraFitting(Vec3(0.3, 0.3, 1.0), Vec3::UnitY());
  const RgbImage image = view.renderImage(600, 600);
  // Grid coordinates: θ from +y, φ from +z towards +x.
  auto point = [](double thetaDeg, double phiDeg) {
    const double t = thetaDeg * kPi / 180, p = phiDeg * kPi / 180;
    return Vec3(std::sin(t) * std::sin(p), std::cos(t), std::sin(t) * std::cos(p));
  };
  auto darkness = [&](const Vec3& p) {
    const auto at = view.worldToDisplay(p);
    EXPECT_TRUE(at);
    int darkest = 255;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const auto c = image.at(static_cast<int>(at->x()) + dx, static_cast<int>(at->y()) + dy);
        darkest = std::min(darkest, static_cast<int>(c[0]));
      }
    }
    return darkest;
  };
  for (double theta : {60.0, 90.0, 120.0}) {
    for (double phi : {0.0, 15.0, 45.0}) {
      EXPECT_LT(darkness(point(theta, phi)), 90) << "parallel θ=" << theta << " φ=" << phi;
    }
  }
  for (double phi : {0.0, 30.0, 330.0}) EXPECT_LT(darkness(point(75.0, phi)), 90) << "meridian φ=" << phi;
  // Cell centres are the surface colour.
  for (double phi : {15.0, 345.0}) EXPECT_GT(darkness(point(75.0, phi)), 180) << "cell centre φ=" << phi;
}

TEST(ViewsRender, CameraFixedGridKeepsThePoleAtTheTop) {
  REQUIRE_DISPLAY();
  const ms::TriangleMesh sphere = ms::makeIcosphere(4);
  SceneView view;
  view.setViewportSize(300, 300);
  CameraFixedGridView grid(sphere, sphere.vertices, Eigen::Matrix3d::Identity(), graticuleTexture(512, 256));
  grid.apply(view);
  for (const Vec3& direction : {Vec3(0, 0, 1), Vec3(1, 2, 0.5), Vec3(-1, 0.3, -2)}) {
    view.setCameraFitting(direction, Vec3(0.2, 1, -0.4).cross(direction).cross(direction).normalized() * -1.0);
    grid.update(view);
    const Eigen::Matrix3d a = view.cameraRotation();
    const Vec3 up = a.row(1).transpose(), back = a.row(2).transpose();
    std::vector<Vec2> uv;
    grid.coordinates().update(grid.frameFor(a), uv);
    // The vertex nearest the camera's up axis has θ ≈ 0 (v ≈ 0); the one facing the viewer φ ≈ 0, θ ≈ 90°.
    int top = 0, front = 0;
    for (int v = 0; v < sphere.vertexCount(); ++v) {
      if (sphere.vertices[v].dot(up) > sphere.vertices[top].dot(up)) top = v;
      if (sphere.vertices[v].dot(back) > sphere.vertices[front].dot(back)) front = v;
    }
    for (std::size_t f = 0; f < sphere.triangles.size(); ++f) {
      for (int i = 0; i < 3; ++i) {
        if (sphere.triangles[f][i] == top) {
          EXPECT_LT(uv[3 * f + i].y(), 0.03);
        }
        if (sphere.triangles[f][i] == front) {
          EXPECT_NEAR(uv[3 * f + i].y(), 0.5, 0.03);
          EXPECT_NEAR(std::remainder(uv[3 * f + i].x(), 1.0), 0.0, 0.03);
        }
      }
    }
    // On screen: the sphere's top point projects to the top of the sphere's image (smallest y).
    const auto topPixel = view.worldToDisplay(sphere.vertices[top]);
    const auto frontPixel = view.worldToDisplay(sphere.vertices[front]);
    ASSERT_TRUE(topPixel && frontPixel);
    EXPECT_LT(topPixel->y(), frontPixel->y() - 50);
  }
}

// The image of the camera-fixed grid (the fragment shader's θ, φ in A·F) against the CPU reference
// (per-vertex coordinates of CameraFixedTextureCoordinates on the unshared surface), for three
// camera turns; and on the image: the graticule's red equator and prime meridian cross at the centre
// of the sphere's image, the equator runs horizontally and the meridian vertically (pole at the top).
TEST(ViewsRender, CameraFixedGridImageMatchesTheCpuCoordinatesAndKeepsThePoleUp) {
  REQUIRE_DISPLAY();
  const ms::TriangleMesh sphere = ms::makeIcosphere(5);
  const TextureImage graticule = graticuleTexture(1024, 512);
  SceneView view;
  view.setViewportSize(300, 300);
  SurfaceStyle flat;
  flat.lit = false;
  CameraFixedGridView grid(sphere, sphere.vertices, Eigen::Matrix3d::Identity(), graticule, flat);
  grid.apply(view);
  SceneView reference;
  reference.setViewportSize(300, 300);
  ms::TriangleMesh unshared;
  unshared.vertices = grid.coordinates().unsharedPositions(sphere.vertices);
  unshared.triangles = grid.coordinates().unsharedTriangles();
  const auto referenceSurface = reference.addSurface(unshared, flat);
  auto isRed = [](const std::array<std::uint8_t, 3>& c) { return c[0] > 120 && c[1] < 90 && c[2] < 90; };
  for (const Vec3& direction : {Vec3(0, 0, 1), Vec3(1, 2, 0.5), Vec3(-1, 0.3, -2)}) {
    const Vec3 up = Vec3(0.2, 1, -0.4).cross(direction).cross(direction).normalized() * -1.0;
    view.setCameraFitting(direction, up);
    grid.update(view);
    const RgbImage image = view.renderImage(300, 300);
    reference.setCameraFitting(direction, up);
    std::vector<Vec2> uv;
    grid.coordinates().update(grid.frameFor(reference.cameraRotation()), uv);
    for (Vec2& c : uv) c.x() *= 0.5;  // the image twice side by side
    reference.setTexture(referenceSurface, periodicInU(graticule), uv);
    const auto d = ms::test::compareImages(image, reference.renderImage(300, 300), 60);
    EXPECT_LT(d.fractionDifferent, 0.01) << direction.transpose();

    const auto centre = view.worldToDisplay(Vec3::Zero());
    ASSERT_TRUE(centre);
    const int cx = static_cast<int>(centre->x()), cy = static_cast<int>(centre->y());
    auto redNear = [&](int x, int y) {
      for (int dy = -2; dy <= 2; ++dy) {
        for (int dx = -2; dx <= 2; ++dx) {
          if (isRed(image.at(x + dx, y + dy))) return true;
        }
      }
      return false;
    };
    EXPECT_TRUE(redNear(cx, cy)) << direction.transpose();
    for (int offset : {-60, -30, 30, 60}) {
      EXPECT_TRUE(redNear(cx + offset, cy)) << "equator, " << offset << " px, " << direction.transpose();
      EXPECT_TRUE(redNear(cx, cy + offset)) << "prime meridian, " << offset << " px, " << direction.transpose();
      EXPECT_FALSE(redNear(cx + offset, cy + offset)) << "diagonal, " << offset << " px, " << direction.transpose();
    }
  }
}

// Colour changes along the image row through `centre`, within ±halfWidth pixels.
int transitions(const RgbImage& image, const Vec2& centre, int halfWidth) {
  int count = 0;
  std::array<std::uint8_t, 3> last = image.at(static_cast<int>(centre.x()) - halfWidth, static_cast<int>(centre.y()));
  for (int x = static_cast<int>(centre.x()) - halfWidth; x <= static_cast<int>(centre.x()) + halfWidth; ++x) {
    const auto c = image.at(x, static_cast<int>(centre.y()));
    if (std::abs(c[0] - last[0]) > 60) ++count;
    last = c;
  }
  return count;
}

TEST(ViewsRender, TextureSeamShowsNoSmearedBand) {
  REQUIRE_DISPLAY();
  const ms::TriangleMesh sphere = ms::makeIcosphere(4);
  // The seam φ = 0 faces +z (grid frame identity); look straight at it, a little above the equator.
  const Vec3 seamPoint = Vec3(0.0, std::sin(0.2), std::cos(0.2));
  auto render = [&](bool split) {
    SceneView view;
    view.setViewportSize(400, 400);
    if (split) {
      TextureView(sphere, sphere.vertices, Eigen::Matrix3d::Identity(), checkerboardTexture(), unlit()).apply(view);
    } else {  // the unsplit mapping this view exists to avoid: the test must see its band
      const auto id = view.addSurface(sphere, unlit());
      std::vector<Vec2> uv;
      for (const Vec3& v : sphere.vertices) {
        const GridCoordinates c = gridCoordinates(Eigen::Matrix3d::Identity(), v);
        uv.emplace_back(c.phi / (2 * kPi), c.theta / kPi);
      }
      view.setTexture(id, checkerboardTexture(), uv);
    }
    view.setCameraFitting(Vec3::UnitZ(), Vec3::UnitY());
    const RgbImage image = view.renderImage(400, 400);
    const auto at = view.worldToDisplay(seamPoint);
    EXPECT_TRUE(at);
    if (split) {
      // Either side of the seam the checkerboard's own squares: θ = 78.5° is row 7, φ = +4° column 0
      // (light), φ = −4° column 35 (dark) — not one colour stretched over the seam triangles.
      const double theta = kPi / 2 - 0.2;
      for (const double phiDeg : {4.0, -4.0}) {
        const double phi = phiDeg * kPi / 180;
        const auto p = view.worldToDisplay(Vec3(std::sin(theta) * std::sin(phi), std::cos(theta), std::sin(theta) * std::cos(phi)));
        EXPECT_TRUE(p);
        const auto c = image.at(static_cast<int>(p->x()), static_cast<int>(p->y()));
        EXPECT_EQ(c[0] > 150, phiDeg > 0) << "φ = " << phiDeg << ": red " << int(c[0]);
      }
    }
    return transitions(image, *at, 12);
  };
  EXPECT_LE(render(true), 2) << "one square border at the seam at most";
  EXPECT_GT(render(false), 4) << "the unsplit mapping shows the band (the check above can fail)";
}

TEST(ViewsRender, TpsMorphAtOneIsTheTpsWarpAndMeetsTheTargetLandmarks) {
  const ms::ResultsFolder results = ms::openResultsFolder(sampleResults());
  const ms::TriangleMesh from = ms::readMean(results, results.comparison->first);
  const ms::TriangleMesh tps = ms::readTpsWarp(results);
  const auto target = ms::meanLandmarks(results, results.comparison->second);
  const auto source = ms::meanLandmarks(results, results.comparison->first);
  const std::vector<Vec3> atOne = morphSurfacePositions(results, ViewKind::Tps, 1.0);
  ASSERT_EQ(atOne.size(), tps.vertices.size());
  const Pose pose = figurePose(results);
  for (std::size_t k = 0; k < atOne.size(); ++k) ASSERT_NEAR((atOne[k] - pose.apply(tps.vertices[k])).norm(), 0.0, 1e-12);
  // The TPS interpolates the landmarks exactly, so the target landmarks lie as close to the morph at
  // t = 1 as the source landmarks lie to the source mean (the means' landmarks are off-surface averages).
  std::vector<Vec3> targetPoints, sourcePoints;
  for (const auto& l : target) targetPoints.push_back(pose.apply(l.position));
  for (const auto& l : source) sourcePoints.push_back(l.position);
  const auto toMorph = ms::distancesToSurface(targetPoints, atOne, from.triangles);
  const auto toSource = ms::distancesToSurface(sourcePoints, from.vertices, from.triangles);
  for (std::size_t i = 0; i < toMorph.size(); ++i) EXPECT_NEAR(toMorph[i], toSource[i], 0.01) << target[i].label;
}

// The morph animation's video decodes: as many Theora frames as PNG frames, at the asked size
// (Theora's even crop), each frame's luma the PNG frame's (BT.601 video range) within the lossy
// coder's error, and the first and last frames differ as the morph does.
TEST(ViewsRender, MorphVideoDecodesToThePngFrames) {
  REQUIRE_DISPLAY();
#ifndef MORPHOSPHERE_HAVE_THEORA_DECODER
  GTEST_SKIP() << "libtheoradec/libogg were not found at configure time: the video is not decoded";
#else
  const ms::ResultsFolder results = ms::openResultsFolder(sampleResults());
  const fs::path dir = scratch.fresh("video") / "frames";
  FigureSpec spec;
  spec.view = ViewKind::Morph;
  constexpr int kFrames = 5;
  renderMorphFrames(results, spec, dir, kFrames, 160, 120);
  const ms::test::DecodedVideo video = ms::test::decodeTheora(dir / "morph.ogv");
  ASSERT_TRUE(video.error.empty()) << video.error;
  EXPECT_EQ(video.width, 160);
  EXPECT_EQ(video.height, 120);
  ASSERT_EQ(static_cast<int>(video.luma.size()), kFrames);
  auto meanDifference = [&](const std::vector<std::uint8_t>& luma, const RgbImage& png) {
    double sum = 0;
    for (int y = 0; y < video.height; ++y) {
      for (int x = 0; x < video.width; ++x) {
        const auto c = png.at(x, y);
        const double expected = 16.0 + 219.0 * (0.299 * c[0] + 0.587 * c[1] + 0.114 * c[2]) / 255.0;
        sum += std::abs(expected - luma[static_cast<std::size_t>(y) * video.width + x]);
      }
    }
    return sum / (video.width * video.height);
  };
  for (int k : {0, kFrames - 1}) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04d.png", k);
    const auto png = ms::test::readPngImage(dir / name);
    ASSERT_TRUE(png);
    EXPECT_LT(meanDifference(video.luma[static_cast<std::size_t>(k)], *png), 6.0) << name;
  }
  double change = 0;
  for (std::size_t i = 0; i < video.luma.front().size(); ++i) change += std::abs(video.luma.front()[i] - video.luma.back()[i]);
  EXPECT_GT(change / static_cast<double>(video.luma.front().size()), 0.5) << "the morph moves between the first and the last frame";
#endif
}

// The animation's progress: one step per frame, "frame k of N" at k / N, ending at 1; a cancel
// requested during the first frame's step throws CancelledError there and leaves neither the
// folder nor its staging folder (nor any frame) behind.
TEST(ViewsRender, MorphFramesStepOncePerFrameAndCancelLeavesNothing) {
  REQUIRE_DISPLAY();
  const ms::ResultsFolder results = ms::openResultsFolder(sampleResults());
  FigureSpec spec;
  spec.view = ViewKind::Morph;
  const fs::path root = scratch.fresh("progress");
  std::vector<std::pair<double, std::string>> steps;
  std::atomic<bool> cancel{false};
  const ms::Progress recording([&](double f, const std::string& stage) { steps.emplace_back(f, stage); }, &cancel);
  const auto written = renderMorphFrames(results, spec, root / "frames", 4, 96, 72, recording);
  EXPECT_GE(written.size(), 5u);  // 4 frames and morph.ogv
  ASSERT_EQ(steps.size(), 4u);
  for (int k = 0; k < 4; ++k) {
    EXPECT_DOUBLE_EQ(steps[static_cast<std::size_t>(k)].first, (k + 1) / 4.0);
    EXPECT_EQ(steps[static_cast<std::size_t>(k)].second, "frame " + std::to_string(k + 1) + " of 4");
  }

  steps.clear();
  const ms::Progress cancelling(
      [&](double f, const std::string& stage) {
        steps.emplace_back(f, stage);
        cancel = true;  // as the GUI's Cancel button during the first frame
      },
      &cancel);
  cancel = false;
  EXPECT_THROW(renderMorphFrames(results, spec, root / "cancelled", 4, 96, 72, cancelling), ms::CancelledError);
  EXPECT_EQ(steps.size(), 1u);
  EXPECT_FALSE(fs::exists(root / "cancelled"));
  EXPECT_FALSE(fs::exists(root / ".cancelled.partial"));
  std::vector<std::string> left;
  for (const auto& entry : fs::directory_iterator(root)) left.push_back(entry.path().filename().string());
  EXPECT_EQ(left, std::vector<std::string>{"frames"});
  // Cancelled before it starts: nothing is created either.
  EXPECT_THROW(renderMorphFrames(results, spec, root / "cancelled", 4, 96, 72, cancelling), ms::CancelledError);
  EXPECT_FALSE(fs::exists(root / "cancelled"));
}

TEST(ViewsRender, DefaultPoseFromTheTemplatesMidplaneAndDirections) {
  const ms::ResultsFolder results = ms::openResultsFolder(sampleResults());
  ASSERT_TRUE(results.templateHasMidplane);
  EXPECT_EQ(results.anteriorLandmark, "frontal_pole");
  const Pose pose = figurePose(results);
  EXPECT_NE(pose.basis.find("midplane"), std::string::npos) << pose.basis;
  for (const auto& l : ms::meanLandmarks(results, "all")) {
    const Vec3 p = pose.apply(l.position);
    if (l.label == "frontal_pole" || l.label == "occipital_pole" || l.label == "vertex") {
      EXPECT_LT(std::fabs(p.y()), 0.05) << l.label << " lies in the xz-plane";
    }
    if (l.label == "frontal_pole") {
      EXPECT_GT(p.x(), 0.5);
    }
    if (l.label == "vertex") {
      EXPECT_GT(p.z(), 0.3);
    }
    if (l.label == "left_euryon") {
      EXPECT_GT(p.y(), 0.5);
    }
  }
}

TEST(ViewsRender, RenderCommandRejectsBadInputWithExitTwoAndNoFile) {
  const fs::path results = sampleResults();
  const fs::path out = scratch.fresh("bad") / "figure.png";
  const std::string r = ms::testing::quoted(results.string()), o = ms::testing::quoted(out.string());
  const std::string cli = ms::testing::quoted(MORPHOSPHERE_BINARY_DIR "/bin/morphosphere-cli");
  struct Case {
    std::string arguments, message;
  };
  const Case cases[] = {
      {ms::testing::quoted(scratch.fresh("empty").string()) + " --view grid --out " + o, "not a results folder"},
      {r + " --view grid --specimen Z99 --out " + o, "no specimen 'Z99'"},
      {r + " --view grid --mean nogroup --out " + o, "no group 'nogroup'"},
      {r + " --view grid --size 0x100 --out " + o, "--size 0x100"},
      {r + " --view grid --size 100000x100 --out " + o, "--size 100000x100"},
      {r + " --view morph --t 1.5 --out " + o, "--t must be in [0, 1]"},
      {r + " --view nonsense --out " + o, "unknown view 'nonsense'"},
  };
  for (const Case& c : cases) {
    const auto result = ms::testing::runShell(cli + " render " + c.arguments + " 2>&1");
    EXPECT_EQ(result.exitCode, 2) << c.arguments << "\n" << result.output;
    EXPECT_NE(result.output.find(c.message), std::string::npos) << result.output;
    EXPECT_FALSE(fs::exists(out)) << c.arguments;
  }
}

struct BaselineCase {
  ViewKind view;
  const char* name;
};

class ViewsBaseline : public ::testing::TestWithParam<BaselineCase> {};

TEST_P(ViewsBaseline, MatchesTheBaseline) {
  REQUIRE_DISPLAY();
  const ms::ResultsFolder results = ms::openResultsFolder(sampleResults());
  FigureSpec spec;
  spec.view = GetParam().view;
  FigureOutput out;
  out.path = scratch.fresh(GetParam().name) / "figure.png";
  out.width = 240;
  out.height = 180;
  renderFigure(results, spec, out);
  const auto image = ms::test::readPngImage(out.path);
  ASSERT_TRUE(image);
  EXPECT_EQ(image->width, 240);
  EXPECT_TRUE(ms::test::matchesBaseline(*image, GetParam().name, {32, 0.04, 5.0}));
}

INSTANTIATE_TEST_SUITE_P(Figures, ViewsBaseline,
                         ::testing::Values(BaselineCase{ViewKind::Grid, "views_grid"}, BaselineCase{ViewKind::Normal, "views_normal"},
                                           BaselineCase{ViewKind::Growth, "views_growth"}, BaselineCase{ViewKind::Pca, "views_pca"},
                                           BaselineCase{ViewKind::Texture, "views_texture"}, BaselineCase{ViewKind::Lod, "views_lod"},
                                           BaselineCase{ViewKind::Sphere, "views_sphere"}),
                         [](const auto& param) { return std::string(param.param.name); });

}  // namespace
