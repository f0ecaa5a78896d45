#include "core/mesh/vertex_clustering.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <unordered_map>
#include <unordered_set>

#include "core/common/errors.h"

namespace ms {
namespace {

// 21 bits per axis: a grid of up to 2 million cells a side.
constexpr std::int64_t kAxisCells = std::int64_t{1} << 21;

std::uint64_t cellKey(const Vec3& p, const Vec3& origin, double cell) {
  std::uint64_t key = 0;
  for (int axis = 0; axis < 3; ++axis) {
    // Clamped as a double, before the conversion: a non-finite coordinate goes to cell 0.
    const double q = std::floor((p[axis] - origin[axis]) / cell);
    const double index = std::isfinite(q) ? std::clamp(q, 0.0, static_cast<double>(kAxisCells - 1)) : 0.0;
    key = (key << 21) | static_cast<std::uint64_t>(index);
  }
  return key;
}

struct TriangleKeyHash {
  std::size_t operator()(const Triangle& t) const {
    std::uint64_t h = static_cast<std::uint32_t>(t[0]);
    h = h * 0x9E3779B97F4A7C15ull ^ static_cast<std::uint32_t>(t[1]);
    h = h * 0x9E3779B97F4A7C15ull ^ static_cast<std::uint32_t>(t[2]);
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};

// The same triangle whichever corner it starts at (orientation kept).
Triangle rotatedToSmallestFirst(const Triangle& t) {
  const int first = t[0] < t[1] ? (t[0] < t[2] ? 0 : 2) : (t[1] < t[2] ? 1 : 2);
  return {t[first], t[(first + 1) % 3], t[(first + 2) % 3]};
}

}  // namespace

ClusteredMesh clusterVertices(const TriangleMesh& mesh, int targetTriangles) {
  if (targetTriangles < 4) throw InvalidInputError("Vertex clustering needs a target of at least 4 triangles; got " +
                                                   std::to_string(targetTriangles) + ".");
  if (mesh.vertices.empty() || mesh.triangles.empty()) throw InvalidInputError("Vertex clustering needs a non-empty mesh.");
  ClusteredMesh result;
  // The grid from the finite vertices only (a broken vertex must not spoil the others' cells).
  Vec3 low = Vec3::Constant(std::numeric_limits<double>::infinity()), high = -low;
  for (const Vec3& p : mesh.vertices) {
    if (!p.allFinite()) continue;
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  if (!(low.x() <= high.x())) low = high = Vec3::Zero();
  // A closed surface of area A cut by cells of edge h occupies about A / h² cells and keeps about
  // twice as many triangles.
  double area = 0.0;
  for (int t = 0; t < mesh.triangleCount(); ++t) {
    const double a = triangleArea(mesh, t);
    if (std::isfinite(a)) area += a;
  }
  const double extent = std::max((high - low).maxCoeff(), 1e-300);
  double cell = std::sqrt(std::max(area, 1e-300) / (0.5 * targetTriangles));
  cell = std::max(cell, extent / static_cast<double>(kAxisCells - 1));
  result.cellSize = cell;

  std::unordered_map<std::uint64_t, int> clusterOfCell;
  clusterOfCell.reserve(static_cast<std::size_t>(targetTriangles));
  result.clusterOf.resize(mesh.vertices.size());
  std::vector<Vec3> sums;
  std::vector<int> counts;
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    const auto [it, inserted] = clusterOfCell.try_emplace(cellKey(mesh.vertices[v], low, cell), static_cast<int>(sums.size()));
    if (inserted) {
      sums.push_back(Vec3::Zero());
      counts.push_back(0);
    }
    result.clusterOf[v] = it->second;
    sums[it->second] += mesh.vertices[v];
    ++counts[it->second];
  }
  result.mesh.vertices.resize(sums.size());
  for (std::size_t c = 0; c < sums.size(); ++c) result.mesh.vertices[c] = sums[c] / counts[c];

  std::unordered_set<Triangle, TriangleKeyHash> kept;
  kept.reserve(static_cast<std::size_t>(targetTriangles) * 2);
  for (const Triangle& t : mesh.triangles) {
    const Triangle c = {result.clusterOf[t[0]], result.clusterOf[t[1]], result.clusterOf[t[2]]};
    if (c[0] == c[1] || c[1] == c[2] || c[0] == c[2]) continue;
    const Triangle key = rotatedToSmallestFirst(c);
    if (kept.insert(key).second) result.mesh.triangles.push_back(key);
  }
  return result;
}

std::vector<double> clusterMeans(const ClusteredMesh& clustered, const std::vector<double>& values) {
  if (values.size() != clustered.clusterOf.size()) {
    throw InvalidInputError("clusterMeans: " + std::to_string(values.size()) + " values for " +
                            std::to_string(clustered.clusterOf.size()) + " vertices.");
  }
  std::vector<double> sums(clustered.mesh.vertices.size(), 0.0);
  std::vector<int> counts(clustered.mesh.vertices.size(), 0);
  for (std::size_t v = 0; v < values.size(); ++v) {
    sums[clustered.clusterOf[v]] += values[v];
    ++counts[clustered.clusterOf[v]];
  }
  for (std::size_t c = 0; c < sums.size(); ++c) sums[c] /= std::max(counts[c], 1);
  return sums;
}

std::vector<Vec3> clusterNormals(const ClusteredMesh& clustered, const std::vector<Vec3>& normals) {
  if (normals.size() != clustered.clusterOf.size()) {
    throw InvalidInputError("clusterNormals: " + std::to_string(normals.size()) + " normals for " +
                            std::to_string(clustered.clusterOf.size()) + " vertices.");
  }
  std::vector<Vec3> sums(clustered.mesh.vertices.size(), Vec3::Zero());
  for (std::size_t v = 0; v < normals.size(); ++v) sums[clustered.clusterOf[v]] += normals[v];
  for (Vec3& n : sums) {
    const double length = n.norm();
    n = length > 0.0 ? Vec3(n / length) : Vec3(0.0, 0.0, 1.0);
  }
  return sums;
}

}  // namespace ms
