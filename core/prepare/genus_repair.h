#pragma once
// Closing, cleaning and topology repair to one closed, manifold, outward-oriented genus-0 surface,
// choosing the smallest change that works. Candidates, in order of increasing change:
//   1. flip the orientation (an inward-oriented but otherwise valid surface);
//   2. keep the largest component (the other components are closed debris), then cut its handles
//      (handle_cutting.h) if it has any;
//   3. join the components by tubes (component_bridging.h), then cut handles;
//   4. for one component: cut its handles;
//   5. alpha-wrap (see alpha_wrap.h) with an increasing alpha/offset schedule: a larger alpha
//      bridges wider tunnels and handles; the first wrap that is genus 0 is kept.
// Every candidate tried is recorded, with its outcome, so nothing is fixed silently.
#include <optional>
#include <string>
#include <vector>

#include "core/common/progress.h"
#include "core/mesh/triangle_mesh.h"
#include "core/prepare/alpha_wrap.h"
#include "core/prepare/handle_cutting.h"
#include "core/prepare/surface_deviation.h"

namespace ms {

struct WrapScheduleEntry {
  double alphaRelative = 0.0;   // fraction of the bounding-box diagonal
  double offsetRelative = 0.0;  // fraction of the bounding-box diagonal
};

// alpha grows by ~1.6x per step (diag/150 ... diag/10); offset grows more slowly, since it is the
// deviation floor. Documented in docs/prepare.md with the finch-skull measurements behind it.
std::vector<WrapScheduleEntry> defaultWrapSchedule();

struct GenusRepairOptions {
  std::vector<WrapScheduleEntry> wrapSchedule = defaultWrapSchedule();
  // A candidate whose mean two-sided deviation exceeds this fraction of the diagonal is refused
  // (the repair would change the shape too much to call it the same specimen).
  double maxMeanDeviationRelative = 0.005;
  bool allowKeepLargestComponent = true;
  bool allowHandleCutting = true;
  bool allowComponentBridging = true;
  HandleCuttingOptions handleCutting;
};

struct RepairAttempt {
  std::string method;  // "flip orientation", "keep largest component", "cut handles", "bridge components", "alpha wrap"
                       // (and combinations such as "keep largest component, cut handles")
  double alpha = 0.0, offset = 0.0;  // mesh units, alpha wrap only
  int vertices = 0;
  int components = 0;
  std::optional<int> genus;
  bool validGenus0 = false;
  std::optional<double> meanDeviationRelative;  // measured when the candidate is valid
  bool accepted = false;
  std::string outcome;  // a sentence: why accepted or refused
};

struct GenusRepairResult {
  TriangleMesh mesh;
  std::vector<RepairAttempt> attempts;  // in the order tried; the last accepted one produced `mesh`
  SurfaceDeviation deviation;           // of `mesh` from the input
  std::string summary;                  // one sentence naming the change made
};

// For an input that is not already a valid, outward-oriented genus-0 surface. Throws
// InvalidInputError naming the last candidate's problem when no candidate is acceptable.
GenusRepairResult repairToGenus0(const TriangleMesh& mesh, const GenusRepairOptions& options = {},
                                 const Progress& progress = {});

}  // namespace ms
