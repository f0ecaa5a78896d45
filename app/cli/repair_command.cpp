// morphosphere-cli repair: explicit repairs, each reported with its counts, written to a new PLY;
// then the check of the written file.
#include <cstdio>
#include <filesystem>
#include <string>

#include "app/cli/cli_support.h"
#include "app/cli/commands.h"
#include "app/cli/vtk_formats.h"
#include "core/io/mesh_io.h"
#include "core/topology/mesh_repair.h"

namespace ms::cli {
namespace {

constexpr const char* kUsage =
    "usage: morphosphere-cli repair IN --out OUT.ply [--drop-degenerate] [--drop-duplicates]\n"
    "                           [--largest-component] [--orient] [--drop-unreferenced] [--all]\n"
    "\n"
    "Applies only the repairs asked for, in this order, reports each with its counts, writes a new\n"
    "PLY (never IN itself) and then checks it. Handles (genus > 0) are reported, not repaired.\n"
    "  --drop-degenerate     remove faces with zero area or a repeated vertex\n"
    "  --drop-duplicates     remove faces with the same three vertices as an earlier face\n"
    "  --largest-component   keep only the connected component with the most faces\n"
    "  --orient              make orientation consistent per component and outward (signed volume > 0)\n"
    "  --drop-unreferenced   remove vertices that no face uses\n"
    "  --all                 all of the above\n"
    "Exit status: 0 the result is valid, 1 it was written but is not valid, 2 bad arguments or input.\n";

bool samePath(const std::filesystem::path& a, const std::filesystem::path& b) {
  std::error_code error;
  if (std::filesystem::exists(a, error) && std::filesystem::exists(b, error)) {
    return std::filesystem::equivalent(a, b, error);
  }
  return std::filesystem::weakly_canonical(a, error) == std::filesystem::weakly_canonical(b, error);
}

}  // namespace

int runRepair(const Args& args) {
  const Arguments arguments(args,
                            {"--drop-degenerate", "--drop-duplicates", "--largest-component", "--orient",
                             "--drop-unreferenced", "--all", "--help"},
                            {"--out"});
  if (arguments.has("--help")) {
    std::printf("%s", kUsage);
    return kExitOk;
  }
  if (arguments.positional().size() != 1) throw UsageError("give exactly one input mesh.");
  const std::filesystem::path in = arguments.positional().front();
  const std::filesystem::path out = arguments.required("--out");
  if (meshFormatFromPath(out) != MeshFormat::Ply) throw UsageError("--out must name a .ply file, not '" + out.string() + "'.");
  if (samePath(in, out)) throw UsageError("--out names the input file; repair never overwrites its input.");

  MeshRepairOptions options;
  if (arguments.has("--all")) options = MeshRepairOptions::all();
  options.dropDegenerateFaces = options.dropDegenerateFaces || arguments.has("--drop-degenerate");
  options.dropDuplicateFaces = options.dropDuplicateFaces || arguments.has("--drop-duplicates");
  options.keepLargestComponent = options.keepLargestComponent || arguments.has("--largest-component");
  options.orient = options.orient || arguments.has("--orient");
  options.dropUnreferencedVertices = options.dropUnreferencedVertices || arguments.has("--drop-unreferenced");
  if (!options.any()) throw UsageError("choose at least one repair (or --all); nothing is repaired unasked.");

  MeshReadInfo info;
  const TriangleMesh mesh = formats::loadMesh(in, &info);  // FileError / ParseError: exit 2 in main
  std::printf("%s: %d vertices, %d faces read", in.string().c_str(), mesh.vertexCount(), mesh.triangleCount());
  if (info.weldedVertices > 0) std::printf(" (STL: %d corners welded)", info.weldedVertices);
  std::printf("\n");
  const MeshRepairResult result = repairMesh(mesh, options, stderrProgress(true));
  for (const MeshRepairChange& change : result.changes) {
    std::printf("  %s: %s\n", change.repair.c_str(), change.description.c_str());
  }
  for (const std::string& warning : result.warnings) std::printf("  warning: %s\n", warning.c_str());
  writePly(out, result.mesh);
  std::printf("wrote %s: %d vertices, %d faces\n\n", out.string().c_str(), result.mesh.vertexCount(),
              result.mesh.triangleCount());
  std::fflush(stdout);
  return runCheck({out.string()});
}

}  // namespace ms::cli
