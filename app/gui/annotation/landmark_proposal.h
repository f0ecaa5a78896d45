#pragma once
// Proposing an unannotated specimen's landmarks. Before any analysis run: align an annotated
// specimen's surface to it (centroid, size, principal axes, then iterative closest points, a
// similarity fit each step) and put the annotated landmarks, carried along, onto the new surface
// (exact closest surface points). After a run: through the consistent parameterization (below).
// The results are proposals: the user accepts or moves them.
#include <optional>
#include <vector>

#include <Eigen/Core>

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

// After a run: the consensus landmarks c_j (Specht et al. 2007, step 3: where every annotated
// specimen's rotated landmark images g_i(f_i(l_ij)) gather on the sphere) pulled back onto the
// unannotated specimen through its own conformal map f (the run's map: zero mass centre, so it is
// fixed up to a rotation). The rotation g is the least-squares fit (Kabsch) of the initial guesses'
// images f(guess_j) onto c_j; each proposal is then f^-1(g^T c_j), the point of the surface whose
// image is there (the sphere triangle containing it, same barycentric weights on the surface).
struct SphereProposalResult {
  SpecimenPoints points;  // Proposed where a consensus point exists, Missing elsewhere
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // g
  double guessResidualRad = 0.0;  // mean angle between g f(guess_j) and c_j (how well the guesses fit)
  double meanShift = 0.0;         // mean distance between a guess and its refined proposal (surface units)
};

// surfaceOnSphere: f(v) per vertex of `surface` (unit vectors, same order); consensus: c_j in
// template order (nullopt where the run has none); guesses: initial points on `surface` (e.g.
// proposeByAlignment's), at least two present where a consensus point exists, not all on one great
// circle's pair of antipodes. Throws InvalidInputError otherwise.
SphereProposalResult proposeThroughSphere(const TriangleMesh& surface, const std::vector<Vec3>& surfaceOnSphere,
                                          const std::vector<std::optional<Vec3>>& consensus,
                                          const SpecimenPoints& guesses);

}  // namespace ms::gui
