// MorphoDig .stv landmark files. Layout taken from the files MorphoDig writes (e.g.
// morphomuseum/MorphoDig-User-Guide, Tutorial01_files/Mouse_cranium.stv): blocks, each a line
// "TYPE COUNT" followed by COUNT lines "Name: x y z nx ny nz [flag]" where (nx, ny, nz) is the point
// one unit along the landmark's orientation. TYPE 0 holds the normal landmarks we read; other types
// (1 target landmarks, 2 curve nodes, 3 curve handles, 4 flags) are skipped. STV has no notion of a
// missing landmark: missing landmarks are left out when writing (absent names = missing).
// We write orientation points at +z (x, y, z + 1), as MorphoDig does for landmarks without orientation.
#include <cmath>

#include "core/common/atomic_file.h"
#include "core/common/errors.h"
#include "core/landmarks/landmark_io.h"
#include "core/landmarks/landmark_text.h"

namespace ms {

using namespace landmark_text;

LandmarkList landmark_text::parseStv(const std::string& text, const std::filesystem::path& path) {
  const std::vector<std::string> lines = splitLines(text);
  LandmarkList landmarks;
  std::set<std::string> seen;
  bool sawNormalBlock = false;
  size_t i = 0;
  while (i < lines.size()) {
    if (trim(lines[i]).empty()) {
      ++i;
      continue;
    }
    const int headerLine = static_cast<int>(i) + 1;
    const std::vector<std::string> header = splitWhitespace(lines[i]);
    const std::optional<long> type = header.size() == 2 ? parseInteger(header[0]) : std::nullopt;
    const std::optional<long> count = header.size() == 2 ? parseInteger(header[1]) : std::nullopt;
    if (!type || !count || *count < 0)
      throw ParseError(path, lineLocation(headerLine), "expected a block header 'TYPE COUNT', found '" +
                                                           std::string(trim(lines[i])) + "'.");
    ++i;
    if (*type == 0) {
      if (sawNormalBlock) throw ParseError(path, lineLocation(headerLine), "a second block of normal landmarks.");
      sawNormalBlock = true;
    }
    for (long read = 0; read < *count; ++read, ++i) {
      if (i >= lines.size())
        throw ParseError(path, lineLocation(static_cast<int>(lines.size())),
                         "the block at line " + std::to_string(headerLine) + " announces " + std::to_string(*count) +
                             " landmarks but the file ends after " + std::to_string(read) + ".");
      if (*type != 0) continue;
      const int lineNumber = static_cast<int>(i) + 1;
      const std::vector<std::string> tokens = splitWhitespace(lines[i]);
      if (tokens.size() < 4)
        throw ParseError(path, lineLocation(lineNumber), "expected 'Name: x y z nx ny nz'.");
      NamedLandmark landmark;
      landmark.name = tokens[0];
      if (!landmark.name.empty() && landmark.name.back() == ':') landmark.name.pop_back();
      checkNewName(seen, landmark.name, path, lineNumber);
      Vec3 position;
      for (int k = 0; k < 3; ++k) {
        const std::optional<double> value = parseNumber(tokens[static_cast<size_t>(k + 1)]);
        if (!value || std::isnan(*value))
          throw ParseError(path, lineLocation(lineNumber), "coordinate '" + tokens[static_cast<size_t>(k + 1)] +
                                                               "' of landmark '" + landmark.name + "' is not a number.");
        position[k] = *value;
      }
      landmark.position = position;
      landmarks.push_back(landmark);
    }
  }
  if (!sawNormalBlock) throw ParseError(path, "line 1", "no block of normal landmarks (type 0).");
  return landmarks;
}

LandmarkList readLandmarksStv(const std::filesystem::path& path) { return parseStv(readWholeFile(path), path); }

void writeLandmarksStv(const std::filesystem::path& path, const LandmarkList& landmarks) {
  requireWhitespaceFreeNames(landmarks, ".stv", path);
  int present = 0;
  for (const NamedLandmark& landmark : landmarks) present += landmark.position ? 1 : 0;
  std::string text = "0 " + std::to_string(present) + "\n";
  for (const NamedLandmark& landmark : landmarks) {
    if (!landmark.position) continue;
    const Vec3& p = *landmark.position;
    text += landmark.name + ": " + formatNumber(p[0]) + " " + formatNumber(p[1]) + " " + formatNumber(p[2]) + " " +
            formatNumber(p[0]) + " " + formatNumber(p[1]) + " " + formatNumber(p[2] + 1.0) + "\n";
  }
  writeTextFileAtomically(path, text);
}

}  // namespace ms
