#include "core/landmarks/landmark_set.h"

#include <algorithm>
#include <map>

#include "core/common/errors.h"

namespace ms {
namespace {

std::string joinQuoted(const std::vector<std::string>& names) {
  std::string joined;
  for (size_t i = 0; i < names.size(); ++i) joined += (i ? ", '" : "'") + names[i] + "'";
  return joined;
}

}  // namespace

int LandmarkTemplate::indexOf(const std::string& name) const {
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

void validateLandmarkTemplate(const LandmarkTemplate& landmarkTemplate, const std::string& context) {
  std::vector<std::string> problems;
  std::map<std::string, int> seen;
  for (size_t i = 0; i < landmarkTemplate.names.size(); ++i) {
    const std::string& name = landmarkTemplate.names[i];
    if (name.empty()) problems.push_back("landmark " + std::to_string(i + 1) + " has an empty name");
    if (seen[name]++ == 1 && !name.empty()) problems.push_back("landmark name '" + name + "' appears more than once");
  }
  if (problems.empty()) return;
  std::string message = context + ": ";
  for (size_t i = 0; i < problems.size(); ++i) message += (i ? "; " : "") + problems[i];
  throw InvalidInputError(message + ".");
}

int LandmarkSet::presentCount() const {
  return static_cast<int>(std::count_if(entries.begin(), entries.end(), [](const auto& e) { return e.has_value(); }));
}

LandmarkList toLandmarkList(const LandmarkSet& set, const LandmarkTemplate& landmarkTemplate) {
  if (set.size() != landmarkTemplate.size())
    throw InvalidInputError("A landmark set of " + std::to_string(set.size()) + " entries does not match the template of " +
                            std::to_string(landmarkTemplate.size()) + " names.");
  LandmarkList list;
  list.reserve(set.entries.size());
  for (size_t i = 0; i < set.entries.size(); ++i) {
    NamedLandmark landmark{landmarkTemplate.names[i], std::nullopt};
    if (set.entries[i]) landmark.position = set.entries[i]->position;
    list.push_back(landmark);
  }
  return list;
}

std::vector<std::optional<Vec3>> alignToTemplate(const LandmarkList& list, const LandmarkTemplate& landmarkTemplate,
                                                 const std::string& context) {
  std::vector<std::optional<Vec3>> aligned(landmarkTemplate.names.size());
  std::vector<bool> filled(landmarkTemplate.names.size(), false);
  std::vector<std::string> unknown, duplicated;
  for (const NamedLandmark& landmark : list) {
    const int index = landmarkTemplate.indexOf(landmark.name);
    if (index < 0) {
      unknown.push_back(landmark.name);
      continue;
    }
    if (filled[static_cast<size_t>(index)]) {
      duplicated.push_back(landmark.name);
      continue;
    }
    filled[static_cast<size_t>(index)] = true;
    aligned[static_cast<size_t>(index)] = landmark.position;
  }
  if (unknown.empty() && duplicated.empty()) return aligned;
  std::string message = context + ": ";
  if (!unknown.empty())
    message += "landmark" + std::string(unknown.size() > 1 ? "s " : " ") + joinQuoted(unknown) +
               (unknown.size() > 1 ? " are" : " is") + " not in the project's landmark template";
  if (!duplicated.empty())
    message += std::string(unknown.empty() ? "" : "; ") + "landmark" + (duplicated.size() > 1 ? "s " : " ") +
               joinQuoted(duplicated) + " given more than once";
  throw InvalidInputError(message + ".");
}

}  // namespace ms
