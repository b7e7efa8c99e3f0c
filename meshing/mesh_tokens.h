#pragma once

// What the mesh-file readers share: lines of whitespace-separated tokens with
// their line numbers, and checked numbers. Private to meshing's readers.

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "core/input_file.h"
#include "core/progress.h"

namespace sightline::meshing {

// A place in a file for messages, "SOURCE:LINE": cheap to pass, its text made
// only when an error is thrown (`where + ": ..."`).
struct Where {
  std::string_view source;
  int line = 0;
  std::string str() const { return std::string(source) + ":" + std::to_string(line); }
};
inline std::string operator+(const Where& where, std::string_view text) {
  return where.str().append(text);
}

// A reader's progress through the bytes of its file, as the task "reading
// NAME": told the offset reached as often as is convenient, it reports once a
// MiB.
class ReadProgress {
 public:
  ReadProgress(std::string_view source, std::size_t size)
      : task_("reading " + std::filesystem::path(source).filename().string(),
              static_cast<double>(size)) {}
  void reached(std::size_t offset) {
    if (offset < next_) return;
    task_.advance(static_cast<double>(offset - done_));
    done_ = offset;
    next_ = offset + kStep;
  }

 private:
  static constexpr std::size_t kStep = std::size_t{1} << 20;
  core::ProgressTask task_;
  std::size_t done_ = 0, next_ = kStep;
};

// Whether '#' starts a comment in a text format (OBJ, OFF) or not (PLY, STL).
enum class HashComments { yes, no };

// Whitespace-separated tokens with their line numbers.
class Tokens {
 public:
  Tokens(std::string_view text, std::string_view source, HashComments comments)
      : text_(text),
        source_(source),
        comments_(comments == HashComments::yes),
        progress_(source, text.size()) {}

  bool next_line(std::vector<std::string_view>& tokens) {
    tokens.clear();
    progress_.reached(at_);
    while (at_ < text_.size()) {
      std::size_t end = text_.find('\n', at_);
      if (end == std::string_view::npos) end = text_.size();
      std::string_view line = text_.substr(at_, end - at_);
      at_ = end + 1;
      ++line_;
      if (comments_) line = line.substr(0, line.find('#'));
      split(line, tokens);
      if (!tokens.empty()) return true;
    }
    return false;
  }
  int line() const { return line_; }
  std::size_t remaining() const { return at_ < text_.size() ? text_.size() - at_ : 0; }
  Where where() const { return {source_, line_}; }

 private:
  static void split(std::string_view line, std::vector<std::string_view>& tokens) {
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && core::is_space(line[i])) ++i;
      std::size_t j = i;
      while (j < line.size() && !core::is_space(line[j])) ++j;
      if (j > i) tokens.push_back(line.substr(i, j - i));
      i = j;
    }
  }
  std::string_view text_, source_;
  bool comments_;
  ReadProgress progress_;
  std::size_t at_ = 0;
  int line_ = 0;
};

// A number token as a finite double; throws core::InputError "WHERE: 'x' is
// not a number" or "WHERE: coordinate x is not finite".
double parse_number(std::string_view token, const Where& where);

// A whole-number token; throws naming `what` ("vertex index").
long long parse_integer(std::string_view token, const Where& where, const char* what);

// Three coordinates x y z from tokens[first..].
glm::dvec3 parse_point(const std::vector<std::string_view>& tokens, std::size_t first,
                       const Where& where);

// Throws unless 0 <= index < count (a 0-based vertex index).
void check_index(long long index, std::size_t count, const Where& where);

}  // namespace sightline::meshing
