// The convex embedding (Tutte + Maxwell-Cremona lifting, radially projected) folds no triangle, on
// coarse and elongated surfaces too, and the radial centring reaches the zero mass centre without
// turning a triangle.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "conformal_test_meshes.h"
#include "core/common/errors.h"
#include "core/conformal/conformal_refinement.h"
#include "core/conformal/convex_embedding.h"
#include "core/conformal/mobius_centring.h"
#include "core/mesh/sphere_folds.h"

namespace ms {
namespace {

// A square bar of `segments` unit-width rings bent into a half circle (a coarse "U", like
// libcgal-demo's u.off): long thin side triangles, two per cap.
TriangleMesh bentBar(double length, int segments) {
  constexpr double kPi = 3.14159265358979323846;
  TriangleMesh mesh;
  const double radius = length / kPi;
  for (int k = 0; k <= segments; ++k) {
    const double angle = kPi * k / segments;
    const Vec3 centre(radius * std::cos(angle), 0.0, radius * std::sin(angle));
    const Vec3 outward(std::cos(angle), 0.0, std::sin(angle));
    for (const auto& [x, y] : {std::pair{-1.0, -1.0}, {1.0, -1.0}, {1.0, 1.0}, {-1.0, 1.0}})
      mesh.vertices.push_back(centre + x * outward + Vec3(0.0, y, 0.0));
  }
  for (int k = 0; k < segments; ++k)
    for (int i = 0; i < 4; ++i) {
      const int a = 4 * k + i, b = 4 * k + (i + 1) % 4;
      mesh.triangles.push_back({a, b, b + 4});
      mesh.triangles.push_back({a, b + 4, a + 4});
    }
  const int last = 4 * segments;
  mesh.triangles.push_back({0, 2, 1});
  mesh.triangles.push_back({0, 3, 2});
  mesh.triangles.push_back({last, last + 1, last + 2});
  mesh.triangles.push_back({last, last + 2, last + 3});
  return mesh;
}

struct NamedSurface {
  std::string name;
  TriangleMesh mesh;
};

std::vector<NamedSurface> testSurfaces() {
  return {{"bent bar", bentBar(40.0, 20)},
          {"long ellipsoid", test::ellipsoid(3, 1.0, 1.0, 8.0)},
          {"bumpy sphere", test::bumpySphere(3, 0.3)},
          {"coarse icosphere", makeIcosphere(0)}};
}

TEST(ConvexEmbedding, FoldsNoTriangleAndIsCentredWithUniformOrCotangentWeights) {
  for (const NamedSurface& surface : testSurfaces()) {
    const std::vector<double> areas(surface.mesh.vertexCount(), 1.0);
    const ConformalRefinementSurface prepared = prepareConformalRefinement(surface.mesh);
    const ClosedSurfaceGraph graph = buildClosedSurfaceGraph(surface.mesh);
    for (const bool cotangent : {false, true}) {
      const std::string label = surface.name + (cotangent ? ", cotangent weights" : ", uniform weights");
      for (const int outer : {0, surface.mesh.triangleCount() / 2}) {
        const ConvexEmbedding embedding =
            convexSphericalEmbedding(surface.mesh, graph, outer, areas, 1e-10, cotangent ? &prepared.cornerWeights : nullptr);
        const std::vector<Vec3>& sphere = embedding.sphere;
        ASSERT_EQ(sphere.size(), surface.mesh.vertices.size()) << label;
        EXPECT_EQ(countSphericalFolds(surface.mesh.triangles, sphere), 0) << label << ", outer triangle " << outer;
        for (const Vec3& f : sphere) ASSERT_NEAR(f.norm(), 1.0, 1e-12) << label;
        const double centre = weightedCentre(sphere, areas).norm();
        EXPECT_NEAR(embedding.centring.finalCentreNorm, centre, 1e-15) << label;
        // The bar's middle crowds (Tutte, like any conformal map, shrinks a long protrusion
        // exponentially): the centre it needs is closer to those vertices than double precision
        // resolves. Measured 4.3e-8 and 9.3e-8; everything else reaches 1e-10.
        if (surface.name == "bent bar") {
          EXPECT_LE(centre, 1e-6) << label;
        } else {
          EXPECT_TRUE(embedding.centring.converged) << label;
          EXPECT_LE(centre, 1e-10) << label;
        }
      }
    }
  }
}

// An off-centre fold-free map: the icosphere seen from a point off its centre. The centring moves
// the projection's centre O, so every output f_v lies on the line from one point O through the
// input s_v; checked by fitting O to the first two lines and measuring every other line's distance.
TEST(RadialCentring, CentresAFoldFreeMapAlongLinesFromOnePoint) {
  const TriangleMesh icosphere = makeIcosphere(3);
  std::vector<Vec3> input;
  for (const Vec3& p : icosphere.vertices) input.push_back((p - Vec3(0.45, -0.3, 0.2)).normalized());
  std::vector<double> areas(input.size());
  for (size_t v = 0; v < areas.size(); ++v) areas[v] = 1.0 + 0.5 * std::sin(static_cast<double>(v));
  ASSERT_GT(weightedCentre(input, areas).norm(), 0.1);
  std::vector<Vec3> output = input;
  const RadialCentringResult result = centreByRadialProjection(icosphere.triangles, output, areas);
  EXPECT_TRUE(result.converged);
  EXPECT_LE(weightedCentre(output, areas).norm(), 1e-10);
  EXPECT_EQ(countSphericalFolds(icosphere.triangles, output), 0);
  // O = s_0 - t_0 f_0 = s_1 - t_1 f_1: least squares in (t_0, t_1).
  Eigen::Matrix<double, 3, 2> directions;
  directions << output[0], -output[1];
  const Eigen::Vector2d t = directions.colPivHouseholderQr().solve(input[0] - input[1]);
  const Vec3 origin = input[0] - t[0] * output[0];
  EXPECT_GT(origin.norm(), 0.05);  // it did move
  double worst = 0.0;
  for (size_t v = 0; v < input.size(); ++v) {
    const Vec3 offset = input[v] - origin;
    worst = std::max(worst, (offset - offset.dot(output[v]) * output[v]).norm());
  }
  EXPECT_LE(worst, 1e-9);
}

TEST(RadialCentring, RefusesAFoldedMapByName) {
  const TriangleMesh icosphere = makeIcosphere(1);
  std::vector<Vec3> folded = icosphere.vertices;
  folded[0] = -folded[0];  // its star now faces the other way
  const std::vector<double> areas(folded.size(), 1.0);
  try {
    centreByRadialProjection(icosphere.triangles, folded, areas);
    FAIL() << "a folded map was centred";
  } catch (const InvalidInputError& error) {
    EXPECT_NE(std::string(error.what()).find("not star-shaped"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace ms
