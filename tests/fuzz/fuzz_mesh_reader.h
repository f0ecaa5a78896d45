#pragma once
// Shared body of the libFuzzer targets: read the bytes as one format; a typed ms::Error is a
// correct outcome, a mesh must satisfy the readers' guarantees, anything else is a bug.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/common/errors.h"
#include "core/io/mesh_io.h"

namespace ms::fuzz {

inline void checkMesh(const TriangleMesh& mesh) {
  if (mesh.triangles.empty()) __builtin_trap();  // readers throw instead of returning no faces
  for (const Vec3& v : mesh.vertices) {
    if (!v.allFinite()) __builtin_trap();
  }
  for (const Triangle& t : mesh.triangles) {
    for (int c : t) {
      if (c < 0 || c >= mesh.vertexCount()) __builtin_trap();
    }
  }
}

inline int readAs(const std::uint8_t* data, std::size_t size, MeshFormat format) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  try {
    MeshReadInfo info;
    const TriangleMesh mesh = readMeshFromMemory(bytes, format, "fuzz-input", &info);
    checkMesh(mesh);
    if (info.triangulatedPolygons < 0 || info.weldedVertices < 0) __builtin_trap();
  } catch (const ms::Error&) {
  }
  return 0;
}

}  // namespace ms::fuzz
