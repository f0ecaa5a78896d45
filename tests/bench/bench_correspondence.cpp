// Speed of the correspondence stages: spherical Procrustes, LDDMM shooting, the flow of a 50k-vertex
// sphere mesh, point location + resampling of 163,842 icosphere points on a 50k mesh, and the
// whole `run` pipeline on the synthetic sample (8 specimens; --benchmark_filter=Pipeline).
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <random>

#include <unistd.h>

#include "core/conformal/spherical_conformal_map.h"
#include "core/correspondence/sphere_lddmm.h"
#include "core/io/mesh_io.h"
#include "core/correspondence/sphere_resampling.h"
#include "core/correspondence/spherical_procrustes.h"
#include "core/mesh/icosphere.h"
#include "core/pipeline/correspondence_pipeline.h"
#include "core/pipeline/sphere_flow_within_reach.h"
#include "core/project/project.h"
#include "core/sample/sample_project.h"

namespace {

using ms::Vec3;

std::vector<Vec3> randomUnit(std::mt19937_64& random, int n) {
  std::normal_distribution<double> gauss;
  std::vector<Vec3> out;
  for (int k = 0; k < n; ++k) out.push_back(Vec3(gauss(random), gauss(random), gauss(random)).normalized());
  return out;
}

std::vector<Vec3> perturbed(std::mt19937_64& random, const std::vector<Vec3>& points, double sigma) {
  std::normal_distribution<double> gauss(0.0, sigma);
  std::vector<Vec3> out;
  for (const Vec3& p : points) out.push_back((p + Vec3(gauss(random), gauss(random), gauss(random))).normalized());
  return out;
}

// A sphere mesh of ~50k vertices (icosphere level 6, 40,962 vertices, and a random jitter-free
// rotation so nothing is axis aligned) with a wavy surface attached.
struct FiftyK {
  ms::TriangleMesh sphere = ms::makeIcosphere(6);
  ms::TriangleMesh surface;
  FiftyK() {
    const Eigen::Matrix3d r = Eigen::AngleAxisd(0.4, Vec3(1, 2, 3).normalized()).toRotationMatrix();
    for (Vec3& v : sphere.vertices) v = r * v;
    surface = sphere;
    for (Vec3& v : surface.vertices) v = Vec3(1.4 * v.x(), v.y(), 0.8 * v.z()) * (1.0 + 0.1 * std::sin(5 * v.x()));
  }
};

void BM_SphericalProcrustes(benchmark::State& state) {
  std::mt19937_64 random(1);
  const std::vector<Vec3> base = randomUnit(random, 20);
  ms::SphericalLandmarkSets sets;
  for (int i = 0; i < 100; ++i) {
    std::vector<std::optional<Vec3>> s;
    for (const Vec3& p : perturbed(random, base, 0.05)) s.push_back(p);
    sets.push_back(s);
  }
  for (auto _ : state) benchmark::DoNotOptimize(ms::alignSphericalLandmarks(sets));
}
BENCHMARK(BM_SphericalProcrustes)->Unit(benchmark::kMillisecond);

void BM_LddmmShooting(benchmark::State& state) {
  std::mt19937_64 random(2);
  const std::vector<Vec3> sources = randomUnit(random, static_cast<int>(state.range(0)));
  const std::vector<Vec3> targets = perturbed(random, sources, 0.1);
  for (auto _ : state) benchmark::DoNotOptimize(ms::shootSphereLandmarks(sources, targets));
}
BENCHMARK(BM_LddmmShooting)->Arg(7)->Arg(30)->Unit(benchmark::kMillisecond);

void BM_LddmmFlow40962(benchmark::State& state) {
  std::mt19937_64 random(3);
  const std::vector<Vec3> sources = randomUnit(random, 7);
  const ms::SphereLddmmResult lddmm = ms::shootSphereLandmarks(sources, perturbed(random, sources, 0.1));
  const FiftyK mesh;
  for (auto _ : state) {
    std::vector<Vec3> points = mesh.sphere.vertices;
    ms::flowOnSphere(lddmm.flow, points);
    benchmark::DoNotOptimize(points.data());
  }
  state.counters["steps"] = lddmm.steps;
}
BENCHMARK(BM_LddmmFlow40962)->Unit(benchmark::kMillisecond);

// The same flow as the pipeline runs it: each point summing only the landmarks it can reach.
void BM_LddmmFlowWithinReach40962(benchmark::State& state) {
  std::mt19937_64 random(3);
  const std::vector<Vec3> sources = randomUnit(random, 7);
  const ms::SphereLddmmResult lddmm = ms::shootSphereLandmarks(sources, perturbed(random, sources, 0.1));
  const FiftyK mesh;
  ms::pipeline::SphereFlowReach reach;
  for (auto _ : state) {
    std::vector<Vec3> points = mesh.sphere.vertices;
    reach = ms::pipeline::flowOnSphereWithinReach(lddmm.flow, points);
    benchmark::DoNotOptimize(points.data());
  }
  state.counters["steps"] = lddmm.steps;
  state.counters["landmarks_per_point"] = static_cast<double>(reach.landmarkVisits) / mesh.sphere.vertexCount();
}
BENCHMARK(BM_LddmmFlowWithinReach40962)->Unit(benchmark::kMillisecond);

void BM_Resample163842On40962(benchmark::State& state) {
  const FiftyK mesh;
  const ms::TriangleMesh sampling = ms::makeIcosphere(7);
  for (auto _ : state) benchmark::DoNotOptimize(ms::resampleOnSphere(mesh.surface, mesh.sphere.vertices, sampling));
}
BENCHMARK(BM_Resample163842On40962)->Unit(benchmark::kMillisecond);

// The same on real data: lion.ply (50,002 vertices) of ../shared/data/conformal-benchmark, mapped once.
void BM_Resample163842OnLion50002(benchmark::State& state) {
  const std::filesystem::path file = MORPHOSPHERE_SOURCE_DIR "/../shared/data/conformal-benchmark/lion.ply";
  if (!std::filesystem::exists(file)) {
    state.SkipWithError("../shared/data/conformal-benchmark/lion.ply is absent");
    return;
  }
  const ms::TriangleMesh surface = ms::readMesh(file);
  const ms::SphericalMapResult map = ms::computeSphericalConformalMap(surface);
  const ms::TriangleMesh sampling = ms::makeIcosphere(7);
  int fallbacks = 0;
  for (auto _ : state) {
    const ms::SphereResamplingResult r = ms::resampleOnSphere(surface, map.sphere.vertices, sampling);
    fallbacks = r.fallbackPoints;
    benchmark::DoNotOptimize(r.remesh.vertices.data());
  }
  state.counters["vertices"] = surface.vertexCount();
  state.counters["fallbacks"] = fallbacks;
}
BENCHMARK(BM_Resample163842OnLion50002)->Unit(benchmark::kMillisecond);

// The whole pipeline on the sample: 8 specimens, mesh level range(0) (5: 10,242 vertices; 6: 40,962),
// level-7 remeshes, 2 workers.
void BM_PipelineSample(benchmark::State& state) {
  const auto root = std::filesystem::temp_directory_path() / ("ms_bench_run_" + std::to_string(::getpid()));
  std::filesystem::remove_all(root);
  ms::SampleOptions options;
  options.meshLevel = static_cast<int>(state.range(0));
  const ms::Project project = ms::loadProject(ms::writeSampleProject(root / "project", options).projectFile);
  int run = 0;
  for (auto _ : state) {
    ms::CorrespondencePipelineOptions pipeline;
    pipeline.workers = 2;
    benchmark::DoNotOptimize(ms::runCorrespondencePipeline(project, root / ("out" + std::to_string(run++)), pipeline));
  }
  std::filesystem::remove_all(root);
}
BENCHMARK(BM_PipelineSample)->Arg(5)->Arg(6)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
