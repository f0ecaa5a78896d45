#pragma once
// What a finished run offers for proposing an unannotated specimen's landmarks through the
// consistent parameterization (landmark_proposal.h, proposeThroughSphere): the consensus c_j of
// the run and the specimen's own conformal map f (the run's, or computed now with the run's
// options and conformal-map cache when the run did not map this surface). Qt-free.
#include <optional>
#include <string>
#include <vector>

#include "core/common/progress.h"
#include "core/mesh/triangle_mesh.h"

namespace ms {
class ProjectAnalysis;
}

namespace ms::gui {

struct SphereProposalInputs {
  std::vector<std::optional<Vec3>> consensus;  // c_j in template order
  std::vector<Vec3> surfaceOnSphere;           // f(v) per vertex of the surface
  bool mapFromRun = false;                     // the run's own map of this surface (else computed now)
};

// Null when the run cannot help: it has no consensus, or its landmark names differ from
// `landmarkNames` (the template changed since). Throws what the conformal map throws
// (InvalidInputError, NumericalError) and CancelledError.
std::optional<SphereProposalInputs> sphereProposalInputs(const ProjectAnalysis& analysis, const std::string& specimenId,
                                                         const TriangleMesh& surface,
                                                         const std::vector<std::string>& landmarkNames,
                                                         const Progress& progress = {});

}  // namespace ms::gui
