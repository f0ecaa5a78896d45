#pragma once
// The readers under fuzzing, shared by the libFuzzer targets (fuzz_<name>.cpp) and the corpus replay
// test (replay_test.cpp). Contract of every reader: valid input parses into a result that keeps the
// reader's guarantees, invalid input throws a typed ms::Error whose message names the input. Any
// other exception escapes readInput (a bug); a broken guarantee comes back as Outcome::violation.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/errors.h"
#include "core/io/mesh_io.h"
#include "core/landmarks/landmark_io.h"
#include "core/project/project.h"

namespace ms::fuzz {

enum class Reader { Ply, Obj, Stl, Off, LandmarksCsv, LandmarksMrkJson, LandmarksFcsv, LandmarksPts, LandmarksNts,
                    LandmarksStv, Project };

struct ReaderTarget {
  const char* name;  // the fuzz target, and the folder of its corpus and crashers
  Reader reader;
};

inline constexpr ReaderTarget kReaderTargets[] = {
    {"fuzz_ply", Reader::Ply},
    {"fuzz_obj", Reader::Obj},
    {"fuzz_stl", Reader::Stl},
    {"fuzz_off", Reader::Off},
    {"fuzz_landmarks_csv", Reader::LandmarksCsv},
    {"fuzz_landmarks_mrk_json", Reader::LandmarksMrkJson},
    {"fuzz_landmarks_fcsv", Reader::LandmarksFcsv},
    {"fuzz_landmarks_pts", Reader::LandmarksPts},
    {"fuzz_landmarks_nts", Reader::LandmarksNts},
    {"fuzz_landmarks_stv", Reader::LandmarksStv},
    {"fuzz_project", Reader::Project},
};

struct Outcome {
  bool parsed = false;                     // the main reader returned a result
  std::vector<std::string> errorMessages;  // what() of every typed error thrown (one per reader run)
  std::string violation;                   // a guarantee the parsed result breaks; empty when none
};

namespace detail {

inline std::string checkMesh(const TriangleMesh& mesh, const MeshReadInfo& info) {
  if (mesh.triangles.empty()) return "a mesh without triangles was returned instead of an error";
  for (const Vec3& v : mesh.vertices)
    if (!v.allFinite()) return "a vertex has a non-finite coordinate";
  for (const Triangle& t : mesh.triangles)
    for (int c : t)
      if (c < 0 || c >= mesh.vertexCount()) return "a triangle index is out of range";
  if (info.triangulatedPolygons < 0 || info.weldedVertices < 0) return "negative read statistics";
  return {};
}

inline std::string checkLandmarks(const LandmarkList& landmarks, bool allPresent) {
  std::set<std::string> names;
  for (const NamedLandmark& landmark : landmarks) {
    if (landmark.name.empty()) return "a landmark without a name";
    if (!names.insert(landmark.name).second) return "the landmark name '" + landmark.name + "' twice";
    if (landmark.position && !landmark.position->allFinite())
      return "landmark '" + landmark.name + "' has a non-finite coordinate (missing is nullopt)";
    if (allPresent && !landmark.position) return "landmark '" + landmark.name + "' is missing in a format without missing";
  }
  return {};
}

// A loaded project is valid (without looking at the disk) and survives projectToJson + parseProject.
inline std::string checkProject(const ms::Project& project, const std::string& sourceName) {
  const std::vector<std::string> problems = validateProject(project, false);
  if (!problems.empty()) return "a loaded project is invalid: " + problems.front();
  const std::filesystem::path folder = project.file.parent_path();
  const ms::Project again = parseProject(projectToJson(project, folder).dump(), folder / "again.json", false);
  if (again.landmarks.names != project.landmarks.names) return "the landmark names do not round-trip";
  if (again.specimens.size() != project.specimens.size()) return "the specimens do not round-trip";
  for (size_t i = 0; i < project.specimens.size(); ++i) {
    const SpecimenEntry& a = project.specimens[i];
    const SpecimenEntry& b = again.specimens[i];
    if (a.id != b.id || a.group != b.group || a.mesh != b.mesh || a.landmarks != b.landmarks)
      return "specimen " + std::to_string(i + 1) + " does not round-trip (" + sourceName + ")";
  }
  if (again.settings.samplingLevel != project.settings.samplingLevel ||
      again.settings.kernelWidth != project.settings.kernelWidth ||
      again.settings.compareFrom != project.settings.compareFrom ||
      again.settings.compareTo != project.settings.compareTo ||
      again.settings.skipInvalid != project.settings.skipInvalid || again.extraSettings != project.extraSettings)
    return "the settings do not round-trip";
  return {};
}

inline std::optional<LandmarkFormat> landmarkFormat(Reader reader) {
  switch (reader) {
    case Reader::LandmarksCsv: return LandmarkFormat::Csv;
    case Reader::LandmarksMrkJson: return LandmarkFormat::MarkupsJson;
    case Reader::LandmarksFcsv: return LandmarkFormat::Fcsv;
    case Reader::LandmarksPts: return LandmarkFormat::Pts;
    case Reader::LandmarksNts: return LandmarkFormat::Nts;
    case Reader::LandmarksStv: return LandmarkFormat::Stv;
    default: return std::nullopt;
  }
}

inline std::optional<MeshFormat> meshFormat(Reader reader) {
  switch (reader) {
    case Reader::Ply: return MeshFormat::Ply;
    case Reader::Obj: return MeshFormat::Obj;
    case Reader::Stl: return MeshFormat::Stl;
    case Reader::Off: return MeshFormat::Off;
    default: return std::nullopt;
  }
}

}  // namespace detail

inline std::optional<Reader> readerOfTarget(std::string_view name) {
  for (const ReaderTarget& target : kReaderTargets)
    if (name == target.name) return target.reader;
  return std::nullopt;
}

// Runs `reader` on `bytes`; `sourceName` is the file name the reader puts into its messages.
inline Outcome readInput(Reader reader, std::string_view bytes, const std::string& sourceName) {
  Outcome outcome;
  try {
    if (const auto format = detail::meshFormat(reader)) {
      MeshReadInfo info;
      const TriangleMesh mesh = readMeshFromMemory(bytes, *format, sourceName, &info);
      outcome.parsed = true;
      outcome.violation = detail::checkMesh(mesh, info);
    } else if (const auto landmarks = detail::landmarkFormat(reader)) {
      const LandmarkList list = readLandmarksFromText(std::string(bytes), *landmarks, sourceName);
      outcome.parsed = true;
      outcome.violation = detail::checkLandmarks(list, reader == Reader::LandmarksStv);
    } else {
      // Files are not looked up: the fuzzed text decides everything (deterministic, no disk state).
      const ms::Project project = parseProject(std::string(bytes), sourceName, false);
      outcome.parsed = true;
      outcome.violation = detail::checkProject(project, sourceName);
    }
  } catch (const ms::Error& e) {
    // A typed error from the round trip of a parsed project is a broken guarantee, not a refusal.
    if (outcome.parsed) outcome.violation = std::string("re-reading the parsed result failed: ") + e.what();
    else outcome.errorMessages.emplace_back(e.what());
  }
  if (reader == Reader::Ply) {  // the vertex-scalar reader parses the same bytes on its own
    try {
      for (const ScalarField& field : readPlyVertexScalarsFromMemory(bytes, sourceName))
        if (field.name.empty() && outcome.violation.empty()) outcome.violation = "a scalar field without a name";
    } catch (const ms::Error& e) {
      outcome.errorMessages.emplace_back(e.what());
    }
  }
  return outcome;
}

}  // namespace ms::fuzz
