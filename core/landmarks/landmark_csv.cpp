// Plain CSV landmarks: a header naming the columns name, x, y, z (any order, other columns ignored,
// case-insensitive), then one landmark per line. Missing landmark: x, y and z all empty (or NA/NaN).
// Lines starting with '#' and blank lines are skipped.
#include <algorithm>
#include <array>

#include "core/common/atomic_file.h"
#include "core/common/errors.h"
#include "core/landmarks/landmark_io.h"
#include "core/landmarks/landmark_text.h"

namespace ms {

using namespace landmark_text;

LandmarkList landmark_text::parseCsv(const std::string& text, const std::filesystem::path& path) {
  const std::vector<std::string> lines = splitLines(text);
  LandmarkList landmarks;
  std::set<std::string> seen;
  int nameColumn = -1;
  std::array<int, 3> coordinateColumns{-1, -1, -1};
  bool haveHeader = false;
  for (size_t i = 0; i < lines.size(); ++i) {
    const int lineNumber = static_cast<int>(i) + 1;
    const std::string_view line = trim(lines[i]);
    if (line.empty() || line.front() == '#') continue;
    const std::vector<std::string> fields = splitCsvLine(lines[i]);
    if (!haveHeader) {
      for (size_t c = 0; c < fields.size(); ++c) {
        const std::string column = toLower(trim(fields[c]));
        if (column == "name" || column == "label") nameColumn = static_cast<int>(c);
        if (column == "x") coordinateColumns[0] = static_cast<int>(c);
        if (column == "y") coordinateColumns[1] = static_cast<int>(c);
        if (column == "z") coordinateColumns[2] = static_cast<int>(c);
      }
      if (nameColumn < 0 || coordinateColumns[0] < 0 || coordinateColumns[1] < 0 || coordinateColumns[2] < 0)
        throw ParseError(path, lineLocation(lineNumber),
                         "expected a header with the columns name,x,y,z, found '" + std::string(line) + "'.");
      haveHeader = true;
      continue;
    }
    int needed = nameColumn;
    for (int c : coordinateColumns) needed = std::max(needed, c);
    if (static_cast<int>(fields.size()) <= needed)
      throw ParseError(path, lineLocation(lineNumber),
                       "expected at least " + std::to_string(needed + 1) + " fields, found " +
                           std::to_string(fields.size()) + ".");
    NamedLandmark landmark;
    landmark.name = std::string(trim(fields[static_cast<size_t>(nameColumn)]));
    checkNewName(seen, landmark.name, path, lineNumber);
    int missingCount = 0;
    Vec3 position;
    for (int k = 0; k < 3; ++k) {
      const std::string& field = fields[static_cast<size_t>(coordinateColumns[static_cast<size_t>(k)])];
      if (isMissingToken(field)) {
        ++missingCount;
        continue;
      }
      const std::optional<double> value = parseNumber(field);
      if (!value)
        throw ParseError(path, lineLocation(lineNumber),
                         "coordinate '" + std::string(trim(field)) + "' of landmark '" + landmark.name +
                             "' is not a number.");
      position[k] = *value;
    }
    if (missingCount == 0) landmark.position = position;
    else if (missingCount != 3)
      throw ParseError(path, lineLocation(lineNumber),
                       "landmark '" + landmark.name + "' has some but not all coordinates; a missing landmark "
                       "leaves x, y and z all empty.");
    landmarks.push_back(landmark);
  }
  if (!haveHeader) throw ParseError(path, "line 1", "empty file; expected a header name,x,y,z.");
  return landmarks;
}

LandmarkList readLandmarksCsv(const std::filesystem::path& path) { return parseCsv(readWholeFile(path), path); }

void writeLandmarksCsv(const std::filesystem::path& path, const LandmarkList& landmarks) {
  std::string text = "name,x,y,z\n";
  for (const NamedLandmark& landmark : landmarks) {
    if (landmark.name.empty() || landmark.name.find_first_of("\r\n") != std::string::npos)
      throw InvalidInputError(path.string() + ": landmark name '" + landmark.name +
                              "' cannot be written as CSV (empty or containing a line break).");
    text += quoteCsvField(landmark.name);
    if (landmark.position)
      text += "," + formatNumber((*landmark.position)[0]) + "," + formatNumber((*landmark.position)[1]) + "," +
              formatNumber((*landmark.position)[2]) + "\n";
    else
      text += ",,,\n";
  }
  writeTextFileAtomically(path, text);
}

}  // namespace ms
