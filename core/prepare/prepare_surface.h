#pragma once
// The whole preparation of a real scan into an analysable surface:
//   check -> (valid, outward and nothing asked: return the input unchanged)
//         -> close, clean and repair to genus 0 (genus_repair.h)
//         -> isotropic remeshing to an edge length (optional) -> simplification to a vertex count
//            (optional) -> final check; the deviation of the result from the input is measured.
// An invalid but closed, manifold input that is to be simplified is simplified before the repair
// (decimation keeps the topology; the repair is then faster) and once more after it.
#include <optional>
#include <string>
#include <vector>

#include "core/common/progress.h"
#include "core/mesh/triangle_mesh.h"
#include "core/prepare/genus_repair.h"
#include "core/prepare/surface_deviation.h"
#include "core/topology/topology_check.h"

namespace ms {

struct PreparationOptions {
  std::optional<int> targetVertices;       // simplify (quadric decimation) to this many vertices
  std::optional<double> targetEdgeLength;  // isotropic remeshing first, in mesh units
  GenusRepairOptions repair;
  double maxNormalFlipDegrees = 60.0;      // simplification: see SimplifyOptions
  int remeshIterations = 3;                // see RemeshOptions
};

struct PreparationStep {
  std::string name;         // "repair", "remesh", "simplify", "pass through"
  std::string description;  // what was done, as a sentence
  int verticesBefore = 0;
  int verticesAfter = 0;
};

struct PreparationResult {
  TriangleMesh mesh;
  bool changed = false;  // false: `mesh` is bit-identical to the input
  TopologyReport inputReport;
  TopologyReport resultReport;
  std::vector<PreparationStep> steps;
  std::vector<RepairAttempt> repairAttempts;  // empty when no repair was needed
  SurfaceDeviation deviation;                 // result vs input; all zero when unchanged
  int verticesBefore = 0;
  int verticesAfter = 0;
};

// Throws InvalidInputError with the reason when no valid genus-0 surface can be reached.
PreparationResult prepareSurface(const TriangleMesh& mesh, const PreparationOptions& options = {},
                                 const Progress& progress = {});

// A readable multi-line report (for the CLI and the GUI), no trailing newline.
std::string describePreparation(const PreparationResult& result);

}  // namespace ms
