// morphosphere-cli map: the spherical conformal map of a closed genus-0 mesh, with its quality report.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "app/cli/cli_support.h"
#include "app/cli/commands.h"
#include "core/common/atomic_file.h"
#include "core/common/errors.h"
#include "core/common/version.h"
#include "core/conformal/blas_policy.h"
#include "core/conformal/sphere_crowding.h"
#include "core/conformal/spherical_conformal_map.h"
#include "core/mesh/sphere_folds.h"
#include "core/io/mesh_io.h"
#include "app/cli/vtk_formats.h"

namespace ms::cli {
namespace {

constexpr const char* kUsage =
    "usage: morphosphere-cli map MESH --out SPHERE.ply [--report REPORT.json] [options]\n"
    "\n"
    "Maps a closed genus-0 surface conformally onto the unit sphere (FLASH two-step map, refined\n"
    "by conformal-energy descent, normalized to zero area-weighted mass centre) and writes the\n"
    "sphere as a double-precision PLY with the input's vertex order and triangles.\n"
    "  --out FILE                  the spherical mesh (.ply)\n"
    "  --report FILE               the quality report as JSON\n"
    "  --refinement-iterations N   conformal-energy descent steps (default 3; 0 = FLASH only)\n"
    "  --south-fixed-fraction F    vertices held in the south-pole Beltrami step (default 0.9)\n"
    "  --sampling-level L          icosphere level of the later semilandmarks, for the crowding\n"
    "                              warning (default 7, as `run`)\n"
    "  --allow-folds               write and exit 0 even if spherical triangles stay folded\n"
    "  --quiet                     no progress lines on stderr\n"
    "Exit status: 0 done, 1 the mesh is not a closed genus-0 surface, the map failed or it folds\n"
    "triangles (without --allow-folds),\n"
    "2 bad arguments or unreadable input.\n";

using Json = nlohmann::ordered_json;

std::string boxText(const Vec3& low, const Vec3& high) {
  char text[160];
  std::snprintf(text, sizeof text, "(%.4g, %.4g, %.4g)-(%.4g, %.4g, %.4g)", low.x(), low.y(), low.z(), high.x(), high.y(),
                high.z());
  return text;
}

// Where the map still folds: the folded triangles, their vertices' box on the surface and the
// smallest image there, as one sentence with what to do.
std::string foldMessage(const TriangleMesh& surface, const TriangleMesh& sphere, int folds) {
  Vec3 low = Vec3::Constant(1e300), high = Vec3::Constant(-1e300);
  double smallest = 1e300;
  for (int t = 0; t < sphere.triangleCount(); ++t) {
    const Triangle& tri = sphere.triangles[t];
    if (!isFoldedOnSphere(sphere.vertices[tri[0]], sphere.vertices[tri[1]], sphere.vertices[tri[2]])) continue;
    for (int v : tri) low = low.cwiseMin(surface.vertices[v]), high = high.cwiseMax(surface.vertices[v]);
    smallest = std::min(smallest, std::abs(sphericalTriangleArea(sphere.vertices[tri[0]], sphere.vertices[tri[1]],
                                                                 sphere.vertices[tri[2]])));
  }
  char area[32];
  std::snprintf(area, sizeof area, "%.2g", smallest);
  return "the spherical map folds " + std::to_string(folds) + " triangles, on the surface within " + boxText(low, high) +
         " (image areas down to " + area + " of the sphere's 4 pi: " +
         (smallest < 1e-20 ? "below what double precision can orient" : "crowded or tangled") +
         "). Remesh that part more evenly or shorten the protrusion (e.g. `morphosphere-cli prepare MESH --edge-length L`) "
         "and map again, or keep this map with --allow-folds.";
}

}  // namespace

int runMap(const Args& args) {
  const Arguments arguments(args, {"--help", "--quiet", "--allow-folds"},
                            {"--out", "--report", "--refinement-iterations", "--south-fixed-fraction", "--sampling-level"});
  if (arguments.has("--help")) {
    std::fputs(kUsage, stdout);
    return kExitOk;
  }
  if (arguments.positional().size() != 1) throw UsageError("give exactly one mesh file.");
  const std::string input = arguments.positional().front();
  const std::string output = arguments.required("--out");
  SphericalConformalMapOptions options;
  options.refinementIterations = static_cast<int>(arguments.integer("--refinement-iterations", options.refinementIterations));
  options.southPoleFixedFraction = arguments.number("--south-fixed-fraction", options.southPoleFixedFraction);
  if (options.refinementIterations < 0) throw UsageError("--refinement-iterations must not be negative.");
  if (!(options.southPoleFixedFraction > 0.0 && options.southPoleFixedFraction < 1.0))
    throw UsageError("--south-fixed-fraction must lie strictly between 0 and 1.");

  const int samplingLevel = static_cast<int>(arguments.integer("--sampling-level", 7));
  if (samplingLevel < 0 || samplingLevel > 10) throw UsageError("--sampling-level must lie between 0 and 10.");

  MeshReadInfo info;
  const TriangleMesh surface = formats::loadMesh(input, &info);
  for (const std::string& note : info.notes) std::fprintf(stderr, "%s: %s\n", input.c_str(), note.c_str());
  SphericalMapResult result;
  try {
    result = computeSphericalConformalMap(surface, options, stderrProgress(arguments.has("--quiet")));
  } catch (const InvalidInputError& e) {
    std::fprintf(stderr, "morphosphere-cli map: %s is not a closed genus-0 surface: %s\n", input.c_str(), e.what());
    return kExitFailure;
  }
  const int folds = result.quality.foldedTriangles;
  const bool allowFolds = arguments.has("--allow-folds");
  if (folds > 0 && !allowFolds) {
    std::fprintf(stderr, "morphosphere-cli map: %s: %s\n", input.c_str(), foldMessage(surface, result.sphere, folds).c_str());
    return kExitFailure;
  }
  writePly(output, result.sphere);
  if (folds > 0)
    std::fprintf(stderr, "morphosphere-cli map: warning: %s: %s\n", input.c_str(), foldMessage(surface, result.sphere, folds).c_str());
  const SphereCrowding crowding = measureSphereCrowding(surface, result.sphere.vertices, samplingLevel);
  if (const std::string warning = crowdingWarning(crowding); !warning.empty())
    std::fprintf(stderr, "morphosphere-cli map: warning: %s: %s\n", input.c_str(), warning.c_str());

  const ConformalQuality& q = result.quality;
  std::printf("%s -> %s: %d vertices, %d triangles\n", input.c_str(), output.c_str(), surface.vertexCount(),
              surface.triangleCount());
  std::printf("  angle distortion   mean %.4f deg, sd %.4f deg, max %.3f deg\n", q.angleDistortionMeanDeg,
              q.angleDistortionSdDeg, q.angleDistortionMaxDeg);
  std::printf("  area distortion    %.4f (mean |log area ratio|)\n", q.areaDistortion);
  std::printf("  folded triangles   %d\n", q.foldedTriangles);
  std::printf("  |mass centre|      %.3g\n", q.massCentreNorm);
  std::printf("  crowding           smallest image triangle %.3g of 4 pi; %d triangles below a level-%d cell; "
              "%.3f %% of the surface unresolved\n",
              crowding.smallestTriangleArea, crowding.trianglesBelowCell, samplingLevel, 100.0 * crowding.unresolvedAreaShare);
  std::printf("  time               %.3f s (", result.seconds);
  for (size_t k = 0; k < result.stageSeconds.size(); ++k)
    std::printf("%s%s %.3f", k ? ", " : "", result.stageSeconds[k].first.c_str(), result.stageSeconds[k].second);
  std::printf(")\n");
  std::printf("  BLAS               %s\n", sparseSolverBlasDescription().c_str());
  for (const std::string& note : result.notes) std::printf("  note: %s\n", note.c_str());

  if (const auto report = arguments.value("--report")) {
    Json stages = Json::object();
    for (const auto& [stage, seconds] : result.stageSeconds) stages[stage] = seconds;
    Json j{{"morphosphere_version", kVersion},
           {"input", input},
           {"output", output},
           {"vertices", surface.vertexCount()},
           {"triangles", surface.triangleCount()},
           {"angle_distortion_mean_deg", q.angleDistortionMeanDeg},
           {"angle_distortion_sd_deg", q.angleDistortionSdDeg},
           {"angle_distortion_max_deg", q.angleDistortionMaxDeg},
           {"area_distortion", q.areaDistortion},
           {"folded_triangles", q.foldedTriangles},
           {"mass_centre_norm", q.massCentreNorm},
           {"crowding", {{"sampling_level", crowding.samplingLevel},
                         {"cell_area", crowding.cellArea},
                         {"smallest_triangle_area", crowding.smallestTriangleArea},
                         {"triangles_below_cell", crowding.trianglesBelowCell},
                         {"unresolved_regions", crowding.unresolvedRegions.size()},
                         {"unresolved_area_share", crowding.unresolvedAreaShare}}},
           {"seconds", result.seconds},
           {"stage_seconds", stages},
           {"blas", sparseSolverBlasDescription()},
           {"notes", result.notes}};
    writeTextFileAtomically(*report, j.dump(2) + "\n");
  }
  return kExitOk;
}

}  // namespace ms::cli
