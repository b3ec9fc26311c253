// The JIT's code cache on disk (code_cache.h).
//
// An entry is the file KEY.obj:
//   intgrl code cache 1\n  KEY\n  LENGTH\n  CHECKSUM\n  the LENGTH bytes
// with CHECKSUM the FNV-1a hash of the bytes in 16 hex digits. A file whose
// header, length or checksum does not match is not an entry.
#include "runtime/eval/code_cache.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <system_error>
#include <vector>

#include <fmt/format.h>
#include <unistd.h>

namespace intgrl::runtime {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view kMagic = "intgrl code cache 1\n";
constexpr std::string_view kEntrySuffix = ".obj";
constexpr std::string_view kTemporaryMark = ".tmp.";
// A temporary file this old was left by a process that died mid-write.
constexpr auto kStaleTemporary = std::chrono::hours(1);

std::uint64_t Checksum(std::string_view bytes) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

bool IsKey(const std::string& key) {
  return !key.empty() && key.size() <= 128 && std::all_of(key.begin(), key.end(), [](char c) {
    return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '-' || c == '_';
  });
}

std::string Header(const std::string& key, std::string_view bytes) {
  return fmt::format("{}{}\n{}\n{:016x}\n", kMagic, key, bytes.size(), Checksum(bytes));
}

std::optional<std::string> ReadWhole(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) return std::nullopt;
  return std::move(s).str();
}

// The entry's bytes if `file` is a whole entry for `key`.
std::optional<std::string> Unwrap(const std::string& file, const std::string& key) {
  std::istringstream in(file);
  std::string magic_line, key_line, length_line, checksum_line;
  std::getline(in, magic_line);
  std::getline(in, key_line);
  std::getline(in, length_line);
  std::getline(in, checksum_line);
  if (!in || magic_line + "\n" != kMagic || key_line != key) return std::nullopt;
  const std::size_t header = kMagic.size() + key_line.size() + length_line.size() + checksum_line.size() + 3;
  char* end = nullptr;
  const unsigned long long length = std::strtoull(length_line.c_str(), &end, 10);
  if (length_line.empty() || *end != '\0' || header > file.size() || file.size() - header != length) {
    return std::nullopt;
  }
  std::string bytes = file.substr(header);
  if (checksum_line != fmt::format("{:016x}", Checksum(bytes))) return std::nullopt;
  return bytes;
}

bool Writable(const fs::path& directory) { return ::access(directory.c_str(), W_OK | X_OK) == 0; }

// A name no other process or thread writes at the same time.
fs::path TemporaryPath(const fs::path& entry) {
  std::random_device random;
  return fs::path(entry.string() +
                  fmt::format("{}{}.{:08x}{:08x}", kTemporaryMark, ::getpid(), random(), random()));
}

}  // namespace

std::optional<CodeCache> CodeCache::FromEnvironment() {
  if (const char* off = std::getenv("INTGRL_NO_CACHE"); off != nullptr && *off != '\0' && std::string(off) != "0") {
    return std::nullopt;
  }
  // The XDG base directory specification: a relative XDG_CACHE_HOME is ignored.
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg != nullptr && xdg[0] == '/') {
    return At(fs::path(xdg) / "intgrl");
  }
  if (const char* home = std::getenv("HOME"); home != nullptr && home[0] != '\0') {
    return At(fs::path(home) / ".cache" / "intgrl");
  }
  return std::nullopt;
}

std::optional<CodeCache> CodeCache::At(const fs::path& directory, std::uintmax_t limit_bytes) {
  std::error_code error;
  fs::create_directories(directory, error);
  if (error || !fs::is_directory(directory, error) || !Writable(directory)) return std::nullopt;
  return CodeCache(directory, limit_bytes);
}

fs::path CodeCache::PathOf(const std::string& key) const { return directory_ / (key + std::string(kEntrySuffix)); }

std::optional<std::string> CodeCache::Load(const std::string& key) const {
  if (!IsKey(key)) return std::nullopt;
  const fs::path path = PathOf(key);
  std::optional<std::string> file = ReadWhole(path);
  if (!file) return std::nullopt;
  std::optional<std::string> bytes = Unwrap(*file, key);
  if (!bytes) return std::nullopt;
  // Least recently used goes first when the directory is trimmed.
  std::error_code ignored;
  fs::last_write_time(path, fs::file_time_type::clock::now(), ignored);
  return bytes;
}

bool CodeCache::Store(const std::string& key, std::string_view bytes) const {
  if (!IsKey(key)) return false;
  const fs::path entry = PathOf(key);
  const fs::path temporary = TemporaryPath(entry);
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << Header(key, bytes);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out) {
      std::error_code ignored;
      fs::remove(temporary, ignored);
      return false;
    }
  }
  std::error_code error;
  fs::rename(temporary, entry, error);  // atomic: readers see the old entry, or this one
  if (error) {
    fs::remove(temporary, error);
    return false;
  }
  Trim();
  return true;
}

void CodeCache::Remove(const std::string& key) const {
  if (!IsKey(key)) return;
  std::error_code ignored;
  fs::remove(PathOf(key), ignored);
}

// Removes the least recently used entries while the entries take more than
// the limit, and temporary files a dead process left. Another process may
// trim at the same time: a file already gone is no error.
void CodeCache::Trim() const {
  struct Entry {
    fs::path path;
    std::uintmax_t size;
    fs::file_time_type time;
  };
  std::vector<Entry> entries;
  std::uintmax_t total = 0;
  const auto now = fs::file_time_type::clock::now();
  std::error_code error;
  for (fs::directory_iterator it(directory_, error), end; !error && it != end; it.increment(error)) {
    std::error_code e;
    if (!it->is_regular_file(e)) continue;
    const std::string name = it->path().filename().string();
    const fs::file_time_type time = it->last_write_time(e);
    if (e) continue;
    if (name.find(kTemporaryMark) != std::string::npos) {
      if (now - time > kStaleTemporary) fs::remove(it->path(), e);
      continue;
    }
    if (name.size() <= kEntrySuffix.size() || name.substr(name.size() - kEntrySuffix.size()) != kEntrySuffix) continue;
    const std::uintmax_t size = it->file_size(e);
    if (e) continue;
    entries.push_back({it->path(), size, time});
    total += size;
  }
  if (total <= limit_bytes_) return;
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) { return a.time < b.time; });
  for (const Entry& entry : entries) {
    if (total <= limit_bytes_) break;
    std::error_code e;
    fs::remove(entry.path, e);
    total -= entry.size;
  }
}

}  // namespace intgrl::runtime
