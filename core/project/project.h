#pragma once
// The project file: which specimens (mesh + landmark file + group) a study holds, the landmark
// template and the analysis settings. JSON, versioned; the layout is documented in docs/project-format.md.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/landmarks/landmark_set.h"

namespace ms {

constexpr int kProjectFormatVersion = 1;
constexpr const char* kProjectFormatName = "morphosphere-project";

struct SpecimenEntry {
  std::string id;                   // unique, non-empty
  std::filesystem::path mesh;       // absolute after loading
  std::string group;                // may be empty (ungrouped)
  std::filesystem::path landmarks;  // absolute after loading
};

struct ProjectSettings {
  int samplingLevel = 7;                    // "sampling_level": icosphere level 0..8
  std::optional<double> kernelWidth;        // "kernel_width": > 0, LDDMM kernel width as a chordal distance on the unit sphere
  // "kernel_selection", used when kernel_width is unset: chosen from the data by hold-out
  // prediction (default), or the former fixed rule (2 x median nearest-neighbour distance).
  enum class KernelSelection { CrossValidation, NearestNeighbourRule };
  KernelSelection kernelSelection = KernelSelection::CrossValidation;
  int refinementIterations = 0;             // "refinement": 0 = off (default); {"iterations": n} / true (3)
  std::optional<std::string> compareFrom;   // "compare": {"from": group, "to": group}
  std::optional<std::string> compareTo;
  bool skipInvalid = false;                 // "skip_invalid": analyse the valid specimens only
};

struct Project {
  std::filesystem::path file;               // the project file this was loaded from / saved to
  LandmarkTemplate landmarks;
  std::vector<SpecimenEntry> specimens;
  ProjectSettings settings;
  nlohmann::json extraSettings = nlohmann::json::object();  // unknown "settings" keys, written back unchanged
};

// Reads and validates a project. Paths are resolved against the project file's folder.
// Every problem found (bad JSON with line/column, wrong format/version, empty or duplicate ids,
// duplicate landmark names, missing mesh or landmark files, bad setting types or ranges) is
// collected and reported together in one InvalidInputError whose message names the file.
// FileError when the file cannot be read.
Project loadProject(const std::filesystem::path& path);

// What loadProject does after reading the file: `text` is the file's content, `path` names the file
// in messages and its folder resolves relative paths; mesh and landmark files are checked on disk
// only when checkFiles is true. JSON nested deeper than 64 levels is refused (as a problem).
Project parseProject(const std::string& text, const std::filesystem::path& path, bool checkFiles = true);

// Checks a project the same way loadProject does (without touching the disk when checkFiles is false)
// and returns the problems as sentences; empty when the project is valid.
std::vector<std::string> validateProject(const Project& project, bool checkFiles = true);

// Writes the project atomically to `path`; mesh and landmark paths are written relative to the
// folder of `path` (with '/' separators) when they lie below it or beside it, absolute otherwise.
// Throws InvalidInputError when the project is invalid (see validateProject, files not checked).
void saveProject(const Project& project, const std::filesystem::path& path);

// The project as JSON, paths relative to `projectFolder` (what saveProject writes).
nlohmann::json projectToJson(const Project& project, const std::filesystem::path& projectFolder);

}  // namespace ms
