#pragma once
// Proposing an unannotated specimen's landmarks before any analysis run: align an annotated
// specimen's surface to it (centroid, size, principal axes, then iterative closest points, a
// similarity fit each step) and put the annotated landmarks, carried along, onto the new surface
// (exact closest surface points). The results are proposals: the user accepts or moves them.
#include "app/gui/annotation/landmark_points.h"
#include "core/common/progress.h"

namespace ms::gui {

struct ProposalOptions {
  int samplePoints = 1500;  // surface vertices used per ICP step (evenly strided)
  int iterations = 30;      // per start; the best of the principal-axis sign choices is refined
};

struct ProposalResult {
  SpecimenPoints points;        // Proposed where the source had a point, Missing elsewhere
  double rmsDistance = 0.0;     // surface-to-surface RMS distance after alignment (target units)
  double scale = 1.0;           // the fitted size ratio target / source
};

// `source` with its landmarks `sourcePoints` (placed or proposed ones are carried) onto `target`.
// Throws InvalidInputError when the source has no landmark or a mesh is empty; CancelledError.
ProposalResult proposeByAlignment(const TriangleMesh& source, const SpecimenPoints& sourcePoints,
                                  const TriangleMesh& target, const ProposalOptions& options = {},
                                  const Progress& progress = {});

}  // namespace ms::gui
