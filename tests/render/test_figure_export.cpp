// Figure export: PNGs at exactly the size asked (also when assembled from tiles smaller than the
// image), transparent backgrounds, vector output with text as text, typed errors and no partial
// files; the labelled scalar bar is inside the image and scales with it; a baseline comparison.
#include <gtest/gtest.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "core/common/errors.h"
#include "core/mesh/icosphere.h"
#include "tests/render/image_compare.h"
#include "tests/render/require_display.h"
#include "viz/render/scene_view.h"

namespace {

namespace fs = std::filesystem;
using ms::Vec3;
using ms::viz::FigureOutput;
using ms::viz::RgbImage;
using ms::viz::SceneView;

fs::path scratchFolder() {
  const fs::path folder = fs::temp_directory_path() / ("morphosphere_test_figure_export_" + std::to_string(::getpid()));
  fs::create_directories(folder);
  return folder;
}

std::array<int, 2> pngSize(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::array<unsigned char, 24> head{};
  in.read(reinterpret_cast<char*>(head.data()), head.size());
  auto bigEndian = [&head](int at) { return (head[at] << 24) | (head[at + 1] << 16) | (head[at + 2] << 8) | head[at + 3]; };
  return {bigEndian(16), bigEndian(20)};
}

RgbImage rgbOf(const std::vector<std::uint8_t>& rgba, int width, int height) {
  RgbImage image;
  image.width = width;
  image.height = height;
  image.pixels.resize(3 * static_cast<std::size_t>(width) * height);
  for (std::size_t i = 0; i < static_cast<std::size_t>(width) * height; ++i)
    for (int k = 0; k < 3; ++k) image.pixels[3 * i + k] = rgba[4 * i + k];
  return image;
}

FigureOutput figure(const fs::path& path, int width, int height,
                    FigureOutput::Format format = FigureOutput::Format::Png) {
  FigureOutput out;
  out.path = path;
  out.width = width;
  out.height = height;
  out.format = format;
  return out;
}

// A low-poly scene with a colour-mapped surface and its scalar bar, a line and a landmark.
void buildScene(SceneView& view) {
  view.setBackground({1.0, 1.0, 1.0});
  const ms::TriangleMesh sphere = ms::makeIcosphere(2);
  const auto id = view.addSurface(sphere);
  ms::viz::ScalarColoring coloring;
  coloring.name = "Normal displacement";
  coloring.units = "mm";
  coloring.map = ms::viz::ColorMap::CoolWarm;
  coloring.symmetricAroundZero = true;
  for (const Vec3& v : sphere.vertices) coloring.values.push_back(v.z());
  view.setScalars(id, coloring);
  ms::viz::LineSet equator;
  for (int i = 0; i <= 64; ++i) {
    const double a = 2 * M_PI * i / 64;
    equator.points.push_back(1.01 * Vec3(std::cos(a), std::sin(a), 0));
  }
  equator.polylines.push_back({});
  for (int i = 0; i <= 64; ++i) equator.polylines.back().push_back(i);
  view.addLines(equator);
  view.setLandmarks({{"Bregma", Vec3(0, -0.6, 0.8), ms::viz::LandmarkState::Placed, true}});  // faces the camera
  view.setCameraFitting(Vec3(0.2, -1.0, 0.6), Vec3(0, 0, 1));
}

TEST(FigureExport, TiledPngHasExactlyTheSizeAskedAndMatchesTheSingleRender) {
  REQUIRE_DISPLAY();
  SceneView view;
  buildScene(view);
  const int width = 6000;
  const int height = 900;
  RecordProperty("maximumTileSide", view.maximumTileSide());
  const RgbImage whole = rgbOf(view.renderRgba(width, height, false, 0), width, height);
  const RgbImage tiled = rgbOf(view.renderRgba(width, height, false, 1024), width, height);  // 6 x 1 tiles
  const ms::test::ImageDifference d = ms::test::compareImages(tiled, whole, 24);
  EXPECT_TRUE(d.sameSize);
  EXPECT_LT(d.fractionDifferent, 0.002) << "largest difference " << d.maxDifference;
  EXPECT_LT(d.meanDifference, 0.5);

  const fs::path path = scratchFolder() / "tiled.png";
  FigureOutput out = figure(path, width, height);
  out.maxTileSide = 1024;
  view.exportFigure(out);
  EXPECT_EQ(pngSize(path), (std::array<int, 2>{width, height}));
  fs::remove(path);
}

TEST(FigureExport, TransparentBackgroundHasAlphaZeroOnlyWhereNothingIsDrawn) {
  REQUIRE_DISPLAY();
  SceneView view;
  buildScene(view);
  const fs::path path = scratchFolder() / "transparent.png";
  FigureOutput out = figure(path, 320, 240);
  out.transparentBackground = true;
  view.exportFigure(out);
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(path.string().c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  ASSERT_EQ(image->GetNumberOfScalarComponents(), 4);
  // VTK image rows start at the bottom; the sphere covers the centre.
  EXPECT_EQ(image->GetScalarComponentAsDouble(2, 2, 0, 3), 0.0);
  EXPECT_EQ(image->GetScalarComponentAsDouble(20, 230, 0, 3), 0.0);
  EXPECT_EQ(image->GetScalarComponentAsDouble(160, 120, 0, 3), 255.0);
  fs::remove(path);
}

TEST(FigureExport, SvgKeepsTheScalarBarTitleAsText) {
  REQUIRE_DISPLAY();
  SceneView view;
  buildScene(view);
  const fs::path path = scratchFolder() / "figure.svg";
  view.exportFigure(figure(path, 800, 600, FigureOutput::Format::Svg));
  std::ifstream in(path);
  std::stringstream content;
  content << in.rdbuf();
  const std::string svg = content.str();
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("<text"), std::string::npos);
  EXPECT_NE(svg.find("Normal displacement (mm)"), std::string::npos);
  EXPECT_NE(svg.find("Bregma"), std::string::npos);
  // The surface, lines and bar (rasterized by GL2PS) are there, as an embedded image below the text.
  const std::size_t image = svg.find("<image");
  ASSERT_NE(image, std::string::npos);
  EXPECT_NE(svg.find("data:image/png;base64,iVBORw0KGgo", image), std::string::npos);  // a PNG signature
  EXPECT_LT(image, svg.find("<text"));
  // No scratch files are left beside the figure.
  int entries = 0;
  for (const auto& entry : fs::directory_iterator(path.parent_path())) entries += entry.path().filename().string()[0] == '.';
  EXPECT_EQ(entries, 0);
  fs::remove(path);
}

TEST(FigureExport, BadSizesAndFoldersGiveTypedErrorsAndNoFile) {
  REQUIRE_DISPLAY();
  SceneView view;
  view.addSurface(ms::makeIcosphere(1));
  const fs::path path = scratchFolder() / "never.png";
  for (const auto& [w, h] : {std::pair{0, 100}, std::pair{100000, 100}, std::pair{100, -3}}) {
    try {
      view.exportFigure(figure(path, w, h));
      ADD_FAILURE() << "expected InvalidInputError for " << w << " x " << h;
    } catch (const ms::InvalidInputError& e) {
      EXPECT_NE(std::string(e.what()).find(std::to_string(w) + " x " + std::to_string(h)), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(path));
  }
  FigureOutput missing;
  missing.path = "/nonexistent-folder-for-morphosphere/figure.svg";
  missing.format = FigureOutput::Format::Svg;
  EXPECT_THROW(view.exportFigure(missing), ms::FileError);
  EXPECT_EQ(ms::viz::figureFormatFromPath("a/b.PDF"), FigureOutput::Format::Pdf);
  EXPECT_THROW(ms::viz::figureFormatFromPath("a/b.tiff"), ms::InvalidInputError);
}

// The region where the bar (with its title and tick labels) changes the image.
struct Box {
  int left = 1 << 30, top = 1 << 30, right = -1, bottom = -1;
};
Box scalarBarBox(int width, int height) {
  auto render = [&](bool bar) {
    SceneView view;
    buildScene(view);
    ms::viz::ScalarColoring coloring;
    coloring.name = "Normal displacement";
    coloring.units = "mm";
    for (const Vec3& v : view.surfaceMesh(1).vertices) coloring.values.push_back(v.z());
    coloring.showScalarBar = bar;
    view.setScalars(1, coloring);
    return view.renderImage(width, height);
  };
  const RgbImage with = render(true);
  const RgbImage without = render(false);
  // Kept for looking at (the build folder's render-actual/).
  ms::test::writePngImage(with, fs::path(MORPHOSPHERE_BINARY_DIR) / "render-actual" /
                                    ("scalar_bar_" + std::to_string(width) + ".png"));
  Box box;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      if (with.at(x, y) == without.at(x, y)) continue;
      box.left = std::min(box.left, x);
      box.right = std::max(box.right, x);
      box.top = std::min(box.top, y);
      box.bottom = std::max(box.bottom, y);
    }
  }
  return box;
}

TEST(FigureExport, ScalarBarWithUnitsIsInsideTheImageAndScalesWithIt) {
  REQUIRE_DISPLAY();
  const Box small = scalarBarBox(800, 600);
  const Box large = scalarBarBox(1600, 1200);
  for (const auto& [box, width, height] : {std::tuple{small, 800, 600}, std::tuple{large, 1600, 1200}}) {
    ASSERT_GE(box.right, 0) << "no scalar bar at " << width << " x " << height;
    EXPECT_LT(box.right, width - 2) << "clipped at the right edge";
    EXPECT_GT(box.top, 2) << "clipped at the top";
    EXPECT_LT(box.bottom, height - 2);
    EXPECT_GT(box.bottom - box.top, height / 2);  // a bar tall enough to read values off
  }
  // Text and bar grow with the image: the title's extent doubles from 600 to 1200 rows.
  const double ratio = static_cast<double>(large.right - large.left) / (small.right - small.left);
  EXPECT_GT(ratio, 1.8);
  EXPECT_LT(ratio, 2.2);
}

TEST(FigureExport, SmallFigureMatchesItsBaseline) {
  REQUIRE_DISPLAY();
  SceneView view;
  buildScene(view);
  EXPECT_TRUE(ms::test::matchesBaseline(view.renderImage(240, 180), "sphere_bar_line_landmark"));
}

}  // namespace
