#pragma once
// The sample-wide steps of the run pipeline beside the spherical Procrustes (internal to
// core/pipeline; docs/correspondence.md): the kernel width of every specimen's LDDMM (step 3b)
// and the optional group-wise refinement of the remeshes (step 6b).
#include <vector>

#include "core/common/progress.h"
#include "core/correspondence/groupwise_refinement.h"
#include "core/correspondence/kernel_selection.h"
#include "core/pipeline/specimen_results.h"
#include "core/project/project.h"

namespace ms::pipeline {

// Sets alignment.kernelWidth (and its source, and the selection when made): settings.kernel_width
// if set, else `fixedWidth` (the caller's SphereLddmmOptions::kernelWidth) if set, else the
// nearest-neighbour rule or the hold-out selection (kernel_selection.h) over `mapped`, whose k-th
// specimen has alignment.procrustes.rotations[k]. Selection shootings run on `workers` threads.
void chooseSampleKernelWidth(SampleAlignment& alignment, const std::vector<const SpecimenResults*>& mapped,
                             const ProjectSettings& settings, const SphereLddmmOptions& lddmm, int workers,
                             const Progress& progress);

// Step 6b: `iterations` of the group-wise refinement over `specimens` (corresponded, with their
// surfaces, maps and flows kept): fills every specimen's `refinement`. Steps run on `workers`
// threads; the result does not depend on their number.
void refineSample(const std::vector<SpecimenResults*>& specimens, const TriangleMesh& samplingSphere,
                  const std::vector<Vec3>& consensus, int iterations, int workers, const Progress& progress);

}  // namespace ms::pipeline
