#pragma once
// Helpers for the mesh IO tests: a per-test temporary folder, byte writers, error assertions.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <iomanip>
#include <string>

#include "core/common/errors.h"
#include "core/io/mesh_io.h"

namespace ms::test {

// A fresh folder under the build tree for one test, removed by the destructor.
class TempFolder {
public:
  TempFolder() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::path(MORPHOSPHERE_BINARY_DIR) / "test-tmp" / "io" /
            (std::string(info->test_suite_name()) + "." + info->name());
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  std::filesystem::path file(const std::string& name, const std::string& bytes) const {
    const std::filesystem::path p = path_ / name;
    std::ofstream out(p, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return p;
  }
  const std::filesystem::path& path() const { return path_; }

private:
  std::filesystem::path path_;
};

// Appends the little- or big-endian bytes of a trivially copyable value.
template <typename T>
void appendBytes(std::string& out, T value, bool bigEndian = false) {
  unsigned char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  const bool hostBig = __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__;
  if (bigEndian != hostBig) {
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(bytes[i], bytes[sizeof(T) - 1 - i]);
  }
  out.append(reinterpret_cast<const char*>(bytes), sizeof(T));
}

inline TriangleMesh readBytes(const std::string& bytes, MeshFormat format, MeshReadInfo* info = nullptr) {
  return readMeshFromMemory(bytes, format, "test-input", info);
}

// Expects a ParseError whose message contains every fragment (and names the source).
inline void expectParseError(const std::function<void()>& action, std::initializer_list<std::string> fragments) {
  try {
    action();
    ADD_FAILURE() << "expected a ParseError, nothing was thrown";
  } catch (const ParseError& error) {
    const std::string message = error.what();
    for (const std::string& fragment : fragments) {
      EXPECT_NE(message.find(fragment), std::string::npos) << "message: " << message << "\nmissing: " << fragment;
    }
  } catch (const std::exception& error) {
    ADD_FAILURE() << "expected a ParseError, got: " << error.what();
  }
}

inline void expectParseErrorIn(const std::string& bytes, MeshFormat format, std::initializer_list<std::string> fragments) {
  expectParseError([&] { readMeshFromMemory(bytes, format, "bad-input.mesh"); }, fragments);
  // Every message names the source.
  try {
    readMeshFromMemory(bytes, format, "bad-input.mesh");
  } catch (const ParseError& error) {
    EXPECT_EQ(error.file(), std::filesystem::path("bad-input.mesh"));
  } catch (...) {
  }
}

// double -> float -> double. The volatile is needed: GCC 12.2 at -O2 (SLP vectorizer) folds a pair of
// such round trips away, e.g. `for (a : {0,1}) v[a] = double(float(v[a]))` leaves v unchanged.
inline double roundToFloat(double value) {
  volatile float rounded = static_cast<float>(value);
  return static_cast<double>(rounded);
}
inline Vec3 roundToFloat(const Vec3& v) { return Vec3(roundToFloat(v.x()), roundToFloat(v.y()), roundToFloat(v.z())); }

// A cube with six quads (outward, counter-clockwise) used by several format tests.
inline const int (&cubeQuads())[6][4] {
  static const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  return quads;
}
inline Vec3 cubeCorner(int i, double size = 1.0) { return Vec3(size * (i & 1), size * ((i >> 1) & 1), size * ((i >> 2) & 1)); }
// The cube as a reader must return it: corners in order, each quad fanned into (q0,q1,q2), (q0,q2,q3).
inline TriangleMesh cubeTriangulated(double size = 1.0) {
  TriangleMesh mesh;
  for (int i = 0; i < 8; ++i) mesh.vertices.push_back(cubeCorner(i, size));
  for (const auto& q : cubeQuads()) {
    mesh.triangles.push_back({q[0], q[1], q[2]});
    mesh.triangles.push_back({q[0], q[2], q[3]});
  }
  return mesh;
}

inline void expectSameMesh(const TriangleMesh& expected, const TriangleMesh& actual) {
  ASSERT_EQ(expected.vertices.size(), actual.vertices.size());
  ASSERT_EQ(expected.triangles.size(), actual.triangles.size());
  for (std::size_t i = 0; i < expected.vertices.size(); ++i) {
    for (int axis = 0; axis < 3; ++axis) {
      EXPECT_EQ(expected.vertices[i][axis], actual.vertices[i][axis]) << std::setprecision(17) << "vertex " << i << " axis " << axis;
    }
  }
  for (std::size_t i = 0; i < expected.triangles.size(); ++i) EXPECT_EQ(expected.triangles[i], actual.triangles[i]) << "triangle " << i;
}

}  // namespace ms::test
