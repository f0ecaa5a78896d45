#pragma once
// Text helpers shared by the landmark file readers and writers (internal to core/landmarks).
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "core/landmarks/landmark_set.h"

namespace ms::landmark_text {

// Lines without their terminators ("\n", "\r\n" or "\r").
std::vector<std::string> splitLines(const std::string& text);
std::string_view trim(std::string_view text);
std::vector<std::string> splitWhitespace(std::string_view line);
std::string toLower(std::string_view text);
bool startsWithIgnoringCase(std::string_view text, std::string_view prefix);

// A finite number in C locale syntax (leading '+' allowed); nullopt for anything else, including
// NaN and infinity in any spelling ("nan", "-nan", "inf", "1e999"): callers test isMissingToken first.
std::optional<double> parseNumber(std::string_view text);
// True for the tokens that mean "no value": empty, NA, NaN (any case).
bool isMissingToken(std::string_view text);
std::optional<long> parseInteger(std::string_view text);

// Shortest decimal that reads back to the same double (std::to_chars), so files round-trip exactly.
std::string formatNumber(double value);

// Fields of one CSV line; quoted fields may contain the separator and "" for a quote.
std::vector<std::string> splitCsvLine(std::string_view line, char separator = ',');
// Quotes a CSV field when it holds the separator, a quote or surrounding spaces.
std::string quoteCsvField(const std::string& field, char separator = ',');

// InvalidInputError when a name is empty or contains whitespace (formats that split on whitespace).
void requireWhitespaceFreeNames(const LandmarkList& landmarks, const std::string& formatName,
                                const std::filesystem::path& path);
// ParseError at `line` when `name` is empty or was already seen in this file.
void checkNewName(std::set<std::string>& seen, const std::string& name, const std::filesystem::path& path,
                  int line);

std::string lineLocation(int line);

// The readers on text in memory (landmark_<format>.cpp); `path` names the source in messages.
LandmarkList parseCsv(const std::string& text, const std::filesystem::path& path);
LandmarkList parseFcsv(const std::string& text, const std::filesystem::path& path);
LandmarkList parseMarkupsJson(const std::string& text, const std::filesystem::path& path);
LandmarkList parsePts(const std::string& text, const std::filesystem::path& path);
LandmarkList parseNts(const std::string& text, const std::filesystem::path& path);
LandmarkList parseStv(const std::string& text, const std::filesystem::path& path);

}  // namespace ms::landmark_text
