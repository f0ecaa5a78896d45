// Wavefront OBJ reader: positions and faces; everything else (texture coordinates, normals,
// groups, materials, lines, points) is recognised and ignored.
#include <climits>
#include <map>
#include <string>

#include "core/common/errors.h"
#include "core/io/mesh_io.h"
#include "core/io/mesh_reading_support.h"

namespace ms::io_detail {
namespace {

bool isIgnoredKeyword(std::string_view keyword) {
  static const char* const kIgnored[] = {"vt", "vn", "vp", "g", "o", "s", "usemtl", "mtllib", "usemap", "maplib",
                                         "cstype", "deg", "bmat", "step", "curv", "curv2", "surf", "parm",
                                         "trim", "hole", "scrv", "sp", "end", "con", "mg", "bevel", "c_interp",
                                         "d_interp", "lod", "shadow_obj", "trace_obj", "ctech", "stech"};
  for (const char* ignored : kIgnored) {
    if (keyword == ignored) return true;
  }
  return false;
}

// The position index of one face corner token: "v", "v/vt", "v//vn" or "v/vt/vn".
bool parseCornerIndex(std::string_view token, long long& index) {
  const std::size_t slash = token.find('/');
  if (!parseInteger(token.substr(0, slash), index)) return false;
  if (slash == std::string_view::npos) return true;
  std::string_view rest = token.substr(slash + 1);
  const std::size_t second = rest.find('/');
  long long ignored = 0;
  const std::string_view texture = rest.substr(0, second);
  if (!texture.empty() && !parseInteger(texture, ignored)) return false;
  if (second == std::string_view::npos) return !texture.empty();
  const std::string_view normal = rest.substr(second + 1);
  return !normal.empty() && parseInteger(normal, ignored);
}

}  // namespace

TriangleMesh parseObj(std::string_view bytes, const std::string& sourceName, MeshReadInfo& info,
                      const Progress& progress) {
  if (trim(bytes).empty()) throw ParseError(sourceName, "", "the file is empty.");
  info.encoding = "obj ascii";
  TriangleMesh mesh;
  LineReader lines(bytes);
  std::string_view line;
  std::vector<int> corners;
  std::map<std::string, int> unknownKeywords;  // ordered, so the note is deterministic
  int ignoredLines = 0;
  while (lines.next(line)) {
    if (lines.lineNumber() % kProgressInterval == 0) {
      progress.step(1.0 - static_cast<double>(lines.remainingBytes()) / static_cast<double>(bytes.size()), "Reading OBJ");
    }
    Tokens tokens(stripComment(line));
    std::string_view keyword;
    if (!tokens.next(keyword)) continue;
    auto fail = [&](const std::string& what) { throw ParseError(sourceName, lineLocation(lines.lineNumber()), what); };
    if (keyword == "v") {
      Vec3 position;
      for (int axis = 0; axis < 3; ++axis) {
        std::string_view token;
        if (!tokens.next(token)) fail("a vertex needs three coordinates, found " + std::to_string(axis) + ".");
        if (!parseDouble(token, position[axis])) fail(quoteToken(token) + " is not a number.");
      }
      if (!position.allFinite()) {
        fail("vertex " + std::to_string(mesh.vertices.size()) + " has a coordinate that is not a finite number.");
      }
      if (mesh.vertices.size() >= static_cast<std::size_t>(INT_MAX)) fail("more vertices than supported.");
      mesh.vertices.push_back(position);  // an optional w and vertex colours follow; they are ignored
    } else if (keyword == "f" || keyword == "fo") {
      corners.clear();
      std::string_view token;
      const long long defined = static_cast<long long>(mesh.vertices.size());
      while (tokens.next(token)) {
        long long index = 0;
        if (!parseCornerIndex(token, index)) fail(quoteToken(token) + " is not a face corner (v, v/vt, v//vn or v/vt/vn).");
        if (index == 0) fail("vertex index 0 is invalid (OBJ indices start at 1; negative ones count back).");
        const long long resolved = index > 0 ? index - 1 : defined + index;
        if (resolved < 0 || resolved >= defined) {
          fail("vertex index " + std::to_string(index) + " is out of range (" + std::to_string(defined) +
               " vertices are defined before this line).");
        }
        corners.push_back(static_cast<int>(resolved));
      }
      if (corners.size() < 3) {
        fail("face " + std::to_string(mesh.triangles.size()) + " has " + std::to_string(corners.size()) +
             " corners; a face needs at least 3.");
      }
      appendFan(mesh.triangles, corners.data(), corners.size());
      if (corners.size() > 3) ++info.triangulatedPolygons;
    } else if (keyword == "l" || keyword == "p") {
      ++ignoredLines;
    } else if (!isIgnoredKeyword(keyword)) {
      ++unknownKeywords[std::string(keyword.substr(0, 40))];
    }
  }
  if (info.triangulatedPolygons > 0) {
    info.notes.push_back("Fan-triangulated " + std::to_string(info.triangulatedPolygons) + " polygons.");
  }
  if (ignoredLines > 0) info.notes.push_back("Ignored " + std::to_string(ignoredLines) + " line/point elements (l, p).");
  for (const auto& [keyword, count] : unknownKeywords) {
    if (info.notes.size() >= 20) break;
    info.notes.push_back("Ignored " + std::to_string(count) + " lines starting with the unknown keyword " +
                         quoteToken(keyword) + ".");
  }
  requireFaces(mesh, sourceName);
  progress.step(1.0, "Reading OBJ");
  return mesh;
}

}  // namespace ms::io_detail
