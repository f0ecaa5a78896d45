#include "core/prepare/prepare_surface.h"

#include <iomanip>
#include <sstream>

#include "core/common/errors.h"
#include "core/prepare/remesh_surface.h"
#include "core/prepare/simplify_surface.h"

namespace ms {
namespace {

std::string joinProblems(const TopologyReport& report) {
  std::string text;
  for (const std::string& p : report.problems) text += (text.empty() ? "" : " ") + p;
  return text.empty() ? "it is oriented inward." : text;
}

}  // namespace

PreparationResult prepareSurface(const TriangleMesh& mesh, const PreparationOptions& options, const Progress& progress) {
  if (mesh.triangles.empty()) throw InvalidInputError("Cannot prepare a mesh without triangles.");
  if (options.targetVertices && *options.targetVertices < 4)
    throw InvalidInputError("The target vertex count must be at least 4.");
  if (options.targetEdgeLength && !(*options.targetEdgeLength > 0.0))
    throw InvalidInputError("The target edge length must be positive.");

  PreparationResult result;
  result.verticesBefore = mesh.vertexCount();
  progress.step(0.0, "checking topology");
  result.inputReport = checkTopology(mesh);
  const bool inputValid = result.inputReport.validGenus0 && result.inputReport.outwardOriented;
  const bool reshapeAsked = options.targetVertices.has_value() || options.targetEdgeLength.has_value();

  if (inputValid && !reshapeAsked) {
    result.mesh = mesh;
    result.resultReport = result.inputReport;
    result.verticesAfter = mesh.vertexCount();
    result.deviation.referenceDiagonal = result.inputReport.bounds.diagonal();
    result.steps.push_back({"pass through", "The input is already one closed, manifold, outward-oriented genus-0 "
                                            "surface and no simplification was asked: it is returned unchanged.",
                            mesh.vertexCount(), mesh.vertexCount()});
    return result;
  }

  TriangleMesh current = mesh;
  // Simplification keeps the topology, so a big closed manifold input that is to be simplified
  // anyway is simplified first: the repair then works on the smaller mesh (much faster).
  const TopologyReport& in = result.inputReport;
  const bool simplifyFirst = !inputValid && options.targetVertices && !options.targetEdgeLength &&
                             mesh.vertexCount() > *options.targetVertices && in.boundaryEdges == 0 &&
                             in.nonManifoldEdges == 0 && in.nonManifoldVertices == 0 && in.consistentlyOriented &&
                             in.degenerateFaces == 0 && in.duplicateFaces == 0 && in.unreferencedVertices == 0;
  if (simplifyFirst) {
    SimplifyOptions simplifyOptions;
    simplifyOptions.targetVertices = *options.targetVertices;
    simplifyOptions.maxNormalFlipDegrees = options.maxNormalFlipDegrees;
    SimplifyResult simplified = simplifySurface(current, simplifyOptions, progress.sub(0.02, 0.2));
    result.steps.push_back({"simplify", "Quadric error simplification to " + std::to_string(simplifyOptions.targetVertices) +
                                            " vertices before the repair (the topology is unchanged by it).",
                            simplified.verticesBefore, simplified.verticesAfter});
    current = std::move(simplified.mesh);
  }
  if (!inputValid) {
    GenusRepairResult repair = repairToGenus0(current, options.repair, progress.sub(0.2, 0.6));
    result.repairAttempts = repair.attempts;
    result.steps.push_back({"repair", "The input is not valid (" + joinProblems(result.inputReport) + ") " +
                                          repair.summary,
                            current.vertexCount(), repair.mesh.vertexCount()});
    current = std::move(repair.mesh);
  }

  if (options.targetEdgeLength) {
    RemeshOptions remeshOptions;
    remeshOptions.targetEdgeLength = *options.targetEdgeLength;
    remeshOptions.iterations = options.remeshIterations;
    RemeshResult remeshed = remeshSurface(current, remeshOptions, progress.sub(0.6, 0.75));
    std::ostringstream s;
    s << "Isotropic remeshing to edge length " << remeshOptions.targetEdgeLength << " (mean edge length now "
      << remeshed.meanEdgeLengthAfter << ").";
    result.steps.push_back({"remesh", s.str(), remeshed.verticesBefore, remeshed.verticesAfter});
    current = std::move(remeshed.mesh);
  }
  if (options.targetVertices) {
    SimplifyOptions simplifyOptions;
    simplifyOptions.targetVertices = *options.targetVertices;
    simplifyOptions.maxNormalFlipDegrees = options.maxNormalFlipDegrees;
    SimplifyResult simplified = simplifySurface(current, simplifyOptions, progress.sub(0.75, 0.9));
    std::ostringstream s;
    if (simplified.verticesBefore <= simplifyOptions.targetVertices)
      s << "No simplification needed: " << simplified.verticesBefore << " vertices is at most the target of "
        << simplifyOptions.targetVertices << ".";
    else
      s << "Quadric error simplification to " << simplifyOptions.targetVertices << " vertices"
        << (simplified.verticesAfter > simplifyOptions.targetVertices ? " (stopped early: no legal collapse left)"
                                                                      : "")
        << ".";
    result.steps.push_back({"simplify", s.str(), simplified.verticesBefore, simplified.verticesAfter});
    current = std::move(simplified.mesh);
  }

  progress.step(0.9, "checking topology");
  result.resultReport = checkTopology(current);
  if (!result.resultReport.validGenus0 || !result.resultReport.outwardOriented)
    throw InvalidInputError("The prepared surface is not a valid genus-0 surface: " + joinProblems(result.resultReport));
  result.deviation = measureSurfaceDeviation(mesh, current, progress.sub(0.9, 1.0));
  result.mesh = std::move(current);
  result.changed = true;
  result.verticesAfter = result.mesh.vertexCount();
  progress.step(1.0, "prepared");
  return result;
}

std::string describePreparation(const PreparationResult& result) {
  std::ostringstream s;
  s << std::setprecision(4);
  s << "vertices: " << result.verticesBefore << " -> " << result.verticesAfter
    << (result.changed ? "" : " (unchanged)") << "\n";
  s << "input: " << (result.inputReport.validGenus0 && result.inputReport.outwardOriented ? "valid genus 0" : "not valid");
  if (result.inputReport.genus) s << ", genus " << *result.inputReport.genus;
  s << ", " << result.inputReport.components << " component(s)\n";
  for (const PreparationStep& step : result.steps)
    s << "step " << step.name << ": " << step.description << " (" << step.verticesBefore << " -> "
      << step.verticesAfter << " vertices)\n";
  for (const RepairAttempt& a : result.repairAttempts) {
    s << "  tried " << a.method;
    if (a.method == "alpha wrap") s << " (alpha " << a.alpha << ", offset " << a.offset << ")";
    s << ": " << a.vertices << " vertices, " << a.components << " component(s)";
    if (a.genus) s << ", genus " << *a.genus;
    s << ". " << a.outcome << "\n";
  }
  const SurfaceDeviation& d = result.deviation;
  s << "deviation from input (two-sided, " << d.twoSided.count << " samples): mean " << d.twoSided.mean << ", 95th "
    << d.twoSided.percentile95 << ", max " << d.twoSided.max << " mesh units = mean " << 100.0 * d.meanRelative()
    << " %, 95th " << 100.0 * d.percentile95Relative() << " %, max " << 100.0 * d.maxRelative()
    << " % of the bounding-box diagonal " << d.referenceDiagonal << "\n";
  s << "result: " << (result.resultReport.validGenus0 ? "valid genus 0" : "not valid") << ", "
    << result.resultReport.vertices << " vertices, " << result.resultReport.faces << " faces";
  return s.str();
}

}  // namespace ms
