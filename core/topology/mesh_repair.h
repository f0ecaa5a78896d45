#pragma once
// Explicit repairs of a triangle mesh. Each one runs only when asked and is reported with its
// counts; nothing is changed silently. Handles (genus > 0) are not repaired: no option here
// removes them, and the check of the result reports them.
#include <string>
#include <vector>

#include "core/common/progress.h"
#include "core/mesh/triangle_mesh.h"

namespace ms {

// Repairs run in the order of the fields below. All are off by default.
struct MeshRepairOptions {
  bool dropDegenerateFaces = false;       // zero area (see degenerateAreaRelative) or a repeated vertex
  bool dropDuplicateFaces = false;        // later faces with the vertex set of an earlier face
  bool keepLargestComponent = false;      // most faces; ties: the component with the lowest face index
  bool orient = false;                    // consistent per patch (BFS flipping), outward per closed patch
  bool dropUnreferencedVertices = false;  // vertices no face uses
  double degenerateAreaRelative = 1e-12;  // as TopologyCheckOptions::degenerateAreaRelative

  static MeshRepairOptions all() { return {true, true, true, true, true}; }
  bool any() const {
    return dropDegenerateFaces || dropDuplicateFaces || keepLargestComponent || orient || dropUnreferencedVertices;
  }
};

struct MeshRepairChange {
  std::string repair;       // the CLI option name: "drop-degenerate", "largest-component", "orient", ...
  int count = 0;            // faces or vertices changed, as the description says; 0 when nothing was to do
  std::string description;  // a sentence with the counts
};

struct MeshRepairResult {
  TriangleMesh mesh;
  std::vector<MeshRepairChange> changes;  // in the order applied, at least one per requested repair
  std::vector<std::string> warnings;      // what a requested repair could not do, as sentences
  std::vector<int> originalVertex;        // per output vertex, its index in the input
  std::vector<int> originalFace;          // per output face, its index in the input
};

// Throws InvalidInputError when a face refers to a vertex that does not exist.
MeshRepairResult repairMesh(const TriangleMesh& mesh, const MeshRepairOptions& options,
                            const Progress& progress = {});

}  // namespace ms
