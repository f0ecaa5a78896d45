#include "core/project/specimen_landmarks.h"

#include "core/common/errors.h"
#include "core/landmarks/landmark_io.h"

namespace ms {
namespace {

std::string context(const SpecimenEntry& specimen) {
  return "specimen '" + specimen.id + "' (" + specimen.landmarks.string() + ")";
}

}  // namespace

LandmarkList loadSpecimenLandmarkList(const SpecimenEntry& specimen, const LandmarkTemplate& landmarkTemplate) {
  if (specimen.landmarks.empty())
    throw InvalidInputError("specimen '" + specimen.id + "' has no landmark file.");
  LandmarkList list = readLandmarks(specimen.landmarks);
  alignToTemplate(list, landmarkTemplate, context(specimen));  // throws naming unknown / duplicate names
  return list;
}

std::vector<std::optional<Vec3>> loadSpecimenLandmarks(const SpecimenEntry& specimen,
                                                       const LandmarkTemplate& landmarkTemplate) {
  return alignToTemplate(loadSpecimenLandmarkList(specimen, landmarkTemplate), landmarkTemplate, context(specimen));
}

}  // namespace ms
