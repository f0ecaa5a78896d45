// Speed of the LDDMM landmark shooting (core/correspondence/sphere_lddmm.h) on specimens far from
// the consensus: range(0) landmarks spread evenly over the sphere (a Fibonacci lattice with a
// deterministic jitter), the specimen a smooth twist of the consensus about the z axis (up to 30
// degrees between the poles, not a rotation, so Procrustes cannot remove it) plus an independent
// move of every landmark by up to a tenth of the landmark spacing. Default kernel width, default
// tolerances. Counters: the step count and shooting iterations the solution needed, its residual.
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "core/correspondence/sphere_lddmm.h"
#include "tests/correspondence/jittered_lattice.h"

namespace {

using ms::Vec3;

constexpr double kPi = 3.14159265358979323846;

// The specimen: a twist by `twist` * z about the z axis, then every landmark moved by up to
// `noise` rad in a random tangent direction.
std::vector<Vec3> farSpecimen(const std::vector<Vec3>& consensus, double twist, double noise, std::mt19937_64& random) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Vec3> out;
  for (const Vec3& c : consensus) {
    const Vec3 twisted = Eigen::AngleAxisd(twist * c.z(), Vec3::UnitZ()) * c;
    Vec3 e1 = Vec3::UnitX().cross(twisted);
    if (e1.norm() < 0.1) e1 = Vec3::UnitY().cross(twisted);
    e1.normalize();
    const Vec3 e2 = twisted.cross(e1);
    const double angle = 2.0 * kPi * unit(random), length = noise * unit(random);
    const Vec3 v = length * (std::cos(angle) * e1 + std::sin(angle) * e2);
    out.push_back((std::cos(length) * twisted + std::sin(length) * v.normalized()).normalized());
  }
  return out;
}

void BM_ShootingFarFromConsensus(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  std::mt19937_64 random(11);
  const std::vector<Vec3> consensus = ms::test::jitteredFibonacciLattice(n, random);
  const double spacing = std::sqrt(4.0 * kPi / n);
  const std::vector<Vec3> specimen = farSpecimen(consensus, 30.0 * kPi / 180.0, 0.1 * spacing, random);
  ms::SphereLddmmResult result;
  for (auto _ : state) {
    result = ms::shootSphereLandmarks(specimen, consensus);
    benchmark::DoNotOptimize(result.reached.data());
  }
  state.counters["steps"] = result.steps;
  state.counters["iterations"] = result.shootingIterations;
  state.counters["jacobians"] = result.jacobianEvaluations;
  state.counters["residual_rad"] = result.landmarkResidual;
  state.counters["kernel_width"] = result.kernelWidth;
}
BENCHMARK(BM_ShootingFarFromConsensus)->Arg(30)->Arg(100)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
