// The analysis object and `run` after one moved landmark (docs/analysis-object.md "Measured"):
//   BM_UpdateAfterLandmarkMove   ProjectAnalysis of 8 sample specimens of 40,962 vertices (mesh
//                                level 6), remeshed at level 7: moving one landmark and getting the
//                                updated analysis (flows, remeshes, PCA, means, comparison fields);
//                                target <= 2 s on 2 cores
//   BM_RunFirst                  runCorrespondencePipeline + shape analysis of the bundled sample
//                                (8 x 10,242 vertices, level 7) with an empty conformal-map cache
//   BM_RunAfterLandmarkMove      the same run after one landmark file changed, cache warm;
//                                target <= 0.3 x BM_RunFirst
// Run with --benchmark_repetitions=3 --benchmark_report_aggregates_only=true for medians. The
// counter process_cpu_s is the CPU time of every thread of the process per iteration: on a shared
// machine it tells the work apart from the waiting (a quiet 2-core machine needs at least half of it).
#include <sys/resource.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include <benchmark/benchmark.h>

#include "core/pipeline/correspondence_pipeline.h"
#include "core/pipeline/project_analysis.h"
#include "core/pipeline/shape_analysis_stage.h"
#include "core/project/project.h"
#include "core/sample/sample_project.h"

namespace {
namespace fs = std::filesystem;

double processCpuSeconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

// Adds the process CPU time of the timed part of each iteration.
class CpuClock {
public:
  void start() { began_ = processCpuSeconds(); }
  void stop() { total_ += processCpuSeconds() - began_; }
  void report(benchmark::State& state) const {
    state.counters["process_cpu_s"] = total_ / static_cast<double>(state.iterations());
  }

private:
  double began_ = 0.0, total_ = 0.0;
};

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("ms_bench_analysis_" + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

ms::Project sampleProject(const std::string& name, int meshLevel) {
  ms::SampleOptions options;
  options.meshLevel = meshLevel;
  return ms::loadProject(ms::writeSampleProject(scratch(name), options).projectFile);
}

void BM_UpdateAfterLandmarkMove(benchmark::State& state) {
  const ms::Project project = sampleProject("object", 6);
  ms::ProjectAnalysisOptions options;
  options.workers = 2;
  ms::ProjectAnalysis analysis(project, options);
  analysis.update();
  const std::string id = project.specimens[3].id;
  const ms::SurfacePoint original = *analysis.results().specimens[3].input.landmarkPoints[2];
  ms::SurfacePoint moved = original;
  moved.barycentric = 0.5 * moved.barycentric + 0.5 * Eigen::Vector3d(0.2, 0.3, 0.5);
  bool toggle = false;
  CpuClock cpu;
  for (auto _ : state) {
    cpu.start();
    analysis.moveLandmark(id, 2, (toggle = !toggle) ? moved : original);
    analysis.update();
    benchmark::DoNotOptimize(analysis.results().analysis->pca.eigenvalues.data());
    cpu.stop();
  }
  cpu.report(state);
  state.counters["conformal_maps"] = analysis.lastUpdateCounts().conformalMaps;
  state.counters["flows"] = analysis.lastUpdateCounts().flows;
  // Where the last update's time went (seconds): flows + remeshes, and the shape analysis.
  for (const auto& [stage, seconds] : analysis.results().stageSeconds)
    if (stage == "correspondence" || stage == "analysis") state.counters[stage + "_s"] = seconds;
}
BENCHMARK(BM_UpdateAfterLandmarkMove)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();

// Moves landmark `row` of a landmark CSV (name,x,y,z) by `delta` along x.
void moveLandmarkInFile(const fs::path& csv, int row, double delta) {
  std::ifstream in(csv);
  std::stringstream out;
  std::string line;
  for (int k = -1; std::getline(in, line); ++k) {
    if (k == row) {
      std::stringstream fields(line);
      std::string name, x, y, z;
      std::getline(fields, name, ',');
      std::getline(fields, x, ',');
      std::getline(fields, y, ',');
      std::getline(fields, z, ',');
      out.precision(17);
      out << name << ',' << std::stod(x) + delta << ',' << y << ',' << z << '\n';
    } else {
      out << line << '\n';
    }
  }
  in.close();
  std::ofstream(csv) << out.str();
}

ms::CorrespondencePipelineOptions runOptions(const ms::Project& project, const fs::path& cacheFolder) {
  ms::CorrespondencePipelineOptions options;
  options.analysis = ms::shapeAnalysisStage(project.settings);
  options.overwrite = true;
  options.cache = std::make_shared<ms::ConformalMapCache>(ms::ConformalMapCacheOptions{cacheFolder, 1ULL << 32});
  return options;
}

void BM_RunFirst(benchmark::State& state) {
  const ms::Project project = sampleProject("run_first", 5);
  const fs::path out = scratch("run_first_out");
  CpuClock cpu;
  for (auto _ : state) {
    const fs::path cache = scratch("run_first_cache");  // empty every time
    cpu.start();
    ms::runCorrespondencePipeline(project, out / "R", runOptions(project, cache));
    cpu.stop();
  }
  cpu.report(state);
}
BENCHMARK(BM_RunFirst)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();

void BM_RunAfterLandmarkMove(benchmark::State& state) {
  const ms::Project project = sampleProject("run_moved", 5);
  const fs::path out = scratch("run_moved_out");
  const fs::path cache = scratch("run_moved_cache");
  ms::runCorrespondencePipeline(project, out / "R", runOptions(project, cache));  // fills the cache
  double delta = 1.0;  // mm along x, then projected back onto the surface
  CpuClock cpu;
  for (auto _ : state) {
    state.PauseTiming();
    moveLandmarkInFile(project.specimens[3].landmarks, 2, delta);
    delta = -delta;
    state.ResumeTiming();
    cpu.start();
    ms::runCorrespondencePipeline(ms::loadProject(project.file), out / "R", runOptions(project, cache));
    cpu.stop();
  }
  cpu.report(state);
}
BENCHMARK(BM_RunAfterLandmarkMove)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
