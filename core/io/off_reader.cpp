// OFF reader (Geomview Object File Format): OFF, COFF, NOFF, CNOFF, STOFF and their combinations,
// ASCII only. Each vertex and face occupies one line; values after the ones needed (normals,
// colours, texture coordinates) are ignored.
#include <climits>
#include <string>

#include "core/common/errors.h"
#include "core/io/mesh_io.h"
#include "core/io/mesh_reading_support.h"

namespace ms::io_detail {
namespace {

// Accepts [ST][C][N][4][n]OFF; returns false for other words.
bool isOffKeyword(std::string_view word, bool& fourDimensional, bool& nDimensional) {
  if (word.size() < 3 || word.substr(word.size() - 3) != "OFF") return false;
  std::string_view prefix = word.substr(0, word.size() - 3);
  if (prefix.substr(0, 2) == "ST") prefix.remove_prefix(2);
  if (!prefix.empty() && prefix.front() == 'C') prefix.remove_prefix(1);
  if (!prefix.empty() && prefix.front() == 'N') prefix.remove_prefix(1);
  fourDimensional = !prefix.empty() && prefix.front() == '4';
  if (fourDimensional) prefix.remove_prefix(1);
  nDimensional = !prefix.empty() && prefix.front() == 'n';
  if (nDimensional) prefix.remove_prefix(1);
  return prefix.empty();
}

// The next line with content after removing comments; false at the end of the file.
bool nextContentLine(LineReader& lines, std::string_view& line) {
  while (lines.next(line)) {
    line = trim(stripComment(line));
    if (!line.empty()) return true;
  }
  return false;
}

}  // namespace

TriangleMesh parseOff(std::string_view bytes, const std::string& sourceName, MeshReadInfo& info,
                      const Progress& progress) {
  LineReader lines(bytes);
  std::string_view line;
  if (!nextContentLine(lines, line)) throw ParseError(sourceName, "", "the file is empty.");
  auto fail = [&](const std::string& location, const std::string& what) {
    throw ParseError(sourceName, location.empty() ? lineLocation(lines.lineNumber()) : location, what);
  };
  const std::string headerWhere = "header, line " + std::to_string(lines.lineNumber());
  Tokens tokens(line);
  std::string_view word;
  tokens.next(word);
  bool fourD = false, nD = false;
  if (isOffKeyword(word, fourD, nD)) {
    if (fourD || nD) fail(headerWhere, "4D and n-dimensional OFF (" + quoteToken(word) + ") are not supported; only 3D surfaces are.");
    std::string_view next;
    Tokens peek = tokens;
    if (peek.next(next) && next == "BINARY") fail(headerWhere, "binary OFF is not supported; convert the file to ASCII OFF.");
    if (tokens.atEnd()) {
      if (!nextContentLine(lines, line)) fail(headerWhere, "the file ends after the OFF keyword (no vertex and face counts).");
      tokens = Tokens(line);
    }
  } else {
    long long ignored = 0;
    if (!parseInteger(word, ignored)) fail(headerWhere, "not an OFF file: it starts with " + quoteToken(word) + ", expected 'OFF'.");
    tokens = Tokens(line);  // the keyword is optional: this line holds the counts
    info.notes.push_back("The OFF keyword is missing; read the counts from the first line.");
  }
  const std::string countsWhere = "header, line " + std::to_string(lines.lineNumber());
  long long counts[2] = {0, 0};
  const char* names[2] = {"vertex", "face"};
  for (int i = 0; i < 2; ++i) {
    std::string_view token;
    if (!tokens.next(token)) fail(countsWhere, std::string("the ") + names[i] + " count is missing.");
    if (!parseInteger(token, counts[i]) || counts[i] < 0 || counts[i] > INT_MAX) {
      fail(countsWhere, std::string("the ") + names[i] + " count " + quoteToken(token) + " is not a valid count.");
    }
  }
  const long long vertexCount = counts[0], faceCount = counts[1];
  // Every vertex has at least 3 values and every face at least 4 ("3 i j k").
  if (!asciiCountFits(3 * vertexCount + 4 * faceCount, lines.remainingBytes())) {
    fail(countsWhere, "the header declares " + std::to_string(vertexCount) + " vertices and " + std::to_string(faceCount) +
                          " faces, more than the remaining " + std::to_string(lines.remainingBytes()) +
                          " bytes can hold.");
  }
  info.encoding = "off ascii";
  TriangleMesh mesh;
  mesh.vertices.reserve(static_cast<std::size_t>(vertexCount));
  mesh.triangles.reserve(static_cast<std::size_t>(faceCount));
  const long long total = vertexCount + faceCount;
  // Locations are only built on failure: "line 12 (vertex 3)".
  auto failAt = [&](const char* kind, long long index, const std::string& what) {
    fail(lineLocation(lines.lineNumber()) + " (" + kind + " " + std::to_string(index) + ")", what);
  };
  for (long long v = 0; v < vertexCount; ++v) {
    if (v % kProgressInterval == 0) progress.step(static_cast<double>(v) / static_cast<double>(total), "Reading OFF");
    if (!nextContentLine(lines, line)) {
      fail("vertex " + std::to_string(v),
           "the file is truncated: it ends after " + std::to_string(v) + " of " + std::to_string(vertexCount) + " vertices.");
    }
    Tokens values(line);
    Vec3 position;
    for (int axis = 0; axis < 3; ++axis) {
      std::string_view token;
      if (!values.next(token)) failAt("vertex", v, "a vertex needs three coordinates, found " + std::to_string(axis) + ".");
      if (!parseDouble(token, position[axis])) failAt("vertex", v, quoteToken(token) + " is not a number.");
    }
    if (!position.allFinite()) failAt("vertex", v, "a coordinate is not a finite number.");
    mesh.vertices.push_back(position);
  }
  std::vector<int> corners;
  for (long long f = 0; f < faceCount; ++f) {
    if (f % kProgressInterval == 0) progress.step(static_cast<double>(vertexCount + f) / static_cast<double>(total), "Reading OFF");
    if (!nextContentLine(lines, line)) {
      fail("face " + std::to_string(f), "the file is truncated: it ends after " + std::to_string(f) + " of " + std::to_string(faceCount) + " faces.");
    }
    Tokens values(line);
    std::string_view token;
    long long n = 0;
    values.next(token);
    if (!parseInteger(token, n)) failAt("face", f, "the corner count " + quoteToken(token) + " is not an integer.");
    if (n < 3) failAt("face", f, "the face has " + std::to_string(n) + " corners; a face needs at least 3.");
    if (static_cast<unsigned long long>(n) > values.countRemaining()) {
      failAt("face", f, "the face declares " + std::to_string(n) + " corners but the line lists only " +
                   std::to_string(values.countRemaining()) + " values.");
    }
    corners.resize(static_cast<std::size_t>(n));
    for (long long c = 0; c < n; ++c) {
      long long index = 0;
      values.next(token);
      if (!parseInteger(token, index)) failAt("face", f, "the corner index " + quoteToken(token) + " is not an integer.");
      if (index < 0 || index >= vertexCount) {
        failAt("face", f, "corner index " + std::to_string(index) + " is out of range (the file declares " +
                     std::to_string(vertexCount) + " vertices).");
      }
      corners[static_cast<std::size_t>(c)] = static_cast<int>(index);
    }
    appendFan(mesh.triangles, corners.data(), corners.size());  // any colour after the indices is ignored
    if (n > 3) ++info.triangulatedPolygons;
  }
  if (nextContentLine(lines, line)) info.notes.push_back("Ignored content after the last face (from line " + std::to_string(lines.lineNumber()) + ").");
  if (info.triangulatedPolygons > 0) {
    info.notes.push_back("Fan-triangulated " + std::to_string(info.triangulatedPolygons) + " polygons.");
  }
  requireFaces(mesh, sourceName);
  progress.step(1.0, "Reading OFF");
  return mesh;
}

}  // namespace ms::io_detail
