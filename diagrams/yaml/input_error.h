#pragma once

#include <stdexcept>
#include <string>

namespace iac {

/// A mistake in user input (a scenario file or a `--set` override), with its position.
/// what() is `FILE:LINE:COLUMN: KEY.PATH: MESSAGE`; the key path and its `: ` are left out
/// at the root. Input without a position (a `--set` value, a file that cannot be read) reads
/// `FILE KEY.PATH: MESSAGE`, e.g. `--set payloads[0].mass: expected a number > 0, got -3`,
/// or `FILE: MESSAGE` at the root. The CLI maps it to exit code 2.
class InputError : public std::invalid_argument {
 public:
  /// `line` and `column` are 1-based; 0 means "no position".
  InputError(std::string file, int line, int column, std::string key_path, std::string message);

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }
  /// From the root, e.g. `controller.gains.kp[1]`; empty at the root.
  const std::string& key_path() const { return key_path_; }
  /// What was expected and what was found, without the position.
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  int line_;
  int column_;
  std::string key_path_;
  std::string message_;
};

}  // namespace iac
