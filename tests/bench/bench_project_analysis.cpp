// The analysis object and `run` after one moved landmark (docs/analysis-object.md "Measured"):
//   BM_UpdateAfterLandmarkMove   ProjectAnalysis of 8 sample specimens of 40,962 vertices (mesh
//                                level 6), remeshed at level 7: moving one landmark and getting the
//                                updated analysis (flows, remeshes, PCA, means, comparison fields);
//                                target <= 2 s on 2 cores
//   BM_UpdateAfterLandmarkMove50k  the same with the issue's 8 x 50,000 vertices (the level-7
//                                sample simplified as `prepare --target-vertices 50000` does)
//   BM_RunFirst                  runCorrespondencePipeline + shape analysis of the bundled sample
//                                (8 x 10,242 vertices, level 7) with an empty conformal-map cache
//   BM_RunAfterLandmarkMove      the same run after one landmark file changed, cache warm;
//                                target <= 0.3 x BM_RunFirst
//   BM_FourBrainRunFirst         `run` of four posed, smoothly deformed copies of brain.ply (the
//                                conformal benchmark's, simplified to 32,000 vertices as `prepare
//                                --target-vertices 32000` does; 7 landmarks at extreme vertices;
//                                level 7), empty cache (skipped without ../shared/data)
//   BM_FourBrainRunAfterLandmarkMove  the same after one landmark file changed, cache warm;
//                                target <= 0.3 x BM_FourBrainRunFirst. Both report report.json's
//                                stage wall times (load_and_check_s, conformal_maps_s, ...).
// Run with --benchmark_repetitions=3 --benchmark_report_aggregates_only=true for medians. The
// counter process_cpu_s is the CPU time of every thread of the process per iteration: on a shared
// machine it tells the work apart from the waiting (a quiet 2-core machine needs at least half of it).
#include <sys/resource.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include <benchmark/benchmark.h>

#include "core/io/mesh_io.h"
#include "core/pipeline/correspondence_pipeline.h"
#include "core/prepare/prepare_surface.h"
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

// The sample at `meshLevel`, every specimen's mesh simplified to `targetVertices` as `prepare
// --target-vertices` does (the landmark files hold positions, projected onto the new surfaces).
ms::Project simplifiedSampleProject(const std::string& name, int meshLevel, int targetVertices) {
  const ms::Project sample = sampleProject(name, meshLevel);
  ms::PreparationOptions prepare;
  prepare.targetVertices = targetVertices;
  for (const auto& specimen : sample.specimens) {
    ms::writePly(specimen.mesh, ms::prepareSurface(ms::readMesh(specimen.mesh), prepare).mesh);
  }
  return ms::loadProject(sample.file);
}

void timeUpdatesAfterLandmarkMove(benchmark::State& state, const ms::Project& project) {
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
  state.counters["specimen_vertices"] = static_cast<double>(analysis.results().specimens[3].input.vertexCount);
}

void BM_UpdateAfterLandmarkMove(benchmark::State& state) { timeUpdatesAfterLandmarkMove(state, sampleProject("object", 6)); }
BENCHMARK(BM_UpdateAfterLandmarkMove)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();

// The issue's size: 8 specimens of 50,000 vertices (the level-7 sample simplified).
void BM_UpdateAfterLandmarkMove50k(benchmark::State& state) {
  timeUpdatesAfterLandmarkMove(state, simplifiedSampleProject("object_50k", 7, 50000));
}
BENCHMARK(BM_UpdateAfterLandmarkMove50k)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();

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

// `run` of `project` with an empty cache every iteration; returns the last run.
ms::CorrespondenceRun timeFirstRuns(benchmark::State& state, const ms::Project& project, const std::string& name) {
  const fs::path out = scratch(name + "_out");
  CpuClock cpu;
  ms::CorrespondenceRun run;
  for (auto _ : state) {
    const fs::path cache = scratch(name + "_cache");  // empty every time
    cpu.start();
    run = ms::runCorrespondencePipeline(project, out / "R", runOptions(project, cache));
    cpu.stop();
  }
  cpu.report(state);
  return run;
}

// `run` of `project` after landmark 2 of specimen `moved` changed in its file (+1 mm along x, then
// back), the cache warmed by one run first; returns the last run.
ms::CorrespondenceRun timeRunsAfterLandmarkMove(benchmark::State& state, const ms::Project& project, int moved,
                                                const std::string& name) {
  const fs::path out = scratch(name + "_out");
  const fs::path cache = scratch(name + "_cache");
  ms::runCorrespondencePipeline(project, out / "R", runOptions(project, cache));  // fills the cache
  double delta = 1.0;  // mm along x, then projected back onto the surface
  CpuClock cpu;
  ms::CorrespondenceRun run;
  for (auto _ : state) {
    state.PauseTiming();
    moveLandmarkInFile(project.specimens[moved].landmarks, 2, delta);
    delta = -delta;
    state.ResumeTiming();
    cpu.start();
    run = ms::runCorrespondencePipeline(ms::loadProject(project.file), out / "R", runOptions(project, cache));
    cpu.stop();
  }
  cpu.report(state);
  return run;
}

void BM_RunFirst(benchmark::State& state) { timeFirstRuns(state, sampleProject("run_first", 5), "run_first"); }
BENCHMARK(BM_RunFirst)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();

void BM_RunAfterLandmarkMove(benchmark::State& state) {
  timeRunsAfterLandmarkMove(state, sampleProject("run_moved", 5), 3, "run_moved");
}
BENCHMARK(BM_RunAfterLandmarkMove)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();

// Four posed copies of brain.ply at 32k vertices: scaled, bulged and rotated differently, with 7
// landmarks at the same vertices (extremes along the axes and two diagonals). Empty path: no data.
fs::path fourBrainProject() {
  // ../shared/data beside the checkout (or beside the worktrees' folder).
  fs::path brainFile = MORPHOSPHERE_SOURCE_DIR "/../shared/data/conformal-benchmark/brain.ply";
  if (!fs::exists(brainFile)) brainFile = MORPHOSPHERE_SOURCE_DIR "/../../shared/data/conformal-benchmark/brain.ply";
  if (!fs::exists(brainFile)) return {};
  const fs::path dir = scratch("four_brains");
  fs::create_directories(dir / "meshes");
  fs::create_directories(dir / "landmarks");
  ms::PreparationOptions prepare;
  prepare.targetVertices = 32000;
  const ms::TriangleMesh brain = ms::prepareSurface(ms::readMesh(brainFile), prepare).mesh;
  ms::Vec3 centre = ms::Vec3::Zero();
  for (const ms::Vec3& v : brain.vertices) centre += v;
  centre /= static_cast<double>(brain.vertexCount());
  const std::vector<ms::Vec3> directions = {{1, 0, 0}, {-1, 0, 0}, {0, 0, 1}, {0, 1, 0}, {0, -1, 0}, {1, 0, -1}, {-1, 1, -1}};
  std::vector<int> landmarkVertices;
  for (const ms::Vec3& d : directions) {
    int best = 0;
    for (int v = 1; v < brain.vertexCount(); ++v)
      if (d.dot(brain.vertices[v]) > d.dot(brain.vertices[best])) best = v;
    landmarkVertices.push_back(best);
  }
  std::ostringstream specimens;
  for (int s = 0; s < 4; ++s) {
    ms::TriangleMesh posed = brain;
    const double angle = 0.15 * s, bump = 0.06 * (s - 1.5);
    for (ms::Vec3& v : posed.vertices) {
      ms::Vec3 p = v - centre;
      const double r = p.norm() + 1e-12;
      p *= 1.0 + bump * std::sin(3 * p.x() / r) * std::cos(2 * p.z() / r);
      p = ms::Vec3((1.0 + 0.05 * s) * p.x(), p.y(), (1.0 - 0.04 * s) * p.z());
      v = ms::Vec3(std::cos(angle) * p.x() - std::sin(angle) * p.y(), std::sin(angle) * p.x() + std::cos(angle) * p.y(),
                   p.z()) + ms::Vec3(10.0 * s, 0, 0);
    }
    const std::string id = "S" + std::to_string(s);
    ms::writePly(dir / "meshes" / (id + ".ply"), posed);
    std::ofstream csv(dir / "landmarks" / (id + ".csv"));
    csv.precision(17);
    csv << "name,x,y,z\n";
    for (size_t l = 0; l < landmarkVertices.size(); ++l) {
      const ms::Vec3& p = posed.vertices[landmarkVertices[l]];
      csv << 'L' << l << ',' << p.x() << ',' << p.y() << ',' << p.z() << '\n';
    }
    specimens << (s ? "," : "") << R"({"id": ")" << id << R"(", "mesh": "meshes/)" << id << R"(.ply", "group": ")"
              << (s < 2 ? 'A' : 'B') << R"(", "landmarks": "landmarks/)" << id << R"(.csv"})";
  }
  std::ofstream(dir / "project.json")
      << R"({"format": "morphosphere-project", "version": 1, "landmarks": [{"name": "L0"}, {"name": "L1"},)"
      << R"( {"name": "L2"}, {"name": "L3"}, {"name": "L4"}, {"name": "L5"}, {"name": "L6"}], "specimens": [)"
      << specimens.str() << R"(], "settings": {"sampling_level": 7}})";
  return dir / "project.json";
}

// report.json's stage wall times of the last run, as counters.
void reportStages(benchmark::State& state, const ms::CorrespondenceRun& run) {
  for (const auto& [stage, seconds] : run.report["totals"]["seconds"].items())
    state.counters[stage + "_s"] = seconds.get<double>();
}

void BM_FourBrainRunFirst(benchmark::State& state) {
  const fs::path projectFile = fourBrainProject();
  if (projectFile.empty()) return state.SkipWithError("missing ../shared/data/conformal-benchmark/brain.ply");
  reportStages(state, timeFirstRuns(state, ms::loadProject(projectFile), "four_brains_first"));
}
BENCHMARK(BM_FourBrainRunFirst)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();

void BM_FourBrainRunAfterLandmarkMove(benchmark::State& state) {
  const fs::path projectFile = fourBrainProject();
  if (projectFile.empty()) return state.SkipWithError("missing ../shared/data/conformal-benchmark/brain.ply");
  reportStages(state, timeRunsAfterLandmarkMove(state, ms::loadProject(projectFile), 1, "four_brains_moved"));
}
BENCHMARK(BM_FourBrainRunAfterLandmarkMove)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
