// Source files and locations: the first stage of the pipeline.
//
// A SourceManager owns the text of every listing a session reads. Everything
// later in the pipeline (cards, tokens, AST nodes, compiled statements) refers
// back to the text through a SourceLoc, so a diagnostic raised anywhere can
// show the original line and put a caret under the offending characters.
#pragma once

#include <cstdint>
#include <deque>
#include <string>
#include <string_view>
#include <vector>

namespace intgrl::lang {

// A position in a source file. Lines and columns count from 1; file_id 0 is
// reserved for "no location" (values that come from the command line).
struct SourceLoc {
  std::uint32_t file_id = 0;
  std::uint32_t line = 0;
  std::uint32_t col = 0;

  bool valid() const { return file_id != 0; }
  friend bool operator==(const SourceLoc&, const SourceLoc&) = default;
};

// A run of characters on one source line, for carets and underlines.
struct SourceSpan {
  SourceLoc loc;
  std::uint32_t length = 1;
};

class SourceFile {
 public:
  SourceFile(std::uint32_t id, std::string name, std::string text);

  std::uint32_t id() const { return id_; }
  const std::string& name() const { return name_; }
  const std::string& text() const { return text_; }
  std::size_t line_count() const { return line_starts_.size(); }
  // The text of line `line` (1-based) without its line terminator.
  std::string_view line(std::uint32_t line) const;
  // Where the INCLUDE card that read this file stands; invalid for the
  // listing itself.
  SourceLoc included_from() const { return included_from_; }
  void set_included_from(SourceLoc at) { included_from_ = at; }

 private:
  std::uint32_t id_;
  std::string name_;
  std::string text_;
  std::vector<std::size_t> line_starts_;
  SourceLoc included_from_;
};

// Owns every source file of a session. Files are never removed, so the
// references it hands out stay valid for the session's lifetime.
class SourceManager {
 public:
  // Adds a file from memory and returns its id (never 0).
  std::uint32_t add(std::string name, std::string text);
  // Reads a file from disk; returns 0 and sets `error` if it cannot be read.
  std::uint32_t load(const std::string& path, std::string& error);

  const SourceFile* file(std::uint32_t id) const;
  SourceFile* file(std::uint32_t id);

 private:
  // A deque: adding a file (an INCLUDE read while others are being parsed)
  // never moves the ones already held.
  std::deque<SourceFile> files_;
};

}  // namespace intgrl::lang
