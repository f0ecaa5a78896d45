#pragma once
// The files of the `run` output folder (internal to core/pipeline), written by the batch run as
// the specimens finish and by writeRunOutputFolder from results kept in memory.
#include <filesystem>

#include <nlohmann/json.hpp>

#include "core/pipeline/project_analysis.h"

namespace ms::pipeline {

// Creates `staging`/spheres and `staging`/remesh.
void createSpecimenFolders(const std::filesystem::path& staging);

// spheres/<id>.ply (h_i(M_i): the surface's triangles on the flow's vertices) and remesh/<id>.ply;
// their write times are added to specimen.seconds when `seconds` is given.
void writeSpecimenFiles(const std::filesystem::path& staging, const SpecimenResults& specimen,
                        StageSeconds* seconds = nullptr);

// consensus.csv: name,x,y,z of the consensus landmarks on the sphere.
void writeConsensusFile(const std::filesystem::path& staging, const ProjectResults& results);

}  // namespace ms::pipeline
