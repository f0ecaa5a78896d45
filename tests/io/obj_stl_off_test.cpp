// OBJ, STL and OFF reading: every index form and header variant, written here byte by byte.
#include <cstdint>
#include <cstring>
#include <string>

#include "tests/io/io_test_support.h"

namespace ms::test {
namespace {

std::string toCrlf(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '\n') out += '\r';
    out += c;
  }
  return out;
}

// The cube in OBJ, with every face written in a different index form.
std::string cubeObj() {
  std::string text = "# cube\nmtllib cube.mtl\no cube\n\n";
  for (int i = 0; i < 8; ++i) {
    const Vec3 p = cubeCorner(i);
    text += "v " + std::to_string(p.x()) + " " + std::to_string(p.y()) + " " + std::to_string(p.z());
    text += i % 2 == 0 ? " 1.0\n" : " 0.5 0.25 0.125\n";  // a w, or vertex colours
  }
  text += "vt 0 0\nvt 1 0\nvt 1 1\nvn 0 0 1\ng side\ns 1\nusemtl red\n";
  const auto& q = cubeQuads();
  auto idx = [](int i) { return std::to_string(i + 1); };
  text += "f " + idx(q[0][0]) + " " + idx(q[0][1]) + " " + idx(q[0][2]) + " " + idx(q[0][3]) + "\n";
  text += "f " + idx(q[1][0]) + "/1 " + idx(q[1][1]) + "/2 " + idx(q[1][2]) + "/3 " + idx(q[1][3]) + "/1\n";
  text += "f " + idx(q[2][0]) + "//1 " + idx(q[2][1]) + "//1 " + idx(q[2][2]) + "//1 " + idx(q[2][3]) + "//1\n";
  text += "f " + idx(q[3][0]) + "/1/1 " + idx(q[3][1]) + "/2/1 " + idx(q[3][2]) + "/3/1 " + idx(q[3][3]) + "/1/1\n";
  // Relative indices: -8 is the first of the 8 vertices defined so far.
  auto rel = [](int i) { return std::to_string(i - 8); };
  text += "f " + rel(q[4][0]) + " " + rel(q[4][1]) + "/-1 " + rel(q[4][2]) + "//-1 " + rel(q[4][3]) + "/-2/-1\n";
  text += "l 1 2\np 3\n# trailing comment\nf " + idx(q[5][0]) + " " + idx(q[5][1]) + " " + idx(q[5][2]) + " " +
          idx(q[5][3]) + "  # a comment after a face\n";
  return text;
}

TEST(ObjRead, AllIndexFormsRelativeIndicesAndIgnoredStatements) {
  for (const std::string& text : {cubeObj(), toCrlf(cubeObj())}) {
    MeshReadInfo info;
    expectSameMesh(cubeTriangulated(), readBytes(text, MeshFormat::Obj, &info));
    EXPECT_EQ(info.triangulatedPolygons, 6);
    EXPECT_EQ(info.encoding, "obj ascii");
  }
}

TEST(ObjRead, FileWithoutFinalLineEnd) {
  const std::string text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3";
  const TriangleMesh mesh = readBytes(text, MeshFormat::Obj);
  ASSERT_EQ(mesh.triangles.size(), 1u);
  EXPECT_EQ(mesh.triangles[0], (Triangle{0, 1, 2}));
}

TEST(ObjRead, ErrorsNameTheLine) {
  expectParseErrorIn("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", MeshFormat::Obj, {"line 4", "vertex index 4 is out of range"});
  expectParseErrorIn("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -4\n", MeshFormat::Obj, {"line 4", "index -4"});
  expectParseErrorIn("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 0 2\n", MeshFormat::Obj, {"line 4", "index 0"});
  expectParseErrorIn("v 0 0 0\nv 1 0 0\n\nf 1 2\n", MeshFormat::Obj, {"line 4", "2 corners", "at least 3"});
  expectParseErrorIn("v 0 0 0\nv 1 nan 0\n", MeshFormat::Obj, {"line 2", "vertex 1", "not a finite number"});
  expectParseErrorIn("v 0 0 0\r\nv 1 inf 0\r\n", MeshFormat::Obj, {"line 2", "not a finite number"});
  expectParseErrorIn("v 0 0\n", MeshFormat::Obj, {"line 1", "three coordinates"});
  expectParseErrorIn("v 0 0 x1\n", MeshFormat::Obj, {"line 1", "'x1' is not a number"});
  expectParseErrorIn("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/2/3/4 2 3\n", MeshFormat::Obj, {"line 4", "'1/2/3/4'"});
  expectParseErrorIn("v 0 0 0\nv 1 0 0\nv 0 1 0\n", MeshFormat::Obj, {"no faces", "3 vertices"});
  expectParseErrorIn(" \n\n", MeshFormat::Obj, {"empty"});
}

// --- STL -------------------------------------------------------------------------------------

std::string asciiStlFacet(const Vec3& a, const Vec3& b, const Vec3& c) {
  auto v = [](const Vec3& p) {
    return "      vertex " + std::to_string(p.x()) + " " + std::to_string(p.y()) + " " + std::to_string(p.z()) + "\n";
  };
  return "  facet normal 0 0 0\n    outer loop\n" + v(a) + v(b) + v(c) + "    endloop\n  endfacet\n";
}

std::string binaryStl(const TriangleMesh& soup, const std::string& header80) {
  std::string bytes = header80;
  bytes.resize(80, ' ');
  appendBytes(bytes, static_cast<std::uint32_t>(soup.triangles.size()));
  for (const Triangle& t : soup.triangles) {
    for (int k = 0; k < 3; ++k) appendBytes(bytes, 0.0f);
    for (int corner : t) {
      for (int axis = 0; axis < 3; ++axis) appendBytes(bytes, static_cast<float>(soup.vertices[corner][axis]));
    }
    appendBytes(bytes, static_cast<std::uint16_t>(0));
  }
  return bytes;
}

TEST(StlRead, AsciiWithTwoSolidsUpperCaseAndCrlfIsWeldedInFirstAppearanceOrder) {
  const TriangleMesh cube = cubeTriangulated();
  std::string first = "solid part_one\n", second = "SOLID part_two\n";
  for (int t = 0; t < 12; ++t) {
    const Triangle& tri = cube.triangles[t];
    (t < 6 ? first : second) += asciiStlFacet(cube.vertices[tri[0]], cube.vertices[tri[1]], cube.vertices[tri[2]]);
  }
  const std::string text = toCrlf(first + "endsolid part_one\n" + second + "ENDSOLID part_two\n");
  MeshReadInfo info;
  const TriangleMesh mesh = readBytes(text, MeshFormat::Stl, &info);
  EXPECT_EQ(info.encoding, "stl ascii");
  EXPECT_EQ(info.weldedVertices, 36 - 8);
  ASSERT_EQ(mesh.vertices.size(), 8u);
  ASSERT_EQ(mesh.triangles.size(), 12u);
  // Welding numbers vertices by first appearance; mapping back gives the same corners.
  std::vector<int> expectedOrder;
  for (const Triangle& t : cube.triangles) {
    for (int c : t) {
      if (std::find(expectedOrder.begin(), expectedOrder.end(), c) == expectedOrder.end()) expectedOrder.push_back(c);
    }
  }
  for (std::size_t i = 0; i < 8; ++i) EXPECT_EQ(mesh.vertices[i], cube.vertices[expectedOrder[i]]);
  for (int t = 0; t < 12; ++t) {
    for (int k = 0; k < 3; ++k) EXPECT_EQ(mesh.vertices[mesh.triangles[t][k]], cube.vertices[cube.triangles[t][k]]);
  }
}

TEST(StlRead, BinaryIncludingOneWhoseHeaderStartsWithSolid) {
  const TriangleMesh cube = cubeTriangulated(0.1);
  for (const std::string& header : {std::string("binary stl from the test"), std::string("solid but binary")}) {
    SCOPED_TRACE(header);
    MeshReadInfo info;
    const TriangleMesh mesh = readBytes(binaryStl(cube, header), MeshFormat::Stl, &info);
    EXPECT_EQ(info.encoding, "stl binary");
    EXPECT_EQ(info.weldedVertices, 28);
    ASSERT_EQ(mesh.triangles.size(), 12u);
    ASSERT_EQ(mesh.vertices.size(), 8u);
    for (int t = 0; t < 12; ++t) {
      for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(mesh.vertices[mesh.triangles[t][k]], roundToFloat(cube.vertices[cube.triangles[t][k]]));
      }
    }
  }
}

TEST(StlRead, WeldsOnlyBitIdenticalCornersAndTreatsSignedZeroAsOne) {
  TriangleMesh soup;
  soup.vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(-0.0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1.0000001, 0)};
  soup.triangles = {{0, 1, 2}, {3, 4, 5}};
  MeshReadInfo info;
  const TriangleMesh mesh = readBytes(binaryStl(soup, "x"), MeshFormat::Stl, &info);
  EXPECT_EQ(mesh.vertices.size(), 4u);  // the nearly-equal corner stays separate
  EXPECT_EQ(info.weldedVertices, 2);
  EXPECT_EQ(mesh.triangles[1], (Triangle{0, 1, 3}));
}

TEST(StlRead, MalformedFilesGiveTypedErrors) {
  const TriangleMesh cube = cubeTriangulated();
  const std::string binary = binaryStl(cube, "binary");
  expectParseErrorIn(binary.substr(0, binary.size() - 7), MeshFormat::Stl, {"header", "12 triangles", "truncated"});
  expectParseErrorIn(binary + "xx", MeshFormat::Stl, {"12 triangles", "the file has 686 bytes"});
  expectParseErrorIn("abc", MeshFormat::Stl, {"too short"});
  expectParseErrorIn("", MeshFormat::Stl, {"empty"});
  std::string nan = binary;
  const float bad = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(&nan[84 + 50 * 4 + 12 + 4], &bad, 4);
  expectParseErrorIn(nan, MeshFormat::Stl, {"triangle 4", "not a finite number"});
  const std::string facet = asciiStlFacet(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0));
  expectParseErrorIn("solid a\n" + facet, MeshFormat::Stl, {"line 8", "endsolid"});
  expectParseErrorIn("solid a\n" + facet.substr(0, facet.find("endloop")), MeshFormat::Stl, {"truncated"});
  expectParseErrorIn("solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\nendfacet\nendsolid a\n",
                     MeshFormat::Stl, {"line 6", "facet 0", "2 corners"});
  expectParseErrorIn("solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 nan\n", MeshFormat::Stl, {"line 4", "finite"});
  expectParseErrorIn("solid a\nvertex 0 0 0\n", MeshFormat::Stl, {"line 2", "out of place"});
  expectParseErrorIn("solid a\nendsolid a\n", MeshFormat::Stl, {"no faces"});
}

// --- OFF -------------------------------------------------------------------------------------

std::string cubeOff(const std::string& keyword, bool countsOnHeaderLine, bool colours) {
  std::string text = "# a comment before the header\n" + keyword;
  text += countsOnHeaderLine ? " 8 6 12\n" : "\n# counts follow\n8 6 12\n";
  const bool normals = keyword.find('N') != std::string::npos;
  for (int i = 0; i < 8; ++i) {
    const Vec3 p = cubeCorner(i);
    text += std::to_string(p.x()) + " " + std::to_string(p.y()) + " " + std::to_string(p.z());
    if (normals) text += " 0 0 1";
    if (colours) text += " 0.5 0.5 0.5 1";
    text += i == 3 ? "  # comment after a vertex\n\n" : "\n";
  }
  for (const auto& q : cubeQuads()) {
    text += "4 " + std::to_string(q[0]) + " " + std::to_string(q[1]) + " " + std::to_string(q[2]) + " " + std::to_string(q[3]);
    text += colours ? " 255 0 0\n" : "\n";
  }
  return text;
}

TEST(OffRead, EveryHeaderVariantCountPlacementAndColours) {
  for (const std::string keyword : {"OFF", "COFF", "NOFF", "CNOFF", "STOFF"}) {
    for (bool onHeaderLine : {true, false}) {
      for (bool colours : {false, true}) {
        SCOPED_TRACE(keyword + (onHeaderLine ? " counts on header line" : " counts on next line") + (colours ? " colours" : ""));
        MeshReadInfo info;
        expectSameMesh(cubeTriangulated(), readBytes(toCrlf(cubeOff(keyword, onHeaderLine, colours)), MeshFormat::Off, &info));
        EXPECT_EQ(info.triangulatedPolygons, 6);
      }
    }
  }
}

TEST(OffRead, MalformedFilesNameTheElement) {
  // Enough trailing bytes that the header counts are plausible, so the reader gets to the element.
  auto padded = [](const std::string& text) { return text + "# padding comment that keeps the counts plausible\n"; };
  expectParseErrorIn(padded("OFF\n3 1 0\n0 0 0\n1 0 0\n"), MeshFormat::Off, {"vertex 2", "truncated", "2 of 3 vertices"});
  expectParseErrorIn(padded("OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"), MeshFormat::Off, {"face 1", "1 of 2 faces"});
  expectParseErrorIn(padded("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n"), MeshFormat::Off, {"line 6", "face 0", "corner index 3 is out of range"});
  expectParseErrorIn(padded("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n"), MeshFormat::Off, {"face 0", "2 corners"});
  expectParseErrorIn(padded("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4 0 1 2\n"), MeshFormat::Off, {"face 0", "declares 4 corners"});
  expectParseErrorIn(padded("OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n"), MeshFormat::Off, {"line 4", "vertex 1", "finite"});
  expectParseErrorIn(padded("OFF\n3 1 0\n0 0 0\n1 0\n0 1 0\n3 0 1 2\n"), MeshFormat::Off, {"line 4", "vertex 1", "three coordinates"});
  expectParseErrorIn("OFF\n2000000000 2000000000 0\n0 0 0\n", MeshFormat::Off, {"header, line 2", "more than the remaining"});
  expectParseErrorIn("OFF\nx 1 0\n", MeshFormat::Off, {"header, line 2", "vertex count 'x'"});
  expectParseErrorIn("OFF\n", MeshFormat::Off, {"no vertex and face counts"});
  expectParseErrorIn("PLY\n", MeshFormat::Off, {"header, line 1", "not an OFF file"});
  expectParseErrorIn("OFF BINARY\n3 1 0\n", MeshFormat::Off, {"binary OFF"});
  expectParseErrorIn("4OFF\n3 1 0\n", MeshFormat::Off, {"not supported"});
  expectParseErrorIn("# only a comment\n", MeshFormat::Off, {"empty"});
  expectParseErrorIn(padded("OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n"), MeshFormat::Off, {"no faces"});
}

}  // namespace
}  // namespace ms::test
