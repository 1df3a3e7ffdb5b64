#pragma once
// Typed exceptions of the Orbita libraries. Library code throws these; only `main` turns them into
// messages and exit codes (InputError -> 2, everything else -> 1).
#include <stdexcept>
#include <string>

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
        key_(std::move(key)) {}
  const std::string& where() const noexcept { return where_; }
  const std::string& key() const noexcept { return key_; }

 private:
  std::string where_;
  std::string key_;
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
