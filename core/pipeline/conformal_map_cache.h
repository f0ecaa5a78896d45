#pragma once
// Conformal maps kept on disk between runs (docs/analysis-object.md "Cache"). An entry is keyed by
// the mesh's content (vertex coordinates and triangles, bit for bit), every map option that changes
// the output, and the program's version and map revision; it holds f_i, its quality and notes.
//   Folder: $XDG_CACHE_HOME/morphosphere/conformal-maps, else ~/.cache/morphosphere/conformal-maps.
//   Bounded: after each store the least recently used entries (file mtime, touched on every hit)
//     are removed until the folder holds at most maxBytes.
//   Two processes at once: an entry is written to a unique temporary file and renamed into place,
//     so a reader sees a whole entry or none; two writers of one key write the same bytes.
//   Truncated or corrupt entries (size, magic, key or checksum wrong): ignored, removed and
//     recomputed, never an error. A cache that cannot be written is skipped with a note.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "core/conformal/spherical_conformal_map.h"
#include "core/mesh/triangle_mesh.h"

namespace ms {

// A 128-bit content hash as 32 hex digits (not cryptographic; collisions only by accident, ~2^-64).
std::string meshContentHash(const TriangleMesh& mesh);

struct ConformalMapCacheOptions {
  std::filesystem::path folder;                     // empty: defaultConformalMapCacheFolder()
  std::uint64_t maxBytes = std::uint64_t(4) << 30;  // bound of the folder's entries
};

struct CachedConformalMap {
  std::vector<Vec3> sphere;
  ConformalQuality quality;
  std::vector<std::string> notes;
};

struct ConformalMapCacheStats {
  int hits = 0, misses = 0, stores = 0, corrupt = 0, evicted = 0, storeFailures = 0;
};

class ConformalMapCache {
public:
  explicit ConformalMapCache(ConformalMapCacheOptions options = {});

  const std::filesystem::path& folder() const { return folder_; }
  // The entry's key: mesh hash + the options that change the map + version. Hex, a file name.
  static std::string key(const std::string& meshHash, const SphericalConformalMapOptions& options);
  // The entry for `key` if it is whole and valid for a mesh of `vertexCount` vertices; a corrupt
  // one is removed. Never throws for the cache's own state.
  std::optional<CachedConformalMap> load(const std::string& key, int vertexCount);
  // Stores atomically, then evicts down to maxBytes. Never throws: a failure is counted.
  void store(const std::string& key, const CachedConformalMap& map);
  ConformalMapCacheStats stats() const;
  // The total size of the entries now in the folder.
  std::uint64_t sizeOnDisk() const;

private:
  void evict();
  std::filesystem::path folder_;
  std::uint64_t maxBytes_;
  mutable std::mutex mutex_;
  ConformalMapCacheStats stats_;
};

// $XDG_CACHE_HOME/morphosphere/conformal-maps (absolute XDG_CACHE_HOME only, as the XDG spec says),
// else $HOME/.cache/morphosphere/conformal-maps; empty when neither is usable.
std::filesystem::path defaultConformalMapCacheFolder();

}  // namespace ms
