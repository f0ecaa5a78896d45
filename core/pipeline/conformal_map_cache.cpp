#include "core/pipeline/conformal_map_cache.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <system_error>

#include "core/common/content_hash.h"

#ifndef MORPHOSPHERE_VERSION
#error "MORPHOSPHERE_VERSION must be defined by the build (core/pipeline/CMakeLists.txt)"
#endif

namespace ms {
namespace {

namespace fs = std::filesystem;

// Raise when the conformal map's output changes for the same input and options (its entries then
// stop matching); the program version is part of the key too.
constexpr int kConformalMapRevision = 6;
constexpr char kMagic[8] = {'M', 'S', 'C', 'M', 'A', 'P', '0', '1'};
constexpr const char* kEntrySuffix = ".map";
// Header: magic, payload size, payload checksum.
constexpr std::size_t kHeaderBytes = sizeof kMagic + 2 * sizeof(std::uint64_t);

class Writer {
public:
  template <typename T>
  void value(const T& v) {
    const auto* p = reinterpret_cast<const char*>(&v);
    bytes.insert(bytes.end(), p, p + sizeof v);
  }
  void text(const std::string& s) {
    value(static_cast<std::uint32_t>(s.size()));
    bytes.insert(bytes.end(), s.begin(), s.end());
  }
  std::string bytes;
};

class Reader {
public:
  Reader(const char* data, std::size_t size) : data_(data), left_(size) {}
  template <typename T>
  bool value(T& v) {
    if (left_ < sizeof v) return false;
    std::memcpy(&v, data_, sizeof v);
    data_ += sizeof v;
    left_ -= sizeof v;
    return true;
  }
  bool text(std::string& s) {
    std::uint32_t size = 0;
    if (!value(size) || left_ < size) return false;
    s.assign(data_, size);
    data_ += size;
    left_ -= size;
    return true;
  }
  bool done() const { return left_ == 0; }

private:
  const char* data_;
  std::size_t left_;
};

std::uint64_t checksum(const char* data, std::size_t size) {
  ContentHasher hasher;
  hasher.add(data, size);
  return hasher.low();
}

std::string encode(const std::string& key, const CachedConformalMap& map) {
  Writer payload;
  payload.text(key);
  payload.value(static_cast<std::int32_t>(map.sphere.size()));
  for (const Vec3& p : map.sphere) {
    payload.value(p.x());
    payload.value(p.y());
    payload.value(p.z());
  }
  const ConformalQuality& q = map.quality;
  for (double d : {q.angleDistortionMeanDeg, q.angleDistortionSdDeg, q.angleDistortionMaxDeg, q.areaDistortion,
                   q.massCentreNorm})
    payload.value(d);
  payload.value(static_cast<std::int32_t>(q.foldedTriangles));
  payload.value(static_cast<std::uint32_t>(map.notes.size()));
  for (const std::string& note : map.notes) payload.text(note);
  Writer entry;
  entry.bytes.append(kMagic, sizeof kMagic);
  entry.value(static_cast<std::uint64_t>(payload.bytes.size()));
  entry.value(checksum(payload.bytes.data(), payload.bytes.size()));
  entry.bytes += payload.bytes;
  return entry.bytes;
}

// The entry, or nullopt when anything about it is off (truncated, foreign, corrupt, other mesh).
std::optional<CachedConformalMap> decode(const std::string& bytes, const std::string& key, int vertexCount) {
  if (bytes.size() < kHeaderBytes || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0) return std::nullopt;
  std::uint64_t payloadBytes = 0, sum = 0;
  std::memcpy(&payloadBytes, bytes.data() + sizeof kMagic, sizeof payloadBytes);
  std::memcpy(&sum, bytes.data() + sizeof kMagic + sizeof payloadBytes, sizeof sum);
  if (payloadBytes != bytes.size() - kHeaderBytes) return std::nullopt;
  const char* payload = bytes.data() + kHeaderBytes;
  if (checksum(payload, payloadBytes) != sum) return std::nullopt;
  Reader in(payload, payloadBytes);
  std::string storedKey;
  std::int32_t count = 0;
  if (!in.text(storedKey) || storedKey != key || !in.value(count) || count != vertexCount) return std::nullopt;
  CachedConformalMap map;
  map.sphere.resize(count);
  for (Vec3& p : map.sphere) {
    double x = 0, y = 0, z = 0;
    if (!in.value(x) || !in.value(y) || !in.value(z)) return std::nullopt;
    p = Vec3(x, y, z);
    if (!p.allFinite() || std::abs(p.norm() - 1.0) > 1e-9) return std::nullopt;
  }
  ConformalQuality& q = map.quality;
  std::int32_t folded = 0;
  std::uint32_t notes = 0;
  if (!in.value(q.angleDistortionMeanDeg) || !in.value(q.angleDistortionSdDeg) || !in.value(q.angleDistortionMaxDeg) ||
      !in.value(q.areaDistortion) || !in.value(q.massCentreNorm) || !in.value(folded) || !in.value(notes))
    return std::nullopt;
  q.foldedTriangles = folded;
  for (std::uint32_t k = 0; k < notes; ++k) {
    std::string note;
    if (!in.text(note)) return std::nullopt;
    map.notes.push_back(std::move(note));
  }
  if (!in.done()) return std::nullopt;
  return map;
}

bool readWholeFile(const fs::path& path, std::string& bytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return !in.bad();
}

bool isEntry(const fs::directory_entry& e) {
  return e.path().extension() == kEntrySuffix && e.path().filename().string().front() != '.';
}

}  // namespace

std::string meshContentHash(const TriangleMesh& mesh) {
  ContentHasher hasher;
  hasher.addVector(mesh.vertices);
  hasher.addVector(mesh.triangles);
  return hasher.hex();
}

fs::path defaultConformalMapCacheFolder() {
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg != nullptr && fs::path(xdg).is_absolute())
    return fs::path(xdg) / "morphosphere" / "conformal-maps";
  if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0')
    return fs::path(home) / ".cache" / "morphosphere" / "conformal-maps";
  return {};
}

ConformalMapCache::ConformalMapCache(ConformalMapCacheOptions options)
    : folder_(options.folder.empty() ? defaultConformalMapCacheFolder() : options.folder),
      maxBytes_(options.maxBytes) {}

std::string ConformalMapCache::key(const std::string& meshHash, const SphericalConformalMapOptions& options) {
  // Every option that changes the output; `threads` does not (the map is deterministic in it).
  ContentHasher hasher;
  hasher.addString(meshHash);
  hasher.addValue(options.southPoleFixedFraction);
  hasher.addValue(options.refinementIterations);
  hasher.addValue(options.refinementRelativeDecrease);
  hasher.addValue(options.anglePolishSweeps);
  hasher.addValue(options.centreMass);
  hasher.addValue(options.massCentreTolerance);
  hasher.addValue(options.massCentreMaxIterations);
  hasher.addValue(options.clampFoldingWeights);
  hasher.addString(MORPHOSPHERE_VERSION);
  hasher.addValue(kConformalMapRevision);
  return hasher.hex();
}

std::optional<CachedConformalMap> ConformalMapCache::load(const std::string& key, int vertexCount) {
  if (folder_.empty()) return std::nullopt;
  const fs::path path = folder_ / (key + kEntrySuffix);
  std::string bytes;
  std::error_code ec;
  if (!fs::exists(path, ec) || !readWholeFile(path, bytes)) {
    std::lock_guard<std::mutex> lock(mutex_);
    ++stats_.misses;
    return std::nullopt;
  }
  std::optional<CachedConformalMap> map = decode(bytes, key, vertexCount);
  std::lock_guard<std::mutex> lock(mutex_);
  if (!map) {
    ++stats_.corrupt;
    ++stats_.misses;
    fs::remove(path, ec);  // recomputed and stored again by the caller
    return std::nullopt;
  }
  ++stats_.hits;
  fs::last_write_time(path, fs::file_time_type::clock::now(), ec);  // most recently used
  return map;
}

void ConformalMapCache::store(const std::string& key, const CachedConformalMap& map) {
  if (folder_.empty()) return;
  static std::atomic<unsigned> counter{0};
  const std::string bytes = encode(key, map);
  std::error_code ec;
  fs::create_directories(folder_, ec);
  // A unique hidden name per process and call: a reader never sees a partly written entry.
  const fs::path temporary = folder_ / ("." + key + ".tmp-" + std::to_string(::getpid()) + "-" +
                                        std::to_string(counter.fetch_add(1)));
  bool written = false;
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    written = out && out.write(bytes.data(), static_cast<std::streamsize>(bytes.size())) && out.flush();
  }
  if (written) fs::rename(temporary, folder_ / (key + kEntrySuffix), ec);
  std::lock_guard<std::mutex> lock(mutex_);
  if (!written || ec) {
    fs::remove(temporary, ec);
    ++stats_.storeFailures;
    return;
  }
  ++stats_.stores;
  evict();
}

void ConformalMapCache::evict() {
  struct Entry {
    fs::path path;
    fs::file_time_type used;
    std::uint64_t bytes;
  };
  std::vector<Entry> entries;
  std::uint64_t total = 0;
  std::error_code ec;
  const auto now = fs::file_time_type::clock::now();
  for (fs::directory_iterator it(folder_, ec), end; !ec && it != end; it.increment(ec)) {
    std::error_code entryError;
    const auto used = it->last_write_time(entryError);
    if (entryError) continue;
    if (!isEntry(*it)) {
      // A temporary file of a writer that died long ago.
      if (it->path().filename().string().find(".tmp-") != std::string::npos && now - used > std::chrono::hours(1))
        fs::remove(it->path(), entryError);
      continue;
    }
    const std::uint64_t bytes = it->file_size(entryError);
    if (entryError) continue;
    entries.push_back({it->path(), used, bytes});
    total += bytes;
  }
  if (total <= maxBytes_) return;
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    return a.used != b.used ? a.used < b.used : a.path < b.path;
  });
  for (const Entry& e : entries) {
    if (total <= maxBytes_) break;
    if (fs::remove(e.path, ec)) ++stats_.evicted;
    total -= e.bytes;  // gone (or removed by another process)
  }
}

ConformalMapCacheStats ConformalMapCache::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

std::uint64_t ConformalMapCache::sizeOnDisk() const {
  std::uint64_t total = 0;
  std::error_code ec;
  for (fs::directory_iterator it(folder_, ec), end; !ec && it != end; it.increment(ec)) {
    std::error_code entryError;
    if (isEntry(*it)) total += it->file_size(entryError);
  }
  return total;
}

}  // namespace ms
