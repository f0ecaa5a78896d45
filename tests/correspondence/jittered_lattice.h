#pragma once
// Landmarks spread evenly over the unit sphere: a Fibonacci lattice with a deterministic jitter
// (the correspondence tests and the shooting benchmark).
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "core/mesh/triangle_mesh.h"

namespace ms::test {

inline std::vector<Vec3> jitteredFibonacciLattice(int n, std::mt19937_64& random) {
  constexpr double kPi = 3.14159265358979323846;
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  const double golden = kPi * (3.0 - std::sqrt(5.0));
  std::vector<Vec3> points;
  for (int k = 0; k < n; ++k) {
    const double z = 1.0 - 2.0 * (k + 0.5 + jitter(random)) / n;
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    const double angle = golden * k + jitter(random);
    points.push_back(Vec3(r * std::cos(angle), r * std::sin(angle), z).normalized());
  }
  return points;
}

}  // namespace ms::test
