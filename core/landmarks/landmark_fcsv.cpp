// 3D Slicer markups fiducial CSV (.fcsv). Layout as read and written by Slicer's
// vtkMRMLMarkupsFiducialStorageNode (Slicer/Slicer, Modules/Loadable/Markups/MRML):
//   # Markups fiducial file version = 5.4
//   # CoordinateSystem = LPS            (older files: 0 = RAS, 1 = LPS)
//   # columns = id,x,y,z,ow,ox,oy,oz,vis,sel,lock,label,desc,associatedNodeID
//   1,x,y,z,0,0,0,1,1,1,0,label,,,2,0
// Slicer 5 appends two unlabelled columns after associatedNodeID; the first is the control point's
// position status (0 undefined, 1 preview, 2 defined, 3 missing; see discourse.slicer.org topic 32318).
// Status 0, 1 or 3 means the landmark is missing here (its coordinates are stale). Files without a
// version line are Slicer 3 files "label,x,y,z,sel,vis". Coordinate system: LPS is kept, RAS is
// converted to LPS (x, y negated); without a CoordinateSystem line, files before Slicer 4.11 (and
// unversioned ones) are RAS, later ones LPS. The "# columns" line, when present, locates the fields.
#include <map>

#include "core/common/atomic_file.h"
#include "core/common/errors.h"
#include "core/landmarks/landmark_io.h"
#include "core/landmarks/landmark_text.h"

namespace ms {

using namespace landmark_text;

namespace {

// Version "4.10.2" -> true when older than 4.11.
bool versionBefore411(const std::string& version) {
  const std::vector<std::string> parts = splitCsvLine(version, '.');
  const long major = parts.empty() ? 0 : parseInteger(parts[0]).value_or(0);
  const long minor = parts.size() < 2 ? 0 : parseInteger(parts[1]).value_or(0);
  return major < 4 || (major == 4 && minor < 11);
}

std::string valueAfterEquals(const std::string& line) {
  const size_t equals = line.find('=');
  return equals == std::string::npos ? std::string() : std::string(trim(std::string_view(line).substr(equals + 1)));
}

}  // namespace

LandmarkList landmark_text::parseFcsv(const std::string& text, const std::filesystem::path& path) {
  const std::vector<std::string> lines = splitLines(text);
  std::string version;
  std::optional<bool> ras;  // coordinate system once known
  std::map<std::string, int> columns;
  LandmarkList landmarks;
  std::set<std::string> seen;
  for (size_t i = 0; i < lines.size(); ++i) {
    const int lineNumber = static_cast<int>(i) + 1;
    const std::string& line = lines[i];
    if (trim(line).empty()) continue;
    if (line.front() == '#') {
      if (startsWithIgnoringCase(line, "# Markups fiducial file version")) {
        version = valueAfterEquals(line);
      } else if (startsWithIgnoringCase(line, "# CoordinateSystem")) {
        const std::string system = valueAfterEquals(line);
        const std::string lower = toLower(system);
        if (lower == "0" || lower == "ras") ras = true;
        else if (lower == "1" || lower == "lps") ras = false;
        else throw ParseError(path, lineLocation(lineNumber), "unsupported coordinate system '" + system + "'.");
      } else if (startsWithIgnoringCase(line, "# columns")) {
        const std::vector<std::string> names = splitCsvLine(valueAfterEquals(line));
        for (size_t c = 0; c < names.size(); ++c) columns[toLower(trim(names[c]))] = static_cast<int>(c);
      }
      continue;
    }
    const bool slicer3 = version.empty();
    const bool inRas = ras.value_or(slicer3 || versionBefore411(version));
    auto column = [&](const char* name, int fallback) {
      const auto it = columns.find(name);
      return it == columns.end() ? fallback : it->second;
    };
    const int labelColumn = slicer3 ? 0 : column("label", 11);
    const int xColumn = slicer3 ? 1 : column("x", 1);
    const int yColumn = slicer3 ? 2 : column("y", 2);
    const int zColumn = slicer3 ? 3 : column("z", 3);
    const int statusColumn = slicer3 ? -1 : column("associatednodeid", 13) + 1;
    const std::vector<std::string> fields = splitCsvLine(line);
    const int needed = std::max(std::max(labelColumn, xColumn), std::max(yColumn, zColumn));
    if (static_cast<int>(fields.size()) <= needed)
      throw ParseError(path, lineLocation(lineNumber), "expected at least " + std::to_string(needed + 1) +
                                                           " fields, found " + std::to_string(fields.size()) + ".");
    NamedLandmark landmark;
    landmark.name = std::string(trim(fields[static_cast<size_t>(labelColumn)]));
    checkNewName(seen, landmark.name, path, lineNumber);
    bool missing = false;
    if (statusColumn >= 0 && statusColumn < static_cast<int>(fields.size())) {
      const std::optional<long> status = parseInteger(fields[static_cast<size_t>(statusColumn)]);
      if (!status || *status < 0 || *status > 3)
        throw ParseError(path, lineLocation(lineNumber), "position status '" + fields[static_cast<size_t>(statusColumn)] +
                                                             "' is not one of 0..3.");
      missing = *status != 2;
    }
    Vec3 position;
    const int coordinateColumns[3] = {xColumn, yColumn, zColumn};
    int missingCoordinates = 0;
    for (int k = 0; k < 3; ++k) {
      const std::string& field = fields[static_cast<size_t>(coordinateColumns[k])];
      if (isMissingToken(field)) {
        ++missingCoordinates;
        continue;
      }
      const std::optional<double> value = parseNumber(field);
      if (!value)
        throw ParseError(path, lineLocation(lineNumber),
                         "coordinate '" + field + "' of landmark '" + landmark.name + "' is not a number.");
      position[k] = *value;
    }
    if (missingCoordinates > 0) missing = true;
    if (!missing) {
      if (inRas) position = Vec3(-position[0], -position[1], position[2]);
      landmark.position = position;
    }
    landmarks.push_back(landmark);
  }
  return landmarks;
}

LandmarkList readLandmarksFcsv(const std::filesystem::path& path) { return parseFcsv(readWholeFile(path), path); }

void writeLandmarksFcsv(const std::filesystem::path& path, const LandmarkList& landmarks) {
  std::string text =
      "# Markups fiducial file version = 5.4\n"
      "# CoordinateSystem = LPS\n"
      "# columns = id,x,y,z,ow,ox,oy,oz,vis,sel,lock,label,desc,associatedNodeID\n";
  for (size_t i = 0; i < landmarks.size(); ++i) {
    const NamedLandmark& landmark = landmarks[i];
    if (landmark.name.empty() || landmark.name.find_first_of("\r\n") != std::string::npos)
      throw InvalidInputError(path.string() + ": landmark name '" + landmark.name +
                              "' cannot be written as .fcsv (empty or containing a line break).");
    const Vec3 p = landmark.position.value_or(Vec3::Zero());
    text += std::to_string(i + 1) + "," + formatNumber(p[0]) + "," + formatNumber(p[1]) + "," + formatNumber(p[2]) +
            ",0,0,0,1,1,1,0," + quoteCsvField(landmark.name) + ",,," + (landmark.position ? "2" : "3") + ",0\n";
  }
  writeTextFileAtomically(path, text);
}

}  // namespace ms
