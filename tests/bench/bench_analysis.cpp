// Shape analysis speed on generated data at icosphere level 7 (163,842 vertices per specimen):
//   BM_AnalyzeShapes/8     the whole analysis (target ≤ 2 s)
//   BM_ShapePca/200        PCA of 200 aligned specimens (target ≤ 10 s, ≤ 4 GB)
//   BM_AnalyzeShapes/200   the whole analysis of 200 specimens, for scale
//   BM_AnalyzeShapes/500   500 specimens (target <= 30 s, <= 8 GB), held in memory
//   BM_AnalyzeShapesFromFiles/500  the same streamed from remesh files, one specimen at a time
//   BM_WriteOutputs/8      writing the CSV/PLY outputs of 8 specimens
// Peak resident memory of the process so far is reported as the counter peak_rss_MB: run one
// benchmark per process (--benchmark_filter) to read it per benchmark.
#include <sys/resource.h>

#include <cmath>
#include <filesystem>
#include <iterator>
#include <random>

#include <Eigen/Geometry>
#include <benchmark/benchmark.h>

#include "core/analysis/pca.h"
#include "core/analysis/shape_analysis.h"
#include "core/io/mesh_io.h"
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

// Specimen after specimen of the sample (sizes, poses, groups alternating), one at a time, so a
// benchmark can write each to a file without holding the sample.
class SampleGenerator {
public:
  static constexpr int kLandmarkVertices[] = {0, 11, 1, 2, 3, 4, 5, 6, 7, 8};

  SampleGenerator() : sphere_(ms::makeIcosphere(kLevel)), rng_(1234) {}

  const ms::TriangleMesh& sphere() const { return sphere_; }

  // The next specimen's remesh positions; its landmarks are the positions of kLandmarkVertices.
  std::vector<ms::Vec3> next(int group) {
    std::vector<ms::Vec3> positions = deformedSphere(sphere_, group, rng_);
    const Eigen::Matrix3d rotation =
        Eigen::Quaterniond(normal_(rng_), normal_(rng_), normal_(rng_), normal_(rng_)).normalized().toRotationMatrix();
    const ms::Vec3 translation(normal_(rng_) * 30.0, normal_(rng_) * 30.0, normal_(rng_) * 30.0);
    const double s = size_(rng_);
    for (ms::Vec3& p : positions) p = rotation * (s * p) + translation;
    return positions;
  }

private:
  ms::TriangleMesh sphere_;
  std::mt19937 rng_;
  std::uniform_real_distribution<double> size_{50.0, 120.0};
  std::normal_distribution<double> normal_{0.0, 1.0};  // one object: it keeps the second of each pair
};

// Specimen i's id, group and landmarks (not its remesh) appended to the input.
void describeSpecimen(ms::ShapeAnalysisInput& input, int i, const std::vector<ms::Vec3>& positions) {
  std::vector<std::optional<ms::Vec3>> landmarks;
  for (int v : SampleGenerator::kLandmarkVertices) landmarks.emplace_back(positions[v]);
  input.landmarks.push_back(std::move(landmarks));
  input.ids.push_back("specimen_" + std::to_string(i));
  input.groups.push_back(i % 2 == 0 ? "A" : "B");
}

ms::ShapeAnalysisInput withLandmarkNames() {
  ms::ShapeAnalysisInput input;
  for (std::size_t l = 0; l < std::size(SampleGenerator::kLandmarkVertices); ++l)
    input.landmarkNames.push_back("L" + std::to_string(l + 1));
  return input;
}

ms::ShapeAnalysisInput generatedSample(int n) {
  SampleGenerator generator;
  ms::ShapeAnalysisInput input = withLandmarkNames();
  for (int i = 0; i < n; ++i) {
    ms::TriangleMesh mesh;
    mesh.vertices = generator.next(i % 2);
    if (i == 0) mesh.triangles = generator.sphere().triangles;  // shared connectivity, stored once
    describeSpecimen(input, i, mesh.vertices);
    input.remeshes.push_back(std::move(mesh));
  }
  return input;
}

// The same sample written as remesh/<id>.ply files (double precision, as `run` writes them), one
// specimen in memory at a time, and the input that streams them back.
ms::ShapeAnalysisInput writtenSample(int n, const std::filesystem::path& dir) {
  SampleGenerator generator;
  ms::ShapeAnalysisInput input = withLandmarkNames();
  std::vector<std::filesystem::path> files;
  std::filesystem::create_directories(dir);
  for (int i = 0; i < n; ++i) {
    ms::TriangleMesh mesh{generator.next(i % 2), generator.sphere().triangles};
    describeSpecimen(input, i, mesh.vertices);
    files.push_back(dir / (input.ids.back() + ".ply"));
    ms::writePly(files.back(), mesh);
  }
  input.streamed = ms::streamRemeshFiles(std::move(files));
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

// The analysis of a study read from its remesh files, one specimen at a time: the process holds
// the aligned copy only (peak_rss_MB; run it alone). Writing the files is not timed.
void BM_AnalyzeShapesFromFiles(benchmark::State& state) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "morphosphere_bench_remeshes";
  std::filesystem::remove_all(dir);
  const ms::ShapeAnalysisInput input = writtenSample(static_cast<int>(state.range(0)), dir);
  ms::ShapeAnalysisTimings timings;
  for (auto _ : state) {
    const ms::ShapeAnalysisResult result = ms::analyzeShapes(input);
    timings = result.timings;
    benchmark::DoNotOptimize(result.pca.eigenvalues.data());
  }
  std::filesystem::remove_all(dir);
  state.counters["read_and_scale_s"] = timings.scaling;
  state.counters["procrustes_s"] = timings.procrustes;
  state.counters["pca_s"] = timings.pca;
  state.counters["comparison_s"] = timings.comparison;
  state.counters["peak_rss_MB"] = peakRssMegabytes();
}
BENCHMARK(BM_AnalyzeShapesFromFiles)->Arg(8)->Arg(500)->Unit(benchmark::kMillisecond)->Iterations(1);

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
