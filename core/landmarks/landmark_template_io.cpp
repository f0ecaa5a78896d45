#include "core/landmarks/landmark_template_io.h"

#include "core/common/atomic_file.h"
#include "core/common/errors.h"
#include "core/landmarks/landmark_text.h"

namespace ms {
namespace {

namespace fs = std::filesystem;
using namespace landmark_text;

std::string typeOf(const nlohmann::json& value) { return value.type_name(); }

LandmarkTemplate readTemplateJson(const std::string& text, const fs::path& path) {
  nlohmann::json root;
  try {
    root = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw ParseError(path, "JSON", std::string("invalid JSON (") + e.what() + ").");
  }
  if (!root.is_object() || root.value("format", "") != kLandmarkTemplateFormatName)
    throw ParseError(path, "\"format\"", std::string("not a landmark template (expected \"format\": \"") +
                                             kLandmarkTemplateFormatName + "\").");
  if (!root.contains("landmarks")) throw ParseError(path, "\"landmarks\"", "the list of landmarks is missing.");
  LandmarkTemplate result;
  std::vector<std::string> problems;
  readLandmarkEntries(root["landmarks"], result, problems);
  if (root.contains("directions")) readLandmarkDirections(root["directions"], result, problems);
  if (!problems.empty()) {
    std::string message;
    for (const std::string& problem : problems) message += (message.empty() ? "" : "; ") + problem;
    throw ParseError(path, "\"landmarks\"", message + ".");
  }
  return result;
}

std::optional<bool> parseFlag(std::string_view field) {
  const std::string value = toLower(trim(field));
  if (value.empty() || value == "false" || value == "no" || value == "0") return false;
  if (value == "true" || value == "yes" || value == "1") return true;
  return std::nullopt;
}

LandmarkTemplate readTemplateCsv(const std::string& text, const fs::path& path) {
  LandmarkTemplate result;
  int nameColumn = -1, descriptionColumn = -1, midplaneColumn = -1;
  bool haveHeader = false;
  const std::vector<std::string> lines = splitLines(text);
  for (size_t i = 0; i < lines.size(); ++i) {
    const int lineNumber = static_cast<int>(i) + 1;
    if (trim(lines[i]).empty() || trim(lines[i]).front() == '#') continue;
    const std::vector<std::string> fields = splitCsvLine(lines[i]);
    if (!haveHeader) {
      for (size_t c = 0; c < fields.size(); ++c) {
        const std::string column = toLower(trim(fields[c]));
        if (column == "name") nameColumn = static_cast<int>(c);
        if (column == "description") descriptionColumn = static_cast<int>(c);
        if (column == "midplane") midplaneColumn = static_cast<int>(c);
      }
      if (nameColumn < 0)
        throw ParseError(path, lineLocation(lineNumber), "expected a header with the columns name,description,midplane.");
      haveHeader = true;
      continue;
    }
    const auto field = [&](int column) {
      return column >= 0 && column < static_cast<int>(fields.size()) ? std::string(trim(fields[static_cast<size_t>(column)]))
                                                                     : std::string();
    };
    const std::optional<bool> onMidplane = parseFlag(field(midplaneColumn));
    if (!onMidplane)
      throw ParseError(path, lineLocation(lineNumber),
                       "midplane must be true or false (or yes/no, 1/0), found '" + field(midplaneColumn) + "'.");
    result.insert(result.size(), field(nameColumn), field(descriptionColumn), *onMidplane);
  }
  if (!haveHeader) throw ParseError(path, "line 1", "the file is empty (expected a header name,description,midplane).");
  return result;
}

}  // namespace

nlohmann::json landmarkEntriesToJson(const LandmarkTemplate& landmarkTemplate) {
  nlohmann::json entries = nlohmann::json::array();
  for (int i = 0; i < landmarkTemplate.size(); ++i) {
    const std::string& name = landmarkTemplate.names[static_cast<size_t>(i)];
    if (landmarkTemplate.description(i).empty() && !landmarkTemplate.isMidplane(i)) {
      entries.push_back(name);
      continue;
    }
    nlohmann::json entry = nlohmann::json::object();
    entry["name"] = name;
    if (!landmarkTemplate.description(i).empty()) entry["description"] = landmarkTemplate.description(i);
    if (landmarkTemplate.isMidplane(i)) entry["midplane"] = true;
    entries.push_back(entry);
  }
  return entries;
}

void readLandmarkEntries(const nlohmann::json& entries, LandmarkTemplate& landmarkTemplate,
                         std::vector<std::string>& problems) {
  if (!entries.is_array()) {
    problems.push_back("\"landmarks\" must be an array of names, found " + typeOf(entries));
    return;
  }
  for (size_t i = 0; i < entries.size(); ++i) {
    const nlohmann::json& entry = entries[i];
    const std::string label = "landmark " + std::to_string(i + 1);
    if (entry.is_string()) {
      landmarkTemplate.insert(landmarkTemplate.size(), entry.get<std::string>());
      continue;
    }
    if (!entry.is_object()) {
      problems.push_back(label + " must be a string, found " + typeOf(entry) +
                         " (or an object {\"name\", \"description\", \"midplane\"})");
      continue;
    }
    bool ok = true;
    const auto text = [&](const char* key) -> std::string {
      if (!entry.contains(key) || entry[key].is_null()) return {};
      if (entry[key].is_string()) return entry[key].get<std::string>();
      problems.push_back(label + ": \"" + key + "\" must be a string, found " + typeOf(entry[key]));
      ok = false;
      return {};
    };
    const std::string name = text("name");
    const std::string description = text("description");
    bool onMidplane = false;
    if (entry.contains("midplane")) {
      if (entry["midplane"].is_boolean()) onMidplane = entry["midplane"].get<bool>();
      else {
        problems.push_back(label + ": \"midplane\" must be true or false, found " + typeOf(entry["midplane"]));
        ok = false;
      }
    }
    if (!entry.contains("name")) {
      problems.push_back(label + " has no \"name\"");
      ok = false;
    }
    if (ok) landmarkTemplate.insert(landmarkTemplate.size(), name, description, onMidplane);
  }
}

nlohmann::json landmarkDirectionsToJson(const LandmarkTemplate& landmarkTemplate) {
  nlohmann::json directions = nlohmann::json::object();
  for (const auto& [direction, landmark] : landmarkTemplate.directions) directions[direction] = landmark;
  return directions;
}

void readLandmarkDirections(const nlohmann::json& directions, LandmarkTemplate& landmarkTemplate,
                            std::vector<std::string>& problems) {
  if (!directions.is_object()) {
    problems.push_back("\"landmark_directions\" must be an object {direction: landmark name}, found " + typeOf(directions));
    return;
  }
  for (const auto& [direction, landmark] : directions.items()) {
    if (landmark.is_string()) landmarkTemplate.directions[direction] = landmark.get<std::string>();
    else problems.push_back("direction '" + direction + "' must name a landmark, found " + typeOf(landmark));
  }
}

LandmarkTemplate readLandmarkTemplateFile(const fs::path& path) {
  const std::string extension = toLower(path.extension().string());
  if (extension != ".json" && extension != ".csv")
    throw FileError(path, "is not a landmark template file (expected .json or .csv).");
  const std::string text = readWholeFile(path);
  LandmarkTemplate result = extension == ".json" ? readTemplateJson(text, path) : readTemplateCsv(text, path);
  validateLandmarkTemplate(result, path.string());
  return result;
}

void writeLandmarkTemplateFile(const fs::path& path, const LandmarkTemplate& landmarkTemplate) {
  validateLandmarkTemplate(landmarkTemplate, path.string());
  const std::string extension = toLower(path.extension().string());
  if (extension == ".json") {
    nlohmann::ordered_json root;
    root["format"] = kLandmarkTemplateFormatName;
    root["version"] = 1;
    root["landmarks"] = nlohmann::ordered_json::parse(landmarkEntriesToJson(landmarkTemplate).dump());
    root["directions"] = nlohmann::ordered_json::parse(landmarkDirectionsToJson(landmarkTemplate).dump());
    writeTextFileAtomically(path, root.dump(2) + "\n");
  } else if (extension == ".csv") {
    for (int i = 0; i < landmarkTemplate.size(); ++i)
      if (landmarkTemplate.description(i).find_first_of("\r\n") != std::string::npos)
        throw InvalidInputError(path.string() + ": the description of '" + landmarkTemplate.names[static_cast<size_t>(i)] +
                                "' has a line break, which a template CSV cannot hold (save as .json).");
    std::string text = "name,description,midplane\n";
    for (int i = 0; i < landmarkTemplate.size(); ++i)
      text += quoteCsvField(landmarkTemplate.names[static_cast<size_t>(i)]) + "," +
              quoteCsvField(landmarkTemplate.description(i)) + "," + (landmarkTemplate.isMidplane(i) ? "true" : "false") +
              "\n";
    writeTextFileAtomically(path, text);
  } else {
    throw FileError(path, "is not a landmark template file name (use .json or .csv).");
  }
}

}  // namespace ms
