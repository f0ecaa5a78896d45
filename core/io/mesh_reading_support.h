#pragma once
// Internal helpers shared by the mesh readers of core/io (not part of the public API):
// line and token scanning over an in-memory buffer, strict number parsing, message pieces.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/errors.h"
#include "core/common/progress.h"
#include "core/io/mesh_io.h"
#include "core/mesh/triangle_mesh.h"

namespace ms::io_detail {

// Splits a buffer into lines ("\n" or "\r\n"); line numbers count from 1.
class LineReader {
public:
  explicit LineReader(std::string_view text, std::size_t start = 0, int firstLineNumber = 1);
  // Returns false at the end of the buffer. The returned line excludes the line break.
  bool next(std::string_view& line);
  int lineNumber() const { return lineNumber_; }  // the line last returned
  std::size_t remainingBytes() const { return text_.size() - position_; }
  std::size_t position() const { return position_; }  // offset of the next line

private:
  std::string_view text_;
  std::size_t position_ = 0;
  int lineNumber_ = 0;
};

// Whitespace-separated tokens of one line.
class Tokens {
public:
  explicit Tokens(std::string_view line) : line_(line) {}
  bool next(std::string_view& token);
  bool atEnd();  // only whitespace remains
  std::size_t countRemaining() const;

private:
  std::string_view line_;
  std::size_t position_ = 0;
};

inline bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }
std::string_view trim(std::string_view text);
// The part of `line` before the first `marker` character.
std::string_view stripComment(std::string_view line, char marker = '#');
bool equalsIgnoreCase(std::string_view a, std::string_view b);
bool startsWithIgnoreCase(std::string_view text, std::string_view prefix);

// Whole-token, locale-independent parsing; a leading '+' is accepted. False when the token is not
// entirely a number of that kind (or out of range). "nan"/"inf" parse; callers reject them.
bool parseDouble(std::string_view token, double& value);
bool parseFloat(std::string_view token, float& value);
bool parseInteger(std::string_view token, long long& value);

// A token for an error message: quoted, shortened, non-printable bytes escaped.
std::string quoteToken(std::string_view token);
std::string lineLocation(int line);  // "line 12"
std::string numberText(double value);  // shortest exact text, e.g. "57", "1.5", "nan"

// Appends the fan triangulation (c0, ci, ci+1) of a polygon with n >= 3 corners.
void appendFan(std::vector<Triangle>& triangles, const int* corners, std::size_t n);

// The bound the readers use before reserving for a count read from a header: every ASCII item needs
// at least one character plus one separator, so `items` items need 2 * items - 1 bytes.
bool asciiCountFits(long long items, std::size_t remainingBytes);

// Every reader ends here: a mesh without faces is not a surface.
void requireFaces(const TriangleMesh& mesh, const std::string& sourceName);

// Progress is reported every this many elements (cheap enough, frequent enough to cancel).
constexpr int kProgressInterval = 1 << 16;

// The per-format readers behind readMeshFromMemory; `info` is always valid here.
TriangleMesh parsePly(std::string_view bytes, const std::string& sourceName, MeshReadInfo& info,
                      const Progress& progress);
TriangleMesh parseObj(std::string_view bytes, const std::string& sourceName, MeshReadInfo& info,
                      const Progress& progress);
TriangleMesh parseStl(std::string_view bytes, const std::string& sourceName, MeshReadInfo& info,
                      const Progress& progress);
TriangleMesh parseOff(std::string_view bytes, const std::string& sourceName, MeshReadInfo& info,
                      const Progress& progress);

}  // namespace ms::io_detail
