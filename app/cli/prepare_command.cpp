// morphosphere-cli prepare: a mesh or a CT/MRI volume -> one closed, manifold, genus-0 surface,
// with every change and the deviation from the input reported; optionally a JSON report.
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "app/cli/cli_support.h"
#include "app/cli/commands.h"
#include "app/cli/vtk_formats.h"
#include "core/common/atomic_file.h"
#include "core/common/errors.h"
#include "core/common/version.h"
#include "core/io/mesh_io.h"
#include "core/prepare/prepare_surface.h"
#include "core/topology/topology_check.h"
#include "viz/volume/types/volume_types.h"

namespace ms::cli {
namespace {

constexpr const char* kUsage =
    "usage: morphosphere-cli prepare INPUT --out OUTPUT.ply [--target-vertices N] [--edge-length L]\n"
    "                                [--threshold T | --label K] [--max-deviation PERCENT]\n"
    "                                [--report REPORT.json] [--quiet]\n"
    "\n"
    "Turns INPUT (a mesh, or a volume: .nii, .nii.gz, .mha, .mhd, .tif, a folder of TIFF slices or\n"
    "DICOM files) into one closed, manifold, outward-oriented genus-0 surface and writes it as a new\n"
    "PLY (never INPUT itself). A valid input with nothing asked is written unchanged.\n"
    "  --target-vertices N   simplify (quadric error) to N vertices\n"
    "  --edge-length L       isotropic remeshing to edge length L (mesh units), before simplifying\n"
    "  --threshold T         volumes: the iso-surface at value T (inside = above T)\n"
    "  --label K             volumes: the boundary of the voxels labelled K\n"
    "  --max-deviation P     refuse repairs whose mean deviation exceeds P % of the diagonal (0.5)\n"
    "  --report R.json       also write the report as JSON\n"
    "Exit status: 0 written and valid, 1 no valid genus-0 surface reachable (reason printed),\n"
    "2 bad arguments or unreadable input.\n";

bool samePath(const std::filesystem::path& a, const std::filesystem::path& b) {
  std::error_code error;
  if (std::filesystem::exists(a, error) && std::filesystem::exists(b, error)) return std::filesystem::equivalent(a, b, error);
  return std::filesystem::weakly_canonical(a, error) == std::filesystem::weakly_canonical(b, error);
}

nlohmann::json statisticsJson(const DistanceStatistics& s) {
  return {{"samples", s.count}, {"mean", s.mean}, {"p95", s.percentile95}, {"max", s.max}};
}

nlohmann::json preparationJson(const PreparationResult& r) {
  nlohmann::json steps = nlohmann::json::array();
  for (const PreparationStep& s : r.steps)
    steps.push_back({{"name", s.name}, {"description", s.description}, {"verticesBefore", s.verticesBefore},
                     {"verticesAfter", s.verticesAfter}});
  nlohmann::json attempts = nlohmann::json::array();
  for (const RepairAttempt& a : r.repairAttempts) {
    nlohmann::json j = {{"method", a.method}, {"vertices", a.vertices}, {"components", a.components},
                        {"validGenus0", a.validGenus0}, {"accepted", a.accepted}, {"outcome", a.outcome}};
    if (a.method == "alpha wrap") j["alpha"] = a.alpha, j["offset"] = a.offset;
    if (a.genus) j["genus"] = *a.genus;
    if (a.meanDeviationRelative) j["meanDeviationRelative"] = *a.meanDeviationRelative;
    attempts.push_back(j);
  }
  const SurfaceDeviation& d = r.deviation;
  return {{"changed", r.changed},
          {"verticesBefore", r.verticesBefore},
          {"verticesAfter", r.verticesAfter},
          {"inputValidGenus0", r.inputReport.validGenus0},
          {"inputComponents", r.inputReport.components},
          {"inputProblems", r.inputReport.problems},
          {"resultValidGenus0", r.resultReport.validGenus0},
          {"steps", steps},
          {"repairAttempts", attempts},
          {"deviation",
           {{"diagonal", d.referenceDiagonal},
            {"twoSided", statisticsJson(d.twoSided)},
            {"inputToResult", statisticsJson(d.referenceToResult)},
            {"resultToInput", statisticsJson(d.resultToReference)},
            {"meanRelative", d.meanRelative()},
            {"p95Relative", d.percentile95Relative()},
            {"maxRelative", d.maxRelative()}}}};
}

}  // namespace

int runPrepare(const Args& args) {
  const Arguments arguments(args, {"--help", "--quiet"},
                            {"--out", "--target-vertices", "--edge-length", "--threshold", "--label", "--report",
                             "--max-deviation"});
  if (arguments.has("--help")) {
    std::printf("%s", kUsage);
    return kExitOk;
  }
  if (arguments.positional().size() != 1) throw UsageError("give exactly one input mesh or volume.");
  const std::filesystem::path in = arguments.positional().front();
  const std::filesystem::path out = arguments.required("--out");
  if (meshFormatFromPath(out) != MeshFormat::Ply) throw UsageError("--out must name a .ply file, not '" + out.string() + "'.");
  if (samePath(in, out)) throw UsageError("--out names the input; prepare never overwrites its input.");
  const std::optional<std::string> reportPath = arguments.value("--report");
  if (reportPath && (samePath(in, *reportPath) || samePath(out, *reportPath)))
    throw UsageError("--report must name a file other than the input and the output.");
  if (arguments.has("--threshold") && arguments.has("--label")) throw UsageError("give --threshold or --label, not both.");

  PreparationOptions options;
  if (arguments.has("--target-vertices")) {
    const long n = arguments.integer("--target-vertices", 0);
    if (n < 4 || n > 100000000) throw UsageError("--target-vertices must be between 4 and 100,000,000.");
    options.targetVertices = static_cast<int>(n);
  }
  if (arguments.has("--edge-length")) {
    const double length = arguments.number("--edge-length", 0.0);
    if (!(length > 0.0)) throw UsageError("--edge-length must be positive.");
    options.targetEdgeLength = length;
  }
  if (arguments.has("--max-deviation")) {
    const double percent = arguments.number("--max-deviation", 0.5);
    if (!(percent > 0.0)) throw UsageError("--max-deviation must be positive.");
    options.repair.maxMeanDeviationRelative = percent / 100.0;
  }
  const Progress progress = stderrProgress(arguments.has("--quiet"));
  const bool isVolume = viz::volumeFormatFromPath(in) != viz::VolumeFormat::Unknown;
  if (!isVolume && (arguments.has("--threshold") || arguments.has("--label")))
    throw UsageError("--threshold and --label apply to volumes; '" + in.string() + "' is read as a mesh.");

  nlohmann::json report = {{"morphosphere_version", kVersion}, {"input", in.string()}, {"output", out.string()}};
  auto writeReport = [&]() {
    if (reportPath) writeTextFileAtomically(*reportPath, report.dump(2) + "\n");
  };
  PreparationResult result;
  try {
    if (isVolume) {
      viz::SurfaceExtractionOptions extraction;
      if (arguments.has("--threshold")) extraction.threshold = arguments.number("--threshold", 0.0);
      if (arguments.has("--label")) extraction.label = static_cast<int>(arguments.integer("--label", 0));
      viz::VolumePreparationResult prepared = formats::prepareVolume(in, extraction, options, progress);
      const viz::ExtractedSurface& e = prepared.extraction;
      std::printf("%s: %s volume %d x %d x %d voxels, spacing %g %g %g, values %g to %g\n", in.string().c_str(),
                  viz::volumeFormatName(e.volume.format), e.volume.dimensions[0], e.volume.dimensions[1],
                  e.volume.dimensions[2], e.volume.spacing[0], e.volume.spacing[1], e.volume.spacing[2],
                  e.volume.minValue, e.volume.maxValue);
      std::printf("surface: %s %g%s, %d vertices extracted\n", e.fromLabel ? "label" : "threshold",
                  e.fromLabel ? static_cast<double>(*extraction.label) : e.isoValue,
                  e.thresholdGuessed ? " (no --threshold given: halfway between minimum and maximum)" : "",
                  e.mesh.vertexCount());
      report["volume"] = {{"format", viz::volumeFormatName(e.volume.format)},
                          {"dimensions", e.volume.dimensions},
                          {"spacing", e.volume.spacing},
                          {"isoValue", e.isoValue},
                          {"fromLabel", e.fromLabel},
                          {"thresholdGuessed", e.thresholdGuessed},
                          {"extractedVertices", e.mesh.vertexCount()}};
      result = std::move(prepared.preparation);
    } else {
      MeshReadInfo info;
      const TriangleMesh mesh = formats::loadMesh(in, &info);
      std::printf("%s: %d vertices, %d faces read", in.string().c_str(), mesh.vertexCount(), mesh.triangleCount());
      if (info.weldedVertices > 0) std::printf(" (STL: %d corners welded)", info.weldedVertices);
      std::printf("\n");
      result = prepareSurface(mesh, options, progress);
    }
  } catch (const InvalidInputError& e) {
    std::printf("cannot prepare %s: %s\n", in.string().c_str(), e.what());
    report["valid"] = false;
    report["reason"] = e.what();
    writeReport();
    return kExitFailure;
  }
  std::printf("%s\n", describePreparation(result).c_str());
  writePly(out, result.mesh);
  std::printf("wrote %s: %d vertices, %d faces\n", out.string().c_str(), result.mesh.vertexCount(),
              result.mesh.triangleCount());
  // What `check` will see: the file as written, read back.
  const TopologyReport written = checkTopology(readMesh(out));
  if (!written.validGenus0) throw NumericalError("The written file " + out.string() + " does not check as genus 0.");
  std::printf("check of %s: valid genus 0\n", out.string().c_str());
  report["valid"] = true;
  report["preparation"] = preparationJson(result);
  writeReport();
  std::fflush(stdout);
  return kExitOk;
}

}  // namespace ms::cli
