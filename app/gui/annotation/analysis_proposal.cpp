#include "app/gui/annotation/analysis_proposal.h"

#include "core/pipeline/conformal_map_cache.h"
#include "core/pipeline/project_analysis.h"
#include "core/pipeline/specimen_stages.h"

namespace ms::gui {

std::optional<SphereProposalInputs> sphereProposalInputs(const ProjectAnalysis& analysis, const std::string& specimenId,
                                                         const TriangleMesh& surface,
                                                         const std::vector<std::string>& landmarkNames,
                                                         const Progress& progress) {
  const ProjectResults& results = analysis.results();
  if (!results.alignment || results.landmarkNames != landmarkNames) return std::nullopt;
  SphereProposalInputs inputs;
  for (const Vec3& c : results.alignment->procrustes.consensus) inputs.consensus.push_back(c);
  const std::string hash = meshContentHash(surface);
  for (const SpecimenResults& s : results.specimens) {
    if (s.entry.id != specimenId || !s.map || s.meshHash != hash || s.map->sphere.size() != surface.vertices.size()) continue;
    inputs.surfaceOnSphere = s.map->sphere;
    inputs.mapFromRun = true;
    return inputs;
  }
  // Not mapped by the run (not annotated then): the same map the run would compute, cache first.
  SpecimenResults specimen;
  specimen.entry.id = specimenId;
  specimen.input.surface = surface;
  specimen.input.vertexCount = static_cast<int>(surface.vertices.size());
  specimen.meshHash = hash;
  ConformalMapCache cache;
  inputs.surfaceOnSphere = pipeline::mapSpecimenToSphere(specimen, {}, &cache, nullptr, progress).sphere;
  return inputs;
}

}  // namespace ms::gui
