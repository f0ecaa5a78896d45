#pragma once
// Landmark names of a study (the template) and the landmarks of one specimen.
#include <optional>
#include <string>
#include <vector>

#include "core/mesh/surface_point.h"
#include "core/mesh/triangle_mesh.h"

namespace ms {

// The ordered, unique landmark names of a study. Order is the order of every analysis output.
struct LandmarkTemplate {
  std::vector<std::string> names;

  int size() const { return static_cast<int>(names.size()); }
  // Index of `name`, or -1 when the template has no such landmark.
  int indexOf(const std::string& name) const;
};

// Throws InvalidInputError naming every empty or duplicate name (`context` names the source, e.g. a file).
void validateLandmarkTemplate(const LandmarkTemplate& landmarkTemplate, const std::string& context = "landmark template");

// A landmark as read from a file: a name and a position in the mesh's coordinates, or no position
// when the file marks the landmark as missing.
struct NamedLandmark {
  std::string name;
  std::optional<Vec3> position;  // nullopt: missing
};
using LandmarkList = std::vector<NamedLandmark>;

// A landmark placed on a specimen's surface: the exact surface point and its 3D position.
struct PlacedLandmark {
  SurfacePoint surface;
  Vec3 position = Vec3::Zero();  // == evaluateSurfacePoint(mesh, surface)
};

// The landmarks of one specimen: one entry per template name, in template order; nullopt = missing.
struct LandmarkSet {
  std::vector<std::optional<PlacedLandmark>> entries;

  int size() const { return static_cast<int>(entries.size()); }
  int presentCount() const;
};

// The set as a list named after the template (missing entries stay missing), e.g. for writing.
LandmarkList toLandmarkList(const LandmarkSet& set, const LandmarkTemplate& landmarkTemplate);

// Positions of a list in template order. Names not in the template and duplicate names raise
// InvalidInputError naming them and `context` (e.g. the file); template names absent from the list
// come back as nullopt (missing).
std::vector<std::optional<Vec3>> alignToTemplate(const LandmarkList& list, const LandmarkTemplate& landmarkTemplate,
                                                 const std::string& context);

}  // namespace ms
