// Offscreen rendering through the SceneView facade: geometry lands where the camera says,
// the background and colour-mapped fields come out in the exact colours asked for, PNGs are valid.
#include <gtest/gtest.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/common/errors.h"
#include "core/mesh/icosphere.h"
#include "tests/render/pixel_checks.h"
#include "tests/render/require_display.h"
#include "tests/render/test_meshes.h"
#include "viz/render/color_map.h"
#include "viz/render/scene_view.h"

namespace {

using ms::viz::ColorMap;
using ms::viz::Rgb;
using ms::viz::RgbImage;
using ms::viz::SceneView;
using ms::test::bytes;
using ms::test::maxChannelDifference;
using ms::test::pixel;

#define EXPECT_COLOR_NEAR(actual, expected, tolerance)                                                   \
  EXPECT_LE(maxChannelDifference(actual, expected), tolerance)                                           \
      << "got (" << (actual)[0] << "," << (actual)[1] << "," << (actual)[2] << "), expected (" << (expected)[0] \
      << "," << (expected)[1] << "," << (expected)[2] << ")"

using ms::test::kBackground;

// Columns of the middle row that are not background.
int coveredColumnsInMiddleRow(const RgbImage& image, const std::array<int, 3>& background) {
  int covered = 0;
  for (int x = 0; x < image.width; ++x) {
    if (maxChannelDifference(pixel(image, x, image.height / 2), background) > 3) ++covered;
  }
  return covered;
}

TEST(ColorMap, EndpointsAndMidpointMatchThePublishedTables) {
  // Moreland 2009: blue (59,76,192), red (180,4,38), white point of the Msh path (221,221,221).
  EXPECT_COLOR_NEAR(bytes(ms::viz::colorMapAt(ColorMap::CoolWarm, 0.0)), (std::array<int, 3>{59, 76, 192}), 1);
  EXPECT_COLOR_NEAR(bytes(ms::viz::colorMapAt(ColorMap::CoolWarm, 1.0)), (std::array<int, 3>{180, 4, 38}), 1);
  EXPECT_COLOR_NEAR(bytes(ms::viz::colorMapAt(ColorMap::CoolWarm, 0.5)), (std::array<int, 3>{221, 221, 221}), 2);
  // viridis: #440154, #21908c at the middle, #fde725.
  EXPECT_COLOR_NEAR(bytes(ms::viz::colorMapAt(ColorMap::Viridis, 0.0)), (std::array<int, 3>{0x44, 0x01, 0x54}), 0);
  EXPECT_COLOR_NEAR(bytes(ms::viz::colorMapAt(ColorMap::Viridis, 0.5)), (std::array<int, 3>{0x21, 0x90, 0x8c}), 0);
  EXPECT_COLOR_NEAR(bytes(ms::viz::colorMapAt(ColorMap::Viridis, 1.0)), (std::array<int, 3>{0xfd, 0xe7, 0x25}), 0);
  // Out-of-range input is clamped.
  EXPECT_COLOR_NEAR(bytes(ms::viz::colorMapAt(ColorMap::Viridis, -3.0)), (std::array<int, 3>{0x44, 0x01, 0x54}), 0);
}

TEST(ColorMap, ViridisLightnessIncreasesMonotonically) {
  double previous = -1.0;
  for (int i = 0; i <= 100; ++i) {
    const Rgb c = ms::viz::colorMapAt(ColorMap::Viridis, i / 100.0);
    const double luma = 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
    EXPECT_GT(luma, previous) << "at t = " << i / 100.0;
    previous = luma;
  }
}

TEST(SceneView, SphereCoversTheCentreAndTheBackgroundIsExact) {
  REQUIRE_DISPLAY();
  SceneView view;
  view.setBackground(kBackground);
  view.addSurface(ms::makeIcosphere(3));
  const RgbImage image = view.renderImage(320, 240);
  ASSERT_EQ(image.width, 320);
  ASSERT_EQ(image.height, 240);
  const auto background = bytes(kBackground);
  EXPECT_GT(maxChannelDifference(pixel(image, 160, 120), background), 40);
  for (const auto& [x, y] : {std::pair{0, 0}, std::pair{319, 0}, std::pair{0, 239}, std::pair{319, 239}, std::pair{5, 120}}) {
    EXPECT_COLOR_NEAR(pixel(image, x, y), background, 1) << "at (" << x << ", " << y << ")";
  }
  // The camera is fitted so that the bounding sphere (radius sqrt 3) fills 1/1.08 of the 30 degree
  // view angle; the unit sphere then spans an independently computable number of pixels.
  const double distance = 1.08 * std::sqrt(3.0) / std::sin(15.0 * M_PI / 180.0);
  const double expectedDiameter = 240.0 * std::tan(std::asin(1.0 / distance)) / std::tan(15.0 * M_PI / 180.0);
  EXPECT_NEAR(coveredColumnsInMiddleRow(image, background), expectedDiameter, 0.03 * expectedDiameter + 2);
}

struct ExtremeCase {
  ColorMap map;
  bool symmetric;
  double expectedLeftT;
  double expectedRightT;
};

class ColorMappedPanels : public ::testing::TestWithParam<ExtremeCase> {};

TEST_P(ColorMappedPanels, UnlitPanelsShowTheMapColoursOfTheirValues) {
  REQUIRE_DISPLAY();
  const ExtremeCase c = GetParam();
  SceneView view;
  view.setBackground(kBackground);
  ms::viz::SurfaceStyle style;
  style.lit = false;
  const auto id = view.addSurface(ms::test::twoPanels(), style);
  ms::viz::ScalarColoring coloring;
  coloring.name = "field";
  coloring.values = {-5, -5, -5, -5, 3, 3, 3, 3};
  coloring.map = c.map;
  coloring.symmetricAroundZero = c.symmetric;
  coloring.showScalarBar = false;
  view.setScalars(id, coloring);
  const RgbImage image = view.renderImage(400, 300);
  // Panel centres x = -1.125 and 1.125 project left and right of the image centre on row 150.
  const auto left = pixel(image, 200 - 60, 150);
  const auto right = pixel(image, 200 + 60, 150);
  EXPECT_COLOR_NEAR(left, bytes(ms::viz::colorMapAt(c.map, c.expectedLeftT)), 2);
  EXPECT_COLOR_NEAR(right, bytes(ms::viz::colorMapAt(c.map, c.expectedRightT)), 2);
  // The gap between the panels shows the background.
  EXPECT_COLOR_NEAR(pixel(image, 200, 150), bytes(kBackground), 1);
}

INSTANTIATE_TEST_SUITE_P(Extremes, ColorMappedPanels,
                         ::testing::Values(ExtremeCase{ColorMap::Viridis, false, 0.0, 1.0},
                                           ExtremeCase{ColorMap::CoolWarm, false, 0.0, 1.0},
                                           // range [-5, 5]: +3 maps to t = 0.8
                                           ExtremeCase{ColorMap::CoolWarm, true, 0.0, 0.8}),
                         [](const ::testing::TestParamInfo<ExtremeCase>& param) {
                           return ms::viz::colorMapName(param.param.map) == "viridis"
                                      ? std::string("Viridis")
                                      : std::string(param.param.symmetric ? "CoolWarmSymmetric" : "CoolWarm");
                         });

TEST(SceneView, OrientationAxesOccupyOnlyTheLowerLeftCorner) {
  REQUIRE_DISPLAY();
  SceneView view;
  view.setBackground(kBackground);
  view.addSurface(ms::makeIcosphere(1));
  const RgbImage without = view.renderImage(400, 300);
  view.setOrientationAxesVisible(true);
  const RgbImage with = view.renderImage(400, 300);
  int changedInCorner = 0;
  int changedElsewhere = 0;
  for (int y = 0; y < 300; ++y) {
    for (int x = 0; x < 400; ++x) {
      if (maxChannelDifference(pixel(with, x, y), pixel(without, x, y)) == 0) continue;
      (x < 110 && y >= 300 - 110 ? changedInCorner : changedElsewhere)++;
    }
  }
  EXPECT_GT(changedInCorner, 300);
  EXPECT_EQ(changedElsewhere, 0);
}

TEST(SceneView, ScalarBarIsDrawnOnTheRightOnlyWhenAsked) {
  REQUIRE_DISPLAY();
  auto render = [](bool bar) {
    SceneView view;
    view.setBackground(kBackground);
    ms::TriangleMesh sphere = ms::makeIcosphere(2);
    const auto id = view.addSurface(sphere);
    ms::viz::ScalarColoring coloring;
    coloring.name = "height";
    for (const ms::Vec3& v : sphere.vertices) coloring.values.push_back(v.z());
    coloring.showScalarBar = bar;
    view.setScalars(id, coloring);
    return view.renderImage(400, 300);
  };
  const RgbImage with = render(true);
  const RgbImage without = render(false);
  int changedRight = 0;
  int changedLeft = 0;
  for (int y = 0; y < 300; ++y) {
    for (int x = 0; x < 400; ++x) {
      if (maxChannelDifference(pixel(with, x, y), pixel(without, x, y)) == 0) continue;
      (x > 320 ? changedRight : changedLeft)++;  // bar, tick labels and title: the right fifth
    }
  }
  EXPECT_GT(changedRight, 500);
  EXPECT_EQ(changedLeft, 0);
}

TEST(SceneView, RejectsScalarsOfTheWrongLength) {
  SceneView view;
  const auto id = view.addSurface(ms::test::twoPanels());
  ms::viz::ScalarColoring coloring;
  coloring.values = {1.0, 2.0};
  EXPECT_THROW(view.setScalars(id, coloring), ms::InvalidInputError);
  ms::TriangleMesh broken = ms::test::twoPanels();
  broken.triangles.push_back({0, 1, 99});
  EXPECT_THROW(view.addSurface(broken), ms::InvalidInputError);
}

TEST(SceneView, LandmarkSphereAppearsWhereItIsPlaced) {
  REQUIRE_DISPLAY();
  SceneView view;
  view.setBackground(kBackground);
  view.addSurface(ms::makeIcosphere(3));
  const RgbImage before = view.renderImage(320, 240);
  view.setLandmarks({{"L1", ms::Vec3(0, 0, 1.02)}});  // on the pole facing the camera
  const RgbImage after = view.renderImage(320, 240);
  const auto centre = pixel(after, 160, 120);
  EXPECT_GT(maxChannelDifference(centre, pixel(before, 160, 120)), 30);
  EXPECT_GT(centre[0], centre[1] + 40);  // the default landmark colour is red
  EXPECT_GT(centre[0], centre[2] + 40);
}

TEST(SceneView, HorizontalDragOfNineTenthsOfTheWidthTurnsTheSceneAround) {
  REQUIRE_DISPLAY();
  SceneView view;
  view.setBackground(kBackground);
  ms::viz::SurfaceStyle style;
  style.lit = false;
  const auto id = view.addSurface(ms::test::twoPanels(), style);
  ms::viz::ScalarColoring coloring;
  coloring.values = {0, 0, 0, 0, 1, 1, 1, 1};
  coloring.showScalarBar = false;
  view.setScalars(id, coloring);
  view.resizeWindow(400, 300);  // interaction is scaled by the (unattached) window size
  const auto low = bytes(ms::viz::colorMapAt(ColorMap::Viridis, 0.0));
  const auto high = bytes(ms::viz::colorMapAt(ColorMap::Viridis, 1.0));
  const RgbImage front = view.renderImage(400, 300);
  EXPECT_COLOR_NEAR(pixel(front, 140, 150), low, 2);
  EXPECT_COLOR_NEAR(pixel(front, 260, 150), high, 2);
  // 200 degrees per viewport width: 360 pixels turn the camera 180 degrees about the view-up axis.
  view.mousePress(ms::viz::MouseButton::Left, 20, 150);
  view.mouseMove(200, 150);
  view.mouseRelease(ms::viz::MouseButton::Left, 380, 150);
  const RgbImage back = view.renderImage(400, 300);
  EXPECT_COLOR_NEAR(pixel(back, 140, 150), high, 2);
  EXPECT_COLOR_NEAR(pixel(back, 260, 150), low, 2);
}

TEST(SceneView, PanMovesTheImageByThePointerDistance) {
  REQUIRE_DISPLAY();
  SceneView view;
  view.setBackground(kBackground);
  view.addSurface(ms::makeIcosphere(3));
  view.resizeWindow(320, 240);
  const auto background = bytes(kBackground);
  auto leftEdge = [&background](const RgbImage& image) {
    for (int x = 0; x < image.width; ++x) {
      if (maxChannelDifference(pixel(image, x, image.height / 2), background) > 3) return x;
    }
    return -1;
  };
  const int before = leftEdge(view.renderImage(320, 240));
  view.mousePress(ms::viz::MouseButton::Middle, 100, 120);
  view.mouseRelease(ms::viz::MouseButton::Middle, 130, 120);
  const int after = leftEdge(view.renderImage(320, 240));
  // Pan is exact at the focal plane; the sphere's silhouette lies slightly in front of it.
  EXPECT_NEAR(after - before, 30, 2);
}

TEST(SceneView, PngExportIsAValidPngOfTheRequestedSizeWithTheRenderedPixels) {
  REQUIRE_DISPLAY();
  SceneView view;
  view.setBackground(kBackground, Rgb{0.9, 0.9, 0.95});
  view.addSurface(ms::makeIcosphere(2));
  const auto path = std::filesystem::temp_directory_path() / "morphosphere_test_render_export.png";
  view.exportPng(path, 210, 130);

  std::ifstream in(path, std::ios::binary);
  ASSERT_TRUE(in) << path;
  std::array<unsigned char, 24> head{};
  in.read(reinterpret_cast<char*>(head.data()), head.size());
  ASSERT_EQ(in.gcount(), 24);
  const std::array<unsigned char, 8> signature{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  EXPECT_TRUE(std::equal(signature.begin(), signature.end(), head.begin()));
  EXPECT_EQ(std::string(head.begin() + 12, head.begin() + 16), "IHDR");
  auto bigEndian = [&head](int at) {
    return (head[at] << 24) | (head[at + 1] << 16) | (head[at + 2] << 8) | head[at + 3];
  };
  EXPECT_EQ(bigEndian(16), 210);
  EXPECT_EQ(bigEndian(20), 130);

  // Decoded independently, the file holds exactly what renderImage returns (rendering is deterministic).
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(path.string().c_str());
  reader->Update();
  vtkImageData* decoded = reader->GetOutput();
  int dims[3];
  decoded->GetDimensions(dims);
  ASSERT_EQ(dims[0], 210);
  ASSERT_EQ(dims[1], 130);
  ASSERT_EQ(decoded->GetNumberOfScalarComponents(), 3);
  const RgbImage direct = view.renderImage(210, 130);
  int mismatches = 0;
  for (int y = 0; y < 130; ++y) {
    for (int x = 0; x < 210; ++x) {
      const auto expected = direct.at(x, y);
      for (int k = 0; k < 3; ++k) {
        const double value = decoded->GetScalarComponentAsDouble(x, 129 - y, 0, k);  // PNG rows from the top
        if (static_cast<int>(value) != expected[k]) ++mismatches;
      }
    }
  }
  EXPECT_EQ(mismatches, 0);
  std::filesystem::remove(path);
}

TEST(SceneView, ExportToAMissingFolderIsAFileError) {
  REQUIRE_DISPLAY();
  SceneView view;
  view.addSurface(ms::makeIcosphere(1));
  EXPECT_THROW(view.exportPng("/nonexistent-folder-for-morphosphere/figure.png", 64, 64), ms::FileError);
  EXPECT_THROW(view.renderImage(0, 64), ms::InvalidInputError);
}

}  // namespace
