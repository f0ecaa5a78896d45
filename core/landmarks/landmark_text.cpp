#include "core/landmarks/landmark_text.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>

#include "core/common/errors.h"

namespace ms::landmark_text {

std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::string current;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n' || c == '\r') {
      lines.push_back(current);
      current.clear();
      if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
    } else {
      current.push_back(c);
    }
  }
  if (!current.empty()) lines.push_back(current);
  return lines;
}

std::string_view trim(std::string_view text) {
  size_t begin = 0, end = text.size();
  while (begin < end && std::isspace(static_cast<unsigned char>(text[begin]))) ++begin;
  while (end > begin && std::isspace(static_cast<unsigned char>(text[end - 1]))) --end;
  return text.substr(begin, end - begin);
}

std::vector<std::string> splitWhitespace(std::string_view line) {
  std::vector<std::string> tokens;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    const size_t start = i;
    while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    if (i > start) tokens.emplace_back(line.substr(start, i - start));
  }
  return tokens;
}

std::string toLower(std::string_view text) {
  std::string lower(text);
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return lower;
}

bool startsWithIgnoringCase(std::string_view text, std::string_view prefix) {
  return text.size() >= prefix.size() && toLower(text.substr(0, prefix.size())) == toLower(prefix);
}

bool isMissingToken(std::string_view text) {
  const std::string lower = toLower(trim(text));
  return lower.empty() || lower == "na" || lower == "nan";
}

std::optional<double> parseNumber(std::string_view text) {
  text = trim(text);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text.empty()) return std::nullopt;
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::optional<long> parseInteger(std::string_view text) {
  text = trim(text);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  long value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

std::string formatNumber(double value) {
  char buffer[64];
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof(buffer), value);
  if (error != std::errc()) throw InvalidInputError("Could not format a landmark coordinate.");
  return std::string(buffer, end);
}

std::vector<std::string> splitCsvLine(std::string_view line, char separator) {
  std::vector<std::string> fields;
  std::string field;
  bool quoted = false;
  bool fieldStarted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"') {
        if (i + 1 < line.size() && line[i + 1] == '"') {
          field.push_back('"');
          ++i;
        } else {
          quoted = false;
        }
      } else {
        field.push_back(c);
      }
    } else if (c == separator) {
      fields.push_back(field);
      field.clear();
      fieldStarted = false;
    } else if (c == '"' && !fieldStarted && std::string(trim(field)).empty()) {
      field.clear();
      quoted = true;
      fieldStarted = true;
    } else {
      field.push_back(c);
      if (!std::isspace(static_cast<unsigned char>(c))) fieldStarted = true;
    }
  }
  fields.push_back(field);
  return fields;
}

std::string quoteCsvField(const std::string& field, char separator) {
  const bool needsQuotes = field.find(separator) != std::string::npos || field.find('"') != std::string::npos ||
                           (!field.empty() && (std::isspace(static_cast<unsigned char>(field.front())) ||
                                               std::isspace(static_cast<unsigned char>(field.back()))));
  if (!needsQuotes) return field;
  std::string quoted = "\"";
  for (char c : field) {
    if (c == '"') quoted.push_back('"');
    quoted.push_back(c);
  }
  quoted.push_back('"');
  return quoted;
}

void requireWhitespaceFreeNames(const LandmarkList& landmarks, const std::string& formatName,
                                const std::filesystem::path& path) {
  for (const NamedLandmark& landmark : landmarks) {
    const bool hasSpace = std::any_of(landmark.name.begin(), landmark.name.end(),
                                      [](unsigned char c) { return std::isspace(c) != 0; });
    if (landmark.name.empty() || hasSpace)
      throw InvalidInputError(path.string() + ": landmark name '" + landmark.name + "' cannot be written as " +
                              formatName + " (names there must be non-empty and free of whitespace).");
  }
}

void checkNewName(std::set<std::string>& seen, const std::string& name, const std::filesystem::path& path,
                  int line) {
  if (name.empty()) throw ParseError(path, lineLocation(line), "empty landmark name.");
  if (!seen.insert(name).second) throw ParseError(path, lineLocation(line), "landmark '" + name + "' appears twice.");
}

std::string lineLocation(int line) { return "line " + std::to_string(line); }

}  // namespace ms::landmark_text
