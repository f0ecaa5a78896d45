// Shape analysis speed on generated data at icosphere level 7 (163,842 vertices per specimen):
//   BM_AnalyzeShapes/8     the whole analysis (target ≤ 2 s)
//   BM_ShapePca/200        PCA of 200 aligned specimens (target ≤ 10 s, ≤ 4 GB)
//   BM_AnalyzeShapes/200   the whole analysis of 200 specimens, for scale
//   BM_AnalyzeShapes/500   500 specimens (target <= 30 s, <= 8 GB)
//   BM_WriteOutputs/8      writing the CSV/PLY outputs of 8 specimens
// Peak resident memory of the process so far is reported as the counter peak_rss_MB: run one
// benchmark per process (--benchmark_filter) to read it per benchmark.
#include <sys/resource.h>

#include <cmath>
#include <filesystem>
#include <random>

#include <Eigen/Geometry>
#include <benchmark/benchmark.h>

#include "core/analysis/pca.h"
#include "core/analysis/shape_analysis.h"
#include "core/mesh/icosphere.h"

namespace {

constexpr int kLevel = 7;

double peakRssMegabytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in kB on Linux
}

// A smooth random deformation of the unit sphere; group 1 carries an extra bulge so that the
// groups differ.
std::vector<ms::Vec3> deformedSphere(const ms::TriangleMesh& sphere, int group, std::mt19937& rng) {
  std::normal_distribution<double> coefficient(0.0, 0.05);
  const double c[6] = {coefficient(rng), coefficient(rng), coefficient(rng),
                       coefficient(rng), coefficient(rng), coefficient(rng)};
  std::vector<ms::Vec3> positions(sphere.vertices.size());
  for (std::size_t k = 0; k < positions.size(); ++k) {
    const ms::Vec3& p = sphere.vertices[k];
    double r = 1.0 + c[0] * (p.x() * p.x() - p.y() * p.y()) + c[1] * p.x() * p.z() + c[2] * p.y() * p.z() +
               c[3] * std::sin(3.0 * p.x()) + c[4] * p.z() * p.z() * p.z() + c[5] * p.x() * p.y();
    if (group == 1) r += 0.15 * std::exp(-(p - ms::Vec3(0.0, 0.0, 1.0)).squaredNorm() / 0.2);
    positions[k] = r * ms::Vec3(1.2 * p.x(), p.y(), 0.8 * p.z());
  }
  return positions;
}

ms::ShapeAnalysisInput generatedSample(int n) {
  const ms::TriangleMesh sphere = ms::makeIcosphere(kLevel);
  std::mt19937 rng(1234);
  std::uniform_real_distribution<double> size(50.0, 120.0);
  std::normal_distribution<double> normal(0.0, 1.0);
  ms::ShapeAnalysisInput input;
  const std::vector<int> landmarkVertices = {0, 11, 1, 2, 3, 4, 5, 6, 7, 8};
  for (std::size_t l = 0; l < landmarkVertices.size(); ++l) input.landmarkNames.push_back("L" + std::to_string(l + 1));
  for (int i = 0; i < n; ++i) {
    const int group = i % 2;
    ms::TriangleMesh mesh;
    mesh.vertices = deformedSphere(sphere, group, rng);
    const Eigen::Matrix3d rotation =
        Eigen::Quaterniond(normal(rng), normal(rng), normal(rng), normal(rng)).normalized().toRotationMatrix();
    const ms::Vec3 translation(normal(rng) * 30.0, normal(rng) * 30.0, normal(rng) * 30.0);
    const double s = size(rng);
    for (ms::Vec3& p : mesh.vertices) p = rotation * (s * p) + translation;
    if (i == 0) mesh.triangles = sphere.triangles;  // shared connectivity, stored once
    std::vector<std::optional<ms::Vec3>> landmarks;
    for (int v : landmarkVertices) landmarks.emplace_back(mesh.vertices[v]);
    input.landmarks.push_back(std::move(landmarks));
    input.remeshes.push_back(std::move(mesh));
    input.ids.push_back("specimen_" + std::to_string(i));
    input.groups.push_back(group == 0 ? "A" : "B");
  }
  return input;
}

void BM_AnalyzeShapes(benchmark::State& state) {
  const ms::ShapeAnalysisInput input = generatedSample(static_cast<int>(state.range(0)));
  ms::ShapeAnalysisTimings timings;
  int iterations = 0;
  for (auto _ : state) {
    const ms::ShapeAnalysisResult result = ms::analyzeShapes(input);
    timings = result.timings;
    iterations = result.procrustes.iterations;
    benchmark::DoNotOptimize(result.pca.eigenvalues.data());
  }
  state.counters["procrustes_s"] = timings.procrustes;
  state.counters["procrustes_rounds"] = iterations;
  state.counters["pca_s"] = timings.pca;
  state.counters["comparison_s"] = timings.comparison;
  state.counters["peak_rss_MB"] = peakRssMegabytes();
}
BENCHMARK(BM_AnalyzeShapes)->Arg(8)->Arg(200)->Arg(500)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_ShapePca(benchmark::State& state) {
  const ms::TriangleMesh sphere = ms::makeIcosphere(kLevel);
  std::mt19937 rng(99);
  std::vector<std::vector<ms::Vec3>> shapes;
  for (int i = 0; i < state.range(0); ++i) shapes.push_back(deformedSphere(sphere, i % 2, rng));
  for (auto _ : state) {
    const ms::PcaResult pca = ms::shapePca(shapes);
    benchmark::DoNotOptimize(pca.eigenvalues.data());
  }
  state.counters["peak_rss_MB"] = peakRssMegabytes();
}
BENCHMARK(BM_ShapePca)->Arg(200)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_WriteOutputs(benchmark::State& state) {
  const ms::ShapeAnalysisInput input = generatedSample(static_cast<int>(state.range(0)));
  const ms::ShapeAnalysisResult result = ms::analyzeShapes(input);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "morphosphere_bench_analysis";
  for (auto _ : state) ms::writeShapeAnalysisOutputs(dir, input, result);
  std::filesystem::remove_all(dir);
  state.counters["peak_rss_MB"] = peakRssMegabytes();
}
BENCHMARK(BM_WriteOutputs)->Arg(8)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
