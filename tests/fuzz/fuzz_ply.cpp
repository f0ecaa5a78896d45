// libFuzzer target: PLY via readMeshFromMemory, plus the vertex-scalar reader on the same bytes.
#include "tests/fuzz/fuzz_mesh_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ms::fuzz::readAs(data, size, ms::MeshFormat::Ply);
  try {
    const auto scalars = ms::readPlyVertexScalarsFromMemory(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz-input");
    for (const auto& field : scalars) {
      if (field.name.empty()) __builtin_trap();
    }
  } catch (const ms::Error&) {
  }
  return 0;
}
