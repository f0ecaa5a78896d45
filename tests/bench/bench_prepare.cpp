// Preparation speed: brain.ply simplified to 20,000 vertices (target <= 2 s), a finch skull with
// handles prepared, and the deviation measurement. Run: build/bin/bench_prepare
#include <benchmark/benchmark.h>

#include <filesystem>

#include "core/io/mesh_io.h"
#include "core/prepare/prepare_surface.h"
#include "core/prepare/simplify_surface.h"
#include "core/prepare/surface_deviation.h"

namespace {

const std::filesystem::path kData = MORPHOSPHERE_SOURCE_DIR "/../shared/data";

void BM_SimplifyBrainTo20k(benchmark::State& state) {
  const std::filesystem::path file = kData / "conformal-benchmark" / "brain.ply";
  if (!std::filesystem::exists(file)) {
    state.SkipWithError("missing ../shared/data/conformal-benchmark/brain.ply");
    return;
  }
  const ms::TriangleMesh brain = ms::readMesh(file);
  ms::PreparationOptions options;
  options.targetVertices = 20000;
  double mean = 0.0;
  for (auto _ : state) {  // check + simplification + final check + deviation, as `prepare` runs it
    const ms::PreparationResult r = ms::prepareSurface(brain, options);
    mean = r.deviation.meanRelative();
    benchmark::DoNotOptimize(r.mesh.vertices.data());
  }
  state.counters["meanDeviationPercent"] = 100.0 * mean;
}
BENCHMARK(BM_SimplifyBrainTo20k)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_SimplifyOnlyBrainTo20k(benchmark::State& state) {  // the decimation alone
  const std::filesystem::path file = kData / "conformal-benchmark" / "brain.ply";
  if (!std::filesystem::exists(file)) {
    state.SkipWithError("missing ../shared/data/conformal-benchmark/brain.ply");
    return;
  }
  const ms::TriangleMesh brain = ms::readMesh(file);
  ms::SimplifyOptions options;
  options.targetVertices = 20000;
  for (auto _ : state) benchmark::DoNotOptimize(ms::simplifySurface(brain, options).mesh.vertices.data());
}
BENCHMARK(BM_SimplifyOnlyBrainTo20k)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_PrepareFinchSkullWithHandles(benchmark::State& state) {
  const std::filesystem::path file = kData / "finch-skulls" / "C.PallidusC.stl";  // 3 components, 2 handles
  if (!std::filesystem::exists(file)) {
    state.SkipWithError("missing ../shared/data/finch-skulls/C.PallidusC.stl");
    return;
  }
  const ms::TriangleMesh skull = ms::readMesh(file);
  for (auto _ : state) {
    const ms::PreparationResult r = ms::prepareSurface(skull);
    benchmark::DoNotOptimize(r.mesh.vertices.data());
  }
}
BENCHMARK(BM_PrepareFinchSkullWithHandles)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_DeviationBrainVsItself(benchmark::State& state) {
  const std::filesystem::path file = kData / "conformal-benchmark" / "brain.ply";
  if (!std::filesystem::exists(file)) {
    state.SkipWithError("missing ../shared/data/conformal-benchmark/brain.ply");
    return;
  }
  const ms::TriangleMesh brain = ms::readMesh(file);
  for (auto _ : state) benchmark::DoNotOptimize(ms::measureSurfaceDeviation(brain, brain).twoSided.mean);
}
BENCHMARK(BM_DeviationBrainVsItself)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
