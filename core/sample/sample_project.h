#pragma once
// The bundled sample: a small, deterministic project of synthetic braincase-like closed surfaces
// in two groups, so that every step of the pipeline can be tried without real data.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/common/progress.h"
#include "core/landmarks/landmark_set.h"
#include "core/mesh/triangle_mesh.h"

namespace ms {

struct SampleOptions {
  int specimensPerGroup = 4;  // groups "A" and "B"
  int meshLevel = 5;          // icosphere level of every surface: 10,242 vertices at 5
  std::uint64_t seed = 20070101;  // individual variation and poses (splitmix64)
};

struct SampleResult {
  std::filesystem::path projectFile;           // <dir>/project.json
  std::vector<std::filesystem::path> meshes;   // in specimen order
  std::vector<std::filesystem::path> landmarkFiles;
};

// Writes <dir>/project.json, <dir>/meshes/<id>.ply (binary PLY) and <dir>/landmarks/<id>.csv
// (one specimen's landmarks as .mrk.json, to exercise another reader). Byte-identical on reruns with
// the same options. `dir` must not exist or be empty (InvalidInputError otherwise).
SampleResult writeSampleProject(const std::filesystem::path& dir, const SampleOptions& options = {},
                                const Progress& progress = {});

// The seven sample landmark names, in template order.
std::vector<std::string> sampleLandmarkNames();
// The sample's template: those names, each described, the three unpaired ones on the midplane, and
// the anterior/posterior/superior/left/right directions (the braincase frame: +x anterior, +y left, +z superior).
LandmarkTemplate sampleLandmarkTemplate();

}  // namespace ms
