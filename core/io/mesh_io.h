#pragma once
// Reading and writing surface meshes in the formats the core handles itself: PLY, OBJ, STL, OFF.
// VTP and legacy VTK are read through VTK in viz/io (core links no VTK); a caller that wants every
// format passes such a loader where a MeshLoader is asked for.
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/progress.h"
#include "core/mesh/triangle_mesh.h"

namespace ms {

enum class MeshFormat { Ply, Obj, Stl, Off, Vtp, Vtk, Unknown };

// By extension (case-insensitive), e.g. "skull.STL" -> Stl.
MeshFormat meshFormatFromPath(const std::filesystem::path& path);

struct MeshReadInfo {
  int weldedVertices = 0;          // STL: corners merged because they were bit-identical (-0 == +0)
  int triangulatedPolygons = 0;    // OBJ/OFF/PLY: faces with more than three corners split
  std::vector<std::string> notes;  // anything else the reader changed or skipped, as sentences
  std::string encoding;            // how the file was stored, e.g. "ply binary_big_endian", "stl ascii"
};

// Reads PLY, OBJ, STL or OFF; throws FileError / ParseError naming the file, line or element.
// The result always has at least one triangle, finite coordinates and indices in range (a file
// without faces is a ParseError); polygons are fan-triangulated (c0, ci, ci+1).
TriangleMesh readMesh(const std::filesystem::path& path, MeshReadInfo* info = nullptr);
TriangleMesh readPly(const std::filesystem::path& path, MeshReadInfo* info = nullptr);
TriangleMesh readObj(const std::filesystem::path& path, MeshReadInfo* info = nullptr);
TriangleMesh readStl(const std::filesystem::path& path, MeshReadInfo* info = nullptr);
TriangleMesh readOff(const std::filesystem::path& path, MeshReadInfo* info = nullptr);

// The same readers on bytes already in memory (the path readers read the whole file and call this).
// `sourceName` names the input in error messages. Ply/Obj/Stl/Off only; Vtp/Vtk/Unknown throw
// FileError. Counts from headers are checked against what the remaining bytes can hold before
// anything is reserved, so hostile input fails fast with a ParseError. Element numbers in messages
// count from 0 ("face 0" is the first face), line numbers from 1.
TriangleMesh readMeshFromMemory(std::string_view bytes, MeshFormat format, const std::string& sourceName,
                                MeshReadInfo* info = nullptr, const Progress& progress = {});

// Optional per-vertex data written as PLY vertex properties.
struct ScalarField {
  std::string name;
  std::vector<double> values;  // one per vertex
};
struct VectorField {
  std::string name;  // written as name_x, name_y, name_z
  std::vector<Vec3> values;
};
struct VertexAttributes {
  std::vector<ScalarField> scalars;
  std::vector<VectorField> vectors;
};

enum class PlyEncoding { BinaryLittleEndian, Ascii };
enum class PlyPrecision { Float, Double };

struct PlyWriteOptions {
  PlyEncoding encoding = PlyEncoding::BinaryLittleEndian;
  PlyPrecision precision = PlyPrecision::Double;
};

// Writes atomically: a temporary file beside the target, then a rename.
void writePly(const std::filesystem::path& path, const TriangleMesh& mesh, const VertexAttributes& attributes = {},
              const PlyWriteOptions& options = {});

// Reads the per-vertex properties of a PLY file beyond x, y, z (as doubles), by name.
std::vector<ScalarField> readPlyVertexScalars(const std::filesystem::path& path);
std::vector<ScalarField> readPlyVertexScalarsFromMemory(std::string_view bytes, const std::string& sourceName);

// The exact bytes writePly saves (deterministic: same mesh, attributes and options, same bytes).
// Throws InvalidInputError for non-finite positions, out-of-range indices, attribute sizes that
// differ from the vertex count, or property names that are empty, contain spaces or repeat.
std::string plyBytes(const TriangleMesh& mesh, const VertexAttributes& attributes = {},
                     const PlyWriteOptions& options = {});

// A function that reads a mesh of any supported format (see viz/io for one that adds VTK formats).
using MeshLoader = std::function<TriangleMesh(const std::filesystem::path&)>;

}  // namespace ms
