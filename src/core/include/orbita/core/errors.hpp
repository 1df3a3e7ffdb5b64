#pragma once
// Typed exceptions of the Orbita libraries. Library code throws these; only `main` turns them into
// messages and exit codes (InputError -> 2, everything else -> 1).
#include <stdexcept>
#include <string>
#include <vector>

namespace orbita {

// Base of every Orbita exception.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The user's input is wrong: a scene file, a command-line option, or an input file. Exit code 2.
class InputError : public Error {
 public:
  using Error::Error;
};

// A scene key is unknown, of the wrong type or out of range. `where` is "file:line" or "--set ...".
class ConfigError : public InputError {
 public:
  ConfigError(std::string where, std::string key, const std::string& message)
      : InputError(where + ": key '" + key + "': " + message),
        where_(std::move(where)),
        key_(std::move(key)),
        message_(message) {}
  const std::string& where() const noexcept { return where_; }
  const std::string& key() const noexcept { return key_; }
  const std::string& message() const noexcept { return message_; }

 protected:
  // For ConfigErrors: `text` is the whole message.
  struct Preformatted {};
  ConfigError(Preformatted, const std::string& text, std::string where, std::string key,
              std::string message)
      : InputError(text),
        where_(std::move(where)),
        key_(std::move(key)),
        message_(std::move(message)) {}

 private:
  std::string where_;
  std::string key_;
  std::string message_;
};

// Every problem of one scene, reported together (a scene with three problems names all three).
// With one problem its message is that problem's; with more, a count line and one line each.
// As a ConfigError it carries the first problem's place, key and reason. `problems` is not empty.
class ConfigErrors : public ConfigError {
 public:
  ConfigErrors(const std::string& file, std::vector<ConfigError> problems, std::string note = {})
      : ConfigError(Preformatted{}, format(file, problems, note), problems.front().where(),
                    problems.front().key(), problems.front().message()),
        problems_(std::move(problems)) {}
  const std::vector<ConfigError>& problems() const noexcept { return problems_; }

 private:
  static std::string format(const std::string& file, const std::vector<ConfigError>& problems,
                            const std::string& note) {
    std::string s;
    if (problems.size() == 1) {
      s = problems.front().what();
    } else {
      s = std::to_string(problems.size()) + " problems in " + file + ":";
      for (const auto& p : problems) s += "\n  " + std::string(p.what());
    }
    if (!note.empty()) s += "\n  (" + note + ")";
    return s;
  }
  std::vector<ConfigError> problems_;
};

// An input or output file cannot be read, written or understood. Exit code 2 when reading input.
class FileError : public InputError {
 public:
  using InputError::InputError;
};

// Something failed while a run was under way (non-finite state, solver divergence, I/O). Exit 1.
class RunError : public Error {
 public:
  using Error::Error;
};

}  // namespace orbita
