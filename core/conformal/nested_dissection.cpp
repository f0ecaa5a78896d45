#include "core/conformal/nested_dissection.h"

#include <algorithm>

namespace ms {
namespace {

class Dissection {
public:
  Dissection(const ClosedSurfaceGraph& graph, const NestedDissectionOptions& options)
      : options_(options), region_(graph.vertexCount, -1), level_(graph.vertexCount, -1) {
    // Symmetric adjacency (CSR) from the lower-triangular pattern.
    const int n = graph.vertexCount;
    start_.assign(n + 1, 0);
    for (int j = 0; j < n; ++j)
      for (int s = graph.columnStart[j] + 1; s < graph.columnStart[j + 1]; ++s) {
        ++start_[j + 1];
        ++start_[graph.rowIndex[s] + 1];
      }
    for (int v = 0; v < n; ++v) start_[v + 1] += start_[v];
    neighbours_.resize(start_[n]);
    std::vector<int> fill(start_.begin(), start_.end() - 1);
    for (int j = 0; j < n; ++j)
      for (int s = graph.columnStart[j] + 1; s < graph.columnStart[j + 1]; ++s) {
        const int i = graph.rowIndex[s];
        neighbours_[fill[j]++] = i;
        neighbours_[fill[i]++] = j;
      }
    order_.reserve(n);
  }

  std::vector<int> run() {
    std::vector<int> all(region_.size());
    for (size_t v = 0; v < all.size(); ++v) all[v] = static_cast<int>(v);
    dissect(all);
    return std::move(order_);
  }

private:
  // Breadth-first search inside the current region from `root`; fills `visited` in BFS order and
  // level_ with distances. Returns the number of levels.
  int breadthFirst(int root, int region, std::vector<int>& visited) {
    visited.clear();
    visited.push_back(root);
    level_[root] = 0;
    int levels = 1;
    for (size_t head = 0; head < visited.size(); ++head) {
      const int v = visited[head];
      for (int e = start_[v]; e < start_[v + 1]; ++e) {
        const int w = neighbours_[e];
        if (region_[w] != region || level_[w] >= 0) continue;
        level_[w] = level_[v] + 1;
        levels = std::max(levels, level_[w] + 1);
        visited.push_back(w);
      }
    }
    for (int v : visited) level_[v] = -1;
    return levels;
  }

  void dissect(std::vector<int> nodes) {
    const int region = nextRegion_++;
    for (int v : nodes) region_[v] = region;
    std::vector<int> visited;
    // Pick up every connected component of the part separately.
    for (size_t k = 0; k < nodes.size(); ++k) {
      const int seed = nodes[k];
      if (region_[seed] != region) continue;
      breadthFirst(seed, region, visited);
      // Pseudo-peripheral root: the last vertex reached from the seed.
      const int root = visited.back();
      std::vector<int> component;
      breadthFirstLevels(root, region, component);
      for (int v : component) region_[v] = -2;  // done at this level (the component leaves the region)
      splitComponent(component);
    }
  }

  // Like breadthFirst but keeps level_ set for the caller (cleared in splitComponent).
  void breadthFirstLevels(int root, int region, std::vector<int>& visited) {
    visited.clear();
    visited.push_back(root);
    level_[root] = 0;
    for (size_t head = 0; head < visited.size(); ++head) {
      const int v = visited[head];
      for (int e = start_[v]; e < start_[v + 1]; ++e) {
        const int w = neighbours_[e];
        if (region_[w] != region || level_[w] >= 0) continue;
        level_[w] = level_[v] + 1;
        visited.push_back(w);
      }
    }
  }

  void splitComponent(const std::vector<int>& component) {
    const int size = static_cast<int>(component.size());
    const int levels = level_[component.back()] + 1;
    if (size <= options_.leafSize || levels < 3) {
      for (int v : component) level_[v] = -1;
      order_.insert(order_.end(), component.begin(), component.end());
      return;
    }
    std::vector<int> levelStart(levels + 1, 0);
    for (int v : component) ++levelStart[level_[v] + 1];
    for (int l = 0; l < levels; ++l) levelStart[l + 1] += levelStart[l];
    // The separator level: the smallest ring among those that leave 30-70 % on either side.
    int best = -1, bestRing = size + 1;
    for (int l = 1; l + 1 < levels; ++l) {
      const int before = levelStart[l], after = size - levelStart[l + 1];
      const int ring = levelStart[l + 1] - levelStart[l];
      if (std::min(before, after) >= 0.3 * size && ring < bestRing) {
        best = l;
        bestRing = ring;
      }
    }
    if (best < 0) {  // no balanced ring (long thin part): cut at the median level
      best = 1;
      while (best + 2 < levels && levelStart[best + 1] < size / 2) ++best;
    }
    std::vector<int> near, far, separator;
    for (int v : component) {  // BFS order: levels appear contiguously and in increasing order
      const int l = level_[v];
      if (l < best) {
        near.push_back(v);
      } else if (l > best) {
        far.push_back(v);
      } else {
        // A ring vertex with no neighbour beyond the ring does not separate anything.
        bool touchesFar = false;
        for (int e = start_[v]; e < start_[v + 1] && !touchesFar; ++e)
          touchesFar = level_[neighbours_[e]] == best + 1 && region_[neighbours_[e]] == -2;
        (touchesFar ? separator : near).push_back(v);
      }
    }
    for (int v : component) level_[v] = -1;
    dissect(std::move(near));
    dissect(std::move(far));
    order_.insert(order_.end(), separator.begin(), separator.end());
  }

  const NestedDissectionOptions options_;
  std::vector<int> start_, neighbours_;
  std::vector<int> region_, level_;
  std::vector<int> order_;
  int nextRegion_ = 0;
};

}  // namespace

std::vector<int> nestedDissectionOrder(const ClosedSurfaceGraph& graph, const NestedDissectionOptions& options) {
  return Dissection(graph, options).run();
}

}  // namespace ms
