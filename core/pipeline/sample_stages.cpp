#include "core/pipeline/sample_stages.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/correspondence/sphere_geometry.h"
#include "core/mesh/icosphere.h"
#include "core/mesh/surface_point.h"
#include "core/pipeline/parallel_specimens.h"
#include "core/pipeline/specimen_stages.h"

namespace ms::pipeline {

void chooseSampleKernelWidth(SampleAlignment& alignment, const std::vector<const SpecimenResults*>& mapped,
                             const ProjectSettings& settings, const SphereLddmmOptions& lddmm, int workers,
                             const Progress& progress) {
  const std::vector<Vec3>& consensus = alignment.procrustes.consensus;
  alignment.kernelSelection.reset();
  alignment.kernelWidthFromSettings = settings.kernelWidth.has_value();
  if (settings.kernelWidth) {
    alignment.kernelWidth = *settings.kernelWidth;
    alignment.kernelWidthSource = "settings.kernel_width";
    return;
  }
  if (lddmm.kernelWidth) {
    alignment.kernelWidth = *lddmm.kernelWidth;
    alignment.kernelWidthSource = "fixed by the caller";
    return;
  }
  if (settings.kernelSelection == ProjectSettings::KernelSelection::NearestNeighbourRule) {
    alignment.kernelWidth = defaultSphereKernelWidth(consensus, lddmm.kernelWidthFactor);
    alignment.kernelWidthSource = "settings.kernel_selection nearest_neighbour_rule: 2 x median nearest-neighbour "
                                  "chordal distance of the consensus";
    return;
  }
  const auto start = std::chrono::steady_clock::now();
  KernelSelectionOptions options;
  options.lddmm = lddmm;
  std::vector<SpecimenLandmarkPairs> pairs;
  for (size_t k = 0; k < mapped.size(); ++k) {
    SpecimenFlow inputs = flowInputs(*mapped[k], alignment.procrustes.rotations[k], consensus, 0.0);
    pairs.push_back({std::move(inputs.sources), std::move(inputs.targets)});
  }
  const ParallelFor onWorkers = [&](int count, const std::function<void(int)>& job) {
    forEachSpecimen(count, workers, {}, "kernel selection", [&](int i, const Progress&) { job(i); });
  };
  KernelSelection selection = selectKernelWidth(pairs, consensus, options, onWorkers, progress);
  selection.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  alignment.kernelWidth = selection.width;
  alignment.kernelWidthSource = "settings.kernel_selection cross_validation: the candidate width with the smallest "
                                "hold-out prediction error of the landmarks on the sphere";
  alignment.kernelSelection = std::move(selection);
}

void refineSample(const std::vector<SpecimenResults*>& specimens, const TriangleMesh& samplingSphere,
                  const std::vector<Vec3>& consensus, int iterations, int workers, const Progress& progress) {
  GroupwiseRefinementOptions options;
  options.iterations = iterations;
  // The semilandmarks of the energy are a level of the sampling sphere (its first vertices), and
  // the field's centres stay coarser than them (at least 4x fewer).
  const int samplingLevel = icosphereLevelOfVertexCount(samplingSphere.vertexCount());
  const int slidingLevel = std::min(options.slidingLevel, samplingLevel);
  const int slidingCount = icosphereVertexCount(slidingLevel);
  options.basisLevel = std::max(0, std::min(options.basisLevel, slidingLevel - 1));
  const SlidingField basis = makeSlidingField(consensus, options);
  const size_t n = specimens.size();
  std::vector<SpecimenRefinement> refined(n);
  std::vector<std::vector<Vec3>> reached(n);  // the exact landmark images, moved with every step
  for (size_t i = 0; i < n; ++i) {
    refined[i].mapped = specimens[i]->flow->mapped;
    refined[i].remesh = *specimens[i]->remesh;
    reached[i] = specimens[i]->flow->lddmm.reached;
  }
  std::vector<const std::vector<std::optional<Vec3>>*> landmarks(n);
  for (size_t i = 0; i < n; ++i) landmarks[i] = &specimens[i]->input.landmarkPositions;
  const std::vector<size_t> common = commonLandmarks(landmarks);
  std::vector<const std::vector<Vec3>*> remeshes(n);
  for (size_t i = 0; i < n; ++i) remeshes[i] = &refined[i].remesh.remesh.vertices;
  for (int iteration = 0; iteration < iterations; ++iteration) {
    const Progress p = progress.sub(iteration / static_cast<double>(iterations), (iteration + 1.0) / iterations);
    p.step(0.0, "refinement: bending energy against the mean");
    const RefinementMean mean = refinementMean(remeshes, options.procrustesIterations);
    for (size_t i = 0; i < n; ++i) refined[i].distanceToMean.push_back(mean.distances[i]);
    // One energy from this iteration's remeshes, before any specimen moves.
    const BendingEnergy energy = bendingEnergyAgainstMean(mean, landmarks, common, slidingCount, options.smoothing, workers, p);
    forEachSpecimen(static_cast<int>(n), workers, p.sub(0.2, 1.0), "refinement", [&](int i, const Progress& sp) {
      const SpecimenResults& s = *specimens[i];
      std::vector<Vec3> fixed;
      for (size_t j : common) fixed.push_back(*(*landmarks[i])[j]);
      RefinementStep step = refineSpecimenStep(s.input.surface, refined[i].mapped, *remeshes[i], fixed, energy,
                                               samplingSphere, basis, options, sp);
      refined[i].bendingEnergy.emplace_back(step.energyBefore, step.energyAfter);
      if (!step.accepted) return;
      refined[i].mapped = std::move(step.sphere);
      refined[i].remesh.remesh = std::move(step.resampled.remesh);
      refined[i].remesh.fallbackPoints = step.resampled.fallbackPoints;
      refined[i].remesh.maxFallbackDistance = step.resampled.maxFallbackDistance;
      refined[i].remesh.skippedSphereTriangles = step.resampled.skippedTriangles;
      flowSlidingField(step.field, -1.0, step.flowSteps, reached[i]);
      ++refined[i].acceptedSteps;
    });
  }
  const RefinementMean final = refinementMean(remeshes, options.procrustesIterations);
  for (size_t i = 0; i < n; ++i) {
    SpecimenResults& s = *specimens[i];
    SpecimenRefinement& r = refined[i];
    r.distanceToMean.push_back(final.distances[i]);
    std::vector<Vec3> rotated(s.map->sphere.size());
    for (size_t v = 0; v < rotated.size(); ++v) rotated[v] = (s.flow->rotation * s.map->sphere[v]).normalized();
    r.folds = measureSphereFolds(s.input.surface.triangles, rotated, r.mapped);
    for (size_t k = 0; k < reached[i].size(); ++k)
      r.landmarkResidual = std::max(r.landmarkResidual, sphere::geodesicDistance(reached[i][k], s.flow->targets[k]));
    for (size_t j = 0, k = 0; j < s.input.landmarkPoints.size(); ++j) {
      const auto& point = s.input.landmarkPoints[j];
      if (!point) continue;
      const Vec3 image = evaluateSurfacePoint(s.input.surface, r.mapped, *point).normalized();
      r.meshLandmarkResidual = std::max(r.meshLandmarkResidual, sphere::geodesicDistance(image, s.flow->targets[k++]));
    }
    s.refinement = std::move(r);
  }
}

}  // namespace ms::pipeline
