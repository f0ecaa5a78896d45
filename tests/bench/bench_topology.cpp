// checkTopology on subdivided icospheres: level 7 has 163,842 vertices and 327,680 faces.
//   ninja -C build bench_topology && build/bin/bench_topology --benchmark_repetitions=5
#include <benchmark/benchmark.h>

#include "core/topology/mesh_repair.h"
#include "core/topology/self_intersections.h"
#include "core/topology/topology_check.h"
#include "tests/topology/test_meshes.h"

namespace {

void BM_CheckTopology(benchmark::State& state) {
  const ms::TriangleMesh mesh = ms::testing::icosphere(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    const ms::TopologyReport report = ms::checkTopology(mesh);
    benchmark::DoNotOptimize(report.eulerCharacteristic);
  }
  state.counters["vertices"] = mesh.vertexCount();
  state.SetItemsProcessed(state.iterations() * mesh.triangleCount());
}
BENCHMARK(BM_CheckTopology)->Arg(5)->Arg(6)->Arg(7)->Unit(benchmark::kMillisecond);

void BM_SelfIntersections(benchmark::State& state) {
  const ms::TriangleMesh mesh = ms::testing::icosphere(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    const ms::SelfIntersectionResult result = ms::findSelfIntersections(mesh);
    benchmark::DoNotOptimize(result.intersectingFaces);
  }
  state.counters["vertices"] = mesh.vertexCount();
}
BENCHMARK(BM_SelfIntersections)->Arg(5)->Arg(7)->Unit(benchmark::kMillisecond);

void BM_RepairAll(benchmark::State& state) {
  const ms::TriangleMesh mesh = ms::testing::flippedAll(ms::testing::icosphere(static_cast<int>(state.range(0))));
  for (auto _ : state) {
    const ms::MeshRepairResult result = ms::repairMesh(mesh, ms::MeshRepairOptions::all());
    benchmark::DoNotOptimize(result.mesh.triangles.data());
  }
  state.counters["vertices"] = mesh.vertexCount();
}
BENCHMARK(BM_RepairAll)->Arg(7)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
