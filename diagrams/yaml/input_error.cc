#include "diagrams/yaml/input_error.h"

#include <utility>

namespace iac {
namespace {

std::string Format(const std::string& file, int line, int column, const std::string& key_path,
                   const std::string& message) {
  std::string text = file;
  if (line > 0) {
    text += ':' + std::to_string(line) + ':' + std::to_string(column) + ':';
    if (!key_path.empty()) text += ' ' + key_path + ':';
  } else if (!key_path.empty()) {
    text += ' ' + key_path + ':';
  } else {
    text += ':';
  }
  return text + ' ' + message;
}

}  // namespace

InputError::InputError(std::string file, int line, int column, std::string key_path,
                       std::string message)
    : std::invalid_argument(Format(file, line, column, key_path, message)),
      file_(std::move(file)),
      line_(line),
      column_(column),
      key_path_(std::move(key_path)),
      message_(std::move(message)) {}

}  // namespace iac
