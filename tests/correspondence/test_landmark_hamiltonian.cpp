// The tangent-linear map of the landmark RK4 integration (the shooting's exact Jacobian) against
// central finite differences of the same discrete map, and the derivative of the log map.
#include <gtest/gtest.h>

#include <random>

#include "core/correspondence/landmark_hamiltonian.h"
#include "core/correspondence/sphere_geometry.h"

namespace ms {
namespace {

using landmark_hamiltonian::Points;
using landmark_hamiltonian::Variations;

Points randomUnit(std::mt19937_64& random, int n) {
  std::normal_distribution<double> gauss;
  Points out;
  for (int k = 0; k < n; ++k) out.push_back(Vec3(gauss(random), gauss(random), gauss(random)).normalized());
  return out;
}

// Tangent momenta of size up to `scale` at every point.
Points randomMomenta(std::mt19937_64& random, const Points& x, double scale) {
  std::normal_distribution<double> gauss;
  Points out;
  for (size_t k = 0; k < x.size(); ++k) out.push_back(scale * Vec3(gauss(random), gauss(random), gauss(random)));
  for (size_t k = 0; k < x.size(); ++k) out[k] -= x[k] * x[k].dot(out[k]);
  return out;
}

TEST(LandmarkHamiltonian, TangentLinearMapMatchesCentralDifferencesOfTheDiscreteMap) {
  std::mt19937_64 random(5);
  const int n = 9, directionCount = 4, steps = 24;
  const Points x0 = randomUnit(random, n);
  // Large momenta (moves of tens of degrees) on a kernel that couples most landmarks.
  const Points a0 = randomMomenta(random, x0, 0.4);
  const WendlandKernel kernel{1.3};
  std::normal_distribution<double> gauss;
  std::vector<Variations> directions(n, Variations(3, directionCount));
  for (auto& d : directions)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < directionCount; ++j) d(i, j) = gauss(random);  // not tangent: p is free in R^3
  const auto tangent = landmark_hamiltonian::integrateWithTangents(kernel, steps, x0, a0, directions);
  const Points reached = landmark_hamiltonian::integrate(kernel, steps, x0, a0).reached;
  for (int k = 0; k < n; ++k) EXPECT_EQ(tangent.reached[k], reached[k]) << "the forward arithmetic is shared";
  double largest = 0.0, worst = 0.0;
  for (int j = 0; j < directionCount; ++j) {
    const double h = 1e-6;
    Points plus = a0, minus = a0;
    for (int k = 0; k < n; ++k) plus[k] += h * directions[k].col(j), minus[k] -= h * directions[k].col(j);
    const Points rp = landmark_hamiltonian::integrate(kernel, steps, x0, plus).reached;
    const Points rm = landmark_hamiltonian::integrate(kernel, steps, x0, minus).reached;
    for (int k = 0; k < n; ++k) {
      const Vec3 difference = (rp[k] - rm[k]) / (2.0 * h);
      const Vec3 exact = tangent.dReached[k].col(j);
      largest = std::max(largest, exact.norm());
      worst = std::max(worst, (difference - exact).norm());
    }
  }
  EXPECT_GT(largest, 0.1) << "the directions must move the landmarks";
  // Central differences are accurate to O(h^2) + rounding / h ~ 1e-9 here.
  EXPECT_LE(worst, 1e-7 * largest);
}

TEST(LandmarkHamiltonian, LogMapVariationMatchesCentralDifferences) {
  std::mt19937_64 random(6);
  const Points c = randomUnit(random, 5);
  std::normal_distribution<double> gauss;
  for (size_t i = 0; i < c.size(); ++i) {
    Vec3 e1, e2;
    sphere::tangentBasis(c[i], e1, e2);
    for (double angle : {1e-7, 0.3, 2.5}) {
      const Vec3 y = sphere::expMap(c[i], angle * (std::cos(1.0 * i) * e1 + std::sin(1.0 * i) * e2));
      Variations dy(3, 3);
      for (int j = 0; j < 3; ++j) dy.col(j) = Vec3(gauss(random), gauss(random), gauss(random));
      const Variations exact = landmark_hamiltonian::logMapVariation(c[i], y, dy);
      for (int j = 0; j < 3; ++j) {
        // Small against the angle (truncation ~ (h / angle)^2), large against rounding (~1e-16 / h).
        const double h = std::min(1e-6, 1e-3 * angle);
        const Vec3 yp = y + h * dy.col(j), ym = y - h * dy.col(j);
        const Vec3 difference = (sphere::logMap(c[i], yp) - sphere::logMap(c[i], ym)) / (2.0 * h);
        EXPECT_LE((difference - Vec3(exact.col(j))).norm(), 1e-5 * (1.0 + difference.norm()))
            << "angle " << angle << " direction " << j;
      }
    }
  }
}

}  // namespace
}  // namespace ms
