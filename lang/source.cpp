// Source files: line tables and file loading.
#include "lang/source.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

namespace intgrl::lang {

SourceFile::SourceFile(std::uint32_t id, std::string name, std::string text)
    : id_(id), name_(std::move(name)), text_(std::move(text)) {
  line_starts_.push_back(0);
  for (std::size_t i = 0; i < text_.size(); ++i) {
    if (text_[i] == '\n' && i + 1 < text_.size()) line_starts_.push_back(i + 1);
  }
}

std::string_view SourceFile::line(std::uint32_t line) const {
  if (line == 0 || line > line_starts_.size()) return {};
  std::size_t begin = line_starts_[line - 1];
  std::size_t end = text_.find('\n', begin);
  if (end == std::string::npos) end = text_.size();
  // Cards punched on other systems may carry CR LF line ends.
  if (end > begin && text_[end - 1] == '\r') --end;
  return std::string_view(text_).substr(begin, end - begin);
}

std::uint32_t SourceManager::add(std::string name, std::string text) {
  auto id = static_cast<std::uint32_t>(files_.size() + 1);
  files_.emplace_back(id, std::move(name), std::move(text));
  return id;
}

std::uint32_t SourceManager::load(const std::string& path, std::string& error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = std::strerror(errno);
    return 0;
  }
  std::ostringstream text;
  text << in.rdbuf();
  return add(path, text.str());
}

SourceFile* SourceManager::file(std::uint32_t id) {
  if (id == 0 || id > files_.size()) return nullptr;
  return &files_[id - 1];
}

const SourceFile* SourceManager::file(std::uint32_t id) const {
  if (id == 0 || id > files_.size()) return nullptr;
  return &files_[id - 1];
}

}  // namespace intgrl::lang
