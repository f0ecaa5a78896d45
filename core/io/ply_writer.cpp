// PLY writer: binary little-endian or ASCII, float or double. Deterministic byte for byte: fixed
// header text, explicit little-endian byte order, shortest round-trip decimal text (std::to_chars).
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <set>
#include <string>

#include "core/common/atomic_file.h"
#include "core/common/errors.h"
#include "core/io/mesh_io.h"

namespace ms {
namespace {

void checkPropertyName(const std::string& name, std::set<std::string>& used) {
  if (name.empty()) throw InvalidInputError("writePly: a vertex attribute has an empty name.");
  for (char c : name) {
    if (static_cast<unsigned char>(c) <= ' ' || c == 127) {
      throw InvalidInputError("writePly: the vertex attribute name '" + name + "' contains a space or control character.");
    }
  }
  if (!used.insert(name).second) {
    throw InvalidInputError("writePly: the vertex property name '" + name + "' is used twice (x, y, z are reserved).");
  }
}

void validate(const TriangleMesh& mesh, const VertexAttributes& attributes, const PlyWriteOptions& options) {
  const std::size_t n = mesh.vertices.size();
  std::set<std::string> used = {"x", "y", "z"};
  for (const ScalarField& field : attributes.scalars) {
    checkPropertyName(field.name, used);
    if (field.values.size() != n) {
      throw InvalidInputError("writePly: scalar attribute '" + field.name + "' has " + std::to_string(field.values.size()) +
                              " values for " + std::to_string(n) + " vertices.");
    }
  }
  for (const VectorField& field : attributes.vectors) {
    for (const char* axis : {"_x", "_y", "_z"}) checkPropertyName(field.name + axis, used);
    if (field.values.size() != n) {
      throw InvalidInputError("writePly: vector attribute '" + field.name + "' has " + std::to_string(field.values.size()) +
                              " values for " + std::to_string(n) + " vertices.");
    }
  }
  for (std::size_t v = 0; v < n; ++v) {
    if (!mesh.vertices[v].allFinite()) {
      throw InvalidInputError("writePly: vertex " + std::to_string(v) + " has a coordinate that is not a finite number.");
    }
    if (options.precision == PlyPrecision::Float &&
        mesh.vertices[v].cwiseAbs().maxCoeff() > static_cast<double>(std::numeric_limits<float>::max())) {
      throw InvalidInputError("writePly: vertex " + std::to_string(v) + " does not fit in float precision.");
    }
  }
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (int corner : mesh.triangles[t]) {
      if (corner < 0 || static_cast<std::size_t>(corner) >= n) {
        throw InvalidInputError("writePly: triangle " + std::to_string(t) + " has the corner index " + std::to_string(corner) +
                                ", out of range for " + std::to_string(n) + " vertices.");
      }
    }
  }
}

class PlyOutput {
public:
  PlyOutput(const PlyWriteOptions& options, std::size_t expectedBytes) : options_(options) { bytes_.reserve(expectedBytes); }
  void text(const std::string& s) { bytes_ += s; }
  void separator(char c) {
    if (options_.encoding == PlyEncoding::Ascii) bytes_ += c;
  }
  void real(double value) {
    if (options_.precision == PlyPrecision::Float) {
      const float f = static_cast<float>(value);
      if (ascii()) {
        decimal(f);
      } else {
        std::uint32_t bits;
        std::memcpy(&bits, &f, sizeof bits);
        littleEndian(bits, 4);
      }
    } else if (ascii()) {
      decimal(value);
    } else {
      std::uint64_t bits;
      std::memcpy(&bits, &value, sizeof bits);
      littleEndian(bits, 8);
    }
  }
  void int32(std::int32_t value) {
    if (ascii()) {
      decimal(value);
    } else {
      littleEndian(static_cast<std::uint32_t>(value), 4);
    }
  }
  void uint8(std::uint8_t value) {
    if (ascii()) {
      decimal(static_cast<int>(value));
    } else {
      bytes_ += static_cast<char>(value);
    }
  }
  std::string take() { return std::move(bytes_); }

private:
  bool ascii() const { return options_.encoding == PlyEncoding::Ascii; }
  template <typename T>
  void decimal(T value) {
    char buffer[64];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    bytes_.append(buffer, result.ptr);
  }
  void littleEndian(std::uint64_t bits, int byteCount) {
    for (int i = 0; i < byteCount; ++i) bytes_ += static_cast<char>((bits >> (8 * i)) & 0xffu);
  }
  const PlyWriteOptions& options_;
  std::string bytes_;
};

}  // namespace

std::string plyBytes(const TriangleMesh& mesh, const VertexAttributes& attributes, const PlyWriteOptions& options) {
  validate(mesh, attributes, options);
  const std::string type = options.precision == PlyPrecision::Double ? "double" : "float";
  std::string header = "ply\nformat ";
  header += options.encoding == PlyEncoding::Ascii ? "ascii 1.0\n" : "binary_little_endian 1.0\n";
  header += "comment MorphoSphere\n";
  header += "element vertex " + std::to_string(mesh.vertices.size()) + "\n";
  for (const char* axis : {"x", "y", "z"}) header += "property " + type + " " + axis + "\n";
  for (const ScalarField& field : attributes.scalars) header += "property " + type + " " + field.name + "\n";
  for (const VectorField& field : attributes.vectors) {
    for (const char* axis : {"_x", "_y", "_z"}) header += "property " + type + " " + field.name + axis + "\n";
  }
  header += "element face " + std::to_string(mesh.triangles.size()) + "\n";
  header += "property list uchar int vertex_indices\nend_header\n";

  const std::size_t valuesPerVertex = 3 + attributes.scalars.size() + 3 * attributes.vectors.size();
  const std::size_t valueBytes = options.precision == PlyPrecision::Double ? 8 : 4;
  PlyOutput out(options, header.size() + mesh.vertices.size() * valuesPerVertex * valueBytes + mesh.triangles.size() * 13);
  out.text(header);
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    for (int axis = 0; axis < 3; ++axis) {
      if (axis > 0) out.separator(' ');
      out.real(mesh.vertices[v][axis]);
    }
    for (const ScalarField& field : attributes.scalars) {
      out.separator(' ');
      out.real(field.values[v]);
    }
    for (const VectorField& field : attributes.vectors) {
      for (int axis = 0; axis < 3; ++axis) {
        out.separator(' ');
        out.real(field.values[v][axis]);
      }
    }
    out.separator('\n');
  }
  for (const Triangle& t : mesh.triangles) {
    out.uint8(3);
    for (int corner : t) {
      out.separator(' ');
      out.int32(corner);
    }
    out.separator('\n');
  }
  return out.take();
}

void writePly(const std::filesystem::path& path, const TriangleMesh& mesh, const VertexAttributes& attributes,
              const PlyWriteOptions& options) {
  const std::string bytes = plyBytes(mesh, attributes, options);
  writeFileAtomically(path, [&](std::ostream& stream) { stream.write(bytes.data(), static_cast<std::streamsize>(bytes.size())); },
                      true);
}

}  // namespace ms
