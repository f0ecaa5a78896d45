#include "core/mesh/icosphere.h"

#include <array>
#include <cmath>
#include <string>

#include "core/common/errors.h"

namespace ms {
namespace {

void checkLevel(int level) {
  if (level < 0 || level > kMaxIcosphereLevel)
    throw InvalidInputError("Icosphere level " + std::to_string(level) + " is outside the supported range 0.." +
                            std::to_string(kMaxIcosphereLevel) + ".");
}

TriangleMesh makeIcosahedron() {
  TriangleMesh mesh;
  mesh.vertices.reserve(12);
  const double ringZ = 1.0 / std::sqrt(5.0);
  const double ringRadius = 2.0 / std::sqrt(5.0);
  const double pi = std::acos(-1.0);
  mesh.vertices.emplace_back(0.0, 0.0, 1.0);
  for (int k = 0; k < 5; ++k) {
    const double longitude = 2.0 * pi * k / 5.0;
    mesh.vertices.emplace_back(ringRadius * std::cos(longitude), ringRadius * std::sin(longitude), ringZ);
  }
  for (int k = 0; k < 5; ++k) {
    const double longitude = 2.0 * pi * (k + 0.5) / 5.0;
    mesh.vertices.emplace_back(ringRadius * std::cos(longitude), ringRadius * std::sin(longitude), -ringZ);
  }
  mesh.vertices.emplace_back(0.0, 0.0, -1.0);
  // Windings checked by hand (viewer outside, up = +z, right = increasing longitude) and by tests.
  for (int k = 0; k < 5; ++k) {
    const int upper = 1 + k, upperNext = 1 + (k + 1) % 5;
    const int lower = 6 + k, lowerNext = 6 + (k + 1) % 5;
    mesh.triangles.push_back({0, upper, upperNext});
    mesh.triangles.push_back({upper, lower, upperNext});
    mesh.triangles.push_back({lower, lowerNext, upperNext});
    mesh.triangles.push_back({11, lowerNext, lower});
  }
  return mesh;
}

// Midpoint vertices of the edges, keyed by the smaller endpoint; a vertex of an icosphere is the
// smaller endpoint of at most 6 edges (valence <= 6), so a fixed small table per vertex suffices.
class EdgeMidpoints {
public:
  explicit EdgeMidpoints(int vertexCount) : slots_(static_cast<size_t>(vertexCount)) {}

  // Returns the midpoint index of edge (a, b), creating it as `next` when absent.
  int getOrCreate(int a, int b, int& next, std::vector<Vec3>& vertices) {
    const int low = a < b ? a : b;
    const int high = a < b ? b : a;
    Slot& slot = slots_[static_cast<size_t>(low)];
    for (int i = 0; i < slot.count; ++i)
      if (slot.other[i] == high) return slot.midpoint[i];
    if (slot.count == kMaxSlots) throw InvalidInputError("Icosphere subdivision met a vertex of valence above 6.");
    const int created = next++;
    vertices[static_cast<size_t>(created)] = (vertices[static_cast<size_t>(a)] + vertices[static_cast<size_t>(b)]).normalized();
    slot.other[slot.count] = high;
    slot.midpoint[slot.count] = created;
    ++slot.count;
    return created;
  }

private:
  static constexpr int kMaxSlots = 6;
  struct Slot {
    std::array<int, kMaxSlots> other{};
    std::array<int, kMaxSlots> midpoint{};
    int count = 0;
  };
  std::vector<Slot> slots_;
};

TriangleMesh subdivide(const TriangleMesh& coarse) {
  const int coarseVertices = coarse.vertexCount();
  const int coarseEdges = coarseVertices + coarse.triangleCount() - 2;  // Euler, genus 0
  TriangleMesh fine;
  fine.vertices.resize(static_cast<size_t>(coarseVertices + coarseEdges));
  std::copy(coarse.vertices.begin(), coarse.vertices.end(), fine.vertices.begin());
  fine.triangles.reserve(coarse.triangles.size() * 4);
  EdgeMidpoints midpoints(coarseVertices);
  int next = coarseVertices;
  for (const Triangle& t : coarse.triangles) {
    const int ab = midpoints.getOrCreate(t[0], t[1], next, fine.vertices);
    const int bc = midpoints.getOrCreate(t[1], t[2], next, fine.vertices);
    const int ca = midpoints.getOrCreate(t[2], t[0], next, fine.vertices);
    fine.triangles.push_back({t[0], ab, ca});
    fine.triangles.push_back({ab, t[1], bc});
    fine.triangles.push_back({ca, bc, t[2]});
    fine.triangles.push_back({ab, bc, ca});
  }
  if (next != static_cast<int>(fine.vertices.size()))
    throw InvalidInputError("Icosphere subdivision produced an unexpected vertex count.");
  return fine;
}

}  // namespace

int icosphereVertexCount(int level) {
  checkLevel(level);
  return 10 * (1 << (2 * level)) + 2;
}

int icosphereTriangleCount(int level) {
  checkLevel(level);
  return 20 * (1 << (2 * level));
}

int icosphereLevelOfVertexCount(int vertexCount) {
  for (int level = 0; level <= kMaxIcosphereLevel; ++level)
    if (icosphereVertexCount(level) == vertexCount) return level;
  throw InvalidInputError(std::to_string(vertexCount) + " vertices is not the vertex count of an icosphere of level 0.." +
                          std::to_string(kMaxIcosphereLevel) + ".");
}

std::optional<std::vector<Triangle>> coarserSubdivisionTriangles(const std::vector<Triangle>& triangles) {
  if (triangles.empty() || triangles.size() % 4 != 0) return std::nullopt;
  std::vector<Triangle> coarse(triangles.size() / 4);
  for (std::size_t f = 0; f < coarse.size(); ++f) {
    const Triangle& t0 = triangles[4 * f];
    const Triangle& t1 = triangles[4 * f + 1];
    const Triangle& t2 = triangles[4 * f + 2];
    const Triangle& t3 = triangles[4 * f + 3];
    const int a = t0[0], b = t1[1], c = t2[2], ab = t0[1], ca = t0[2], bc = t1[2];
    if (t1[0] != ab || t2[0] != ca || t2[1] != bc || t3 != Triangle{ab, bc, ca}) return std::nullopt;
    if (a == b || b == c || c == a) return std::nullopt;
    coarse[f] = {a, b, c};
  }
  return coarse;
}

TriangleMesh makeIcosphere(int level) {
  checkLevel(level);
  TriangleMesh mesh = makeIcosahedron();
  for (int l = 0; l < level; ++l) mesh = subdivide(mesh);
  return mesh;
}

}  // namespace ms
