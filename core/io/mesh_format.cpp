// Format dispatch: extension -> format, path readers -> in-memory readers.
#include <algorithm>
#include <cctype>
#include <string>

#include "core/common/atomic_file.h"
#include "core/common/errors.h"
#include "core/io/mesh_io.h"
#include "core/io/mesh_reading_support.h"

namespace ms {

MeshFormat meshFormatFromPath(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension == ".ply") return MeshFormat::Ply;
  if (extension == ".obj") return MeshFormat::Obj;
  if (extension == ".stl") return MeshFormat::Stl;
  if (extension == ".off") return MeshFormat::Off;
  if (extension == ".vtp") return MeshFormat::Vtp;
  if (extension == ".vtk") return MeshFormat::Vtk;
  return MeshFormat::Unknown;
}

TriangleMesh readMeshFromMemory(std::string_view bytes, MeshFormat format, const std::string& sourceName,
                                MeshReadInfo* info, const Progress& progress) {
  MeshReadInfo local;
  MeshReadInfo& out = info != nullptr ? *info : local;
  out = MeshReadInfo{};
  switch (format) {
    case MeshFormat::Ply: return io_detail::parsePly(bytes, sourceName, out, progress);
    case MeshFormat::Obj: return io_detail::parseObj(bytes, sourceName, out, progress);
    case MeshFormat::Stl: return io_detail::parseStl(bytes, sourceName, out, progress);
    case MeshFormat::Off: return io_detail::parseOff(bytes, sourceName, out, progress);
    case MeshFormat::Vtp:
    case MeshFormat::Vtk:
      throw FileError(sourceName, "VTK formats (.vtp, .vtk) are read through VTK: use ms::viz::loadMesh.");
    case MeshFormat::Unknown: break;
  }
  throw FileError(sourceName, "unknown mesh format (expected .ply, .obj, .stl or .off).");
}

namespace {

TriangleMesh readFile(const std::filesystem::path& path, MeshFormat format, MeshReadInfo* info) {
  const std::string bytes = readWholeFile(path);
  return readMeshFromMemory(bytes, format, path.string(), info);
}

}  // namespace

TriangleMesh readMesh(const std::filesystem::path& path, MeshReadInfo* info) {
  const MeshFormat format = meshFormatFromPath(path);
  if (format == MeshFormat::Unknown) {
    const std::string extension = path.extension().string();
    throw FileError(path, "unknown mesh file extension " +
                              (extension.empty() ? std::string("(none)") : io_detail::quoteToken(extension)) +
                              "; expected .ply, .obj, .stl or .off (.vtp and .vtk through ms::viz::loadMesh).");
  }
  if (format == MeshFormat::Vtp || format == MeshFormat::Vtk) {
    throw FileError(path, "VTK formats (.vtp, .vtk) are read through VTK: use ms::viz::loadMesh.");
  }
  return readFile(path, format, info);
}

TriangleMesh readPly(const std::filesystem::path& path, MeshReadInfo* info) { return readFile(path, MeshFormat::Ply, info); }
TriangleMesh readObj(const std::filesystem::path& path, MeshReadInfo* info) { return readFile(path, MeshFormat::Obj, info); }
TriangleMesh readStl(const std::filesystem::path& path, MeshReadInfo* info) { return readFile(path, MeshFormat::Stl, info); }
TriangleMesh readOff(const std::filesystem::path& path, MeshReadInfo* info) { return readFile(path, MeshFormat::Off, info); }

std::vector<ScalarField> readPlyVertexScalars(const std::filesystem::path& path) {
  const std::string bytes = readWholeFile(path);
  return readPlyVertexScalarsFromMemory(bytes, path.string());
}

}  // namespace ms
