// PLY reader (ascii, binary_little_endian, binary_big_endian), on an in-memory buffer.
// Header counts are checked against the bytes that follow the header before anything is reserved.
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "core/common/errors.h"
#include "core/io/mesh_io.h"
#include "core/io/mesh_reading_support.h"
#include "core/io/ply_header.h"

namespace ms::io_detail {
namespace {

constexpr bool kHostBigEndian = __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__;

// What a vertex property feeds: a coordinate, an extra scalar column, or nothing.
constexpr int kSkip = -1;

struct PlyContent {
  TriangleMesh mesh;
  std::vector<ScalarField> scalars;  // extra vertex scalars, when asked for
};

std::string elementLabel(const PlyElement& element, long long index) {
  return element.name + " " + std::to_string(index);
}

template <typename T>
T loadScalar(const unsigned char* data, bool swap) {
  unsigned char bytes[sizeof(T)];
  std::memcpy(bytes, data, sizeof(T));
  if (swap) {
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(bytes[i], bytes[sizeof(T) - 1 - i]);
  }
  T value;
  std::memcpy(&value, bytes, sizeof(T));
  return value;
}

double loadValue(const unsigned char* data, PlyType type, bool swap) {
  switch (type) {
    case PlyType::Int8: return loadScalar<std::int8_t>(data, swap);
    case PlyType::UInt8: return loadScalar<std::uint8_t>(data, swap);
    case PlyType::Int16: return loadScalar<std::int16_t>(data, swap);
    case PlyType::UInt16: return loadScalar<std::uint16_t>(data, swap);
    case PlyType::Int32: return loadScalar<std::int32_t>(data, swap);
    case PlyType::UInt32: return loadScalar<std::uint32_t>(data, swap);
    case PlyType::Float32: return loadScalar<float>(data, swap);
    case PlyType::Float64: return loadScalar<double>(data, swap);
  }
  return 0.0;
}

bool parseAsciiValue(std::string_view token, PlyType type, double& value) {
  if (type == PlyType::Float32) {
    float f = 0.0f;  // parsed as float so that a float property reads exactly as in binary
    if (!parseFloat(token, f)) return false;
    value = f;
    return true;
  }
  if (type == PlyType::Float64) return parseDouble(token, value);
  long long integer = 0;
  if (!parseInteger(token, integer)) return false;
  long long low = 0, high = 0;
  switch (type) {
    case PlyType::Int8: low = -128, high = 127; break;
    case PlyType::UInt8: low = 0, high = 255; break;
    case PlyType::Int16: low = -32768, high = 32767; break;
    case PlyType::UInt16: low = 0, high = 65535; break;
    case PlyType::Int32: low = std::numeric_limits<std::int32_t>::min(), high = std::numeric_limits<std::int32_t>::max(); break;
    default: low = 0, high = std::numeric_limits<std::uint32_t>::max(); break;
  }
  if (integer < low || integer > high) return false;
  value = static_cast<double>(integer);
  return true;
}

// The roles of the elements and properties the mesh needs.
struct PlyLayout {
  int vertexElement = -1;
  int faceElement = -1;
  int faceListProperty = -1;
  std::vector<int> vertexTargets;  // per vertex property: 0..2 coordinate, 3+k scalar column k, kSkip
  std::vector<std::string> scalarNames;
};

PlyLayout analyseLayout(const PlyHeader& header, const std::string& sourceName, bool wantScalars,
                        MeshReadInfo& info) {
  PlyLayout layout;
  for (int e = 0; e < static_cast<int>(header.elements.size()); ++e) {
    const PlyElement& element = header.elements[e];
    const std::string where = "header, line " + std::to_string(element.headerLine);
    if (element.name == "vertex") {
      layout.vertexElement = e;
      layout.vertexTargets.assign(element.properties.size(), kSkip);
      bool seen[3] = {false, false, false};
      std::string ignored;
      for (std::size_t p = 0; p < element.properties.size(); ++p) {
        const PlyProperty& property = element.properties[p];
        const int axis = property.name == "x" ? 0 : property.name == "y" ? 1 : property.name == "z" ? 2 : -1;
        if (axis >= 0) {
          if (property.isList) throw ParseError(sourceName, where, "vertex property " + quoteToken(property.name) + " is a list, expected a scalar.");
          layout.vertexTargets[p] = axis;
          seen[axis] = true;
        } else if (wantScalars && !property.isList) {
          layout.vertexTargets[p] = 3 + static_cast<int>(layout.scalarNames.size());
          layout.scalarNames.push_back(property.name);
        } else {
          ignored += (ignored.empty() ? "" : ", ") + property.name;
        }
      }
      for (int axis = 0; axis < 3; ++axis) {
        if (!seen[axis]) throw ParseError(sourceName, where, std::string("the vertex element has no '") + "xyz"[axis] + "' property.");
      }
      if (!ignored.empty()) info.notes.push_back("Ignored vertex properties: " + ignored + ".");
    } else if (element.name == "face") {
      layout.faceElement = e;
      for (std::size_t p = 0; p < element.properties.size(); ++p) {
        const PlyProperty& property = element.properties[p];
        if (property.name != "vertex_indices" && property.name != "vertex_index") continue;
        if (!property.isList) throw ParseError(sourceName, where, "face property " + quoteToken(property.name) + " is not a list.");
        layout.faceListProperty = static_cast<int>(p);
      }
      if (layout.faceListProperty < 0) {
        throw ParseError(sourceName, where, "the face element has no 'vertex_indices' (or 'vertex_index') list property.");
      }
    } else {
      info.notes.push_back("Skipped element " + quoteToken(element.name) + " (" + std::to_string(element.count) + " entries).");
    }
  }
  if (layout.vertexElement < 0) throw ParseError(sourceName, "header", "there is no 'vertex' element.");
  return layout;
}

// Rejects counts the remaining bytes cannot possibly hold, before anything is reserved.
void checkCountsFit(const PlyHeader& header, std::size_t remaining, const std::string& sourceName) {
  const bool ascii = header.encoding == PlyFileEncoding::Ascii;
  unsigned long long needed = 0;  // bytes (binary) or items (ascii)
  for (const PlyElement& element : header.elements) {
    unsigned long long perEntry = 0;
    for (const PlyProperty& property : element.properties) {
      perEntry += ascii ? 1 : static_cast<unsigned long long>(plyTypeSize(property.isList ? property.countType : property.type));
    }
    needed += perEntry * static_cast<unsigned long long>(element.count);  // < 2^31 * 2^16 * 8, no overflow
    const bool fits = ascii ? asciiCountFits(static_cast<long long>(needed), remaining) : needed <= remaining;
    if (!fits) {
      throw ParseError(sourceName, "header, line " + std::to_string(element.headerLine),
                       "element " + quoteToken(element.name) + " declares " + std::to_string(element.count) +
                           " entries, more than the file can hold: the elements up to it need at least " +
                           std::to_string(needed) + (ascii ? " values" : " bytes") + " but only " +
                           std::to_string(remaining) + " bytes follow the header.");
    }
  }
}

// One entry's values: either from a binary cursor or from an ASCII line.
class EntrySource {
public:
  virtual ~EntrySource() = default;
  virtual void begin(const PlyElement& element, long long index) = 0;
  // "face 3041": built only when a message needs it.
  virtual std::string label() const { return elementLabel(*element_, index_); }
  // Reads one value of `type`; `what` says which for messages.
  virtual double value(PlyType type, const char* what) = 0;
  virtual void skip(PlyType type, unsigned long long count) = 0;
  // Whether `count` more values of `type` can possibly follow in this entry (checked before allocating).
  virtual bool canHold(PlyType type, unsigned long long count) const = 0;
  virtual void end() = 0;

protected:
  void setEntry(const PlyElement& element, long long index) {
    element_ = &element;
    index_ = index;
  }

private:
  const PlyElement* element_ = nullptr;
  long long index_ = 0;
};

class BinarySource final : public EntrySource {
public:
  BinarySource(std::string_view bytes, std::size_t offset, bool bigEndian, const std::string& sourceName)
      : data_(reinterpret_cast<const unsigned char*>(bytes.data())), size_(bytes.size()), position_(offset),
        swap_(bigEndian != kHostBigEndian), sourceName_(sourceName) {}
  void begin(const PlyElement& element, long long index) override { setEntry(element, index); }
  double value(PlyType type, const char* what) override {
    const std::size_t size = static_cast<std::size_t>(plyTypeSize(type));
    if (size_ - position_ < size) truncated(what);
    const double v = loadValue(data_ + position_, type, swap_);
    position_ += size;
    return v;
  }
  void skip(PlyType type, unsigned long long count) override {
    if (!canHold(type, count)) truncated("list items");
    position_ += static_cast<std::size_t>(count * static_cast<unsigned long long>(plyTypeSize(type)));
  }
  bool canHold(PlyType type, unsigned long long count) const override {
    return count <= (size_ - position_) / static_cast<unsigned long long>(plyTypeSize(type));
  }
  void end() override {}
  std::size_t remaining() const { return size_ - position_; }

private:
  [[noreturn]] void truncated(const char* what) const {
    throw ParseError(sourceName_, label(), std::string("the file is truncated: it ends while reading ") + what + ".");
  }
  const unsigned char* data_;
  std::size_t size_;
  std::size_t position_;
  bool swap_;
  const std::string& sourceName_;
};

class AsciiSource final : public EntrySource {
public:
  AsciiSource(std::string_view bytes, const PlyHeader& header, const std::string& sourceName)
      : lines_(bytes, header.dataOffset, header.dataFirstLine), tokens_(std::string_view()), sourceName_(sourceName) {}
  void begin(const PlyElement& element, long long index) override {
    setEntry(element, index);
    std::string_view line;
    do {
      if (!lines_.next(line)) {
        throw ParseError(sourceName_, EntrySource::label(), "the file is truncated: it ends before this entry (line " +
                                                 std::to_string(lines_.lineNumber() + 1) + ").");
      }
    } while (trim(line).empty());
    tokens_ = Tokens(line);
    remainingTokens_ = tokens_.countRemaining();  // counted once, so list checks stay linear
  }
  double value(PlyType type, const char* what) override {
    std::string_view token;
    if (!tokens_.next(token)) fail(std::string("the line ends before the ") + what + ".");
    --remainingTokens_;
    double v = 0.0;
    if (!parseAsciiValue(token, type, v)) fail(quoteToken(token) + " is not a valid value for the " + what + ".");
    return v;
  }
  void skip(PlyType type, unsigned long long count) override {
    if (!canHold(type, count)) fail("a list declares " + std::to_string(count) + " items but the line has fewer.");
    for (unsigned long long i = 0; i < count; ++i) value(type, "list item");
  }
  bool canHold(PlyType, unsigned long long count) const override { return count <= remainingTokens_; }
  std::string label() const override { return lineLocation(lines_.lineNumber()) + " (" + EntrySource::label() + ")"; }
  void end() override {
    std::string_view token;
    if (tokens_.next(token)) fail("unexpected value " + quoteToken(token) + " after the declared properties.");
  }
  bool hasMoreContent() {
    std::string_view line;
    while (lines_.next(line)) {
      if (!trim(line).empty()) return true;
    }
    return false;
  }

private:
  [[noreturn]] void fail(const std::string& what) const {
    throw ParseError(sourceName_, label(), what);
  }
  LineReader lines_;
  Tokens tokens_;
  std::size_t remainingTokens_ = 0;
  const std::string& sourceName_;
};

template <class Source>
long long readListCount(Source& source, const PlyProperty& property, const std::string& sourceName) {
  const double count = source.value(property.countType, "list count");
  if (count < 0) throw ParseError(sourceName, source.label(), "list property " + quoteToken(property.name) + " has a negative count.");
  return static_cast<long long>(count);
}

// Every entry of every element, through the concrete source type so that its per-value calls
// inline (the binary reader spends most of its time there).
template <class Source>
void readEntries(Source& source, const PlyHeader& header, const PlyLayout& layout, const std::string& sourceName,
                 PlyContent& content, MeshReadInfo& info, const Progress& progress) {
  const long long vertexCount = header.elements[layout.vertexElement].count;
  long long totalEntries = 0, done = 0;
  for (const PlyElement& element : header.elements) totalEntries += element.properties.empty() ? 0 : element.count;
  std::vector<int> corners;
  for (int e = 0; e < static_cast<int>(header.elements.size()); ++e) {
    const PlyElement& element = header.elements[e];
    if (element.properties.empty()) continue;  // entries without properties occupy no bytes
    const bool isVertex = e == layout.vertexElement;
    const bool isFace = e == layout.faceElement;
    for (long long i = 0; i < element.count; ++i, ++done) {
      if (done % kProgressInterval == 0) progress.step(static_cast<double>(done) / static_cast<double>(totalEntries), "Reading PLY");
      source.begin(element, i);
      Vec3 position = Vec3::Zero();
      for (std::size_t p = 0; p < element.properties.size(); ++p) {
        const PlyProperty& property = element.properties[p];
        if (property.isList) {
          const long long count = readListCount(source, property, sourceName);
          if (!isFace || static_cast<int>(p) != layout.faceListProperty) {
            source.skip(property.type, static_cast<unsigned long long>(count));
            continue;
          }
          if (count < 3) {
            throw ParseError(sourceName, source.label(), "the face has " + std::to_string(count) + " corners; a face needs at least 3.");
          }
          if (!source.canHold(property.type, static_cast<unsigned long long>(count))) {
            throw ParseError(sourceName, source.label(), "the face declares " + std::to_string(count) +
                                                    " corners but fewer values follow (truncated file?).");
          }
          corners.resize(static_cast<std::size_t>(count));
          for (long long c = 0; c < count; ++c) {
            const double index = source.value(property.type, "corner index");
            if (!(index >= 0 && index < static_cast<double>(vertexCount)) || index != std::floor(index)) {
              throw ParseError(sourceName, source.label(), "corner index " + numberText(index) +
                                                      " is out of range (the file declares " + std::to_string(vertexCount) +
                                                      " vertices).");
            }
            corners[static_cast<std::size_t>(c)] = static_cast<int>(index);
          }
          appendFan(content.mesh.triangles, corners.data(), corners.size());
          if (count > 3) ++info.triangulatedPolygons;
          continue;
        }
        const double value = source.value(property.type, "property value");
        if (!isVertex) continue;
        const int target = layout.vertexTargets[p];
        if (target >= 0 && target < 3) {
          position[target] = value;
        } else if (target >= 3) {
          content.scalars[static_cast<std::size_t>(target - 3)].values.push_back(value);
        }
      }
      source.end();
      if (isVertex) {
        if (!position.allFinite()) throw ParseError(sourceName, source.label(), "a coordinate is not a finite number.");
        content.mesh.vertices.push_back(position);
      }
    }
  }
}

PlyContent parsePlyContent(std::string_view bytes, const std::string& sourceName, bool wantScalars,
                           MeshReadInfo& info, const Progress& progress) {
  const PlyHeader header = parsePlyHeader(bytes, sourceName);
  info.encoding = std::string("ply ") + plyEncodingName(header.encoding);
  if (header.unknownLines > 0) {
    info.notes.push_back("Skipped " + std::to_string(header.unknownLines) + " header lines with an unknown keyword (first: line " +
                         std::to_string(header.firstUnknownLine) + ").");
  }
  const PlyLayout layout = analyseLayout(header, sourceName, wantScalars, info);
  checkCountsFit(header, bytes.size() - header.dataOffset, sourceName);

  const PlyElement& vertexElement = header.elements[layout.vertexElement];
  const long long vertexCount = vertexElement.count;
  PlyContent content;
  content.mesh.vertices.reserve(static_cast<std::size_t>(vertexCount));
  for (const std::string& name : layout.scalarNames) {
    content.scalars.push_back(ScalarField{name, {}});
    content.scalars.back().values.reserve(static_cast<std::size_t>(vertexCount));
  }
  if (layout.faceElement >= 0) content.mesh.triangles.reserve(static_cast<std::size_t>(header.elements[layout.faceElement].count));

  BinarySource binary(bytes, header.dataOffset, header.encoding == PlyFileEncoding::BinaryBigEndian, sourceName);
  AsciiSource ascii(bytes, header, sourceName);
  if (header.encoding == PlyFileEncoding::Ascii) {
    readEntries(ascii, header, layout, sourceName, content, info, progress);
  } else {
    readEntries(binary, header, layout, sourceName, content, info, progress);
  }
  if (header.encoding == PlyFileEncoding::Ascii) {
    if (ascii.hasMoreContent()) info.notes.push_back("Ignored text after the last declared element.");
  } else if (binary.remaining() > 0) {
    info.notes.push_back("Ignored " + std::to_string(binary.remaining()) + " bytes after the last declared element.");
  }
  if (info.triangulatedPolygons > 0) {
    info.notes.push_back("Fan-triangulated " + std::to_string(info.triangulatedPolygons) + " polygons.");
  }
  progress.step(1.0, "Reading PLY");
  return content;
}

}  // namespace

TriangleMesh parsePly(std::string_view bytes, const std::string& sourceName, MeshReadInfo& info,
                      const Progress& progress) {
  PlyContent content = parsePlyContent(bytes, sourceName, false, info, progress);
  requireFaces(content.mesh, sourceName);
  return std::move(content.mesh);
}

}  // namespace ms::io_detail

namespace ms {

std::vector<ScalarField> readPlyVertexScalarsFromMemory(std::string_view bytes, const std::string& sourceName) {
  MeshReadInfo info;
  return io_detail::parsePlyContent(bytes, sourceName, true, info, Progress()).scalars;
}

}  // namespace ms
