// Volume import and surface extraction on synthetic volumes written with VTK in the test:
// a ball (analytic area and volume), a labelled ball, and an ellipsoid with a hole (genus 1).
#include <gtest/gtest.h>

#include <vtkImageData.h>
#include <vtkMetaImageWriter.h>
#include <vtkNIFTIImageWriter.h>
#include <vtkNew.h>
#include <vtkTIFFWriter.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>

#include "core/common/errors.h"
#include "core/topology/topology_check.h"
#include "viz/volume/volume_reader.h"
#include "viz/volume/volume_surface.h"

namespace ms::viz {
namespace {

namespace fs = std::filesystem;

fs::path scratchFolder(const std::string& name) {
  const fs::path folder = fs::path(MORPHOSPHERE_BINARY_DIR) / "test-volume-scratch" / name;
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

// A volume of n^3 voxels of `spacing` mm whose value at physical point p is value(p).
template <int VtkType>
vtkSmartPointer<vtkImageData> makeVolume(int n, double spacing, const std::function<double(const Vec3&)>& value) {
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(n, n, n);
  image->SetSpacing(spacing, spacing, spacing);
  image->SetOrigin(0, 0, 0);
  image->AllocateScalars(VtkType, 1);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        image->SetScalarComponentFromDouble(i, j, k, 0, value(Vec3(i, j, k) * spacing));
  return image;
}

const Vec3 kCentre(16, 16, 16);

TEST(VolumeImport, BallFromNiftiHasTheAnalyticAreaAndVolume) {
  const double radius = 10.0;
  auto ball = makeVolume<VTK_FLOAT>(64, 0.5, [&](const Vec3& p) { return radius - (p - kCentre).norm(); });
  const fs::path file = scratchFolder("ball") / "ball.nii.gz";
  vtkNew<vtkNIFTIImageWriter> writer;
  writer->SetInputData(ball);
  writer->SetFileName(file.string().c_str());
  writer->Write();

  VolumeInfo info;
  auto image = readVolume(file, &info);
  EXPECT_EQ(info.format, VolumeFormat::Nifti);
  EXPECT_EQ(info.dimensions, (std::array<int, 3>{64, 64, 64}));
  EXPECT_NEAR(info.spacing[0], 0.5, 1e-6);

  SurfaceExtractionOptions options;
  options.threshold = 0.0;
  const ExtractedSurface surface = extractSurface(image, options);
  const TopologyReport report = checkTopology(surface.mesh);
  EXPECT_TRUE(report.validGenus0 && report.outwardOriented);
  EXPECT_NEAR(surfaceArea(surface.mesh), 4 * M_PI * radius * radius, 0.01 * 4 * M_PI * radius * radius);
  EXPECT_NEAR(signedVolume(surface.mesh), 4.0 / 3.0 * M_PI * std::pow(radius, 3), 0.01 * 4.0 / 3.0 * M_PI * std::pow(radius, 3));
  for (const Vec3& p : surface.mesh.vertices) EXPECT_NEAR((p - kCentre).norm(), radius, 0.1);

  // The whole chain: already valid, so prepared without change.
  const VolumePreparationResult prepared = prepareVolume(file, options);
  EXPECT_FALSE(prepared.preparation.changed);
  EXPECT_TRUE(prepared.preparation.resultReport.validGenus0);
}

TEST(VolumeImport, LabelBoundaryFromMetaImage) {
  // Label 1: a shell around label 2, a ball of radius 8 mm; the boundary of label 2 is the ball.
  auto labels = makeVolume<VTK_UNSIGNED_CHAR>(64, 0.5, [&](const Vec3& p) {
    const double r = (p - kCentre).norm();
    return r <= 8.0 ? 2.0 : (r <= 12.0 ? 1.0 : 0.0);
  });
  const fs::path file = scratchFolder("labels") / "labels.mha";
  vtkNew<vtkMetaImageWriter> writer;
  writer->SetInputData(labels);
  writer->SetFileName(file.string().c_str());
  writer->SetCompression(false);
  writer->Write();

  SurfaceExtractionOptions options;
  options.label = 2;
  const ExtractedSurface surface = extractSurface(readVolume(file), options);
  EXPECT_TRUE(surface.fromLabel);
  EXPECT_TRUE(checkTopology(surface.mesh).validGenus0);
  const double volume = 4.0 / 3.0 * M_PI * 512.0;
  EXPECT_NEAR(signedVolume(surface.mesh), volume, 0.05 * volume);
  options.label = 7;
  EXPECT_THROW(extractSurface(readVolume(file), options), InvalidInputError);
  options.threshold = 1.5;
  options.label = 2;
  EXPECT_THROW(extractSurface(readVolume(file), options), InvalidInputError);
}

TEST(VolumeImport, EllipsoidWithAHoleFromAMultiPageTiffIsGenusOneThenRepaired) {
  // Semi-axes 12, 9, 6 mm; a cylinder of radius 3 mm along z is drilled through the middle.
  auto mask = makeVolume<VTK_UNSIGNED_CHAR>(64, 0.5, [&](const Vec3& p) {
    const Vec3 d = p - kCentre;
    const bool inEllipsoid = std::pow(d.x() / 12, 2) + std::pow(d.y() / 9, 2) + std::pow(d.z() / 6, 2) <= 1.0;
    const bool inHole = d.x() * d.x() + d.y() * d.y() <= 9.0;
    return inEllipsoid && !inHole ? 255.0 : 0.0;
  });
  const fs::path file = scratchFolder("ellipsoid") / "ellipsoid.tif";
  vtkNew<vtkTIFFWriter> writer;  // a 3D image becomes one multi-page TIFF
  writer->SetInputData(mask);
  writer->SetFileName(file.string().c_str());
  writer->Write();
  ASSERT_EQ(volumeFormatFromPath(file), VolumeFormat::Tiff);

  VolumeInfo info;
  auto image = readVolume(file, &info);
  EXPECT_EQ(info.dimensions, (std::array<int, 3>{64, 64, 64}));
  SurfaceExtractionOptions options;
  options.threshold = 127.5;
  const ExtractedSurface surface = extractSurface(image, options);
  const TopologyReport report = checkTopology(surface.mesh);
  EXPECT_EQ(report.components, 1);
  EXPECT_EQ(report.genus, 1);

  const PreparationResult prepared = prepareSurface(surface.mesh);
  EXPECT_TRUE(prepared.changed);
  EXPECT_TRUE(prepared.resultReport.validGenus0);
  ASSERT_FALSE(prepared.steps.empty());
  EXPECT_EQ(prepared.steps.front().name, "repair");
  EXPECT_LT(prepared.deviation.meanRelative(), 0.005);
}

TEST(VolumeImport, FolderOfTiffSlicesIsOneVolume) {
  const double radius = 5.0;
  const fs::path folder = scratchFolder("stack");
  const int n = 24;
  for (int k = 0; k < n; ++k) {  // one 2D file per z slice, named in slice order
    auto slice = vtkSmartPointer<vtkImageData>::New();
    slice->SetDimensions(n, n, 1);
    slice->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        slice->SetScalarComponentFromDouble(i, j, 0, 0, (Vec3(i, j, k) - Vec3(12, 12, 12)).norm() <= radius ? 255 : 0);
    char name[32];
    std::snprintf(name, sizeof name, "z%03d.tif", k);
    vtkNew<vtkTIFFWriter> writer;
    writer->SetInputData(slice);
    writer->SetFileName((folder / name).string().c_str());
    writer->Write();
  }
  ASSERT_EQ(volumeFormatFromPath(folder), VolumeFormat::TiffStackFolder);
  VolumeInfo info;
  auto image = readVolume(folder, &info);
  EXPECT_EQ(info.dimensions, (std::array<int, 3>{n, n, n}));
  EXPECT_EQ(info.maxValue, 255.0);
  SurfaceExtractionOptions options;
  options.threshold = 127.5;
  const ExtractedSurface surface = extractSurface(image, options);
  EXPECT_TRUE(checkTopology(surface.mesh).validGenus0);
  // A voxelized ball of radius 5 voxels: the smoothed surface encloses about 4/3 pi r^3.
  EXPECT_NEAR(signedVolume(surface.mesh), 4.0 / 3.0 * M_PI * 125.0, 0.1 * 4.0 / 3.0 * M_PI * 125.0);
}

TEST(VolumeImport, TypedErrors) {
  const fs::path folder = scratchFolder("errors");
  EXPECT_THROW(readVolume(folder / "missing.nii"), FileError);
  const fs::path text = folder / "notes.txt";
  std::ofstream(text) << "not a volume";
  EXPECT_THROW(readVolume(text), FileError);
  const fs::path garbage = folder / "garbage.nii";
  std::ofstream(garbage) << std::string(400, 'x');
  EXPECT_THROW(readVolume(garbage), ParseError);
  auto flat = makeVolume<VTK_FLOAT>(8, 1.0, [](const Vec3&) { return 1.0; });
  SurfaceExtractionOptions options;
  options.threshold = 0.5;
  EXPECT_THROW(extractSurface(flat, options), InvalidInputError);
}

}  // namespace
}  // namespace ms::viz
