// PLY reading: every encoding, every scalar type under both names, any property order, extra
// properties and elements (with lists) skipped, both face-list names, polygons fan-triangulated.
#include <charconv>
#include <cstdint>
#include <string>
#include <vector>

#include "tests/io/io_test_support.h"

namespace ms::test {
namespace {

enum class Encoding { Ascii, Little, Big };
const char* encodingName(Encoding e) {
  return e == Encoding::Ascii ? "ascii" : e == Encoding::Little ? "binary_little_endian" : "binary_big_endian";
}

// Canonical C++ type of a PLY type name of either family.
std::string canonical(const std::string& type) {
  if (type == "int8") return "char";
  if (type == "uint8") return "uchar";
  if (type == "int16") return "short";
  if (type == "uint16") return "ushort";
  if (type == "int32") return "int";
  if (type == "uint32") return "uint";
  if (type == "float32") return "float";
  if (type == "float64") return "double";
  return type;
}

template <typename T>
void appendText(std::string& out, T value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

// One value of `type`, written independently of the reader under test.
void appendValue(std::string& out, const std::string& type, double value, Encoding encoding) {
  const std::string t = canonical(type);
  const bool big = encoding == Encoding::Big;
  if (encoding == Encoding::Ascii) {
    if (!out.empty() && out.back() != '\n') out += ' ';
    if (t == "float") {
      appendText(out, static_cast<float>(value));
    } else if (t == "double") {
      appendText(out, value);
    } else {
      appendText(out, static_cast<long long>(value));
    }
    return;
  }
  if (t == "char") appendBytes(out, static_cast<std::int8_t>(value), big);
  else if (t == "uchar") appendBytes(out, static_cast<std::uint8_t>(value), big);
  else if (t == "short") appendBytes(out, static_cast<std::int16_t>(value), big);
  else if (t == "ushort") appendBytes(out, static_cast<std::uint16_t>(value), big);
  else if (t == "int") appendBytes(out, static_cast<std::int32_t>(value), big);
  else if (t == "uint") appendBytes(out, static_cast<std::uint32_t>(value), big);
  else if (t == "float") appendBytes(out, static_cast<float>(value), big);
  else appendBytes(out, value, big);
}

void endEntry(std::string& out, Encoding encoding) {
  if (encoding == Encoding::Ascii) out += '\n';
}

struct CubeFileOptions {
  std::string coordinateType = "float";
  std::string countType = "uchar";
  std::string indexType = "int";
  std::string faceListName = "vertex_indices";
  bool faceElementFirst = false;
  double size = 2.0;
};

// A cube whose vertex and face elements are surrounded by extra properties and elements.
std::string cubePly(Encoding encoding, const CubeFileOptions& o) {
  std::string header = "ply\nformat " + std::string(encodingName(encoding)) + " 1.0\n";
  header += "comment written by the test\nobj_info generator: ply_read_test\n";
  std::string material = "element material 2\nproperty list ushort int ids\nproperty uchar shininess\n";
  std::string vertex = "element vertex 8\nproperty float nx\nproperty " + o.coordinateType + " z\n" +
                       "property list uchar int tags\nproperty " + o.coordinateType + " x\nproperty " +
                       o.coordinateType + " y\nproperty double quality\n";
  std::string edge = "element edge 3\nproperty int vertex1\nproperty int vertex2\nproperty list uint double weights\n";
  std::string face = "element face 6\nproperty short flags\nproperty list " + o.countType + " " + o.indexType + " " +
                     o.faceListName + "\nproperty list uchar float texcoord\n";
  header += material + (o.faceElementFirst ? face + vertex : vertex + face) + edge + "end_header\n";

  std::string body;
  for (int m = 0; m < 2; ++m) {
    appendValue(body, "ushort", 3, encoding);
    for (int k = 0; k < 3; ++k) appendValue(body, "int", m * 10 + k, encoding);
    appendValue(body, "uchar", 7, encoding);
    endEntry(body, encoding);
  }
  std::string vertices, faces;
  for (int i = 0; i < 8; ++i) {
    const Vec3 p = cubeCorner(i, o.size);
    appendValue(vertices, "float", 0.5, encoding);
    appendValue(vertices, o.coordinateType, p.z(), encoding);
    appendValue(vertices, "uchar", 2, encoding);
    appendValue(vertices, "int", i, encoding);
    appendValue(vertices, "int", -i, encoding);
    appendValue(vertices, o.coordinateType, p.x(), encoding);
    appendValue(vertices, o.coordinateType, p.y(), encoding);
    appendValue(vertices, "double", 0.25 * i, encoding);
    endEntry(vertices, encoding);
  }
  for (int f = 0; f < 6; ++f) {
    appendValue(faces, "short", -f, encoding);
    appendValue(faces, o.countType, 4, encoding);
    for (int c = 0; c < 4; ++c) appendValue(faces, o.indexType, cubeQuads()[f][c], encoding);
    appendValue(faces, "uchar", 2, encoding);
    appendValue(faces, "float", 0.125, encoding);
    appendValue(faces, "float", 0.75, encoding);
    endEntry(faces, encoding);
  }
  body += o.faceElementFirst ? faces + vertices : vertices + faces;
  for (int e = 0; e < 3; ++e) {
    appendValue(body, "int", e, encoding);
    appendValue(body, "int", e + 1, encoding);
    appendValue(body, "uint", 2, encoding);
    appendValue(body, "double", 1.5, encoding);
    appendValue(body, "double", -2.5, encoding);
    endEntry(body, encoding);
  }
  return header + body;
}

TriangleMesh expectedCube(const CubeFileOptions& o) {
  TriangleMesh mesh = cubeTriangulated(o.size);
  if (canonical(o.coordinateType) == "float") {
    for (Vec3& v : mesh.vertices) v = roundToFloat(v);
  }
  return mesh;
}

const std::vector<std::string> kAllTypeNames = {"char", "int8", "uchar", "uint8", "short", "int16", "ushort", "uint16",
                                                "int", "int32", "uint", "uint32", "float", "float32", "double", "float64"};
const std::vector<std::string> kIntegerTypeNames = {"char", "int8", "uchar", "uint8", "short", "int16",
                                                    "ushort", "uint16", "int", "int32", "uint", "uint32"};

TEST(PlyRead, EveryEncodingAndCoordinateTypeUnderBothNames) {
  for (Encoding encoding : {Encoding::Ascii, Encoding::Little, Encoding::Big}) {
    for (const std::string& type : kAllTypeNames) {
      SCOPED_TRACE(std::string(encodingName(encoding)) + " " + type);
      CubeFileOptions options;
      options.coordinateType = type;
      // Integer types hold the integer cube; float types a cube of 0.1, whose float rounding must survive.
      options.size = canonical(type) == "float" || canonical(type) == "double" ? 0.1 : 2.0;
      MeshReadInfo info;
      const TriangleMesh mesh = readBytes(cubePly(encoding, options), MeshFormat::Ply, &info);
      expectSameMesh(expectedCube(options), mesh);
      EXPECT_EQ(info.triangulatedPolygons, 6);
      EXPECT_EQ(info.encoding, std::string("ply ") + encodingName(encoding));
    }
  }
}

TEST(PlyRead, EveryListCountAndIndexType) {
  for (Encoding encoding : {Encoding::Ascii, Encoding::Little, Encoding::Big}) {
    for (const std::string& countType : kIntegerTypeNames) {
      for (const std::string& indexType : kAllTypeNames) {
        SCOPED_TRACE(std::string(encodingName(encoding)) + " list " + countType + " " + indexType);
        CubeFileOptions options;
        options.countType = countType;
        options.indexType = indexType;
        expectSameMesh(expectedCube(options), readBytes(cubePly(encoding, options), MeshFormat::Ply));
      }
    }
  }
}

TEST(PlyRead, FaceElementBeforeVertexAndVertexIndexName) {
  for (Encoding encoding : {Encoding::Ascii, Encoding::Little, Encoding::Big}) {
    SCOPED_TRACE(encodingName(encoding));
    CubeFileOptions options;
    options.faceElementFirst = true;
    options.faceListName = "vertex_index";
    MeshReadInfo info;
    expectSameMesh(expectedCube(options), readBytes(cubePly(encoding, options), MeshFormat::Ply, &info));
    // The skipped elements are reported.
    bool notedEdge = false;
    for (const std::string& note : info.notes) notedEdge |= note.find("'edge'") != std::string::npos;
    EXPECT_TRUE(notedEdge);
  }
}

TEST(PlyRead, AsciiWithCrlfLineEndsAndBlankLines) {
  std::string text = cubePly(Encoding::Ascii, {});
  std::string crlf;
  for (char c : text) {
    if (c == '\n') crlf += "\r\n\r\n";
    else crlf += c;
  }
  expectSameMesh(expectedCube({}), readBytes(crlf, MeshFormat::Ply));
}

TEST(PlyRead, FreeTextHeaderLinesAreSkippedWithANote) {
  // Blender 2.47 wrote "Created by Blender3D ..." into the header without 'comment'.
  const std::string text = cubePly(Encoding::Ascii, {});
  const std::string withText = "ply\nformat ascii 1.0\nCreated by some exporter\n" + text.substr(text.find("comment"));
  MeshReadInfo info;
  expectSameMesh(expectedCube({}), readBytes(withText, MeshFormat::Ply, &info));
  ASSERT_FALSE(info.notes.empty());
  EXPECT_NE(info.notes.front().find("(first: line 3)"), std::string::npos) << info.notes.front();
}

TEST(PlyRead, ReadsExtraVertexScalarsBack) {
  TempFolder folder;
  for (Encoding encoding : {Encoding::Ascii, Encoding::Little, Encoding::Big}) {
    SCOPED_TRACE(encodingName(encoding));
    const auto path = folder.file("cube.ply", cubePly(encoding, {}));
    const std::vector<ScalarField> scalars = readPlyVertexScalars(path);
    ASSERT_EQ(scalars.size(), 2u);  // nx and quality; the list 'tags' is not a scalar
    EXPECT_EQ(scalars[0].name, "nx");
    EXPECT_EQ(scalars[1].name, "quality");
    ASSERT_EQ(scalars[1].values.size(), 8u);
    for (int i = 0; i < 8; ++i) {
      EXPECT_EQ(scalars[0].values[i], 0.5);
      EXPECT_EQ(scalars[1].values[i], 0.25 * i);
    }
  }
}

TEST(PlyRead, PathReaderAndDispatchAgree) {
  TempFolder folder;
  const std::string bytes = cubePly(Encoding::Big, {});
  const auto upper = folder.file("CUBE.PLY", bytes);
  expectSameMesh(readBytes(bytes, MeshFormat::Ply), readMesh(upper));
  expectSameMesh(readBytes(bytes, MeshFormat::Ply), readPly(upper));
}

}  // namespace
}  // namespace ms::test
