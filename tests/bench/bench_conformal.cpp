// Speed and memory of the spherical conformal map (computeSphericalConformalMap) on the
// conformal-benchmark meshes (skipped when ../shared/data is absent) and on a 150k-vertex
// cortex-like surface: CGAL's closed genus-0 bunny00.off Loop-subdivided once and folded by
// gyri-like ripples along its normals. Reports the process's memory high-water mark.
//
//   bench_conformal [--write-cortex=FILE.ply] [benchmark flags]
// --write-cortex writes the generated mesh (for timing `morphosphere-cli map` on it) and exits.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "core/conformal/angle_polish.h"
#include "core/conformal/closed_surface_graph.h"
#include "core/conformal/sparse_spd_solver.h"
#include "core/conformal/spherical_conformal_map.h"
#include "core/conformal/surface_laplacian.h"
#include "core/io/mesh_io.h"

namespace {

// ../shared/data next to the source tree, or MORPHOSPHERE_SHARED_DATA (e.g. from a git worktree).
const std::filesystem::path kSharedData = std::getenv("MORPHOSPHERE_SHARED_DATA") != nullptr
                                              ? std::filesystem::path(std::getenv("MORPHOSPHERE_SHARED_DATA"))
                                              : std::filesystem::path(MORPHOSPHERE_SOURCE_DIR "/../shared/data");
const std::filesystem::path kBenchmarkData = kSharedData / "conformal-benchmark";
const std::filesystem::path kCortexData = kSharedData / "cortex-surfaces";
const char* kCgalArchive = "/usr/share/doc/libcgal-demo/data.tar.gz";

double maxResidentMegabytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;  // Linux reports kilobytes
}

// Loop subdivision (Loop 1987): edge points 3/8 (a + b) + 1/8 (c + d), vertex points
// (1 - n beta) v + beta sum(neighbours), beta = 1/n (5/8 - (3/8 + 1/4 cos(2 pi / n))^2).
ms::TriangleMesh loopSubdivide(const ms::TriangleMesh& mesh) {
  const int n = mesh.vertexCount();
  std::map<std::pair<int, int>, std::array<int, 3>> edges;  // -> {new vertex, opposite 1, opposite 2}
  std::vector<std::vector<int>> neighbours(n);
  for (const ms::Triangle& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3], c = t[(k + 2) % 3];
      auto [it, inserted] = edges.try_emplace({std::min(a, b), std::max(a, b)}, std::array<int, 3>{-1, c, -1});
      if (!inserted) it->second[2] = c;
      if (inserted) {
        neighbours[a].push_back(b);
        neighbours[b].push_back(a);
      }
    }
  ms::TriangleMesh out;
  out.vertices.resize(n);
  for (int v = 0; v < n; ++v) {
    const double valence = static_cast<double>(neighbours[v].size());
    const double inner = 3.0 / 8.0 + 0.25 * std::cos(2.0 * M_PI / valence);
    const double beta = (5.0 / 8.0 - inner * inner) / valence;
    ms::Vec3 sum = ms::Vec3::Zero();
    for (int w : neighbours[v]) sum += mesh.vertices[w];
    out.vertices[v] = (1.0 - valence * beta) * mesh.vertices[v] + beta * sum;
  }
  for (auto& [edge, info] : edges) {
    info[0] = static_cast<int>(out.vertices.size());
    out.vertices.push_back(0.375 * (mesh.vertices[edge.first] + mesh.vertices[edge.second]) +
                           0.125 * (mesh.vertices[info[1]] + mesh.vertices[info[2]]));
  }
  const auto mid = [&](int a, int b) { return edges.at({std::min(a, b), std::max(a, b)})[0]; };
  for (const ms::Triangle& t : mesh.triangles) {
    const int ab = mid(t[0], t[1]), bc = mid(t[1], t[2]), ca = mid(t[2], t[0]);
    out.triangles.push_back({t[0], ab, ca});
    out.triangles.push_back({ab, t[1], bc});
    out.triangles.push_back({ca, bc, t[2]});
    out.triangles.push_back({ab, bc, ca});
  }
  return out;
}

// The 150k cortex-like mesh; empty when the CGAL demo data is not installed.
const ms::TriangleMesh& cortexLikeMesh() {
  static const ms::TriangleMesh mesh = [] {
    ms::TriangleMesh result;
    const std::filesystem::path folder = std::filesystem::temp_directory_path() / "morphosphere-bench-cgal";
    const std::filesystem::path off = folder / "data/meshes/bunny00.off";
    if (!std::filesystem::exists(off)) {
      if (!std::filesystem::exists(kCgalArchive)) return result;
      std::filesystem::create_directories(folder);
      const std::string command = std::string("tar xzf ") + kCgalArchive + " -C " + folder.string() +
                                  " data/meshes/bunny00.off";
      if (std::system(command.c_str()) != 0) return result;
    }
    result = loopSubdivide(ms::readOff(off));
    // Gyri: ripples along the normals, about 1.5 % of the size, ~20 folds across the surface.
    const ms::BoundingBox box = ms::boundingBox(result);
    const double size = box.diagonal();
    const std::vector<ms::Vec3> normals = ms::vertexNormals(result);
    for (size_t v = 0; v < result.vertices.size(); ++v) {
      const ms::Vec3 p = (result.vertices[v] - box.min) * (20.0 / size);
      const double ripple = std::sin(p.x() + 0.7 * std::sin(p.y())) * std::sin(p.y() + 0.6 * std::cos(p.z())) *
                            std::cos(p.z() + 0.5 * std::sin(p.x()));
      result.vertices[v] += 0.015 * size * ripple * normals[v];
    }
    return result;
  }();
  return mesh;
}

void reportQuality(benchmark::State& state, const ms::SphericalMapResult& result, const ms::TriangleMesh& mesh) {
  state.counters["vertices"] = mesh.vertexCount();
  state.counters["angle_mean_deg"] = result.quality.angleDistortionMeanDeg;
  state.counters["folds"] = result.quality.foldedTriangles;
  state.counters["centre"] = result.quality.massCentreNorm;
  state.counters["max_rss_MB"] = maxResidentMegabytes();
}

void mapMesh(benchmark::State& state, const ms::TriangleMesh& mesh) {
  ms::SphericalMapResult result;
  for (auto _ : state) {
    result = ms::computeSphericalConformalMap(mesh);
    benchmark::DoNotOptimize(result.sphere.vertices.data());
  }
  reportQuality(state, result, mesh);
}

void benchmarkFile(benchmark::State& state, const char* name) {
  const std::filesystem::path file = kBenchmarkData / name;
  if (!std::filesystem::exists(file)) {
    state.SkipWithError(("missing " + file.string()).c_str());
    return;
  }
  const ms::TriangleMesh mesh = ms::readPly(file);
  mapMesh(state, mesh);
}

void BM_MapBrain(benchmark::State& state) { benchmarkFile(state, "brain.ply"); }
void BM_MapLion(benchmark::State& state) { benchmarkFile(state, "lion.ply"); }
void BM_MapDavid(benchmark::State& state) { benchmarkFile(state, "david.ply"); }
void BM_MapCortexLike150k(benchmark::State& state) {
  const ms::TriangleMesh& mesh = cortexLikeMesh();
  if (mesh.vertices.empty()) {
    state.SkipWithError("the CGAL demo data (libcgal-demo) is not installed");
    return;
  }
  mapMesh(state, mesh);
}

void BM_MapCortexWhite(benchmark::State& state) {
  const std::filesystem::path file = kCortexData / "S1_white_lh.ply";
  if (!std::filesystem::exists(file)) {
    state.SkipWithError(("missing " + file.string()).c_str());
    return;
  }
  mapMesh(state, ms::readPly(file));
}

// The sparse solver's stages on the north-pole system of the white-matter cortex (152,893
// vertices): the symbolic analysis (AMD ordering, supernodal structure, solve schedule), the
// numeric factorization, and one substitution of three right-hand sides (as in each refinement
// step) on state.range(0) threads.
struct CortexSystem {
  ms::TriangleMesh mesh;
  ms::ClosedSurfaceGraph graph;
  std::vector<double> values;
  Eigen::MatrixXd rhs;
};
const CortexSystem* cortexSystem() {
  static const std::unique_ptr<CortexSystem> system = []() -> std::unique_ptr<CortexSystem> {
    const std::filesystem::path file = kCortexData / "S1_white_lh.ply";
    if (!std::filesystem::exists(file)) return nullptr;
    auto s = std::make_unique<CortexSystem>();
    s->mesh = ms::readPly(file);
    s->graph = ms::buildClosedSurfaceGraph(s->mesh);
    if (!ms::cotangentLaplacianValues(s->mesh, s->graph, s->values)) return nullptr;
    const ms::Triangle& first = s->mesh.triangles.front();
    Eigen::MatrixXd fixedValues(3, 2);
    fixedValues << 0.0, 0.0, 1.0, 0.0, 0.5, 0.8;
    Eigen::MatrixXd dirichlet = Eigen::MatrixXd::Zero(s->mesh.vertexCount(), 2);
    ms::applyDirichlet(s->graph, {first[0], first[1], first[2]}, fixedValues, s->values, dirichlet);
    s->rhs = Eigen::MatrixXd::Random(s->mesh.vertexCount(), 3);
    return s;
  }();
  return system.get();
}
void BM_CortexSolverAnalysis(benchmark::State& state) {
  const CortexSystem* system = cortexSystem();
  if (system == nullptr) return state.SkipWithError("the cortex surfaces (../shared/data) are absent");
  for (auto _ : state) {
    ms::SurfaceSpdSolver solver(system->graph);
    benchmark::DoNotOptimize(&solver);
  }
}
void BM_CortexFactorization(benchmark::State& state) {
  const CortexSystem* system = cortexSystem();
  if (system == nullptr) return state.SkipWithError("the cortex surfaces (../shared/data) are absent");
  ms::SurfaceSpdSolver solver(system->graph);
  for (auto _ : state) benchmark::DoNotOptimize(solver.factorize(system->values));
}
void BM_CortexSubstitution(benchmark::State& state) {
  const CortexSystem* system = cortexSystem();
  if (system == nullptr) return state.SkipWithError("the cortex surfaces (../shared/data) are absent");
  ms::SurfaceSpdSolver solver(system->graph);
  if (!solver.factorize(system->values)) return state.SkipWithError("the cortex system is not positive definite");
  solver.setSolveThreads(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    Eigen::MatrixXd x = solver.solve(system->rhs);
    benchmark::DoNotOptimize(x.data());
  }
}

// One sweep of the corner-angle polish (angle_polish.h) on S1_pial_lh's map before it, on
// state.range(0) threads.
void BM_PialAnglePolish(benchmark::State& state) {
  const std::filesystem::path file = kCortexData / "S1_pial_lh.ply";
  if (!std::filesystem::exists(file)) return state.SkipWithError(("missing " + file.string()).c_str());
  static const auto prepared = [&file] {
    std::pair<ms::TriangleMesh, ms::SphericalMapResult> p{ms::readPly(file), {}};
    ms::SphericalConformalMapOptions options;
    options.anglePolishSweeps = 0;
    p.second = ms::computeSphericalConformalMap(p.first, options);
    return p;
  }();
  const ms::ConformalQualityReference reference = ms::conformalQualityReference(prepared.first);
  ms::AnglePolishOptions options;
  options.threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
    state.PauseTiming();
    std::vector<ms::Vec3> sphere = prepared.second.sphere.vertices;
    state.ResumeTiming();
    ms::polishCornerAngles(prepared.first.triangles, reference.cornerAngles, sphere, options);
    benchmark::DoNotOptimize(sphere.data());
  }
}

BENCHMARK(BM_PialAnglePolish)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK(BM_CortexSolverAnalysis)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK(BM_CortexFactorization)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK(BM_CortexSubstitution)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK(BM_MapCortexWhite)->Unit(benchmark::kMillisecond)->Iterations(3)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK(BM_MapDavid)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MapBrain)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MapLion)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MapCortexLike150k)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (std::strncmp(argv[i], "--write-cortex=", 15) == 0) {
      const ms::TriangleMesh& mesh = cortexLikeMesh();
      if (mesh.vertices.empty()) {
        std::fprintf(stderr, "the CGAL demo data (libcgal-demo) is not installed\n");
        return 1;
      }
      ms::writePly(argv[i] + 15, mesh);
      std::printf("wrote %s: %d vertices\n", argv[i] + 15, mesh.vertexCount());
      return 0;
    }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
