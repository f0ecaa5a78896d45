#include "core/project/project.h"

#include <cmath>
#include <cstdint>
#include <map>
#include <set>
#include <system_error>

#include "core/common/atomic_file.h"
#include "core/common/errors.h"
#include "core/common/text_location.h"
#include "core/landmarks/landmark_template_io.h"
#include "core/mesh/icosphere.h"

namespace ms {
namespace {

namespace fs = std::filesystem;

std::string quoted(const std::string& text) { return "'" + text + "'"; }

std::string specimenLabel(size_t index, const std::string& id) {
  return "specimen " + std::to_string(index + 1) + (id.empty() ? "" : " (" + quoted(id) + ")");
}

fs::path resolveAgainst(const fs::path& folder, const std::string& text) {
  if (text.empty()) return {};
  const fs::path path(text);
  return (path.is_absolute() ? path : folder / path).lexically_normal();
}

std::string relativeTo(const fs::path& folder, const fs::path& path) {
  if (path.empty()) return "";
  if (!path.is_absolute()) return path.generic_string();
  const fs::path relative = path.lexically_normal().lexically_relative(folder.lexically_normal());
  return relative.empty() ? path.generic_string() : relative.generic_string();
}

std::string jsonTypeName(const nlohmann::json& value) { return value.type_name(); }

// A value for a message: numbers and (shortened) strings as JSON text, anything else by its type.
std::string describe(const nlohmann::json& value) {
  if (value.is_number() || value.is_boolean() || value.is_null()) return value.dump();
  if (!value.is_string()) return "a JSON " + jsonTypeName(value);
  const std::string& text = value.get_ref<const std::string&>();
  constexpr size_t kMaxShown = 60;
  if (text.size() <= kMaxShown) return value.dump();
  const nlohmann::json start(text.substr(0, kMaxShown));  // may cut a UTF-8 sequence: dump replaces it
  return start.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + " (shortened)";
}

// Project files nest 4 levels (plus what unknown settings hold); deeper input is refused before
// anything recurses over it (copying, dumping).
constexpr int kMaxJsonDepth = 64;
struct TooDeep {};
bool rejectDeepNesting(int depth, nlohmann::json::parse_event_t, nlohmann::json&) {
  if (depth > kMaxJsonDepth) throw TooDeep{};
  return true;
}


bool fileExists(const fs::path& path) {
  std::error_code error;
  return fs::is_regular_file(path, error);
}

// "refinement": false / null (off), true (3 iterations) or {"iterations": 0..20}.
void readRefinement(const nlohmann::json& value, ProjectSettings& settings, std::vector<std::string>& problems) {
  constexpr int kDefaultIterations = 3, kMaxIterations = 20;
  if (value.is_null() || value == false) settings.refinementIterations = 0;
  else if (value == true) settings.refinementIterations = kDefaultIterations;
  else if (value.is_object()) {
    settings.refinementIterations = kDefaultIterations;
    for (const auto& [key, item] : value.items()) {
      if (key != "iterations") {
        problems.push_back("setting \"refinement\" has the unknown key \"" + key + "\" (expected \"iterations\")");
      } else if (item.is_number_integer() && item.get<std::int64_t>() >= 0 && item.get<std::int64_t>() <= kMaxIterations) {
        settings.refinementIterations = item.get<int>();
      } else {
        problems.push_back("setting \"refinement\"/\"iterations\" must be an integer 0.." + std::to_string(kMaxIterations) +
                           ", found " + item.dump());
      }
    }
  } else {
    problems.push_back("setting \"refinement\" must be true, false or {\"iterations\": n}, found " + jsonTypeName(value));
  }
}

// Reads one settings object into `settings` and `extra`; type problems go to `problems`.
void readSettings(const nlohmann::json& json, ProjectSettings& settings, nlohmann::json& extra,
                  std::vector<std::string>& problems, bool& compareTypeReported) {
  if (!json.is_object()) {
    problems.push_back("\"settings\" must be an object, found " + jsonTypeName(json));
    return;
  }
  for (const auto& [key, value] : json.items()) {
    if (key == "sampling_level") {
      if (value.is_number_integer()) {
        // Range-check before narrowing: 4294967303 must not become 7.
        const bool fits = value.is_number_unsigned()
                              ? value.get<std::uint64_t>() <= static_cast<std::uint64_t>(kMaxIcosphereLevel)
                              : value.get<std::int64_t>() >= 0 && value.get<std::int64_t>() <= kMaxIcosphereLevel;
        if (fits) settings.samplingLevel = value.get<int>();
        else problems.push_back("setting \"sampling_level\" is " + value.dump() + ", outside 0.." +
                                std::to_string(kMaxIcosphereLevel));
      } else problems.push_back("setting \"sampling_level\" must be an integer 0.." + std::to_string(kMaxIcosphereLevel) +
                              ", found " + jsonTypeName(value));
    } else if (key == "kernel_width") {
      if (value.is_number()) settings.kernelWidth = value.get<double>();
      else if (!value.is_null()) problems.push_back("setting \"kernel_width\" must be a number, found " + jsonTypeName(value));
    } else if (key == "kernel_selection") {
      if (value == "cross_validation") settings.kernelSelection = ProjectSettings::KernelSelection::CrossValidation;
      else if (value == "nearest_neighbour_rule")
        settings.kernelSelection = ProjectSettings::KernelSelection::NearestNeighbourRule;
      else problems.push_back("setting \"kernel_selection\" must be \"cross_validation\" or \"nearest_neighbour_rule\", found " +
                              value.dump());
    } else if (key == "refinement") {
      readRefinement(value, settings, problems);
    } else if (key == "compare") {
      if (!value.is_object()) {
        problems.push_back("setting \"compare\" must be an object {\"from\": group, \"to\": group}, found " +
                           jsonTypeName(value));
        compareTypeReported = true;
        continue;
      }
      for (const auto& [side, group] : value.items()) {
        if (side != "from" && side != "to") {
          compareTypeReported = true;
          problems.push_back("setting \"compare\" has the unknown key \"" + side + "\" (expected \"from\" and \"to\")");
          continue;
        }
        if (!group.is_string()) {
          problems.push_back("setting \"compare\"/\"" + side + "\" must be a group name, found " + jsonTypeName(group));
          compareTypeReported = true;
          continue;
        }
        (side == "from" ? settings.compareFrom : settings.compareTo) = group.get<std::string>();
      }
    } else if (key == "skip_invalid") {
      if (value.is_boolean()) settings.skipInvalid = value.get<bool>();
      else problems.push_back("setting \"skip_invalid\" must be true or false, found " + jsonTypeName(value));
    } else {
      extra[key] = value;
    }
  }
}

// A string member of `object`, or "" when absent; a present non-string is a problem (nullopt).
std::optional<std::string> stringMember(const nlohmann::json& object, const char* key, const std::string& owner,
                                        std::vector<std::string>& problems) {
  if (!object.contains(key) || object[key].is_null()) return std::string();
  if (object[key].is_string()) return object[key].get<std::string>();
  problems.push_back(owner + ": \"" + key + "\" must be a string, found " + jsonTypeName(object[key]));
  return std::nullopt;
}

// Values already reported as having the wrong type: validation does not report them again as
// empty or incomplete (a numeric id is one problem, not also "an empty id").
struct ReportedTypes {
  std::set<size_t> id, mesh, landmarks;  // specimen indices
  bool compare = false;
};

std::vector<std::string> validate(const Project& project, bool checkFiles, const ReportedTypes& reported);

[[noreturn]] void throwProblems(const fs::path& file, const std::vector<std::string>& problems) {
  std::string message = file.string() + ": the project has " + std::to_string(problems.size()) + " problem" +
                        (problems.size() > 1 ? "s" : "") + ":";
  for (const std::string& problem : problems) message += "\n  - " + problem + ".";
  throw InvalidInputError(message);
}

}  // namespace

std::vector<std::string> validateProject(const Project& project, bool checkFiles) {
  return validate(project, checkFiles, {});
}

namespace {

std::vector<std::string> validate(const Project& project, bool checkFiles, const ReportedTypes& reported) {
  std::vector<std::string> problems = landmarkTemplateProblems(project.landmarks);
  std::map<std::string, int> idCounts;
  std::set<std::string> groups;
  for (size_t i = 0; i < project.specimens.size(); ++i) {
    const SpecimenEntry& specimen = project.specimens[i];
    const std::string label = specimenLabel(i, specimen.id);
    if (specimen.id.empty()) {
      if (reported.id.count(i) == 0) problems.push_back(label + " has an empty id");
    }
    else if (++idCounts[specimen.id] == 2) problems.push_back("specimen id " + quoted(specimen.id) + " is used more than once");
    if (specimen.id.find_first_of("/\\") != std::string::npos || specimen.id == "." || specimen.id == "..")
      problems.push_back(label + ": the id must not contain path separators or be '.' or '..'");
    groups.insert(specimen.group);
    if (specimen.mesh.empty()) {
      if (reported.mesh.count(i) == 0) problems.push_back(label + " has no mesh file");
    }
    else if (checkFiles && !fileExists(specimen.mesh))
      problems.push_back(label + ": mesh file " + specimen.mesh.string() + " does not exist");
    if (specimen.landmarks.empty()) {
      if (reported.landmarks.count(i) == 0) problems.push_back(label + " has no landmark file");
    }
    else if (checkFiles && !fileExists(specimen.landmarks))
      problems.push_back(label + ": landmark file " + specimen.landmarks.string() + " does not exist");
  }
  const ProjectSettings& settings = project.settings;
  if (settings.samplingLevel < 0 || settings.samplingLevel > kMaxIcosphereLevel)
    problems.push_back("setting \"sampling_level\" is " + std::to_string(settings.samplingLevel) +
                       ", outside 0.." + std::to_string(kMaxIcosphereLevel));
  if (settings.kernelWidth && !(std::isfinite(*settings.kernelWidth) && *settings.kernelWidth > 0.0))
    problems.push_back("setting \"kernel_width\" must be a positive number");
  if (settings.refinementIterations < 0 || settings.refinementIterations > 20)
    problems.push_back("setting \"refinement\"/\"iterations\" is " + std::to_string(settings.refinementIterations) +
                       ", outside 0..20");
  for (const auto* side : {&settings.compareFrom, &settings.compareTo}) {
    if (*side && groups.count(**side) == 0)
      problems.push_back("setting \"compare\" names the group " + quoted(**side) + ", which no specimen belongs to");
  }
  if (settings.compareFrom && settings.compareTo && *settings.compareFrom == *settings.compareTo)
    problems.push_back("setting \"compare\" compares the group " + quoted(*settings.compareFrom) + " with itself");
  if (settings.compareFrom.has_value() != settings.compareTo.has_value() && !reported.compare)
    problems.push_back("setting \"compare\" needs both \"from\" and \"to\"");
  if (!project.extraSettings.is_object()) problems.push_back("the extra settings must be a JSON object");
  return problems;
}

}  // namespace

Project loadProject(const fs::path& path) { return parseProject(readWholeFile(path), path, true); }

Project parseProject(const std::string& text, const fs::path& path, bool checkFiles) {
  Project project;
  project.file = fs::absolute(path).lexically_normal();
  const fs::path folder = project.file.parent_path();
  nlohmann::json root;
  try {
    root = nlohmann::json::parse(text, rejectDeepNesting);
  } catch (const nlohmann::json::parse_error& e) {
    throwProblems(path, {"invalid JSON at " + lineAndColumnOfByte(text, e.byte > 0 ? e.byte - 1 : 0) + " (" + e.what() + ")"});
  } catch (const nlohmann::json::exception& e) {  // e.g. out_of_range 406 for a number like 1e999
    throwProblems(path, {std::string("invalid JSON (") + e.what() + ")"});
  } catch (const TooDeep&) {
    throwProblems(path, {"invalid JSON: nested deeper than " + std::to_string(kMaxJsonDepth) + " levels"});
  }
  std::vector<std::string> problems;
  ReportedTypes reported;
  if (!root.is_object()) throwProblems(path, {"the top level must be a JSON object, found " + jsonTypeName(root)});

  if (!root.contains("format")) problems.push_back("\"format\" is missing (expected \"" + std::string(kProjectFormatName) + "\")");
  else if (root["format"] != kProjectFormatName)
    problems.push_back("\"format\" is " + describe(root["format"]) + ", expected \"" + kProjectFormatName + "\"");
  if (!root.contains("version")) problems.push_back("\"version\" is missing (expected " + std::to_string(kProjectFormatVersion) + ")");
  else if (!root["version"].is_number_integer())
    problems.push_back("\"version\" must be an integer, found " + jsonTypeName(root["version"]));
  else if (root["version"].get<long>() != kProjectFormatVersion)
    problems.push_back("format version " + root["version"].dump() + " is not supported (this program reads version " +
                       std::to_string(kProjectFormatVersion) + ")");

  if (root.contains("landmarks")) readLandmarkEntries(root["landmarks"], project.landmarks, problems);
  else problems.push_back("\"landmarks\" (the list of landmark names) is missing");
  if (root.contains("landmark_directions"))
    readLandmarkDirections(root["landmark_directions"], project.landmarks, problems);

  if (root.contains("specimens")) {
    const nlohmann::json& specimens = root["specimens"];
    if (!specimens.is_array()) problems.push_back("\"specimens\" must be an array, found " + jsonTypeName(specimens));
    else
      for (size_t i = 0; i < specimens.size(); ++i) {
        const nlohmann::json& item = specimens[i];
        if (!item.is_object()) {
          problems.push_back(specimenLabel(i, "") + " must be an object, found " + jsonTypeName(item));
          continue;
        }
        SpecimenEntry specimen;
        const std::optional<std::string> id = stringMember(item, "id", specimenLabel(i, ""), problems);
        specimen.id = id.value_or("");
        const std::string owner = specimenLabel(i, specimen.id);
        const std::optional<std::string> mesh = stringMember(item, "mesh", owner, problems);
        const std::optional<std::string> group = stringMember(item, "group", owner, problems);
        const std::optional<std::string> landmarks = stringMember(item, "landmarks", owner, problems);
        specimen.mesh = resolveAgainst(folder, mesh.value_or(""));
        specimen.group = group.value_or("");
        specimen.landmarks = resolveAgainst(folder, landmarks.value_or(""));
        if (!id) reported.id.insert(i);
        if (!mesh) reported.mesh.insert(i);
        if (!landmarks) reported.landmarks.insert(i);
        project.specimens.push_back(specimen);
      }
  } else {
    problems.push_back("\"specimens\" is missing");
  }

  if (root.contains("settings"))
    readSettings(root["settings"], project.settings, project.extraSettings, problems, reported.compare);

  const std::vector<std::string> semantic = validate(project, checkFiles, reported);
  problems.insert(problems.end(), semantic.begin(), semantic.end());
  if (!problems.empty()) throwProblems(path, problems);
  return project;
}

namespace {

// The project in the documented key order (nlohmann::ordered_json keeps insertion order).
nlohmann::ordered_json orderedProjectJson(const Project& project, const fs::path& projectFolder) {
  nlohmann::ordered_json root;
  root["format"] = kProjectFormatName;
  root["version"] = kProjectFormatVersion;
  root["landmarks"] = nlohmann::ordered_json::parse(landmarkEntriesToJson(project.landmarks).dump());
  if (!project.landmarks.directions.empty())
    root["landmark_directions"] = nlohmann::ordered_json::parse(landmarkDirectionsToJson(project.landmarks).dump());
  nlohmann::ordered_json specimens = nlohmann::ordered_json::array();
  for (const SpecimenEntry& specimen : project.specimens) {
    nlohmann::ordered_json item;
    item["id"] = specimen.id;
    item["mesh"] = relativeTo(projectFolder, specimen.mesh);
    item["group"] = specimen.group;
    item["landmarks"] = relativeTo(projectFolder, specimen.landmarks);
    specimens.push_back(item);
  }
  root["specimens"] = specimens;
  nlohmann::ordered_json settings = nlohmann::ordered_json::object();
  settings["sampling_level"] = project.settings.samplingLevel;
  if (project.settings.kernelWidth) settings["kernel_width"] = *project.settings.kernelWidth;
  if (project.settings.kernelSelection == ProjectSettings::KernelSelection::NearestNeighbourRule)
    settings["kernel_selection"] = "nearest_neighbour_rule";
  if (project.settings.refinementIterations > 0)
    settings["refinement"] = {{"iterations", project.settings.refinementIterations}};
  if (project.settings.compareFrom || project.settings.compareTo) {
    nlohmann::ordered_json compare;
    if (project.settings.compareFrom) compare["from"] = *project.settings.compareFrom;
    if (project.settings.compareTo) compare["to"] = *project.settings.compareTo;
    settings["compare"] = compare;
  }
  settings["skip_invalid"] = project.settings.skipInvalid;
  // Unknown settings go back unchanged, after the known ones, in key order.
  if (project.extraSettings.is_object())
    for (const auto& [key, value] : project.extraSettings.items())
      if (!settings.contains(key)) settings[key] = nlohmann::ordered_json::parse(value.dump());
  root["settings"] = settings;
  return root;
}

}  // namespace

nlohmann::json projectToJson(const Project& project, const fs::path& projectFolder) {
  return nlohmann::json::parse(orderedProjectJson(project, projectFolder).dump());
}

void saveProject(const Project& project, const fs::path& path) {
  const std::vector<std::string> problems = validateProject(project, false);
  if (!problems.empty()) throwProblems(path, problems);
  const fs::path folder = fs::absolute(path).lexically_normal().parent_path();
  writeTextFileAtomically(path, orderedProjectJson(project, folder).dump(2) + "\n");
}

}  // namespace ms
