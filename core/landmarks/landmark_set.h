#pragma once
// Landmark names of a study (the template) and the landmarks of one specimen.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/mesh/surface_point.h"
#include "core/mesh/triangle_mesh.h"

namespace ms {

// The anatomical directions a template may name, e.g. for camera presets:
// "anterior" -> the anterior-most landmark.
inline const std::vector<std::string>& landmarkDirectionNames() {
  static const std::vector<std::string> names{"anterior", "posterior", "superior", "inferior", "left", "right"};
  return names;
}

// The ordered, unique landmark names of a study. Order is the order of every analysis output.
// Descriptions and midplane flags run parallel to `names`; they may be shorter (a template built
// from names only): a landmark without an entry has no description and is not on the midplane.
struct LandmarkTemplate {
  std::vector<std::string> names;
  std::vector<std::string> descriptions;  // what the landmark is, for the annotator ("most anterior point of ...")
  std::vector<bool> midplane;             // lies on the mid-sagittal plane (unpaired)
  // Direction name (one of landmarkDirectionNames()) -> the landmark lying furthest that way.
  std::map<std::string, std::string> directions;

  int size() const { return static_cast<int>(names.size()); }
  // Index of `name`, or -1 when the template has no such landmark.
  int indexOf(const std::string& name) const;
  const std::string& description(int index) const;  // "" when none
  bool isMidplane(int index) const;
  // descriptions and midplane padded to size() (what the editing functions below keep).
  void padDetails();

  // Editing keeps the parallel vectors and the directions consistent.
  void insert(int index, const std::string& name, const std::string& description = {}, bool onMidplane = false);
  void erase(int index);  // directions naming it are dropped
  void move(int from, int to);
  void rename(int index, const std::string& newName);  // directions follow
};

// Every empty or duplicate name, details longer than the names, unknown direction names and
// directions naming no template landmark, as sentences (empty: valid).
std::vector<std::string> landmarkTemplateProblems(const LandmarkTemplate& landmarkTemplate);

// Throws InvalidInputError naming every problem above (`context` names the source, e.g. a file).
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
