// The JIT's code cache: object files LLVM compiled, kept on disk under
// $XDG_CACHE_HOME/intgrl (~/.cache/intgrl when it is unset), so that the
// next process that runs the same listing loads them instead of compiling
// (jit.cpp; docs/performance.md, "The code cache").
//
// The key is the caller's (jit.cpp hashes the module's IR with the LLVM
// version, the host CPU and its features); this file only stores bytes
// under it, safely:
// - an entry is written to a temporary file in the same directory and
//   renamed into place, so a concurrent reader sees the whole entry or none;
// - every entry carries its key, its length and a checksum of its bytes: a
//   truncated or damaged file is a miss (and is replaced when the object is
//   compiled again), never a crash;
// - the directory is kept under a size limit, the entries least recently
//   used (by mtime; a hit touches its entry) removed first;
// - a directory that cannot be made or written disables the cache quietly.
// Nothing here knows LLVM.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace intgrl::runtime {

// The cache's default bound: the objects of a thesis listing's phases and
// RK5 step are about 10-20 KB, so this holds thousands of listings.
constexpr std::uintmax_t kCodeCacheBytes = 64ull << 20;

class CodeCache {
 public:
  // The cache of this process's environment: none if INTGRL_NO_CACHE is set
  // (to anything but "" or "0"), if neither XDG_CACHE_HOME (an absolute
  // path) nor HOME says where, or if the directory cannot be made.
  static std::optional<CodeCache> FromEnvironment();
  // The cache in `directory` (made if missing); none if it cannot be made.
  static std::optional<CodeCache> At(const std::filesystem::path& directory,
                                     std::uintmax_t limit_bytes = kCodeCacheBytes);

  // The bytes stored under `key` (letters, digits, '-' and '_'), or none if
  // there are none or the entry is not whole.
  std::optional<std::string> Load(const std::string& key) const;
  // Stores `bytes` under `key`, then trims the directory to the limit.
  // Returns false (and leaves the cache as it was) if it could not write.
  bool Store(const std::string& key, std::string_view bytes) const;
  // Forgets `key` (an entry that loaded but that LLVM refused).
  void Remove(const std::string& key) const;

  const std::filesystem::path& directory() const { return directory_; }
  std::filesystem::path PathOf(const std::string& key) const;

 private:
  CodeCache(std::filesystem::path directory, std::uintmax_t limit_bytes)
      : directory_(std::move(directory)), limit_bytes_(limit_bytes) {}
  void Trim() const;

  std::filesystem::path directory_;
  std::uintmax_t limit_bytes_;
};

}  // namespace intgrl::runtime
