// Malformed input: every failure is a typed error naming the file, the line or element and the
// problem; hostile header counts fail fast without allocating.
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>

#include "tests/io/allocation_probe.h"
#include "tests/io/io_test_support.h"

namespace ms::test {
namespace {

std::string replaceOnce(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

std::string asciiCube() { return plyBytes(cubeTriangulated(), {}, {PlyEncoding::Ascii, PlyPrecision::Double}); }
std::string binaryCube() { return plyBytes(cubeTriangulated(), {}, {PlyEncoding::BinaryLittleEndian, PlyPrecision::Double}); }
std::size_t bodyStart(const std::string& ply) { return ply.find("end_header\n") + 11; }

TEST(PlyMalformed, HeaderProblems) {
  expectParseErrorIn("", MeshFormat::Ply, {"empty"});
  expectParseErrorIn("plx\nformat ascii 1.0\nend_header\n", MeshFormat::Ply, {"header, line 1", "not a PLY file"});
  expectParseErrorIn("ply\nformat ascii 1.0\nelement vertex 3\n", MeshFormat::Ply, {"end_header"});
  expectParseErrorIn("ply\nformat binary_middle_endian 1.0\nend_header\n", MeshFormat::Ply, {"header, line 2", "unknown encoding"});
  expectParseErrorIn(replaceOnce(asciiCube(), "property double y", "property real y"), MeshFormat::Ply,
                     {"header, line 6", "unknown property type 'real'"});
  expectParseErrorIn(replaceOnce(asciiCube(), "property double x", "property double u"), MeshFormat::Ply, {"no 'x' property"});
  expectParseErrorIn(replaceOnce(asciiCube(), "vertex_indices", "corners"), MeshFormat::Ply, {"no 'vertex_indices'"});
  expectParseErrorIn(replaceOnce(asciiCube(), "element vertex 8", "element vertex -8"), MeshFormat::Ply, {"not a non-negative integer"});
  expectParseErrorIn(replaceOnce(asciiCube(), "format ascii 1.0\n", ""), MeshFormat::Ply, {"no 'format' line"});
}

TEST(PlyMalformed, BodyProblemsNameTheElement) {
  const std::string binary = binaryCube();
  expectParseErrorIn(binary.substr(0, binary.size() - 5), MeshFormat::Ply, {"face 11", "truncated"});
  // Counts that do not match the data: one vertex more than there are vertex lines, one face too many.
  expectParseErrorIn(replaceOnce(asciiCube(), "element vertex 8", "element vertex 9"), MeshFormat::Ply,
                     {"line 19 (vertex 8)", "unexpected value '3'"});
  expectParseErrorIn(replaceOnce(asciiCube(), "element face 12", "element face 13"), MeshFormat::Ply, {"face 12", "truncated"});
  expectParseErrorIn(replaceOnce(asciiCube(), "\n3 0 2 3\n", "\n3 0 2 8\n"), MeshFormat::Ply,
                     {"line 19 (face 0)", "corner index 8 is out of range (the file declares 8 vertices)"});
  expectParseErrorIn(replaceOnce(asciiCube(), "\n3 0 2 3\n", "\n3 0 -2 3\n"), MeshFormat::Ply, {"face 0", "corner index -2 is out of range"});
  expectParseErrorIn(replaceOnce(asciiCube(), "\n3 0 2 3\n", "\n300 0 2 3\n"), MeshFormat::Ply, {"face 0", "'300'"});
  expectParseErrorIn(replaceOnce(asciiCube(), "\n3 0 2 3\n", "\n2 0 2\n"), MeshFormat::Ply, {"face 0", "2 corners", "at least 3"});
  expectParseErrorIn(replaceOnce(asciiCube(), "\n1 1 0\n", "\n1 nan 0\n"), MeshFormat::Ply, {"vertex 3", "not a finite number"});
  expectParseErrorIn(replaceOnce(asciiCube(), "\n1 1 0\n", "\n1 -inf 0\n"), MeshFormat::Ply, {"vertex 3", "not a finite number"});
  expectParseErrorIn(replaceOnce(asciiCube(), "\n1 1 0\n", "\n1 one 0\n"), MeshFormat::Ply, {"line 14 (vertex 3)", "'one'"});
  expectParseErrorIn(replaceOnce(asciiCube(), "\n1 1 0\n", "\n1 1\n"), MeshFormat::Ply, {"vertex 3", "line ends"});
  std::string nan = binary;
  const double bad = std::numeric_limits<double>::quiet_NaN();
  std::memcpy(&nan[bodyStart(nan) + 5 * 24 + 16], &bad, 8);
  expectParseErrorIn(nan, MeshFormat::Ply, {"vertex 5", "not a finite number"});
  std::string shortFace = binary;
  shortFace[bodyStart(binary) + 8 * 24 + 13] = 1;  // face 1 claims one corner
  expectParseErrorIn(shortFace, MeshFormat::Ply, {"face 1", "1 corners"});
  std::string negative = replaceOnce(binary, "property list uchar int", "property list char int");
  negative[bodyStart(negative) + 8 * 24] = static_cast<char>(-1);
  expectParseErrorIn(negative, MeshFormat::Ply, {"face 0", "negative count"});
  TriangleMesh points = cubeTriangulated();
  points.triangles.clear();
  expectParseErrorIn(plyBytes(points), MeshFormat::Ply, {"no faces", "8 vertices"});
}

// Header counts far beyond the file size must be rejected before anything is reserved.
TEST(HugeCounts, FailFastWithoutAllocating) {
  const std::string tail(100, '\0');
  const std::string binaryHeader =
      "ply\nformat binary_little_endian 1.0\nelement vertex 2000000000\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const std::string asciiHeader = replaceOnce(binaryHeader, "binary_little_endian", "ascii");
  std::string hugeList = "ply\nformat binary_big_endian 1.0\nelement vertex 3\nproperty uchar x\nproperty uchar y\n"
                         "property uchar z\nelement face 1\nproperty list uint int vertex_indices\nend_header\n";
  hugeList += std::string(9, '\0') + "\xff\xff\xff\xff" + std::string(12, '\0');
  std::string hugeStl(84, ' ');
  std::memset(&hugeStl[80], 0xff, 4);
  hugeStl += std::string(500, '\0');
  struct Case {
    std::string bytes;
    MeshFormat format;
    std::string fragment;
  };
  const Case cases[] = {
      {binaryHeader + tail, MeshFormat::Ply, "declares 2000000000 entries, more than the file can hold"},
      {asciiHeader + "0 0 0\n3 0 0 0\n", MeshFormat::Ply, "more than the file can hold"},
      {replaceOnce(binaryHeader, "2000000000", "99999999999") + tail, MeshFormat::Ply, "at most 2147483647"},
      {hugeList, MeshFormat::Ply, "declares 4294967295 corners"},
      {"OFF\n2147483647 2147483647 0\n0 0 0\n", MeshFormat::Off, "more than the remaining"},
      {hugeStl, MeshFormat::Stl, "declares 4294967295 triangles"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.fragment);
    const auto start = std::chrono::steady_clock::now();
    const std::size_t largest = largestAllocationDuring([&] { expectParseErrorIn(c.bytes, c.format, {c.fragment}); });
    EXPECT_LT(largest, 64u * 1024u) << "a hostile count must not be reserved";
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1));
  }
}

TEST(Dispatch, UnknownFormatsMissingFilesAndFolders) {
  TempFolder folder;
  const std::string cube = asciiCube();
  auto expectFileError = [](const std::function<void()>& action, const std::string& fragment) {
    try {
      action();
      ADD_FAILURE() << "expected FileError";
    } catch (const FileError& error) {
      EXPECT_NE(std::string(error.what()).find(fragment), std::string::npos) << error.what();
    }
  };
  expectFileError([&] { readMesh(folder.file("mesh.xyz", cube)); }, "unknown mesh file extension '.xyz'");
  expectFileError([&] { readMesh(folder.file("mesh", cube)); }, "(none)");
  expectFileError([&] { readMesh(folder.path() / "missing.ply"); }, "no such file");
  std::filesystem::create_directories(folder.path() / "dir.ply");
  expectFileError([&] { readMesh(folder.path() / "dir.ply"); }, "folder");
  expectFileError([&] { readMesh(folder.file("mesh.vtp", cube)); }, "ms::viz::loadMesh");
  expectFileError([&] { readMeshFromMemory(cube, MeshFormat::Unknown, "memory"); }, "unknown mesh format");
  EXPECT_EQ(meshFormatFromPath("a/b/Skull.STL"), MeshFormat::Stl);
  EXPECT_EQ(meshFormatFromPath("x.Obj"), MeshFormat::Obj);
  EXPECT_EQ(meshFormatFromPath("x.off"), MeshFormat::Off);
  EXPECT_EQ(meshFormatFromPath("x.vtk"), MeshFormat::Vtk);
  EXPECT_EQ(meshFormatFromPath("x.ply.gz"), MeshFormat::Unknown);
  // Errors from path readers name the path.
  try {
    readPly(folder.file("broken.ply", "ply\n"));
    ADD_FAILURE() << "expected ParseError";
  } catch (const ParseError& error) {
    EXPECT_EQ(error.file(), folder.path() / "broken.ply");
    EXPECT_NE(std::string(error.what()).find("broken.ply"), std::string::npos);
  }
}

}  // namespace
}  // namespace ms::test
