#pragma once
// Joining the components of a closed surface into one: each extra component is connected to the
// main (largest-area) one by a short triangular tube between their closest faces (a connected sum,
// so the genus is the sum of the components' genera). For separate pieces of one specimen (a
// skull scanned as several bones) this keeps every input vertex where removing pieces would not.
#include <vector>

#include "core/common/progress.h"
#include "core/mesh/triangle_mesh.h"

namespace ms {

struct ComponentBridge {
  int component = 0;           // id in triangleComponents order
  Vec3 from = Vec3::Zero();    // centre of the removed face on the component
  Vec3 to = Vec3::Zero();      // centre of the removed face on the main component
  double length = 0.0;         // |to - from|, mesh units
};

struct ComponentBridgingResult {
  TriangleMesh mesh;  // same vertices as the input; 2 faces removed and 6 added per bridge
  std::vector<ComponentBridge> bridges;
};

// Every component must be closed and consistently oriented (throws InvalidInputError otherwise).
ComponentBridgingResult bridgeComponents(const TriangleMesh& mesh, const Progress& progress = {});

}  // namespace ms
