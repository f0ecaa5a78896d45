#pragma once
// A fast 128-bit hash of bytes, for cache keys and checksums (docs/analysis-object.md "Cache").
// Not cryptographic: two different inputs share a hash only by accident (about 2^-64 for a pair).
// Deterministic across runs and processes on one machine (it hashes the bytes as they lie in memory).
#include <cstddef>
#include <cstdint>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace ms {

class ContentHasher {
public:
  void add(const void* data, std::size_t bytes);
  template <typename T>
  void addValue(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>, "hash plain values only");
    add(&value, sizeof value);
  }
  template <typename T>
  void addVector(const std::vector<T>& values) {
    addValue(static_cast<std::uint64_t>(values.size()));
    if (!values.empty()) add(values.data(), values.size() * sizeof(T));
  }
  void addString(const std::string& text) {
    addValue(static_cast<std::uint64_t>(text.size()));
    add(text.data(), text.size());
  }
  // 32 lowercase hex digits of the two 64-bit lanes.
  std::string hex() const;
  std::uint64_t low() const;

private:
  void addWord(std::uint64_t word);
  std::pair<std::uint64_t, std::uint64_t> finish() const;
  std::uint64_t lane1_ = 0x6a09e667f3bcc908ULL, lane2_ = 0xbb67ae8584caa73bULL;
  std::uint64_t total_ = 0;
  unsigned char pending_[8] = {};
  std::size_t pendingBytes_ = 0;
};

}  // namespace ms
