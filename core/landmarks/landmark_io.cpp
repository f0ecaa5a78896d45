#include "core/landmarks/landmark_io.h"

#include "core/common/errors.h"
#include "core/landmarks/landmark_text.h"

namespace ms {

LandmarkFormat landmarkFormatFromPath(const std::filesystem::path& path) {
  const std::string name = landmark_text::toLower(path.filename().string());
  auto endsWith = [&](const std::string& suffix) {
    return name.size() >= suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  if (endsWith(".json")) return LandmarkFormat::MarkupsJson;  // covers .mrk.json
  if (endsWith(".fcsv")) return LandmarkFormat::Fcsv;
  if (endsWith(".csv")) return LandmarkFormat::Csv;
  if (endsWith(".pts")) return LandmarkFormat::Pts;
  if (endsWith(".nts")) return LandmarkFormat::Nts;
  if (endsWith(".stv")) return LandmarkFormat::Stv;
  return LandmarkFormat::Unknown;
}

std::string landmarkFormatName(LandmarkFormat format) {
  switch (format) {
    case LandmarkFormat::Csv: return "CSV";
    case LandmarkFormat::Fcsv: return "Slicer FCSV";
    case LandmarkFormat::MarkupsJson: return "Slicer markups JSON";
    case LandmarkFormat::Pts: return "Landmark Editor PTS";
    case LandmarkFormat::Nts: return "NTSYS NTS";
    case LandmarkFormat::Stv: return "MorphoDig STV";
    case LandmarkFormat::Unknown: break;
  }
  return "unknown";
}

namespace {

[[noreturn]] void unknownFormat(const std::filesystem::path& path) {
  throw FileError(path, "unknown landmark file extension; supported: .csv, .fcsv, .mrk.json, .pts, .nts, .stv.");
}

}  // namespace

LandmarkList readLandmarks(const std::filesystem::path& path) {
  switch (landmarkFormatFromPath(path)) {
    case LandmarkFormat::Csv: return readLandmarksCsv(path);
    case LandmarkFormat::Fcsv: return readLandmarksFcsv(path);
    case LandmarkFormat::MarkupsJson: return readLandmarksMarkupsJson(path);
    case LandmarkFormat::Pts: return readLandmarksPts(path);
    case LandmarkFormat::Nts: return readLandmarksNts(path);
    case LandmarkFormat::Stv: return readLandmarksStv(path);
    case LandmarkFormat::Unknown: break;
  }
  unknownFormat(path);
}

LandmarkList readLandmarksFromText(const std::string& text, LandmarkFormat format,
                                   const std::filesystem::path& sourceName) {
  switch (format) {
    case LandmarkFormat::Csv: return landmark_text::parseCsv(text, sourceName);
    case LandmarkFormat::Fcsv: return landmark_text::parseFcsv(text, sourceName);
    case LandmarkFormat::MarkupsJson: return landmark_text::parseMarkupsJson(text, sourceName);
    case LandmarkFormat::Pts: return landmark_text::parsePts(text, sourceName);
    case LandmarkFormat::Nts: return landmark_text::parseNts(text, sourceName);
    case LandmarkFormat::Stv: return landmark_text::parseStv(text, sourceName);
    case LandmarkFormat::Unknown: break;
  }
  throw InvalidInputError(sourceName.string() + ": no landmark format given for the text.");
}

void writeLandmarks(const std::filesystem::path& path, const LandmarkList& landmarks) {
  switch (landmarkFormatFromPath(path)) {
    case LandmarkFormat::Csv: return writeLandmarksCsv(path, landmarks);
    case LandmarkFormat::Fcsv: return writeLandmarksFcsv(path, landmarks);
    case LandmarkFormat::MarkupsJson: return writeLandmarksMarkupsJson(path, landmarks);
    case LandmarkFormat::Pts: return writeLandmarksPts(path, landmarks);
    case LandmarkFormat::Nts: return writeLandmarksNts(path, landmarks);
    case LandmarkFormat::Stv: return writeLandmarksStv(path, landmarks);
    case LandmarkFormat::Unknown: break;
  }
  unknownFormat(path);
}

}  // namespace ms
