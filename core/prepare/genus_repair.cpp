#include "core/prepare/genus_repair.h"

#include <iomanip>
#include <sstream>

#include "core/common/errors.h"
#include "core/prepare/component_bridging.h"
#include "core/prepare/handle_cutting.h"
#include "core/prepare/mesh_components.h"
#include "core/topology/topology_check.h"

namespace ms {
namespace {

std::string percent(double fraction) {
  std::ostringstream s;
  s << std::setprecision(3) << 100.0 * fraction << " %";
  return s.str();
}

void flipOrientation(TriangleMesh& mesh) {
  for (Triangle& t : mesh.triangles) std::swap(t[1], t[2]);
}

std::string firstProblem(const TopologyReport& report) {
  if (!report.problems.empty()) return report.problems.front();
  if (!report.outwardOriented) return "The surface is oriented inward.";
  return "The surface is not a valid genus-0 surface.";
}

class CandidateJudge {
public:
  CandidateJudge(const TriangleMesh& input, const GenusRepairOptions& options, GenusRepairResult& result)
      : input_(input), options_(options), result_(result) {}

  // Checks the candidate; accepts it when valid and close enough to the input.
  bool consider(TriangleMesh candidate, RepairAttempt attempt, const Progress& progress) {
    const TopologyReport report = checkTopology(candidate);
    attempt.vertices = candidate.vertexCount();
    attempt.components = report.components;
    attempt.genus = report.genus;
    attempt.validGenus0 = report.validGenus0 && report.outwardOriented;
    if (!attempt.validGenus0) {
      attempt.outcome = "Refused: " + firstProblem(report);
      result_.attempts.push_back(attempt);
      return false;
    }
    const SurfaceDeviation deviation = measureSurfaceDeviation(input_, candidate, progress);
    attempt.meanDeviationRelative = deviation.meanRelative();
    if (deviation.meanRelative() > options_.maxMeanDeviationRelative) {
      deviationTooLarge_ = true;
      attempt.outcome = "Refused: valid genus 0, but its mean deviation from the input, " +
                        percent(deviation.meanRelative()) + " of the bounding-box diagonal, exceeds the limit of " +
                        percent(options_.maxMeanDeviationRelative) + ".";
      result_.attempts.push_back(attempt);
      return false;
    }
    attempt.accepted = true;
    attempt.outcome = "Accepted: valid genus 0 with a mean deviation of " + percent(deviation.meanRelative()) +
                      " of the bounding-box diagonal.";
    result_.attempts.push_back(attempt);
    result_.mesh = std::move(candidate);
    result_.deviation = deviation;
    return true;
  }
  bool deviationTooLarge() const { return deviationTooLarge_; }
  void forgetDeviationRefusals() { deviationTooLarge_ = false; }

private:
  const TriangleMesh& input_;
  const GenusRepairOptions& options_;
  GenusRepairResult& result_;
  bool deviationTooLarge_ = false;
};

// Cuts the handles of a one-component candidate; records the attempt. True when accepted.
bool tryHandleCutting(const TriangleMesh& base, const std::string& before, const std::string& method,
                      CandidateJudge& judge, const GenusRepairOptions& options, GenusRepairResult& result,
                      const Progress& progress) {
  if (!options.allowHandleCutting) return false;
  const TopologyReport report = checkTopology(base);
  if (report.components != 1 || !report.genus || *report.genus == 0 || !report.consistentlyOriented) return false;
  RepairAttempt attempt;
  attempt.method = method;
  try {
    HandleCuttingResult cut = cutHandles(base, options.handleCutting, progress.sub(0.0, 0.8));
    if (signedVolume(cut.mesh) < 0.0) flipOrientation(cut.mesh);
    std::ostringstream s;
    if (!before.empty()) s << before << " ";
    s << "Cut " << cut.cuts.size() << " handle(s) along their shortest non-separating loops and capped the cuts (";
    for (size_t i = 0; i < cut.cuts.size(); ++i)
      s << (i ? "; " : "") << "loop of " << cut.cuts[i].loopVertices << " vertices, length " << cut.cuts[i].loopLength
        << ", at (" << cut.cuts[i].loopCentre.x() << ", " << cut.cuts[i].loopCentre.y() << ", "
        << cut.cuts[i].loopCentre.z() << ")";
    s << ").";
    if (judge.consider(std::move(cut.mesh), attempt, progress.sub(0.8, 1.0))) {
      result.summary = s.str();
      return true;
    }
  } catch (const InvalidInputError& e) {
    attempt.outcome = std::string("Refused: ") + e.what();
    result.attempts.push_back(attempt);
  }
  return false;
}

}  // namespace

std::vector<WrapScheduleEntry> defaultWrapSchedule() {
  return {{1.0 / 150, 1.0 / 4000}, {1.0 / 100, 1.0 / 3000}, {1.0 / 60, 1.0 / 2500}, {1.0 / 40, 1.0 / 2000},
          {1.0 / 25, 1.0 / 1500},  {1.0 / 15, 1.0 / 1000},  {1.0 / 10, 1.0 / 700}};
}

GenusRepairResult repairToGenus0(const TriangleMesh& mesh, const GenusRepairOptions& options, const Progress& progress) {
  if (mesh.triangles.empty()) throw InvalidInputError("Cannot repair a mesh without triangles.");
  GenusRepairResult result;
  CandidateJudge judge(mesh, options, result);
  progress.step(0.0, "checking topology");
  const TopologyReport input = checkTopology(mesh);

  if (input.validGenus0 && !input.outwardOriented) {
    TriangleMesh flipped = mesh;
    flipOrientation(flipped);
    RepairAttempt attempt;
    attempt.method = "flip orientation";
    if (judge.consider(std::move(flipped), attempt, progress.sub(0.0, 0.05))) {
      result.summary = "Flipped the orientation of every triangle (the surface was oriented inward).";
      return result;
    }
  }
  if (input.components > 1) {
    // Two ways to one component; both are tried and the one closer to the input is kept.
    GenusRepairResult byRemoval, byBridging;
    CandidateJudge removalJudge(mesh, options, byRemoval), bridgingJudge(mesh, options, byBridging);
    bool removed = false, bridged = false;
    if (options.allowKeepLargestComponent) {
      LargestComponentResult largest = keepLargestComponent(mesh);
      if (signedVolume(largest.mesh) < 0.0) flipOrientation(largest.mesh);
      std::ostringstream s;
      s << "Kept the largest of " << largest.componentsBefore << " components, removing "
        << largest.removedComponents << " (" << largest.removedTriangles << " triangles).";
      RepairAttempt attempt;
      attempt.method = "keep largest component";
      removed = removalJudge.consider(largest.mesh, attempt, progress.sub(0.0, 0.02));
      if (removed) byRemoval.summary = s.str();
      removed = removed || tryHandleCutting(largest.mesh, s.str(), "keep largest component, cut handles", removalJudge,
                                            options, byRemoval, progress.sub(0.02, 0.03));
    }
    if (options.allowComponentBridging) {
      RepairAttempt attempt;
      attempt.method = "bridge components";
      try {
        ComponentBridgingResult joined = bridgeComponents(mesh, progress.sub(0.03, 0.035));
        std::ostringstream s;
        s << "Joined " << joined.bridges.size() + 1 << " components by " << joined.bridges.size()
          << " triangular tube(s) between their closest faces (lengths";
        for (const ComponentBridge& b : joined.bridges) s << " " << b.length;
        s << " mesh units).";
        bridged = bridgingJudge.consider(joined.mesh, attempt, progress.sub(0.035, 0.04));
        if (bridged) byBridging.summary = s.str();
        bridged = bridged || tryHandleCutting(joined.mesh, s.str(), "bridge components, cut handles", bridgingJudge,
                                              options, byBridging, progress.sub(0.04, 0.05));
      } catch (const InvalidInputError& e) {
        attempt.outcome = std::string("Refused: ") + e.what();
        byBridging.attempts.push_back(attempt);
      }
    }
    if (removed && bridged) {
      const bool removalCloser = byRemoval.deviation.twoSided.mean <= byBridging.deviation.twoSided.mean;
      GenusRepairResult& other = removalCloser ? byBridging : byRemoval;
      other.attempts.back().accepted = false;
      other.attempts.back().outcome = "Valid, but not chosen: " + other.attempts.back().outcome.substr(10) +
                                      " The other way to one component deviates less.";
      if (!removalCloser) removed = false;
    }
    result.attempts = byRemoval.attempts;
    result.attempts.insert(result.attempts.end(), byBridging.attempts.begin(), byBridging.attempts.end());
    if (removed || bridged) {
      const GenusRepairResult& chosen = removed ? byRemoval : byBridging;
      result.mesh = chosen.mesh;
      result.deviation = chosen.deviation;
      result.summary = chosen.summary;
      return result;
    }
  }
  if (input.components == 1 &&
      tryHandleCutting(mesh, "", "cut handles", judge, options, result, progress.sub(0.0, 0.05)))
    return result;
  judge.forgetDeviationRefusals();  // only a wrap's deviation tells that wider wraps are futile
  const size_t steps = options.wrapSchedule.size();
  for (size_t i = 0; i < steps; ++i) {
    const double begin = 0.05 + 0.95 * static_cast<double>(i) / static_cast<double>(steps);
    const double end = 0.05 + 0.95 * static_cast<double>(i + 1) / static_cast<double>(steps);
    AlphaWrapOptions wrapOptions;
    wrapOptions.alphaRelative = options.wrapSchedule[i].alphaRelative;
    wrapOptions.offsetRelative = options.wrapSchedule[i].offsetRelative;
    AlphaWrapResult wrap = alphaWrapSurface(mesh, wrapOptions, progress.sub(begin, 0.5 * (begin + end)));
    RepairAttempt attempt;
    attempt.method = "alpha wrap";
    attempt.alpha = wrap.alpha;
    attempt.offset = wrap.offset;
    if (judge.consider(std::move(wrap.mesh), attempt, progress.sub(0.5 * (begin + end), end))) {
      std::ostringstream s;
      s << "Replaced the surface by its alpha wrap (alpha " << wrap.alpha << ", offset " << wrap.offset
        << " mesh units";
      if (wrap.removedComponents > 0) s << "; " << wrap.removedComponents << " separate wrapped pieces removed";
      s << ").";
      result.summary = s.str();
      return result;
    }
    // A larger alpha only moves the wrap further from the input.
    if (judge.deviationTooLarge()) break;
  }
  std::string reason = result.attempts.empty() ? "no repair was tried" : result.attempts.back().outcome;
  if (!result.attempts.empty() && result.attempts.back().method == "alpha wrap" && !judge.deviationTooLarge()) {
    std::ostringstream s;
    s << "even the widest alpha wrap tried (alpha " << result.attempts.back().alpha << ") was refused: " << reason;
    reason = s.str();
  }
  throw InvalidInputError("Could not reach a valid genus-0 surface: " + reason);
}

}  // namespace ms
