// The views of issue 12 on a level-7 remesh connectivity (163,842 vertices, 327,680 triangles):
// the camera-fixed grid's per-frame update (texture coordinates for a new camera rotation, and the
// same plus the in-place upload to the SceneView), and the spherical grid extraction.
// Run: build/bin/bench_views (the upload benchmark needs an X display: xvfb-run -a build/bin/bench_views).
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>

#include "core/mesh/icosphere.h"
#include "viz/views/spherical_grid.h"
#include "viz/views/surface_views.h"

namespace {

const ms::TriangleMesh& level7() {
  static const ms::TriangleMesh mesh = ms::makeIcosphere(7);
  return mesh;
}

Eigen::Matrix3d rotationFor(int frame) {
  return Eigen::AngleAxisd(0.01 * frame, ms::Vec3(0.3, 1.0, 0.2).normalized()).toRotationMatrix();
}

void BM_CameraFixedUpdate(benchmark::State& state) {
  const ms::viz::CameraFixedTextureCoordinates mapping(level7().triangles, level7().vertices);
  std::vector<ms::Vec2> uv;
  int frame = 0;
  for (auto _ : state) {
    mapping.update(rotationFor(frame++), uv);
    benchmark::DoNotOptimize(uv.data());
  }
  state.counters["vertices"] = level7().vertexCount();
}
BENCHMARK(BM_CameraFixedUpdate)->Unit(benchmark::kMillisecond);

// The camera-fixed grid's update as drawn: the frame A·F is a uniform of the fragment shader
// (SceneView::setSphericalTexture), so an update is the camera rotation read and one uniform set
// (pushed at the next render); the whole frame with its render is BM_CameraFixedFrame1280x800.
// The graticule as the camera-fixed grid on the level-7 surface, in a 1280 x 800 view.
struct CameraFixedScene {
  ms::viz::SceneView view;
  ms::viz::CameraFixedGridView grid{level7(), level7().vertices, Eigen::Matrix3d::Identity(), ms::viz::graticuleTexture()};
  CameraFixedScene() {
    view.setViewportSize(1280, 800);
    grid.apply(view);
  }
};

bool displayOrSkip(benchmark::State& state) {
  if (ms::viz::renderingUnavailableReason().empty()) return true;
  state.SkipWithError("no X display (run under xvfb-run)");
  return false;
}

void BM_CameraFixedGridViewUpdate(benchmark::State& state) {
  if (!displayOrSkip(state)) return;
  CameraFixedScene scene;
  ms::viz::SceneView& view = scene.view;
  ms::viz::CameraFixedGridView& grid = scene.grid;
  int frame = 0;
  for (auto _ : state) {
    state.PauseTiming();  // the camera turn itself (a bounds pass over the surface) is not the grid's
    view.setCameraFitting(rotationFor(frame++) * ms::Vec3(0, 0, 1), ms::Vec3(0, 1, 0));
    state.ResumeTiming();
    grid.update(view);
  }
}
BENCHMARK(BM_CameraFixedGridViewUpdate)->Unit(benchmark::kMicrosecond)->Iterations(300);

// A whole camera-fixed frame: camera turned, grid frame updated, rendered at 1280 x 800 and read back.
void BM_CameraFixedFrame1280x800(benchmark::State& state) {
  if (!displayOrSkip(state)) return;
  CameraFixedScene scene;
  ms::viz::SceneView& view = scene.view;
  ms::viz::CameraFixedGridView& grid = scene.grid;
  view.renderImage(1280, 800);
  int frame = 0;
  for (auto _ : state) {
    view.setCameraFitting(rotationFor(frame++) * ms::Vec3(0, 0, 1), ms::Vec3(0, 1, 0));
    grid.update(view);
    benchmark::DoNotOptimize(view.renderImage(1280, 800));
  }
  state.counters["frames_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_CameraFixedFrame1280x800)->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();

void BM_SphericalGridExtraction(benchmark::State& state) {
  ms::viz::SphericalGridOptions options;
  options.spacingDegrees = 10.0;
  options.frame = rotationFor(17);
  for (auto _ : state) {
    const auto lines = ms::viz::extractSphericalGrid(level7().triangles, level7().vertices, options);
    benchmark::DoNotOptimize(lines.points.data());
  }
}
BENCHMARK(BM_SphericalGridExtraction)->Unit(benchmark::kMillisecond);

void BM_GridFollowsMorph(benchmark::State& state) {
  ms::viz::SphericalGridOptions options;
  const auto lines = ms::viz::extractSphericalGrid(level7().triangles, level7().vertices, options);
  const std::vector<ms::Vec3> normals = ms::vertexNormals(level7());
  for (auto _ : state) {
    const auto points = ms::viz::evaluatePolylinePoints(lines, level7().triangles, level7().vertices, normals, 0.003);
    benchmark::DoNotOptimize(points.data());
  }
}
BENCHMARK(BM_GridFollowsMorph)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
