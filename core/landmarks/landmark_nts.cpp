// NTSYS-pc .nts landmarks of one specimen (Rohlf 2012, NTSYSpc 2.2 manual). Layout as documented and
// parsed by geomorph's readland.nts (geomorphR/geomorph, R/readland.nts.r):
//   lines starting with '"' (or "'") are comments;
//   parameter line "1 ROWS[L] COLS[L] MISSING [MISSING_VALUE] DIM=k": 1 = rectangular matrix, an L
//   after ROWS / COLS means row / column labels follow, MISSING is 0 (complete) or 1 followed by the
//   code that marks missing values; DIM=k (any case) is the landmark dimension;
//   then the row labels, the column labels, and ROWS x COLS numbers, all whitespace-separated.
// We read the single-specimen layout (one row per landmark, COLS = 3, row labels = landmark names)
// and the one-specimen multi-specimen layout (ROWS = 1, COLS = 3 x landmarks; landmarks are then named
// by their 1-based index since the format carries no landmark names there). A landmark with any
// missing coordinate (the missing code, or NA) is missing. We write the single-specimen layout with
// the missing code 9999 when a landmark is missing.
#include "core/common/atomic_file.h"
#include "core/common/errors.h"
#include "core/landmarks/landmark_io.h"
#include "core/landmarks/landmark_text.h"

namespace ms {

using namespace landmark_text;

namespace {

constexpr double kNtsMissingValue = 9999.0;

struct Token {
  std::string text;
  int line = 0;
};

struct Dimension {
  long count = 0;
  bool labelled = false;
};

Dimension parseDimension(const Token& token, const std::filesystem::path& path, const char* what) {
  std::string text = token.text;
  Dimension dimension;
  if (!text.empty() && (text.back() == 'L' || text.back() == 'l')) {
    dimension.labelled = true;
    text.pop_back();
  }
  const std::optional<long> count = parseInteger(text);
  if (!count || *count < 0)
    throw ParseError(path, lineLocation(token.line), std::string("the ") + what + " count '" + token.text +
                                                         "' of the parameter line is not a number.");
  dimension.count = *count;
  return dimension;
}

}  // namespace

LandmarkList landmark_text::parseNts(const std::string& text, const std::filesystem::path& path) {
  const std::vector<std::string> lines = splitLines(text);
  std::vector<Token> header;
  std::vector<Token> body;
  bool haveHeader = false;
  for (size_t i = 0; i < lines.size(); ++i) {
    const std::string_view line = trim(lines[i]);
    if (line.empty() || line.front() == '"' || line.front() == '\'') continue;
    for (std::string& token : splitWhitespace(line))
      (haveHeader ? body : header).push_back({std::move(token), static_cast<int>(i) + 1});
    haveHeader = true;
  }
  if (header.empty()) throw ParseError(path, "line 1", "no NTSYS parameter line found.");
  const int headerLine = header.front().line;
  if (header[0].text != "1")
    throw ParseError(path, lineLocation(headerLine), "the parameter line must start with 1 (a rectangular matrix).");
  if (header.size() < 5)
    throw ParseError(path, lineLocation(headerLine), "the parameter line needs '1 ROWS COLS MISSING ... DIM=3'.");
  const Dimension rows = parseDimension(header[1], path, "row");
  const Dimension columns = parseDimension(header[2], path, "column");
  const std::optional<long> missingFlag = parseInteger(header[3].text);
  if (!missingFlag || (*missingFlag != 0 && *missingFlag != 1))
    throw ParseError(path, lineLocation(headerLine), "the missing-data flag must be 0 or 1, found '" + header[3].text + "'.");
  std::optional<double> missingValue;
  size_t next = 4;
  if (*missingFlag == 1) {
    // A NaN / NA code needs no comparison: isMissingToken catches those tokens below.
    const bool missingToken = isMissingToken(header[4].text);
    if (!missingToken) missingValue = parseNumber(header[4].text);
    if (!missingToken && !missingValue)
      throw ParseError(path, lineLocation(headerLine), "the missing-value code '" + header[4].text + "' is not a number.");
    next = 5;
  }
  long dimension = -1;
  for (size_t i = next; i < header.size(); ++i)
    if (startsWithIgnoringCase(header[i].text, "dim=")) dimension = parseInteger(header[i].text.substr(4)).value_or(-1);
  if (dimension != 3)
    throw ParseError(path, lineLocation(headerLine), "expected DIM=3 on the parameter line (3D landmarks).");

  long landmarkCount = 0;
  bool rowsAreLandmarks = true;
  if (columns.count == 3) {
    landmarkCount = rows.count;
  } else if (rows.count == 1 && columns.count % 3 == 0) {
    landmarkCount = columns.count / 3;
    rowsAreLandmarks = false;
  } else {
    throw ParseError(path, lineLocation(headerLine),
                     "expected one specimen: one row per landmark with 3 columns, or 1 row of 3 x landmarks columns.");
  }

  // Every landmark needs three values: refuse impossible counts before allocating for them.
  if (static_cast<unsigned long>(landmarkCount) > body.size() / 3)
    throw ParseError(path, lineLocation(body.empty() ? headerLine : body.back().line),
                     "the file ends before all coordinates were read (the parameter line announces " +
                         std::to_string(landmarkCount) + " landmarks, the file holds " + std::to_string(body.size()) +
                         " values).");
  size_t cursor = 0;
  auto take = [&](const char* what) -> const Token& {
    if (cursor >= body.size())
      throw ParseError(path, lineLocation(body.empty() ? headerLine : body.back().line),
                       std::string("the file ends before all ") + what + " were read.");
    return body[cursor++];
  };
  std::vector<std::string> names;
  std::set<std::string> seen;
  if (rows.labelled)
    for (long r = 0; r < rows.count; ++r) {
      const Token& label = take("row labels");
      if (rowsAreLandmarks) {
        checkNewName(seen, label.text, path, label.line);
        names.push_back(label.text);
      }
    }
  if (columns.labelled)
    for (long c = 0; c < columns.count; ++c) take("column labels");
  for (long l = static_cast<long>(names.size()); l < landmarkCount; ++l) names.push_back(std::to_string(l + 1));

  LandmarkList landmarks;
  for (long l = 0; l < landmarkCount; ++l) {
    NamedLandmark landmark{names[static_cast<size_t>(l)], std::nullopt};
    bool missing = false;
    Vec3 position;
    for (int k = 0; k < 3; ++k) {
      const Token& token = take("coordinates");
      if (isMissingToken(token.text)) {
        missing = true;
        continue;
      }
      const std::optional<double> value = parseNumber(token.text);
      if (!value)
        throw ParseError(path, lineLocation(token.line), "coordinate '" + token.text + "' is not a number.");
      if (missingValue && *value == *missingValue) missing = true;
      position[k] = *value;
    }
    if (!missing) landmark.position = position;
    landmarks.push_back(landmark);
  }
  if (cursor < body.size())
    throw ParseError(path, lineLocation(body[cursor].line), "unexpected values after the " +
                                                                 std::to_string(landmarkCount) + " landmarks.");
  return landmarks;
}

LandmarkList readLandmarksNts(const std::filesystem::path& path) { return parseNts(readWholeFile(path), path); }

void writeLandmarksNts(const std::filesystem::path& path, const LandmarkList& landmarks) {
  requireWhitespaceFreeNames(landmarks, ".nts", path);
  bool anyMissing = false;
  for (const NamedLandmark& landmark : landmarks) anyMissing = anyMissing || !landmark.position;
  const std::string missing = formatNumber(kNtsMissingValue);
  std::string text = "\" MorphoSphere landmarks: one row per landmark, columns x y z\n";
  text += "1 " + std::to_string(landmarks.size()) + "L 3 " + (anyMissing ? "1 " + missing : std::string("0")) +
          " DIM=3\n";
  for (size_t i = 0; i < landmarks.size(); ++i) text += (i ? " " : "") + landmarks[i].name;
  text += "\n";
  for (const NamedLandmark& landmark : landmarks) {
    for (int k = 0; k < 3; ++k)
      text += (k ? " " : "") + (landmark.position ? formatNumber((*landmark.position)[k]) : missing);
    text += "\n";
  }
  writeTextFileAtomically(path, text);
}

}  // namespace ms
