#pragma once
// Expensive inputs shared by many evaluations (cone tables, aerodynamic tables of one vehicle
// geometry): built once per distinct key, then shared read-only as shared_ptr<const T>.
//
// Keys are hashes of the inputs that produce the object (see cache_key) together with its type,
// so two samples with the same geometry share one table and a different geometry gets its own.
// get_or_build is thread-safe: the first caller builds, concurrent callers of the same key wait
// (tbb::collaborative_call_once: a waiting worker helps with the build's own TBB tasks instead of
// blocking, so a build that itself runs a parallel_for cannot deadlock the arena), and callers
// of other keys proceed in parallel. A build that throws leaves the key unbuilt; the exception
// reaches the caller (its row gets status error) and the next caller tries again.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string_view>
#include <typeindex>
#include <unordered_map>
#include <utility>

#include <nlohmann/json.hpp>
#include <oneapi/tbb/collaborative_call_once.h>

#include "studies/spec/hash.hpp"

namespace spinfin::studies {

// Bytes an object holds, for the cache's cap: its bytes() when it has one (the large tables:
// fins::AeroTable, flight::TabulatedBodyAero), else its own size.
template <class T>
std::size_t cache_bytes(const T& value) {
  if constexpr (requires { value.bytes(); }) return value.bytes();
  else return sizeof(T);
}

// Key of an object built from `inputs` (e.g. the vehicle geometry subtree) for purpose `tag`.
inline std::uint64_t cache_key(std::string_view tag, const nlohmann::json& inputs) {
  return fnv1a64(inputs.dump(), fnv1a64(tag));
}

// Memory of a cache with a byte cap: when the built objects' bytes exceed the cap, the least
// recently used ones are dropped (an evaluation still holding one keeps it alive until it is
// done) and built again if asked for later. Builds are deterministic, so eviction changes run
// time, never results.
struct CacheStats {
  std::size_t byte_cap = 0;  // 0: no cap
  std::size_t bytes = 0, peak_bytes = 0;
  std::uint64_t builds = 0, evictions = 0;
};

inline constexpr std::size_t kDefaultCacheByteCap = std::size_t{512} << 20;  // 512 MiB

class SharedCache {
 public:
  explicit SharedCache(std::size_t byte_cap = kDefaultCacheByteCap) : byte_cap_(byte_cap) {}

  template <class T, class Build>
  std::shared_ptr<const T> get_or_build(std::uint64_t key, Build&& build) {
    const std::shared_ptr<Entry> e = entry(key, std::type_index(typeid(T)));  // alive while used here
    tbb::collaborative_call_once(e->once, [&] {
      auto value = std::make_shared<T>(std::forward<Build>(build)());
      const std::size_t bytes = cache_bytes(*value);
      e->value = std::shared_ptr<const T>(std::move(value));
      built(*e, bytes);
    });
    return std::static_pointer_cast<const T>(e->value);
  }

  std::size_t size() const {
    std::lock_guard lock(mutex_);
    return entries_.size();
  }
  CacheStats stats() const {
    std::lock_guard lock(mutex_);
    return stats_;
  }

 private:
  struct Entry {
    tbb::collaborative_once_flag once;
    std::shared_ptr<const void> value;
    std::size_t bytes = 0;
    std::uint64_t last_use = 0;
    bool built = false;  // guarded by mutex_
  };
  using Key = std::pair<std::uint64_t, std::type_index>;
  struct KeyHash {
    std::size_t operator()(const Key& k) const {
      return static_cast<std::size_t>(k.first ^ (k.second.hash_code() * 0x9e3779b97f4a7c15ULL));
    }
  };

  std::shared_ptr<Entry> entry(std::uint64_t key, std::type_index type) {
    std::lock_guard lock(mutex_);
    auto& slot = entries_[{key, type}];
    if (!slot) slot = std::make_shared<Entry>();
    slot->last_use = ++clock_;
    return slot;
  }

  // Accounts a finished build and drops least recently used built entries (never `fresh`)
  // while the total is above the cap.
  void built(Entry& fresh, std::size_t bytes) {
    std::lock_guard lock(mutex_);
    fresh.bytes = bytes, fresh.built = true;
    ++stats_.builds;
    stats_.bytes += bytes;
    stats_.peak_bytes = std::max(stats_.peak_bytes, stats_.bytes);
    while (byte_cap_ > 0 && stats_.bytes > byte_cap_) {
      auto oldest = entries_.end();
      for (auto it = entries_.begin(); it != entries_.end(); ++it)
        if (it->second.get() != &fresh && it->second->built && (oldest == entries_.end() || it->second->last_use < oldest->second->last_use))
          oldest = it;
      if (oldest == entries_.end()) break;  // only the fresh one: it stays, whatever its size
      stats_.bytes -= oldest->second->bytes;
      ++stats_.evictions;
      entries_.erase(oldest);
    }
  }

  const std::size_t byte_cap_;
  mutable std::mutex mutex_;
  std::uint64_t clock_ = 0;
  CacheStats stats_{byte_cap_};
  std::unordered_map<Key, std::shared_ptr<Entry>, KeyHash> entries_;
};

}  // namespace spinfin::studies
