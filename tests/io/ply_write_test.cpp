// PLY writing: round trips give identical doubles (or exactly the float rounding), the output is
// deterministic byte for byte, the file is written atomically and bad input is rejected.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>

#include "core/common/atomic_file.h"
#include "tests/io/io_test_support.h"

namespace ms::test {
namespace {

// Awkward doubles: random mantissas over many exponents, signed zeros, subnormals, extremes.
double awkwardDouble(std::mt19937_64& random, int i) {
  switch (i % 7) {
    case 0: return -0.0;
    case 1: return std::numeric_limits<double>::denorm_min() * static_cast<double>(1 + i);
    case 2: return std::numeric_limits<double>::max() / static_cast<double>(1 + i);
    default: break;
  }
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-300, 300);
  return std::ldexp(mantissa(random), exponent(random));
}

struct Sample {
  TriangleMesh mesh;
  VertexAttributes attributes;
};

Sample makeSample(bool floatRange) {
  std::mt19937_64 random(12345);
  Sample s;
  const int n = 300;
  for (int i = 0; i < n; ++i) {
    Vec3 p(awkwardDouble(random, i), awkwardDouble(random, i + 3), awkwardDouble(random, i + 5));
    if (floatRange) p = p.unaryExpr([](double v) { return std::abs(v) > 1e30 ? 1e30 : v; });
    s.mesh.vertices.push_back(p);
  }
  std::uniform_int_distribution<int> index(0, n - 1);
  for (int t = 0; t < 500; ++t) s.mesh.triangles.push_back({index(random), index(random), index(random)});
  ScalarField curvature{"curvature", {}};
  ScalarField special{"special", {}};
  VectorField displacement{"displacement", {}};
  for (int i = 0; i < n; ++i) {
    curvature.values.push_back(floatRange ? 0.1 * i : awkwardDouble(random, i + 1));
    const double specials[] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                               -std::numeric_limits<double>::infinity(), -0.0, 1.0 / 3.0};
    special.values.push_back(specials[i % 5]);
    displacement.values.emplace_back(i, -0.5 * i, floatRange ? 1e-3 * i : awkwardDouble(random, i + 2));
  }
  s.attributes.scalars = {curvature, special};
  s.attributes.vectors = {displacement};
  return s;
}

void expectSameValue(double expected, double actual, const std::string& what) {
  if (std::isnan(expected)) {
    EXPECT_TRUE(std::isnan(actual)) << what;
  } else {
    std::uint64_t a, b;
    std::memcpy(&a, &expected, 8);
    std::memcpy(&b, &actual, 8);
    EXPECT_EQ(a, b) << what << ": expected " << expected << ", got " << actual;  // bit-identical, -0 included
  }
}

double roundedTo(PlyPrecision precision, double v) {
  return precision == PlyPrecision::Float ? roundToFloat(v) : v;
}

TEST(PlyWrite, RoundTripGivesIdenticalValuesInEveryEncodingAndPrecision) {
  for (PlyEncoding encoding : {PlyEncoding::BinaryLittleEndian, PlyEncoding::Ascii}) {
    for (PlyPrecision precision : {PlyPrecision::Double, PlyPrecision::Float}) {
      SCOPED_TRACE(std::string(encoding == PlyEncoding::Ascii ? "ascii " : "binary ") +
                   (precision == PlyPrecision::Float ? "float" : "double"));
      const Sample s = makeSample(precision == PlyPrecision::Float);
      const std::string bytes = plyBytes(s.mesh, s.attributes, {encoding, precision});
      const TriangleMesh back = readBytes(bytes, MeshFormat::Ply);
      ASSERT_EQ(back.vertices.size(), s.mesh.vertices.size());
      ASSERT_EQ(back.triangles, s.mesh.triangles);
      for (std::size_t v = 0; v < s.mesh.vertices.size(); ++v) {
        for (int axis = 0; axis < 3; ++axis) {
          expectSameValue(roundedTo(precision, s.mesh.vertices[v][axis]), back.vertices[v][axis], "vertex " + std::to_string(v));
        }
      }
      const std::vector<ScalarField> scalars = readPlyVertexScalarsFromMemory(bytes, "round-trip");
      ASSERT_EQ(scalars.size(), 5u);
      const char* names[] = {"curvature", "special", "displacement_x", "displacement_y", "displacement_z"};
      for (int k = 0; k < 5; ++k) {
        EXPECT_EQ(scalars[k].name, names[k]);
        ASSERT_EQ(scalars[k].values.size(), s.mesh.vertices.size());
        for (std::size_t v = 0; v < s.mesh.vertices.size(); ++v) {
          const double original = k < 2 ? s.attributes.scalars[k].values[v] : s.attributes.vectors[0].values[v][k - 2];
          expectSameValue(roundedTo(precision, original), scalars[k].values[v], std::string(names[k]) + " " + std::to_string(v));
        }
      }
    }
  }
}

TEST(PlyWrite, BinaryLayoutIsExactlyHeaderPlusFixedSizeRecords) {
  const Sample s = makeSample(false);
  const std::string bytes = plyBytes(s.mesh, s.attributes);
  const std::size_t headerEnd = bytes.find("end_header\n") + std::string("end_header\n").size();
  ASSERT_NE(bytes.find("format binary_little_endian 1.0\n"), std::string::npos);
  const std::size_t perVertex = (3 + 2 + 3) * sizeof(double);
  const std::size_t perFace = 1 + 3 * sizeof(std::int32_t);
  EXPECT_EQ(bytes.size(), headerEnd + s.mesh.vertices.size() * perVertex + s.mesh.triangles.size() * perFace);
  // The first x is stored little-endian at the start of the body.
  std::uint64_t bits = 0;
  for (int i = 0; i < 8; ++i) bits |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes[headerEnd + i])) << (8 * i);
  double x;
  std::memcpy(&x, &bits, 8);
  expectSameValue(s.mesh.vertices[0].x(), x, "first x");
}

TEST(PlyWrite, OutputIsDeterministicAndWrittenAtomically) {
  TempFolder folder;
  const Sample s = makeSample(false);
  for (PlyEncoding encoding : {PlyEncoding::BinaryLittleEndian, PlyEncoding::Ascii}) {
    const PlyWriteOptions options{encoding, PlyPrecision::Double};
    const std::string expected = plyBytes(s.mesh, s.attributes, options);
    EXPECT_EQ(expected, plyBytes(s.mesh, s.attributes, options));
    const auto path = folder.path() / "out.ply";
    writePly(path, s.mesh, s.attributes, options);
    writePly(path, s.mesh, s.attributes, options);  // overwrites in place
    EXPECT_EQ(readWholeFile(path), expected);
    int files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(folder.path())) files += entry.is_regular_file();
    EXPECT_EQ(files, 1) << "no temporary file may be left behind";
  }
}

TEST(PlyWrite, AsciiTextIsShortestRoundTrip) {
  TriangleMesh mesh;
  mesh.vertices = {Vec3(0.1, -2.0, 1e-300), Vec3(1.0 / 3.0, 0.0, 5.0), Vec3(1, 1, 1)};
  mesh.triangles = {{0, 1, 2}};
  const std::string text = plyBytes(mesh, {}, {PlyEncoding::Ascii, PlyPrecision::Double});
  EXPECT_NE(text.find("\n0.1 -2 1e-300\n0.3333333333333333 0 5\n1 1 1\n3 0 1 2\n"), std::string::npos) << text;
  const std::string floats = plyBytes(mesh, {}, {PlyEncoding::Ascii, PlyPrecision::Float});
  EXPECT_NE(floats.find("property float x\n"), std::string::npos);
  EXPECT_NE(floats.find("\n0.1 -2 0\n0.33333334 0 5\n"), std::string::npos) << floats;
}

TEST(PlyWrite, RejectsInvalidInputWithoutWritingAFile) {
  TempFolder folder;
  const auto path = folder.path() / "never.ply";
  const TriangleMesh cube = cubeTriangulated();
  auto expectRejected = [&](const TriangleMesh& mesh, const VertexAttributes& attributes, const std::string& fragment) {
    try {
      writePly(path, mesh, attributes);
      ADD_FAILURE() << "expected InvalidInputError mentioning " << fragment;
    } catch (const InvalidInputError& error) {
      EXPECT_NE(std::string(error.what()).find(fragment), std::string::npos) << error.what();
    }
    EXPECT_FALSE(std::filesystem::exists(path));
  };
  VertexAttributes shortField;
  shortField.scalars = {{"curvature", {1.0, 2.0}}};
  expectRejected(cube, shortField, "has 2 values for 8 vertices");
  VertexAttributes spaced;
  spaced.scalars = {{"mean curvature", std::vector<double>(8, 0.0)}};
  expectRejected(cube, spaced, "contains a space");
  VertexAttributes clash;
  clash.scalars = {{"x", std::vector<double>(8, 0.0)}};
  expectRejected(cube, clash, "used twice");
  VertexAttributes vectorClash;
  vectorClash.scalars = {{"d_x", std::vector<double>(8, 0.0)}};
  vectorClash.vectors = {{"d", std::vector<Vec3>(8, Vec3::Zero())}};
  expectRejected(cube, vectorClash, "'d_x' is used twice");
  TriangleMesh nan = cube;
  nan.vertices[3].y() = std::numeric_limits<double>::quiet_NaN();
  expectRejected(nan, {}, "vertex 3");
  TriangleMesh badIndex = cube;
  badIndex.triangles[5][1] = 8;
  expectRejected(badIndex, {}, "triangle 5");
}

}  // namespace
}  // namespace ms::test
