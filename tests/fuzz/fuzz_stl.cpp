// libFuzzer target: Stl via readMeshFromMemory.
#include "tests/fuzz/fuzz_mesh_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return ms::fuzz::readAs(data, size, ms::MeshFormat::Stl);
}
