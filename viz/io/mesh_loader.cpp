#include "viz/io/mesh_loader.h"

#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataReader.h>
#include <vtkSmartPointer.h>
#include <vtkTriangleFilter.h>
#include <vtkXMLPolyDataReader.h>

#include <cmath>
#include <string>

#include "core/common/errors.h"
#include "viz/io/vtk_output_capture.h"

namespace ms::viz {
namespace {

// The informative line of a VTK message ("ERROR: In file.cxx, line 375\nvtkXMLDataParser (0x..): what"):
// the first line that is not the location header, without the object prefix.
std::string vtkMessageSummary(const std::string& text) {
  std::size_t begin = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(begin, end - begin);
    begin = end + 1;
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    if (line.empty() || line.rfind("ERROR: In ", 0) == 0 || line.rfind("Warning: In ", 0) == 0) continue;
    const std::size_t prefix = line.find("): ");
    if (prefix != std::string::npos && line.find(" (0x") < prefix) line = line.substr(prefix + 3);
    return line.substr(0, 300);
  }
  return {};
}

[[noreturn]] void vtkFailure(const std::filesystem::path& path, const std::string& what, const std::string& vtkText) {
  const std::string summary = vtkMessageSummary(vtkText);
  throw ParseError(path, "", what + (summary.empty() ? std::string() : " VTK says: " + summary));
}

const char* legacyDatasetKind(vtkPolyDataReader& reader) {
  if (reader.IsFileStructuredPoints()) return "STRUCTURED_POINTS (image data)";
  if (reader.IsFileStructuredGrid()) return "STRUCTURED_GRID";
  if (reader.IsFileRectilinearGrid()) return "RECTILINEAR_GRID";
  if (reader.IsFileUnstructuredGrid()) return "UNSTRUCTURED_GRID";
  return nullptr;
}

TriangleMesh polyDataToMesh(vtkPolyData* input, const std::filesystem::path& path, MeshReadInfo& info) {
  if (input == nullptr || input->GetNumberOfPoints() == 0) throw ParseError(path, "", "the file contains no points.");
  const vtkIdType lines = input->GetNumberOfLines();
  const vtkIdType verts = input->GetNumberOfVerts();
  const vtkIdType strips = input->GetNumberOfStrips();
  if (lines > 0) info.notes.push_back("Ignored " + std::to_string(lines) + " line cells.");
  if (verts > 0) info.notes.push_back("Ignored " + std::to_string(verts) + " vertex cells.");
  if (strips > 0) info.notes.push_back("Triangulated " + std::to_string(strips) + " triangle strips.");
  vtkCellArray* polys = input->GetPolys();
  vtkIdType npts = 0;
  const vtkIdType* pts = nullptr;
  for (vtkIdType c = 0; c < input->GetNumberOfPolys(); ++c) {
    polys->GetCellAtId(c, npts, pts);
    if (npts < 3) throw ParseError(path, "polygon " + std::to_string(c), "it has " + std::to_string(npts) + " corners; a face needs at least 3.");
    if (npts > 3) ++info.triangulatedPolygons;
  }
  if (info.triangulatedPolygons > 0) info.notes.push_back("Triangulated " + std::to_string(info.triangulatedPolygons) + " polygons.");

  vtkNew<vtkTriangleFilter> triangulate;
  triangulate->SetInputData(input);
  triangulate->PassVertsOff();
  triangulate->PassLinesOff();
  triangulate->Update();
  vtkPolyData* output = triangulate->GetOutput();

  TriangleMesh mesh;
  const vtkIdType pointCount = output->GetNumberOfPoints();
  mesh.vertices.reserve(static_cast<std::size_t>(pointCount));
  for (vtkIdType i = 0; i < pointCount; ++i) {
    double p[3];
    output->GetPoint(i, p);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) {
      throw ParseError(path, "vertex " + std::to_string(i), "a coordinate is not a finite number.");
    }
    mesh.vertices.emplace_back(p[0], p[1], p[2]);
  }
  vtkCellArray* triangles = output->GetPolys();
  mesh.triangles.reserve(static_cast<std::size_t>(triangles->GetNumberOfCells()));
  for (vtkIdType c = 0; c < triangles->GetNumberOfCells(); ++c) {
    triangles->GetCellAtId(c, npts, pts);
    if (npts != 3) continue;  // vtkTriangleFilter emits triangles only
    Triangle t{};
    for (int k = 0; k < 3; ++k) {
      if (pts[k] < 0 || pts[k] >= pointCount) {
        throw ParseError(path, "triangle " + std::to_string(c), "a corner index is out of range.");
      }
      t[k] = static_cast<int>(pts[k]);
    }
    mesh.triangles.push_back(t);
  }
  if (mesh.triangles.empty()) {
    throw ParseError(path, "", "the file contains no polygons (" + std::to_string(pointCount) +
                                   " points); a surface mesh is needed.");
  }
  return mesh;
}

TriangleMesh readVtp(const std::filesystem::path& path, MeshReadInfo& info) {
  OutputCapture capture;
  vtkNew<vtkXMLPolyDataReader> reader;
  vtkNew<ErrorObserver> errors;
  reader->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->AddObserver(vtkCommand::WarningEvent, errors);
  if (reader->CanReadFile(path.string().c_str()) == 0) {
    vtkFailure(path, "not a VTK XML PolyData (.vtp) file.", capture.text());
  }
  reader->SetFileName(path.string().c_str());
  reader->Update();
  // VTK readers return partial (even uninitialised) data after a warning such as "Error reading ascii
  // data", so any error, warning or console text during the read rejects the file.
  if (errors->errors > 0 || reader->GetErrorCode() != 0 || !capture.text().empty()) {
    vtkFailure(path, "VTK could not read the file (malformed or truncated).",
               errors->message.empty() ? capture.text() : errors->message);
  }
  info.encoding = "vtp";
  return polyDataToMesh(reader->GetOutput(), path, info);
}

TriangleMesh readLegacyVtk(const std::filesystem::path& path, MeshReadInfo& info) {
  OutputCapture capture;
  vtkNew<vtkPolyDataReader> reader;
  vtkNew<ErrorObserver> errors;
  reader->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->AddObserver(vtkCommand::WarningEvent, errors);
  reader->SetFileName(path.string().c_str());
  if (reader->IsFilePolyData() == 0) {
    if (const char* kind = legacyDatasetKind(*reader)) {
      throw ParseError(path, "header", std::string("the legacy VTK file holds a ") + kind +
                                           " dataset, not POLYDATA; only polygonal surfaces can be read.");
    }
    vtkFailure(path, "not a readable legacy VTK POLYDATA file (bad or missing header).",
               errors->message.empty() ? capture.text() : errors->message);
  }
  reader->Update();
  // VTK readers return partial (even uninitialised) data after a warning such as "Error reading ascii
  // data", so any error, warning or console text during the read rejects the file.
  if (errors->errors > 0 || reader->GetErrorCode() != 0 || !capture.text().empty()) {
    vtkFailure(path, "VTK could not read the file (malformed or truncated).",
               errors->message.empty() ? capture.text() : errors->message);
  }
  info.encoding = "vtk legacy";
  return polyDataToMesh(reader->GetOutput(), path, info);
}

}  // namespace

TriangleMesh loadMesh(const std::filesystem::path& path, MeshReadInfo* info) {
  const MeshFormat format = meshFormatFromPath(path);
  if (format != MeshFormat::Vtp && format != MeshFormat::Vtk) return readMesh(path, info);
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw FileError(path, "no such file.");
  if (std::filesystem::is_directory(path, ec)) throw FileError(path, "is a folder, not a file.");
  if (std::filesystem::file_size(path, ec) == 0) throw ParseError(path, "", "the file is empty.");
  MeshReadInfo local;
  MeshReadInfo& out = info != nullptr ? *info : local;
  out = MeshReadInfo{};
  return format == MeshFormat::Vtp ? readVtp(path, out) : readLegacyVtk(path, out);
}

MeshLoader anyFormatLoader() {
  return [](const std::filesystem::path& path) { return loadMesh(path); };
}

}  // namespace ms::viz
