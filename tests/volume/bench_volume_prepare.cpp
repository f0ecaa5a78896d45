// A 256^3 volume to a prepared 50,000-vertex surface (target <= 20 s): an ellipsoid with a hole
// (genus 1, so the repair runs too), as a grey-level signed distance.
// Run: build/bin/bench_volume_prepare
#include <benchmark/benchmark.h>

#include <vtkImageData.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <cmath>

#include "core/prepare/prepare_surface.h"
#include "viz/volume/volume_surface.h"

namespace {

vtkSmartPointer<vtkImageData> holedEllipsoid(int n) {
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(n, n, n);
  image->SetSpacing(1, 1, 1);
  image->AllocateScalars(VTK_FLOAT, 1);
  float* values = static_cast<float*>(image->GetScalarPointer());
  const double c = 0.5 * (n - 1), a = 0.45 * n, b = 0.35 * n, h = 0.25 * n, hole = 0.06 * n;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double x = i - c, y = j - c, z = k - c;
        // Approximate signed distances (positive inside), combined by min = intersection.
        const double ellipsoid = (1.0 - std::sqrt(x * x / (a * a) + y * y / (b * b) + z * z / (h * h))) * h;
        const double outsideHole = std::sqrt(x * x + y * y) - hole;
        values[(static_cast<size_t>(k) * n + j) * n + i] = static_cast<float>(std::min(ellipsoid, outsideHole));
      }
  return image;
}

void BM_Volume256ToPrepared50k(benchmark::State& state) {
  const auto image = holedEllipsoid(256);
  ms::viz::SurfaceExtractionOptions extraction;
  extraction.threshold = 0.0;
  ms::PreparationOptions preparation;
  preparation.targetVertices = 50000;
  int extracted = 0, vertices = 0;
  for (auto _ : state) {
    const ms::viz::ExtractedSurface surface = ms::viz::extractSurface(image, extraction);
    const ms::PreparationResult r = ms::prepareSurface(surface.mesh, preparation);
    extracted = surface.mesh.vertexCount();
    vertices = r.verticesAfter;
    benchmark::DoNotOptimize(r.mesh.vertices.data());
  }
  state.counters["extractedVertices"] = extracted;
  state.counters["preparedVertices"] = vertices;
}
BENCHMARK(BM_Volume256ToPrepared50k)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
