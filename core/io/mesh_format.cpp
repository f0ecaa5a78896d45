#include <algorithm>
#include <cctype>
#include <string>

#include "core/io/mesh_io.h"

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

}  // namespace ms
