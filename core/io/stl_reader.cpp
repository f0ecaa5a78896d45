// STL reader (ASCII and binary). STL stores every triangle with its own three corners; corners with
// bit-identical coordinates are welded into one vertex, numbered in order of first appearance.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <unordered_map>

#include "core/common/errors.h"
#include "core/io/mesh_io.h"
#include "core/io/mesh_reading_support.h"

namespace ms::io_detail {
namespace {

constexpr std::size_t kBinaryHeaderBytes = 84;  // 80-byte comment + uint32 triangle count
constexpr std::size_t kBinaryTriangleBytes = 50;  // normal, three corners (12 floats), uint16 attribute

struct CornerKey {
  std::uint64_t bits[3];
  bool operator==(const CornerKey& other) const { return std::memcmp(bits, other.bits, sizeof bits) == 0; }
};
struct CornerKeyHash {
  std::size_t operator()(const CornerKey& key) const {
    std::uint64_t h = 1469598103934665603ull;
    for (std::uint64_t b : key.bits) h = (h ^ b) * 1099511628211ull ^ (b >> 29);
    return static_cast<std::size_t>(h);
  }
};

// Assigns vertex indices to corners; the map is only looked up, never iterated, so the numbering is
// the deterministic first-appearance order.
class Welder {
public:
  explicit Welder(TriangleMesh& mesh) : mesh_(mesh) {}
  int add(Vec3 p) {
    p += Vec3::Zero();  // -0.0 + 0.0 == +0.0: a signed zero must not split a vertex
    CornerKey key{};
    for (int axis = 0; axis < 3; ++axis) std::memcpy(&key.bits[axis], &p[axis], sizeof(double));
    ++corners_;
    const auto [it, inserted] = index_.emplace(key, static_cast<int>(mesh_.vertices.size()));
    if (inserted) mesh_.vertices.push_back(p);
    return it->second;
  }
  int welded() const { return static_cast<int>(corners_ - static_cast<long long>(mesh_.vertices.size())); }
  void reserve(std::size_t corners) { index_.reserve(corners); mesh_.vertices.reserve(corners / 2 + 3); }

private:
  TriangleMesh& mesh_;
  std::unordered_map<CornerKey, int, CornerKeyHash> index_;
  long long corners_ = 0;
};

float loadLittleEndianFloat(const unsigned char* data) {
  const std::uint32_t bits = static_cast<std::uint32_t>(data[0]) | static_cast<std::uint32_t>(data[1]) << 8 |
                             static_cast<std::uint32_t>(data[2]) << 16 | static_cast<std::uint32_t>(data[3]) << 24;
  float value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

std::uint32_t binaryTriangleCount(std::string_view bytes) {
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data()) + 80;
  return static_cast<std::uint32_t>(data[0]) | static_cast<std::uint32_t>(data[1]) << 8 |
         static_cast<std::uint32_t>(data[2]) << 16 | static_cast<std::uint32_t>(data[3]) << 24;
}

bool hasExactBinarySize(std::string_view bytes) {
  return bytes.size() >= kBinaryHeaderBytes &&
         (bytes.size() - kBinaryHeaderBytes) / kBinaryTriangleBytes == binaryTriangleCount(bytes) &&
         (bytes.size() - kBinaryHeaderBytes) % kBinaryTriangleBytes == 0;
}

void finish(TriangleMesh& mesh, const Welder& welder, const std::string& sourceName, MeshReadInfo& info) {
  requireFaces(mesh, sourceName);
  info.weldedVertices = welder.welded();
  info.notes.push_back("Welded " + std::to_string(info.weldedVertices) + " bit-identical corners into " +
                       std::to_string(mesh.vertices.size()) + " vertices.");
  int degenerate = 0;
  for (const Triangle& t : mesh.triangles) degenerate += t[0] == t[1] || t[1] == t[2] || t[0] == t[2];
  if (degenerate > 0) info.notes.push_back(std::to_string(degenerate) + " triangles repeat a vertex after welding.");
}

TriangleMesh parseBinaryStl(std::string_view bytes, const std::string& sourceName, MeshReadInfo& info,
                            const Progress& progress) {
  const std::uint32_t count = binaryTriangleCount(bytes);
  const unsigned long long needed = kBinaryHeaderBytes + static_cast<unsigned long long>(count) * kBinaryTriangleBytes;
  if (needed != bytes.size()) {
    throw ParseError(sourceName, "header",
                     "the binary STL header declares " + std::to_string(count) + " triangles, which need " +
                         std::to_string(needed) + " bytes, but the file has " + std::to_string(bytes.size()) +
                         (needed > bytes.size() ? " bytes (truncated file?)." : " bytes."));
  }
  info.encoding = "stl binary";
  TriangleMesh mesh;
  mesh.triangles.reserve(count);
  Welder welder(mesh);
  welder.reserve(static_cast<std::size_t>(count) * 3);
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data()) + kBinaryHeaderBytes;
  for (std::uint32_t t = 0; t < count; ++t, data += kBinaryTriangleBytes) {
    if (t % kProgressInterval == 0) progress.step(static_cast<double>(t) / count, "Reading STL");
    Triangle triangle{};
    for (int corner = 0; corner < 3; ++corner) {
      const unsigned char* p = data + 12 + 12 * corner;
      const Vec3 position(loadLittleEndianFloat(p), loadLittleEndianFloat(p + 4), loadLittleEndianFloat(p + 8));
      if (!position.allFinite()) {
        throw ParseError(sourceName, "triangle " + std::to_string(t), "a corner coordinate is not a finite number.");
      }
      triangle[corner] = welder.add(position);
    }
    mesh.triangles.push_back(triangle);
  }
  finish(mesh, welder, sourceName, info);
  return mesh;
}

TriangleMesh parseAsciiStl(std::string_view bytes, const std::string& sourceName, MeshReadInfo& info,
                           const Progress& progress) {
  TriangleMesh mesh;
  Welder welder(mesh);
  LineReader lines(bytes);
  std::string_view line;
  // The grammar as states: between facets, inside a facet, inside its loop.
  enum class State { OutsideSolid, InSolid, InFacet, InLoop, AfterLoop } state = State::OutsideSolid;
  std::vector<int> loop;
  int facets = 0;
  auto fail = [&](const std::string& what) { throw ParseError(sourceName, lineLocation(lines.lineNumber()), what); };
  while (lines.next(line)) {
    if (lines.lineNumber() % kProgressInterval == 0) {
      progress.step(1.0 - static_cast<double>(lines.remainingBytes()) / static_cast<double>(bytes.size()), "Reading STL");
    }
    Tokens tokens(line);
    std::string_view keyword;
    if (!tokens.next(keyword)) continue;
    auto expect = [&](State wanted, const char* context) {
      if (state != wanted) fail(quoteToken(keyword) + " is out of place (expected " + context + ").");
    };
    if (equalsIgnoreCase(keyword, "solid")) {
      expect(State::OutsideSolid, "'facet' or 'endsolid'");
      state = State::InSolid;
    } else if (equalsIgnoreCase(keyword, "endsolid")) {
      expect(State::InSolid, "'endloop' or 'endfacet'");
      state = State::OutsideSolid;
    } else if (equalsIgnoreCase(keyword, "facet")) {
      expect(State::InSolid, "'solid' before the first facet");
      state = State::InFacet;  // the normal that follows is recomputed by users from the corners
    } else if (equalsIgnoreCase(keyword, "outer")) {
      expect(State::InFacet, "'facet' before 'outer loop'");
      state = State::InLoop;
      loop.clear();
    } else if (equalsIgnoreCase(keyword, "vertex")) {
      expect(State::InLoop, "'outer loop' before 'vertex'");
      Vec3 position;
      for (int axis = 0; axis < 3; ++axis) {
        std::string_view token;
        if (!tokens.next(token)) fail("a vertex needs three coordinates, found " + std::to_string(axis) + ".");
        if (!parseDouble(token, position[axis])) fail(quoteToken(token) + " is not a number.");
      }
      if (!position.allFinite()) fail("facet " + std::to_string(facets) + " has a coordinate that is not a finite number.");
      loop.push_back(welder.add(position));
    } else if (equalsIgnoreCase(keyword, "endloop")) {
      expect(State::InLoop, "'vertex' lines");
      if (loop.size() < 3) {
        fail("facet " + std::to_string(facets) + " has " + std::to_string(loop.size()) + " corners; a face needs at least 3.");
      }
      appendFan(mesh.triangles, loop.data(), loop.size());
      if (loop.size() > 3) ++info.triangulatedPolygons;
      state = State::AfterLoop;
    } else if (equalsIgnoreCase(keyword, "endfacet")) {
      expect(State::AfterLoop, "'endloop' before 'endfacet'");
      state = State::InSolid;
      ++facets;
    } else {
      fail("unknown keyword " + quoteToken(keyword) + " in an ASCII STL file.");
    }
  }
  if (state != State::OutsideSolid) {
    throw ParseError(sourceName, lineLocation(lines.lineNumber()),
                     "the file ends inside a solid (truncated file? expected 'endsolid').");
  }
  info.encoding = "stl ascii";
  finish(mesh, welder, sourceName, info);
  return mesh;
}

bool startsWithSolid(std::string_view bytes) {
  const std::string_view text = trim(bytes.substr(0, 512));
  return startsWithIgnoreCase(text, "solid") && (text.size() == 5 || isSpace(text[5]));
}

}  // namespace

TriangleMesh parseStl(std::string_view bytes, const std::string& sourceName, MeshReadInfo& info,
                      const Progress& progress) {
  if (bytes.empty()) throw ParseError(sourceName, "", "the file is empty.");
  const bool solid = startsWithSolid(bytes);
  if (hasExactBinarySize(bytes)) {
    if (!solid) return parseBinaryStl(bytes, sourceName, info, progress);
    // Binary files may start with "solid" too: the size says binary, so binary unless it parses as text.
    try {
      MeshReadInfo asciiInfo;
      TriangleMesh mesh = parseAsciiStl(bytes, sourceName, asciiInfo, progress);
      info = asciiInfo;
      return mesh;
    } catch (const ParseError&) {
      return parseBinaryStl(bytes, sourceName, info, progress);
    }
  }
  if (solid) return parseAsciiStl(bytes, sourceName, info, progress);
  if (bytes.size() < kBinaryHeaderBytes) {
    throw ParseError(sourceName, "header",
                     "the file has " + std::to_string(bytes.size()) +
                         " bytes: too short for a binary STL (84-byte header) and it does not start with 'solid'.");
  }
  return parseBinaryStl(bytes, sourceName, info, progress);  // reports the size mismatch
}

}  // namespace ms::io_detail
