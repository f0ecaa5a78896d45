// Mesh IO speed: reading a large generated mesh (about 1M triangles) from memory in each format,
// and writing binary PLY. Run: build/bin/bench_io
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

#include "core/io/mesh_io.h"
#include "tests/bench/bench_meshes.h"

namespace {

const ms::TriangleMesh& largeMesh() {
  static const ms::TriangleMesh mesh = ms::bench::latLongSphere(500, 1000);  // ~1M triangles, ~0.5M vertices
  return mesh;
}

std::string binaryStl(const ms::TriangleMesh& mesh) {
  std::string bytes(80, ' ');
  auto put = [&](const void* p, std::size_t n) { bytes.append(static_cast<const char*>(p), n); };  // host is little-endian
  const std::uint32_t count = static_cast<std::uint32_t>(mesh.triangles.size());
  put(&count, 4);
  for (const ms::Triangle& t : mesh.triangles) {
    const float normal[3] = {0, 0, 0};
    put(normal, 12);
    for (int c : t) {
      const float p[3] = {static_cast<float>(mesh.vertices[c].x()), static_cast<float>(mesh.vertices[c].y()),
                          static_cast<float>(mesh.vertices[c].z())};
      put(p, 12);
    }
    const std::uint16_t attribute = 0;
    put(&attribute, 2);
  }
  return bytes;
}

std::string obj(const ms::TriangleMesh& mesh) {
  std::string text;
  char line[128];
  for (const ms::Vec3& v : mesh.vertices) {
    std::snprintf(line, sizeof line, "v %.9g %.9g %.9g\n", v.x(), v.y(), v.z());
    text += line;
  }
  for (const ms::Triangle& t : mesh.triangles) {
    std::snprintf(line, sizeof line, "f %d %d %d\n", t[0] + 1, t[1] + 1, t[2] + 1);
    text += line;
  }
  return text;
}

void runRead(benchmark::State& state, const std::string& bytes, ms::MeshFormat format) {
  for (auto _ : state) {
    ms::TriangleMesh mesh = ms::readMeshFromMemory(bytes, format, "bench");
    benchmark::DoNotOptimize(mesh.triangles.data());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(bytes.size()));
  state.counters["triangles/s"] = benchmark::Counter(static_cast<double>(largeMesh().triangles.size()) * state.iterations(),
                                                     benchmark::Counter::kIsRate);
}

void BM_ReadPlyBinaryDouble(benchmark::State& state) {
  static const std::string bytes = ms::plyBytes(largeMesh());
  runRead(state, bytes, ms::MeshFormat::Ply);
}
void BM_ReadPlyBinaryFloat(benchmark::State& state) {
  static const std::string bytes = ms::plyBytes(largeMesh(), {}, {ms::PlyEncoding::BinaryLittleEndian, ms::PlyPrecision::Float});
  runRead(state, bytes, ms::MeshFormat::Ply);
}
void BM_ReadPlyAscii(benchmark::State& state) {
  static const std::string bytes = ms::plyBytes(largeMesh(), {}, {ms::PlyEncoding::Ascii, ms::PlyPrecision::Double});
  runRead(state, bytes, ms::MeshFormat::Ply);
}
void BM_ReadStlBinary(benchmark::State& state) {
  static const std::string bytes = binaryStl(largeMesh());
  runRead(state, bytes, ms::MeshFormat::Stl);
}
void BM_ReadObj(benchmark::State& state) {
  static const std::string bytes = obj(largeMesh());
  runRead(state, bytes, ms::MeshFormat::Obj);
}
void BM_WritePlyBinaryBytes(benchmark::State& state) {
  std::size_t size = 0;
  for (auto _ : state) {
    const std::string bytes = ms::plyBytes(largeMesh());
    size = bytes.size();
    benchmark::DoNotOptimize(bytes.data());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(size));
}

BENCHMARK(BM_ReadPlyBinaryDouble)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReadPlyBinaryFloat)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReadPlyAscii)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReadStlBinary)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReadObj)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WritePlyBinaryBytes)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
