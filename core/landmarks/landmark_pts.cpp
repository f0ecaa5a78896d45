// IDAV Landmark Editor / Morpho .pts: "Version 1.0", the landmark count, then "name x y z" per line.
// Layout as written by Morpho's write.pts (zarquon42b/Morpho, R/write.pts.r) and read by read.pts
// (skip two lines, whitespace-separated table). Missing coordinates are Morpho's NA.string 9999 (or NA);
// a landmark with any missing coordinate is missing.
#include "core/common/atomic_file.h"
#include "core/common/errors.h"
#include "core/landmarks/landmark_io.h"
#include "core/landmarks/landmark_text.h"

namespace ms {

using namespace landmark_text;

namespace {
constexpr double kPtsMissingValue = 9999.0;
}

LandmarkList landmark_text::parsePts(const std::string& text, const std::filesystem::path& path) {
  const std::vector<std::string> lines = splitLines(text);
  size_t i = 0;
  auto nextContentLine = [&]() -> int {
    while (i < lines.size() && trim(lines[i]).empty()) ++i;
    return i < lines.size() ? static_cast<int>(i++) : -1;
  };
  const int versionLine = nextContentLine();
  if (versionLine < 0 || !startsWithIgnoringCase(trim(lines[static_cast<size_t>(versionLine)]), "version"))
    throw ParseError(path, lineLocation(versionLine < 0 ? 1 : versionLine + 1),
                     "expected the header 'Version 1.0' of a .pts file.");
  const int countLine = nextContentLine();
  const std::optional<long> count =
      countLine < 0 ? std::nullopt : parseInteger(lines[static_cast<size_t>(countLine)]);
  if (!count || *count < 0)
    throw ParseError(path, lineLocation(countLine < 0 ? versionLine + 2 : countLine + 1),
                     "expected the number of landmarks on the second line.");
  LandmarkList landmarks;
  std::set<std::string> seen;
  while (true) {
    const int index = nextContentLine();
    if (index < 0) break;
    const int lineNumber = index + 1;
    if (static_cast<long>(landmarks.size()) == *count)
      throw ParseError(path, lineLocation(lineNumber),
                       "more landmark lines than the " + std::to_string(*count) + " announced.");
    const std::vector<std::string> tokens = splitWhitespace(lines[static_cast<size_t>(index)]);
    if (tokens.size() != 4)
      throw ParseError(path, lineLocation(lineNumber),
                       "expected 'name x y z', found " + std::to_string(tokens.size()) + " fields.");
    NamedLandmark landmark;
    landmark.name = tokens[0];
    checkNewName(seen, landmark.name, path, lineNumber);
    bool missing = false;
    Vec3 position;
    for (int k = 0; k < 3; ++k) {
      const std::string& token = tokens[static_cast<size_t>(k + 1)];
      if (isMissingToken(token)) {
        missing = true;
        continue;
      }
      const std::optional<double> value = parseNumber(token);
      if (!value)
        throw ParseError(path, lineLocation(lineNumber),
                         "coordinate '" + token + "' of landmark '" + landmark.name + "' is not a number.");
      if (value.value() == kPtsMissingValue) missing = true;
      position[k] = value.value();
    }
    if (!missing) landmark.position = position;
    landmarks.push_back(landmark);
  }
  if (static_cast<long>(landmarks.size()) != *count)
    throw ParseError(path, lineLocation(static_cast<int>(lines.size())),
                     "announced " + std::to_string(*count) + " landmarks but found " +
                         std::to_string(landmarks.size()) + ".");
  return landmarks;
}

LandmarkList readLandmarksPts(const std::filesystem::path& path) { return parsePts(readWholeFile(path), path); }

void writeLandmarksPts(const std::filesystem::path& path, const LandmarkList& landmarks) {
  requireWhitespaceFreeNames(landmarks, ".pts", path);
  std::string text = "Version 1.0\n" + std::to_string(landmarks.size()) + "\n";
  const std::string missing = formatNumber(kPtsMissingValue);
  for (const NamedLandmark& landmark : landmarks) {
    text += landmark.name;
    for (int k = 0; k < 3; ++k) text += " " + (landmark.position ? formatNumber((*landmark.position)[k]) : missing);
    text += "\n";
  }
  writeTextFileAtomically(path, text);
}

}  // namespace ms
