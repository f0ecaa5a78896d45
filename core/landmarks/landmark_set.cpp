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

const std::string& LandmarkTemplate::description(int index) const {
  static const std::string none;
  return index >= 0 && index < static_cast<int>(descriptions.size()) ? descriptions[static_cast<size_t>(index)] : none;
}

bool LandmarkTemplate::isMidplane(int index) const {
  return index >= 0 && index < static_cast<int>(midplane.size()) && midplane[static_cast<size_t>(index)];
}

void LandmarkTemplate::padDetails() {
  descriptions.resize(names.size());
  midplane.resize(names.size(), false);
}

void LandmarkTemplate::insert(int index, const std::string& name, const std::string& description, bool onMidplane) {
  padDetails();
  const auto at = static_cast<std::ptrdiff_t>(std::clamp(index, 0, size()));
  names.insert(names.begin() + at, name);
  descriptions.insert(descriptions.begin() + at, description);
  midplane.insert(midplane.begin() + at, onMidplane);
}

void LandmarkTemplate::erase(int index) {
  if (index < 0 || index >= size()) return;
  padDetails();
  const std::string name = names[static_cast<size_t>(index)];
  names.erase(names.begin() + index);
  descriptions.erase(descriptions.begin() + index);
  midplane.erase(midplane.begin() + index);
  for (auto it = directions.begin(); it != directions.end();) it = it->second == name ? directions.erase(it) : std::next(it);
}

void LandmarkTemplate::move(int from, int to) {
  if (from < 0 || from >= size() || to < 0 || to >= size() || from == to) return;
  padDetails();
  const std::string name = names[static_cast<size_t>(from)], text = descriptions[static_cast<size_t>(from)];
  const bool flag = midplane[static_cast<size_t>(from)];
  const std::map<std::string, std::string> keptDirections = directions;
  erase(from);
  insert(to, name, text, flag);
  directions = keptDirections;
}

void LandmarkTemplate::rename(int index, const std::string& newName) {
  if (index < 0 || index >= size()) return;
  std::string& name = names[static_cast<size_t>(index)];
  for (auto& [direction, landmark] : directions)
    if (landmark == name) landmark = newName;
  name = newName;
}

std::vector<std::string> landmarkTemplateProblems(const LandmarkTemplate& landmarkTemplate) {
  std::vector<std::string> problems;
  std::map<std::string, int> seen;
  for (size_t i = 0; i < landmarkTemplate.names.size(); ++i) {
    const std::string& name = landmarkTemplate.names[i];
    if (name.empty()) problems.push_back("landmark " + std::to_string(i + 1) + " has an empty name");
    else if (++seen[name] == 2) problems.push_back("landmark name '" + name + "' appears more than once");
  }
  if (landmarkTemplate.descriptions.size() > landmarkTemplate.names.size() ||
      landmarkTemplate.midplane.size() > landmarkTemplate.names.size())
    problems.push_back("the template has more descriptions or midplane flags than landmarks");
  const std::vector<std::string>& known = landmarkDirectionNames();
  for (const auto& [direction, landmark] : landmarkTemplate.directions) {
    if (std::find(known.begin(), known.end(), direction) == known.end())
      problems.push_back("direction '" + direction + "' is not one of " + joinQuoted(known));
    if (landmarkTemplate.indexOf(landmark) < 0)
      problems.push_back("direction '" + direction + "' names the landmark '" + landmark + "', which is not in the template");
  }
  return problems;
}

void validateLandmarkTemplate(const LandmarkTemplate& landmarkTemplate, const std::string& context) {
  const std::vector<std::string> problems = landmarkTemplateProblems(landmarkTemplate);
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
