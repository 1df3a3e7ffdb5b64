// The bounds a scene's text must keep before it is parsed (limits.hpp).
#include "limits.hpp"

#include <string_view>

#include "orbita/core/errors.hpp"

namespace orbita::detail {

namespace {

[[noreturn]] void refuse(const std::string& name, std::size_t line, const std::string& why) {
  throw FileError(name + ":" + std::to_string(line) + ": " + why);
}

// Scans brackets and braces outside strings and comments; the TOML grammar itself is left to the
// parser, which reports its own errors with their lines.
class Scanner {
 public:
  Scanner(const std::string& text, const std::string& name) : t_(text), name_(name) {}

  void run() {
    std::size_t line_start = 0;
    for (i_ = 0; i_ < t_.size(); ++i_) {
      const char c = t_[i_];
      if (c == '\n') {
        check_line(line_start);
        ++line_;
        line_start = i_ + 1;
      } else if (c == '#') {
        while (i_ + 1 < t_.size() && t_[i_ + 1] != '\n') ++i_;
      } else if (c == '"' || c == '\'') {
        skip_string(c, line_start);
      } else if (c == '[' || c == '{') {
        if (depth_ == kMaxNesting)
          refuse(name_, line_,
                 "arrays and tables nested deeper than " + std::to_string(kMaxNesting) + " levels");
        // A table header's name, and an inline table's first key, are keys.
        if (c == '{' || (depth_ == 0 && at_line_start(line_start))) key_parts_ = 1;
        open_[depth_++] = c;
      } else if ((c == ']' || c == '}') && depth_ > 0) {
        --depth_;
        if (depth_ == 0) key_parts_ = 0;
      } else if (c == ',' && depth_ > 0 && open_[depth_ - 1] == '{') {
        key_parts_ = 1;
      } else if (c == '=') {
        key_parts_ = 0;
      } else if (c == '.' && key_parts_ > 0 && ++key_parts_ > kMaxNesting) {
        refuse(name_, line_, "a dotted key of more than " + std::to_string(kMaxNesting) + " parts");
      }
      if (c == '\n' && depth_ == 0) key_parts_ = 1;  // a new line starts with a key
    }
    check_line(line_start);
  }

 private:
  bool at_line_start(std::size_t start) const {
    for (std::size_t k = start; k < i_; ++k)
      if (t_[k] != ' ' && t_[k] != '\t') return false;
    return true;
  }

  void check_line(std::size_t start) const {
    if (i_ - start > kMaxLineBytes)
      refuse(name_, line_,
             "line longer than " + std::to_string(kMaxLineBytes) + " characters (" +
                 std::to_string(i_ - start) + ")");
  }

  // Moves i_ to the closing quote of the string opening at i_ (multi-line ones count their lines).
  void skip_string(char q, std::size_t& line_start) {
    const bool multi = t_.compare(i_, 3, std::string(3, q)) == 0;
    i_ += multi ? 3 : 1;
    for (; i_ < t_.size(); ++i_) {
      const char c = t_[i_];
      if (c == '\\' && q == '"') {
        ++i_;
      } else if (c == '\n') {
        check_line(line_start);
        ++line_;
        line_start = i_ + 1;
        if (!multi) return;  // an unterminated string: the parser names it
      } else if (c == q && (!multi || t_.compare(i_, 3, std::string(3, q)) == 0)) {
        if (multi) i_ += 2;
        return;
      }
    }
  }

  const std::string& t_;
  const std::string& name_;
  std::size_t i_ = 0, line_ = 1;
  int depth_ = 0;
  char open_[kMaxNesting] = {};  // the bracket or brace that opened each level
  int key_parts_ = 1;            // parts of the key being read (0: in a value)
};

}  // namespace

void check_scene_limits(const std::string& text, const std::string& name) {
  if (text.size() > kMaxSceneBytes)
    throw FileError(name + ": " + std::to_string(text.size()) + " bytes; a scene file may hold " +
                    std::to_string(kMaxSceneBytes));
  Scanner(text, name).run();
}

}  // namespace orbita::detail
