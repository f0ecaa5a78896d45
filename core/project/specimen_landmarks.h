#pragma once
// Loading one specimen's landmark file against the project's template.
#include <optional>
#include <vector>

#include "core/landmarks/landmark_set.h"
#include "core/project/project.h"

namespace ms {

// Reads the specimen's landmark file (any supported format) and returns the positions in template
// order (nullopt = missing). Throws FileError / ParseError from the reader, and InvalidInputError
// naming the specimen, the file and every name that is not in the template (or duplicated).
std::vector<std::optional<Vec3>> loadSpecimenLandmarks(const SpecimenEntry& specimen,
                                                       const LandmarkTemplate& landmarkTemplate);

// The same, keeping the file's names (for projectLandmarks), after the same name check.
LandmarkList loadSpecimenLandmarkList(const SpecimenEntry& specimen, const LandmarkTemplate& landmarkTemplate);

}  // namespace ms
