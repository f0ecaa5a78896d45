#include "core/io/mesh_reading_support.h"

#include <cctype>
#include <charconv>
#include <cstdio>
#include <limits>

namespace ms::io_detail {

LineReader::LineReader(std::string_view text, std::size_t start, int firstLineNumber)
    : text_(text), position_(start < text.size() ? start : text.size()), lineNumber_(firstLineNumber - 1) {}

bool LineReader::next(std::string_view& line) {
  if (position_ >= text_.size()) return false;
  const std::size_t end = text_.find('\n', position_);
  const std::size_t stop = end == std::string_view::npos ? text_.size() : end;
  line = text_.substr(position_, stop - position_);
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  position_ = end == std::string_view::npos ? text_.size() : end + 1;
  ++lineNumber_;
  return true;
}

bool Tokens::next(std::string_view& token) {
  while (position_ < line_.size() && isSpace(line_[position_])) ++position_;
  if (position_ >= line_.size()) return false;
  const std::size_t begin = position_;
  while (position_ < line_.size() && !isSpace(line_[position_])) ++position_;
  token = line_.substr(begin, position_ - begin);
  return true;
}

bool Tokens::atEnd() {
  while (position_ < line_.size() && isSpace(line_[position_])) ++position_;
  return position_ >= line_.size();
}

std::size_t Tokens::countRemaining() const {
  std::size_t count = 0;
  bool inToken = false;
  for (std::size_t i = position_; i < line_.size(); ++i) {
    const bool space = isSpace(line_[i]);
    if (!space && !inToken) ++count;
    inToken = !space;
  }
  return count;
}

std::string_view trim(std::string_view text) {
  while (!text.empty() && isSpace(text.front())) text.remove_prefix(1);
  while (!text.empty() && isSpace(text.back())) text.remove_suffix(1);
  return text;
}

std::string_view stripComment(std::string_view line, char marker) {
  const std::size_t at = line.find(marker);
  return at == std::string_view::npos ? line : line.substr(0, at);
}

bool equalsIgnoreCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i]))) return false;
  }
  return true;
}

bool startsWithIgnoreCase(std::string_view text, std::string_view prefix) {
  return text.size() >= prefix.size() && equalsIgnoreCase(text.substr(0, prefix.size()), prefix);
}

namespace {

template <typename T>
bool parseWhole(std::string_view token, T& value) {
  bool hadPlus = false;
  if (!token.empty() && token.front() == '+') {
    token.remove_prefix(1);
    hadPlus = true;
  }
  if (token.empty() || (hadPlus && (token.front() == '+' || token.front() == '-'))) return false;
  const char* end = token.data() + token.size();
  const auto result = std::from_chars(token.data(), end, value);
  return result.ec == std::errc() && result.ptr == end;
}

}  // namespace

bool parseDouble(std::string_view token, double& value) { return parseWhole(token, value); }
bool parseFloat(std::string_view token, float& value) { return parseWhole(token, value); }
bool parseInteger(std::string_view token, long long& value) { return parseWhole(token, value); }

std::string quoteToken(std::string_view token) {
  constexpr std::size_t kMaxShown = 40;
  std::string text = "'";
  for (std::size_t i = 0; i < token.size() && i < kMaxShown; ++i) {
    const unsigned char c = static_cast<unsigned char>(token[i]);
    if (std::isprint(c)) {
      text += static_cast<char>(c);
    } else {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\x%02x", c);
      text += escaped;
    }
  }
  if (token.size() > kMaxShown) text += "...";
  return text + "'";
}

std::string lineLocation(int line) { return "line " + std::to_string(line); }

std::string numberText(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

void appendFan(std::vector<Triangle>& triangles, const int* corners, std::size_t n) {
  for (std::size_t i = 1; i + 1 < n; ++i) triangles.push_back({corners[0], corners[i], corners[i + 1]});
}

bool asciiCountFits(long long items, std::size_t remainingBytes) {
  if (items <= 0) return true;
  // 2 * items - 1 <= remaining, written without overflow.
  return static_cast<unsigned long long>(items) <= (static_cast<unsigned long long>(remainingBytes) + 1) / 2;
}

void requireFaces(const TriangleMesh& mesh, const std::string& sourceName) {
  if (mesh.triangles.empty()) {
    throw ParseError(sourceName, "",
                     "the file contains no faces (" + std::to_string(mesh.vertices.size()) +
                         " vertices); a surface mesh is needed, not a point cloud.");
  }
}

}  // namespace ms::io_detail
