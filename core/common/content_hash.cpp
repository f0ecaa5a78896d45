#include "core/common/content_hash.h"

#include <cstdio>
#include <cstring>

namespace ms {
namespace {

// MurmurHash3's 64-bit finalizer: every input bit changes about half the output bits.
std::uint64_t avalanche(std::uint64_t x) {
  x ^= x >> 33;
  x *= 0xff51afd7ed558ccdULL;
  x ^= x >> 33;
  x *= 0xc4ceb9fe1a85ec53ULL;
  x ^= x >> 33;
  return x;
}

std::uint64_t rotateLeft(std::uint64_t x, int bits) { return (x << bits) | (x >> (64 - bits)); }

}  // namespace

void ContentHasher::addWord(std::uint64_t word) {
  lane1_ = rotateLeft(lane1_ ^ avalanche(word), 27) * 5 + 0x52dce729ULL;
  lane2_ = rotateLeft(lane2_ ^ avalanche(word ^ 0x9e3779b97f4a7c15ULL), 31) * 5 + 0x38495ab5ULL;
}

void ContentHasher::add(const void* data, std::size_t bytes) {
  const auto* p = static_cast<const unsigned char*>(data);
  total_ += bytes;
  while (bytes > 0 && pendingBytes_ > 0) {
    pending_[pendingBytes_++] = *p++;
    --bytes;
    if (pendingBytes_ == 8) {
      std::uint64_t word;
      std::memcpy(&word, pending_, 8);
      addWord(word);
      pendingBytes_ = 0;
    }
  }
  for (; bytes >= 8; bytes -= 8, p += 8) {
    std::uint64_t word;
    std::memcpy(&word, p, 8);
    addWord(word);
  }
  for (; bytes > 0; --bytes) pending_[pendingBytes_++] = *p++;
}

std::pair<std::uint64_t, std::uint64_t> ContentHasher::finish() const {
  ContentHasher copy = *this;
  std::uint64_t tail = 0;
  std::memcpy(&tail, copy.pending_, copy.pendingBytes_);
  copy.addWord(tail ^ (copy.total_ << 3));  // the length tells "ab" + "" from "a" + "b\0"
  return {avalanche(copy.lane1_ + copy.lane2_), avalanche(copy.lane2_ ^ rotateLeft(copy.lane1_, 29))};
}

std::uint64_t ContentHasher::low() const { return finish().second; }

std::string ContentHasher::hex() const {
  const auto [a, b] = finish();
  char text[33];
  std::snprintf(text, sizeof text, "%016llx%016llx", static_cast<unsigned long long>(a),
                static_cast<unsigned long long>(b));
  return text;
}

}  // namespace ms
