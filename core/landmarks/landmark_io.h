#pragma once
// Landmark files. One reader and one writer per format (landmark_<format>.cpp) and a dispatcher by
// extension. Positions are in the coordinates of the mesh file they were digitized on.
//
// Formats (extension -> layout; what "missing" looks like):
//   .csv       header `name,x,y,z`, one landmark per line; missing = empty x,y,z fields (or NA/NaN).
//   .fcsv      3D Slicer markups fiducial CSV (`# Markups fiducial file version`, `# CoordinateSystem`,
//              `# columns`); missing = Slicer 5 position-status column 3 (missing) or 0 (undefined).
//   .mrk.json  3D Slicer markups JSON, one "Fiducial" markup; controlPoints label/position;
//              missing = positionStatus "missing"/"undefined" (position written as "").
//   .pts       IDAV Landmark Editor / Morpho `Version 1.0`, count, `name x y z`; missing = 9999.
//   .nts       NTSYS-pc rectangular matrix, one specimen: rows = landmarks (labelled), columns x y z;
//              missing = the header's missing-value code (9999 when we write).
//   .stv       MorphoDig landmark file, block `0 N` of normal landmarks `name: x y z nx ny nz`;
//              the format has no missing marker, so missing landmarks are left out (absent names).
// Slicer coordinate systems: mesh files are taken to be in LPS, Slicer's default for model and
// markups files since 4.11; RAS positions are converted to LPS (x, y negated) on reading, and Slicer
// files are written in LPS.
//
// Readers throw FileError (cannot open) or ParseError (file + line, or file + JSON element).
// Writers save atomically and throw InvalidInputError when a name cannot be stored in the format
// (e.g. whitespace in a whitespace-separated format) and FileError when writing fails.
#include <filesystem>
#include <string>

#include "core/landmarks/landmark_set.h"

namespace ms {

enum class LandmarkFormat { Csv, Fcsv, MarkupsJson, Pts, Nts, Stv, Unknown };

// By (case-insensitive) extension; ".mrk.json" (and plain ".json") -> MarkupsJson.
LandmarkFormat landmarkFormatFromPath(const std::filesystem::path& path);
std::string landmarkFormatName(LandmarkFormat format);

// Dispatch by extension; an unknown extension is a FileError naming the supported ones.
LandmarkList readLandmarks(const std::filesystem::path& path);
// The reader of `format` on text already in memory (what the path readers run after reading the
// file); `sourceName` stands for the file in messages. Unknown format: InvalidInputError.
LandmarkList readLandmarksFromText(const std::string& text, LandmarkFormat format,
                                   const std::filesystem::path& sourceName);
void writeLandmarks(const std::filesystem::path& path, const LandmarkList& landmarks);

LandmarkList readLandmarksCsv(const std::filesystem::path& path);
void writeLandmarksCsv(const std::filesystem::path& path, const LandmarkList& landmarks);
LandmarkList readLandmarksFcsv(const std::filesystem::path& path);
void writeLandmarksFcsv(const std::filesystem::path& path, const LandmarkList& landmarks);
LandmarkList readLandmarksMarkupsJson(const std::filesystem::path& path);
void writeLandmarksMarkupsJson(const std::filesystem::path& path, const LandmarkList& landmarks);
LandmarkList readLandmarksPts(const std::filesystem::path& path);
void writeLandmarksPts(const std::filesystem::path& path, const LandmarkList& landmarks);
LandmarkList readLandmarksNts(const std::filesystem::path& path);
void writeLandmarksNts(const std::filesystem::path& path, const LandmarkList& landmarks);
LandmarkList readLandmarksStv(const std::filesystem::path& path);
void writeLandmarksStv(const std::filesystem::path& path, const LandmarkList& landmarks);

}  // namespace ms
