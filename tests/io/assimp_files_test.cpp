// The real-world and deliberately broken files shipped with assimp (Debian package assimp-testmodels):
// every .ply/.obj/.stl/.off either reads into a valid mesh or throws a typed error, never crashes.
#include <algorithm>
#include <cctype>
#include <string>
#include <vector>

#include "tests/io/io_test_support.h"

namespace ms::test {
namespace {

const std::filesystem::path kModels = "/usr/share/assimp/models";

std::string lowerExtension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

void expectValidMesh(const TriangleMesh& mesh, const std::string& name) {
  EXPECT_FALSE(mesh.triangles.empty()) << name;
  for (const Vec3& v : mesh.vertices) ASSERT_TRUE(v.allFinite()) << name;
  for (const Triangle& t : mesh.triangles) {
    for (int c : t) ASSERT_TRUE(c >= 0 && c < mesh.vertexCount()) << name;
  }
}

TEST(AssimpModels, EveryMeshFileReadsOrFailsWithATypedError) {
  if (!std::filesystem::is_directory(kModels)) GTEST_SKIP() << kModels << " is missing (install assimp-testmodels)";
  int read = 0, rejected = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(kModels)) {
    const std::string ext = lowerExtension(entry.path());
    if (!entry.is_regular_file() || (ext != ".ply" && ext != ".obj" && ext != ".stl" && ext != ".off")) continue;
    SCOPED_TRACE(entry.path().string());
    try {
      MeshReadInfo info;
      expectValidMesh(readMesh(entry.path(), &info), entry.path().string());
      ++read;
    } catch (const ParseError& error) {
      EXPECT_EQ(error.file(), entry.path());
      ++rejected;
    } catch (const FileError& error) {
      EXPECT_EQ(error.file(), entry.path());
      ++rejected;
    } catch (const std::exception& error) {
      ADD_FAILURE() << "untyped error: " << error.what();
    }
  }
  EXPECT_GT(read, 10);
  EXPECT_GT(rejected, 3);
}

TEST(AssimpModels, DeliberatelyBrokenFilesGiveSpecificErrors) {
  if (!std::filesystem::is_directory(kModels / "invalid")) GTEST_SKIP() << kModels / "invalid" << " is missing";
  for (const char* empty : {"empty.obj", "empty.off", "empty.ply"}) {
    expectParseError([&] { readMesh(kModels / "invalid" / empty); }, {empty, "the file is empty"});
  }
  // invalid.off declares 4 faces but holds three short lines; malformed.obj refers to vertex 12 of 8; malformed2.obj has a face without corners.
  expectParseError([&] { readMesh(kModels / "invalid/malformed.obj"); }, {"malformed.obj", "line 23", "vertex index 12 is out of range"});
  expectParseError([&] { readMesh(kModels / "invalid/malformed2.obj"); }, {"malformed2.obj", "line 23", "0 corners"});
  expectParseError([&] { readMesh(kModels / "invalid/OutOfMemory.off"); }, {"OutOfMemory.off"});
  expectParseError([&] { readMesh(kModels / "OFF/invalid.off"); }, {"invalid.off", "header, line 2", "3 vertices and 4 faces"});
}

TEST(AssimpModels, AsciiAndBinaryVersionsOfTheSameModelAgree) {
  if (!std::filesystem::is_directory(kModels / "STL")) GTEST_SKIP() << kModels / "STL" << " is missing";
  MeshReadInfo asciiInfo, binaryInfo;
  const TriangleMesh ascii = readMesh(kModels / "STL/Spider_ascii.stl", &asciiInfo);
  const TriangleMesh binary = readMesh(kModels / "STL/Spider_binary.stl", &binaryInfo);
  EXPECT_EQ(asciiInfo.encoding, "stl ascii");
  EXPECT_EQ(binaryInfo.encoding, "stl binary");
  EXPECT_EQ(ascii.triangles.size(), binary.triangles.size());
  EXPECT_EQ(ascii.vertices.size(), binary.vertices.size());
  const TriangleMesh plyAscii = readMesh(kModels / "PLY/cube.ply");
  const TriangleMesh plyBinary = readMesh(kModels / "PLY/cube_binary.ply");
  EXPECT_EQ(plyAscii.triangles, plyBinary.triangles);
  ASSERT_EQ(plyAscii.vertices.size(), plyBinary.vertices.size());
  for (std::size_t i = 0; i < plyAscii.vertices.size(); ++i) EXPECT_EQ(plyAscii.vertices[i], plyBinary.vertices[i]);
}

}  // namespace
}  // namespace ms::test
