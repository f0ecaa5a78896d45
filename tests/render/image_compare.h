#pragma once
// Tolerant image comparison for render tests: an image matches its baseline PNG (small, kept in
// tests/render/baselines) when few pixels differ noticeably and the mean difference is small —
// never exact pixel equality, which differs between OpenGL implementations. On failure the actual
// image is written to <build>/render-actual/<name>.png and the message says where; with
// MORPHOSPHERE_UPDATE_BASELINES=1 the actual image becomes the baseline.
#include <gtest/gtest.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <optional>
#include <sstream>
#include <string>

#include "viz/render/png_image.h"
#include "viz/render/scene_view.h"

namespace ms::test {

struct ImageTolerance {
  int pixelTolerance = 24;             // a pixel differs when a channel differs by more than this (0-255)
  double maxFractionDifferent = 0.01;  // at most this fraction of pixels may differ
  double maxMeanDifference = 2.5;      // mean absolute channel difference over the image
};

struct ImageDifference {
  bool sameSize = false;
  double fractionDifferent = 1.0;
  double meanDifference = 255.0;
  int maxDifference = 255;
};

inline ImageDifference compareImages(const viz::RgbImage& actual, const viz::RgbImage& expected, int pixelTolerance) {
  ImageDifference d;
  d.sameSize = actual.width == expected.width && actual.height == expected.height;
  if (!d.sameSize || actual.pixels.empty()) return d;
  std::size_t different = 0;
  double sum = 0.0;
  d.maxDifference = 0;
  const std::size_t count = static_cast<std::size_t>(actual.width) * static_cast<std::size_t>(actual.height);
  for (std::size_t i = 0; i < count; ++i) {
    int pixelMax = 0;
    for (int k = 0; k < 3; ++k) {
      const int diff = std::abs(static_cast<int>(actual.pixels[3 * i + k]) - static_cast<int>(expected.pixels[3 * i + k]));
      sum += diff;
      pixelMax = std::max(pixelMax, diff);
    }
    d.maxDifference = std::max(d.maxDifference, pixelMax);
    if (pixelMax > pixelTolerance) ++different;
  }
  d.fractionDifferent = static_cast<double>(different) / static_cast<double>(count);
  d.meanDifference = sum / (3.0 * static_cast<double>(count));
  return d;
}

inline std::optional<viz::RgbImage> readPngImage(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) return std::nullopt;
  const viz::TextureImage rgba = viz::readPngImage(path);
  viz::RgbImage image;
  image.width = rgba.width;
  image.height = rgba.height;
  image.pixels.resize(3 * static_cast<std::size_t>(rgba.width) * static_cast<std::size_t>(rgba.height));
  for (std::size_t p = 0; p < image.pixels.size() / 3; ++p) std::memcpy(&image.pixels[3 * p], &rgba.rgba[4 * p], 3);
  return image;
}

inline void writePngImage(const viz::RgbImage& image, const std::filesystem::path& path) {
  std::filesystem::create_directories(path.parent_path());
  vtkNew<vtkImageData> data;
  data->SetDimensions(image.width, image.height, 1);
  data->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* target = static_cast<unsigned char*>(data->GetScalarPointer());
  const std::size_t row = 3 * static_cast<std::size_t>(image.width);
  for (int y = 0; y < image.height; ++y) {
    std::memcpy(target + row * static_cast<std::size_t>(image.height - 1 - y), image.pixels.data() + row * y, row);
  }
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(data);
  writer->SetFileName(path.string().c_str());
  writer->Write();
}

// EXPECT_TRUE(ms::test::matchesBaseline(image, "sphere_lit")) compares with
// tests/render/baselines/sphere_lit.png.
inline ::testing::AssertionResult matchesBaseline(const viz::RgbImage& actual, const std::string& name,
                                                  const ImageTolerance& tolerance = {}) {
  const std::filesystem::path baseline =
      std::filesystem::path(MORPHOSPHERE_SOURCE_DIR) / "tests" / "render" / "baselines" / (name + ".png");
  const std::filesystem::path written = std::filesystem::path(MORPHOSPHERE_BINARY_DIR) / "render-actual" / (name + ".png");
  const char* update = std::getenv("MORPHOSPHERE_UPDATE_BASELINES");
  if (update != nullptr && std::string(update) == "1") {
    writePngImage(actual, baseline);
    return ::testing::AssertionSuccess() << "baseline written: " << baseline;
  }
  const std::optional<viz::RgbImage> expected = readPngImage(baseline);
  if (!expected) {
    writePngImage(actual, written);
    return ::testing::AssertionFailure() << "no baseline " << baseline << "; the actual image is " << written
                                         << " (run with MORPHOSPHERE_UPDATE_BASELINES=1 to accept it)";
  }
  const ImageDifference d = compareImages(actual, *expected, tolerance.pixelTolerance);
  if (d.sameSize && d.fractionDifferent <= tolerance.maxFractionDifferent &&
      d.meanDifference <= tolerance.maxMeanDifference) {
    return ::testing::AssertionSuccess();
  }
  writePngImage(actual, written);
  std::ostringstream why;
  if (!d.sameSize) {
    why << "size " << actual.width << " x " << actual.height << " differs from the baseline's " << expected->width
        << " x " << expected->height;
  } else {
    why << 100.0 * d.fractionDifferent << "% of pixels differ by more than " << tolerance.pixelTolerance
        << " (allowed " << 100.0 * tolerance.maxFractionDifferent << "%), mean difference " << d.meanDifference
        << " (allowed " << tolerance.maxMeanDifference << "), largest " << d.maxDifference;
  }
  return ::testing::AssertionFailure() << name << ": " << why.str() << "; actual image written to " << written
                                       << ", baseline " << baseline;
}

}  // namespace ms::test
