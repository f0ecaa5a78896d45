#pragma once
// The landmark template as JSON (inside the project file and in template files) and template
// files on their own, for sharing a template between projects:
//   .json  {"format": "morphosphere-landmark-template", "version": 1,
//           "landmarks": [...as in the project file...], "directions": {"anterior": name, ...}}
//   .csv   header `name,description,midplane` (description and midplane optional; midplane
//          true/false, yes/no or 1/0), one landmark per line, template order. CSV has no directions.
// The JSON layout of "landmarks" and "landmark_directions" is documented in docs/project-format.md.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/landmarks/landmark_set.h"

namespace ms {

constexpr const char* kLandmarkTemplateFormatName = "morphosphere-landmark-template";

// "landmarks": a plain name string for a landmark without description and midplane flag (what
// version-1 readers before descriptions understood), {"name", "description", "midplane"} otherwise.
nlohmann::json landmarkEntriesToJson(const LandmarkTemplate& landmarkTemplate);
// Reads "landmarks" (strings and objects may be mixed) into `landmarkTemplate`; every type problem
// goes to `problems` as a sentence.
void readLandmarkEntries(const nlohmann::json& entries, LandmarkTemplate& landmarkTemplate,
                         std::vector<std::string>& problems);
// "landmark_directions": {"anterior": name, ...}; empty object when none.
nlohmann::json landmarkDirectionsToJson(const LandmarkTemplate& landmarkTemplate);
void readLandmarkDirections(const nlohmann::json& directions, LandmarkTemplate& landmarkTemplate,
                            std::vector<std::string>& problems);

// Template files by extension (.json or .csv). Readers throw FileError / ParseError (file + line
// or element) and InvalidInputError for an invalid template; writers save atomically.
LandmarkTemplate readLandmarkTemplateFile(const std::filesystem::path& path);
void writeLandmarkTemplateFile(const std::filesystem::path& path, const LandmarkTemplate& landmarkTemplate);

}  // namespace ms
