// Rendering speed of the viz engine (SceneView), measured under the X display of the run
// (xvfb-run with Mesa llvmpipe here). Run:
//   xvfb-run -a -s "-screen 0 1920x1080x24" build/bin/bench_render --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
// (a) one 4000 x 3000 PNG of a 163,842-vertex surface with a line layer through SceneView, beside
//     a bare VTK offscreen render of the same surface written by vtkPNGWriter; counters split the
//     time into first render, read-back and PNG compression;
// (b) a morph frame at 1280 x 800, same surface and lines: new positions written and uploaded
//     (CPU path), or a new t for the vertex shader (GPU path: both endpoints uploaded once); a
//     camera turn; the GPU frame without the lines; and the floor: bare VTK drawing the same
//     surface unlit, nothing else;
// (c) picking on a 2 M-triangle sphere-like mesh (no display needed), and the tree build apart;
//     adding that mesh to a SceneView, and its first frame (VTK's upload and render).
#include <benchmark/benchmark.h>
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkLightKit.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>

#include "core/mesh/icosphere.h"
#include "core/mesh/triangle_bvh.h"
#include "tests/bench/bench_meshes.h"
#include "viz/render/scene_view.h"
#include "viz/render/x_display.h"

namespace {

using Clock = std::chrono::steady_clock;
double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

const ms::TriangleMesh& remesh() {  // the size of a level-7 remesh: 163,842 vertices
  static const ms::TriangleMesh mesh = [] {
    ms::TriangleMesh m = ms::makeIcosphere(7);
    for (ms::Vec3& v : m.vertices) v *= 1.0 + 0.15 * std::sin(3 * v.x()) * std::cos(2 * v.y());  // not a plain sphere
    return m;
  }();
  return mesh;
}

// A 10-degree latitude/longitude grid just above the unit sphere (about 6,500 points).
ms::viz::LineSet gridLines() {
  ms::viz::LineSet lines;
  const double pi = std::acos(-1.0);
  auto point = [](double theta, double phi) -> ms::Vec3 {
    return 1.16 * ms::Vec3(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
  };
  for (int k = 1; k < 18; ++k) {
    lines.polylines.emplace_back();
    for (int s = 0; s <= 360; ++s) {
      lines.polylines.back().push_back(static_cast<int>(lines.points.size()));
      lines.points.push_back(point(pi * k / 18, 2 * pi * s / 360));
    }
  }
  for (int k = 0; k < 36; ++k) {
    lines.polylines.emplace_back();
    for (int s = 0; s <= 180; ++s) {
      lines.polylines.back().push_back(static_cast<int>(lines.points.size()));
      lines.points.push_back(point(pi * s / 180, 2 * pi * k / 36));
    }
  }
  return lines;
}

bool displayOrSkip(benchmark::State& state) {
  const std::string why = ms::viz::renderingUnavailableReason();
  if (why.empty()) return true;
  state.SkipWithError(why.c_str());
  return false;
}

const std::filesystem::path kOutput = std::filesystem::temp_directory_path() / "morphosphere_bench_render.png";

void BM_FigurePng4000x3000_SceneView(benchmark::State& state) {
  if (!displayOrSkip(state)) return;
  double render = 0, readBack = 0, encode = 0;
  for (auto _ : state) {
    ms::viz::SceneView view;  // a new view each time: the first render (context, upload) is counted
    view.setBackground({1, 1, 1});
    view.addSurface(remesh());
    view.addLines(gridLines());
    view.setStandardView(ms::viz::StandardView::Isometric);
    ms::viz::FigureOutput out;
    out.path = kOutput;
    out.width = 4000;
    out.height = 3000;
    view.exportFigure(out);
    const ms::viz::RenderTimings t = view.lastRenderTimings();
    render += t.renderSeconds;
    readBack += t.readBackSeconds;
    encode += t.encodeSeconds + t.writeSeconds;
  }
  state.counters["first_render_s"] = benchmark::Counter(render, benchmark::Counter::kAvgIterations);
  state.counters["read_back_s"] = benchmark::Counter(readBack, benchmark::Counter::kAvgIterations);
  state.counters["png_s"] = benchmark::Counter(encode, benchmark::Counter::kAvgIterations);
  state.counters["png_MB"] = static_cast<double>(std::filesystem::file_size(kOutput)) / 1e6;
}

// The same surface straight through VTK: points, triangles and normals, one actor, the light kit,
// an offscreen window of the given size.
struct BareVtkScene {
  vtkNew<vtkPoints> points;
  vtkNew<vtkDoubleArray> normalArray;
  vtkNew<vtkPolyData> poly;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderWindow> window;

  vtkNew<vtkActor> actor;

  BareVtkScene(const ms::TriangleMesh& mesh, void* display, int width, int height) {
    const std::vector<ms::Vec3> normals = ms::vertexNormals(mesh);
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(mesh.vertexCount());
    normalArray->SetNumberOfComponents(3);
    normalArray->SetNumberOfTuples(mesh.vertexCount());
    for (int v = 0; v < mesh.vertexCount(); ++v) {
      points->SetPoint(v, mesh.vertices[v].data());
      normalArray->SetTuple(v, normals[v].data());
    }
    vtkNew<vtkCellArray> cells;
    for (const ms::Triangle& t : mesh.triangles) {
      const vtkIdType ids[3] = {t[0], t[1], t[2]};
      cells->InsertNextCell(3, ids);
    }
    poly->SetPoints(points);
    poly->SetPolys(cells);
    poly->GetPointData()->SetNormals(normalArray);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(poly);
    actor->SetMapper(mapper);
    renderer->AddActor(actor);
    renderer->SetBackground(1, 1, 1);
    vtkNew<vtkLightKit> lights;
    lights->AddLightsToRenderer(renderer);
    renderer->GetActiveCamera()->SetPosition(1, -1, 1);
    renderer->GetActiveCamera()->SetViewUp(0, 0, 1);
    renderer->ResetCamera();
    window->SetDisplayId(display);
    window->SetOffScreenRendering(1);
    window->SetMultiSamples(0);
    window->SetSize(width, height);
    window->AddRenderer(renderer);
  }
  ~BareVtkScene() { window->Finalize(); }
};

// Bare VTK figure: the scene built and rendered, vtkWindowToImageFilter, vtkPNGWriter at its
// default compression.
void BM_FigurePng4000x3000_BareVtk(benchmark::State& state) {
  if (!displayOrSkip(state)) return;
  std::string why;
  const std::shared_ptr<void> display = ms::viz::detail::openXDisplay(&why);
  double render = 0, readBack = 0, encode = 0;
  for (auto _ : state) {
    const auto start = Clock::now();
    BareVtkScene scene(remesh(), display.get(), 4000, 3000);
    vtkRenderWindow* window = scene.window;
    window->Render();
    const auto rendered = Clock::now();
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(window);
    grab->ReadFrontBufferOff();
    grab->ShouldRerenderOff();
    grab->Update();
    const auto grabbed = Clock::now();
    vtkNew<vtkPNGWriter> writer;
    writer->SetInputConnection(grab->GetOutputPort());
    writer->SetFileName(kOutput.string().c_str());
    writer->Write();
    const auto written = Clock::now();
    render += seconds(start, rendered);
    readBack += seconds(rendered, grabbed);
    encode += seconds(grabbed, written);
  }
  state.counters["first_render_s"] = benchmark::Counter(render, benchmark::Counter::kAvgIterations);
  state.counters["read_back_s"] = benchmark::Counter(readBack, benchmark::Counter::kAvgIterations);
  state.counters["png_s"] = benchmark::Counter(encode, benchmark::Counter::kAvgIterations);
  state.counters["png_MB"] = static_cast<double>(std::filesystem::file_size(kOutput)) / 1e6;
}

// The morph benchmarks' scene: the remesh and the grid lines, and their end shapes.
struct MorphScene {
  const ms::TriangleMesh& from = remesh();
  const ms::viz::LineSet lines = gridLines();
  std::vector<ms::Vec3> to = stretched(from.vertices);
  std::vector<ms::Vec3> linesTo = stretched(lines.points);
  ms::viz::SceneView view;
  ms::viz::SceneView::SurfaceId id = view.addSurface(from);
  ms::viz::SceneView::LayerId grid = view.addLines(lines);

  static std::vector<ms::Vec3> stretched(std::vector<ms::Vec3> points) {
    for (ms::Vec3& p : points) p = p.cwiseProduct(ms::Vec3(1.3, 0.8, 1.0));
    return points;
  }
};

// One morph frame: positions interpolated between two shapes, written in place, rendered.
void BM_MorphFrame1280x800(benchmark::State& state) {
  if (!displayOrSkip(state)) return;
  MorphScene scene;
  const ms::TriangleMesh& from = scene.from;
  const std::vector<ms::Vec3>& to = scene.to;
  ms::viz::SceneView& view = scene.view;
  const auto id = scene.id;
  const std::vector<ms::Vec3>& linesFrom = scene.lines.points;
  const std::vector<ms::Vec3>& linesTo = scene.linesTo;
  const auto grid = scene.grid;
  view.setStandardView(ms::viz::StandardView::Isometric);
  view.renderImage(1280, 800);  // context and first upload outside the loop
  std::vector<ms::Vec3> positions(from.vertices.size());
  std::vector<ms::Vec3> linePoints(linesFrom.size());
  int frame = 0;
  double render = 0, readBack = 0;
  for (auto _ : state) {
    const double t = 0.5 - 0.5 * std::cos(0.2 * frame++);
    for (std::size_t i = 0; i < positions.size(); ++i) positions[i] = (1 - t) * from.vertices[i] + t * to[i];
    for (std::size_t i = 0; i < linePoints.size(); ++i) linePoints[i] = (1 - t) * linesFrom[i] + t * linesTo[i];
    view.setSurfacePositions(id, positions);
    view.setLinePoints(grid, linePoints);
    benchmark::DoNotOptimize(view.renderImage(1280, 800));
    render += view.lastRenderTimings().renderSeconds;
    readBack += view.lastRenderTimings().readBackSeconds;
  }
  state.counters["render_s"] = benchmark::Counter(render, benchmark::Counter::kAvgIterations);
  state.counters["read_back_s"] = benchmark::Counter(readBack, benchmark::Counter::kAvgIterations);
  state.counters["frames_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// The same morph frame drawn by the vertex shader (SceneView::setSurfaceMorph / setLineMorph):
// both endpoints of the surface (163,842 vertices) and of the grid lines uploaded once, a frame is
// a new t (two uniforms), the render and the read-back. With MeasureProcessCPUTime the CPU column
// counts every thread of the process (llvmpipe's rasterizer threads too). Without the grid: what
// the lines cost (drawn as ribbons of triangles, line_ribbons.h).
// Animating (SceneView::setAnimating, as while the morph plays or its slider is held): the surface
// drawn as its level 6 on its own vertices, the grid whole.
void gpuMorphFrames(benchmark::State& state, bool withGrid, bool animating = false) {
  if (!displayOrSkip(state)) return;
  MorphScene scene;
  ms::viz::SceneView& view = scene.view;
  const auto id = scene.id;
  const auto grid = scene.grid;
  view.setSurfaceMorph(id, scene.to);
  view.setLineMorph(grid, scene.linesTo);
  view.setLayerVisible(grid, withGrid);
  view.setStandardView(ms::viz::StandardView::Isometric);
  view.setAnimating(animating);
  view.renderImage(1280, 800);  // context, shaders and the one upload outside the loop
  int frame = 0;
  for (auto _ : state) {
    const double t = 0.5 - 0.5 * std::cos(0.2 * frame++);
    view.setSurfaceMorphT(id, t);
    view.setLineMorphT(grid, t);
    benchmark::DoNotOptimize(view.renderImage(1280, 800));
  }
  state.counters["frames_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["triangles"] = static_cast<double>(view.lastDrawnSurfaceTriangles());
}
void BM_MorphFrame1280x800_Gpu(benchmark::State& state) { gpuMorphFrames(state, true); }
void BM_MorphFrame1280x800_GpuAnimating(benchmark::State& state) { gpuMorphFrames(state, true, true); }
void BM_MorphFrame1280x800_GpuSurfaceOnly(benchmark::State& state) { gpuMorphFrames(state, false); }

// The animating frame with 12 labelled landmarks following the morph, set each frame as the
// results window's MorphView does. Arg 1: moved in place (their actors' matrices); arg 0: rebuilt
// every frame (spheres, mappers, label texts and their uploads), which is what every morph frame
// did before in-place moves, forced here by a radius that alternates in its 12th digit; arg 2:
// moved in place, without labels (what the labels cost).
void BM_MorphFrame1280x800_GpuAnimatingLandmarks(benchmark::State& state) {
  if (!displayOrSkip(state)) return;
  const bool inPlace = state.range(0) >= 1;
  MorphScene scene;
  ms::viz::SceneView& view = scene.view;
  view.setSurfaceMorph(scene.id, scene.to);
  view.setLineMorph(scene.grid, scene.linesTo);
  view.setStandardView(ms::viz::StandardView::Isometric);
  view.setAnimating(true);
  std::vector<ms::viz::Landmark> from, landmarks;
  for (int k = 0; k < 12; ++k) {
    const ms::Vec3 direction = ms::Vec3(std::cos(0.52 * k), std::sin(0.52 * k), 0.6 * std::sin(1.7 * k)).normalized();
    from.push_back({"landmark_" + std::to_string(k + 1), 1.1 * direction});
  }
  landmarks = from;
  ms::viz::LandmarkStyle style;
  style.showLabels = state.range(0) != 2;
  view.setLandmarks(landmarks, style);
  view.renderImage(1280, 800);
  int frame = 0;
  for (auto _ : state) {
    const double t = 0.5 - 0.5 * std::cos(0.2 * frame++);
    view.setSurfaceMorphT(scene.id, t);
    view.setLineMorphT(scene.grid, t);
    for (std::size_t k = 0; k < from.size(); ++k) {
      landmarks[k].position = (1 - t) * from[k].position + t * from[k].position.cwiseProduct(ms::Vec3(1.3, 0.8, 1.0));
    }
    if (!inPlace) style.radiusRelative = (frame % 2) ? 0.012 : 0.012 * (1 + 1e-12);
    view.setLandmarks(landmarks, style);
    benchmark::DoNotOptimize(view.renderImage(1280, 800));
  }
  state.counters["frames_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// A frame after a camera turn, nothing uploaded: what the rasterizer alone costs.
void BM_CameraFrame1280x800(benchmark::State& state) {
  if (!displayOrSkip(state)) return;
  ms::viz::SceneView view;
  view.addSurface(remesh());
  view.addLines(gridLines());
  view.setViewportSize(1280, 800);
  view.setStandardView(ms::viz::StandardView::Isometric);
  view.renderImage(1280, 800);
  for (auto _ : state) {
    view.wheel(0.01);
    benchmark::DoNotOptimize(view.renderImage(1280, 800));
  }
  state.counters["frames_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// The bare VTK equivalent of a morph frame: new points and normals into the arrays, Render, the
// pixels read back (without lines: a lower bound for what VTK itself costs).
void BM_MorphFrame1280x800_BareVtk(benchmark::State& state) {
  if (!displayOrSkip(state)) return;
  std::string why;
  const std::shared_ptr<void> display = ms::viz::detail::openXDisplay(&why);
  ms::TriangleMesh mesh = remesh();
  const std::vector<ms::Vec3> from = mesh.vertices;
  BareVtkScene scene(mesh, display.get(), 1280, 800);
  scene.window->Render();
  vtkNew<vtkUnsignedCharArray> pixels;
  int frame = 0;
  for (auto _ : state) {
    const double t = 0.5 - 0.5 * std::cos(0.2 * frame++);
    for (std::size_t i = 0; i < from.size(); ++i) mesh.vertices[i] = from[i].cwiseProduct(ms::Vec3(1 + 0.3 * t, 1 - 0.2 * t, 1));
    const std::vector<ms::Vec3> normals = ms::vertexNormals(mesh);
    for (int v = 0; v < mesh.vertexCount(); ++v) {
      scene.points->SetPoint(v, mesh.vertices[v].data());
      scene.normalArray->SetTuple(v, normals[v].data());
    }
    scene.points->Modified();
    scene.normalArray->Modified();
    scene.window->Render();
    scene.window->GetPixelData(0, 0, 1279, 799, 0, pixels);
  }
  state.counters["frames_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// The floor of any frame of this surface here: bare VTK, unlit (no lighting code at all), back
// faces culled, no lines, nothing uploaded; the camera turns a degree per frame, pixels read back.
void BM_CameraFrame1280x800_BareVtkUnlit(benchmark::State& state) {
  if (!displayOrSkip(state)) return;
  std::string why;
  const std::shared_ptr<void> display = ms::viz::detail::openXDisplay(&why);
  BareVtkScene scene(remesh(), display.get(), 1280, 800);
  scene.actor->GetProperty()->LightingOff();
  scene.actor->GetProperty()->BackfaceCullingOn();
  scene.window->Render();
  vtkNew<vtkUnsignedCharArray> pixels;
  for (auto _ : state) {
    scene.renderer->GetActiveCamera()->Azimuth(1.0);
    scene.window->Render();
    scene.window->GetPixelData(0, 0, 1279, 799, 0, pixels);
  }
  state.counters["frames_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

const ms::TriangleMesh& twoMillionTriangles() {
  static const ms::TriangleMesh mesh = [] {
    ms::TriangleMesh m = ms::bench::latLongSphere(708, 1414);  // 2,000,000 triangles
    for (ms::Vec3& v : m.vertices) v *= 1.0 + 0.1 * std::sin(5 * v.x()) * std::sin(4 * v.z());
    return m;
  }();
  return mesh;
}

// What the window's thread does to show a new large surface: SceneView::addSurface (the VTK
// arrays wrapping the mesh, normals, the closed-orientation check) and then the first frame (VTK's
// upload of 2,000,000 triangles and their first render at 1280 x 800).
void BM_AddSurface2M(benchmark::State& state) {
  const ms::TriangleMesh& mesh = twoMillionTriangles();
  for (auto _ : state) {
    ms::viz::SceneView view;
    benchmark::DoNotOptimize(view.addSurface(mesh));
  }
  state.counters["triangles"] = mesh.triangleCount();
}

void BM_FirstFrame2M(benchmark::State& state) {
  if (!displayOrSkip(state)) return;
  const ms::TriangleMesh& mesh = twoMillionTriangles();
  for (auto _ : state) {
    state.PauseTiming();
    ms::viz::SceneView view;
    view.renderImage(1280, 800);  // the context and its shaders, as in an open window
    view.addSurface(mesh);
    state.ResumeTiming();
    benchmark::DoNotOptimize(view.renderImage(1280, 800));
  }
}

// The window thread's share of opening a large mesh (viz::PreparedSurface made by the read job,
// before the timing): the prepared surface moved into the view, then its first frame (VTK's upload
// and draw). counter draw_ms: a second frame of the same camera, the draw alone.
void BM_FirstFramePrepared2M(benchmark::State& state) {
  if (!displayOrSkip(state)) return;
  double draw = 0.0, add = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    ms::viz::SceneView view;
    view.renderImage(1280, 800);  // the context and its shaders, as in an open window
    if (state.range(0) == 1) {
      view.addSurface(twoMillionTriangles());
      view.renderImage(1280, 800);
      view.clear();
      view.renderImage(1280, 800);
    }
    ms::viz::PreparedSurface prepared(twoMillionTriangles());
    state.ResumeTiming();
    const auto a = Clock::now();
    view.addSurface(std::move(prepared));
    add += seconds(a, Clock::now());
    benchmark::DoNotOptimize(view.renderImage(1280, 800));
    state.PauseTiming();
    const auto start = Clock::now();
    benchmark::DoNotOptimize(view.renderImage(1280, 800));
    draw += seconds(start, Clock::now());
    state.ResumeTiming();
  }
  state.counters["draw_ms"] = 1e3 * draw / static_cast<double>(state.iterations());
  state.counters["add_ms"] = 1e3 * add / static_cast<double>(state.iterations());
}

// A frame of a camera drag over a 2,000,000-triangle surface (the window's size, read back): drawn
// whole (range 0), or as the stand-in the view draws while the camera moves (range 1; built before
// the loop, on the drag's first frame). counter triangles: what was drawn.
void BM_DragFrame2M(benchmark::State& state) {
  if (!displayOrSkip(state)) return;
  const bool standIn = state.range(0) == 1;
  ms::viz::SceneView view;
  view.addSurface(twoMillionTriangles());
  view.setViewportSize(1280, 800);
  view.setStandardView(ms::viz::StandardView::Isometric);
  view.renderImage(1280, 800);
  if (standIn) view.setInteracting(true);
  view.renderImage(1280, 800);
  for (auto _ : state) {
    view.wheel(0.01);  // a new camera each frame
    benchmark::DoNotOptimize(view.renderImage(1280, 800));
  }
  state.counters["triangles"] = static_cast<double>(view.lastDrawnSurfaceTriangles());
  state.counters["frames_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// The drag's first frame: the stand-in built (vertex clustering) and uploaded, then drawn.
void BM_DragFirstFrame2M(benchmark::State& state) {
  if (!displayOrSkip(state)) return;
  for (auto _ : state) {
    state.PauseTiming();
    ms::viz::SceneView view;
    view.addSurface(twoMillionTriangles());
    view.setViewportSize(1280, 800);
    view.renderImage(1280, 800);
    state.ResumeTiming();
    view.mousePress(ms::viz::MouseButton::Left, 0, 400, {});
    view.mouseMove(4, 400);
    benchmark::DoNotOptimize(view.renderImage(1280, 800));
  }
}

// range: threads (2: what a prepared surface uses, viz::PreparedSurface).
void BM_PickTreeBuild2M(benchmark::State& state) {
  const ms::TriangleMesh& mesh = twoMillionTriangles();
  for (auto _ : state) benchmark::DoNotOptimize(ms::TriangleBvh(mesh, static_cast<int>(state.range(0))));
  state.counters["triangles"] = mesh.triangleCount();
}

// pick() at pixels spread over the view; the first call (the tree build) happens before the loop.
void BM_Pick2M(benchmark::State& state) {
  ms::viz::SceneView view;
  view.addSurface(twoMillionTriangles());
  view.setViewportSize(1280, 800);
  view.setStandardView(ms::viz::StandardView::Isometric);
  benchmark::DoNotOptimize(view.pick(640, 400));
  int i = 0;
  int hits = 0;
  for (auto _ : state) {
    const double x = 440 + (i * 37) % 400;
    const double y = 200 + (i * 53) % 400;
    ++i;
    hits += view.pick(x, y).has_value();
  }
  state.counters["hit_fraction"] = static_cast<double>(hits) / std::max<std::int64_t>(1, state.iterations());
  state.counters["triangles"] = twoMillionTriangles().triangleCount();
}

}  // namespace

BENCHMARK(BM_FigurePng4000x3000_SceneView)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_FigurePng4000x3000_BareVtk)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_MorphFrame1280x800)->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();
BENCHMARK(BM_MorphFrame1280x800_Gpu)->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();
BENCHMARK(BM_MorphFrame1280x800_GpuAnimating)->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();
BENCHMARK(BM_MorphFrame1280x800_GpuAnimatingLandmarks)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();
BENCHMARK(BM_MorphFrame1280x800_GpuSurfaceOnly)->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();
BENCHMARK(BM_CameraFrame1280x800)->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();
BENCHMARK(BM_MorphFrame1280x800_BareVtk)->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();
BENCHMARK(BM_CameraFrame1280x800_BareVtkUnlit)->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();
BENCHMARK(BM_AddSurface2M)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_FirstFrame2M)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();
BENCHMARK(BM_FirstFramePrepared2M)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();
BENCHMARK(BM_DragFrame2M)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_DragFirstFrame2M)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();
BENCHMARK(BM_PickTreeBuild2M)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_Pick2M)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
