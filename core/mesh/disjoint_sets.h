#pragma once
// Union-find with path halving and union by index: the smaller root index wins, so the root of a
// set is always its smallest member and labels do not depend on the order of unions.
#include <numeric>
#include <vector>

namespace ms {

class DisjointSets {
public:
  explicit DisjointSets(int size) : parent_(static_cast<size_t>(size)) {
    std::iota(parent_.begin(), parent_.end(), 0);
  }

  int find(int x) {
    while (parent_[x] != x) {
      parent_[x] = parent_[parent_[x]];
      x = parent_[x];
    }
    return x;
  }

  // Returns true when a and b were in different sets.
  bool unite(int a, int b) {
    a = find(a);
    b = find(b);
    if (a == b) return false;
    if (a < b) {
      parent_[b] = a;
    } else {
      parent_[a] = b;
    }
    return true;
  }

private:
  std::vector<int> parent_;
};

}  // namespace ms
