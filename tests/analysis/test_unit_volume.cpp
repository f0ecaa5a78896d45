#include <cmath>

#include <gtest/gtest.h>

#include "analysis_test_shapes.h"
#include "core/analysis/unit_volume.h"
#include "core/common/errors.h"

namespace ms {
namespace {

TriangleMesh cube(double side) {
  // Outward-oriented cube [0, side]^3: volume side^3 exactly.
  TriangleMesh mesh;
  for (int i = 0; i < 8; ++i) mesh.vertices.emplace_back(side * (i & 1), side * ((i >> 1) & 1), side * ((i >> 2) & 1));
  mesh.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                    {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return mesh;
}

TEST(UnitVolume, CubeVolumeIsSideCubedAndScalingGivesUnitVolume) {
  const TriangleMesh mesh = cube(3.0);
  const UnitVolumeScaling s = unitVolumeScaling(mesh.vertices, mesh.triangles);
  EXPECT_NEAR(s.volume, 27.0, 1e-12);
  EXPECT_NEAR(s.scale, 1.0 / 3.0, 1e-15);
  EXPECT_NEAR(enclosedVolume(scaled(mesh.vertices, s.scale), mesh.triangles), 1.0, 1e-14);
}

TEST(UnitVolume, AgreesWithTheMeshModuleAndIsTranslationInvariant) {
  TriangleMesh mesh = test::ellipsoid(3, 2.0, 1.0, 0.5);
  test::transform(mesh, 7.0, Eigen::Matrix3d::Identity(), Vec3(100.0, -40.0, 3.0));
  const double volume = enclosedVolume(mesh.vertices, mesh.triangles);
  EXPECT_NEAR(volume, signedVolume(mesh), 1e-10 * volume);
  const UnitVolumeScaling s = unitVolumeScaling(mesh.vertices, mesh.triangles);
  EXPECT_NEAR(enclosedVolume(scaled(mesh.vertices, s.scale), mesh.triangles), 1.0, 1e-13);
  // Volume scales with the cube of a uniform scale.
  EXPECT_NEAR(enclosedVolume(scaled(mesh.vertices, 2.0), mesh.triangles), 8.0 * volume, 1e-10 * volume);
}

TEST(UnitVolume, RefusesInwardOrientedSurfaces) {
  TriangleMesh mesh = cube(1.0);
  for (Triangle& t : mesh.triangles) std::swap(t[1], t[2]);
  EXPECT_THROW(unitVolumeScaling(mesh.vertices, mesh.triangles, "specimen 'x'"), InvalidInputError);
}

}  // namespace
}  // namespace ms
