#pragma once
// Mesh loading for every format: VTP and legacy VTK through VTK, everything else via ms::readMesh.
#include <filesystem>

#include "core/io/mesh_io.h"

namespace ms::viz {

// .vtp (vtkXMLPolyDataReader) and .vtk (vtkPolyDataReader, polydata only) are triangulated with
// vtkTriangleFilter; lines and vertices are ignored with a note in `info`. Other extensions are read
// by ms::readMesh. Throws FileError / ParseError; VTK's own console output is captured, not printed.
ms::TriangleMesh loadMesh(const std::filesystem::path& path, ms::MeshReadInfo* info = nullptr);

// A MeshLoader for core functions that ask for one, covering every supported format.
ms::MeshLoader anyFormatLoader();

}  // namespace ms::viz
