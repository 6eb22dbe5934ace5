#pragma once

#include <cctype>
#include <cstdlib>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace iac {

/// A JSON value read by JsonReader: just enough of JSON for the animation tests.
struct JsonValue {
  enum class Type { kNull, kBool, kNumber, kString, kArray, kObject } type = Type::kNull;
  double number = 0;
  bool boolean = false;
  std::string text;
  std::vector<JsonValue> items;
  std::map<std::string, JsonValue> members;

  const JsonValue& operator[](const std::string& key) const { return members.at(key); }
  const JsonValue& operator[](size_t i) const { return items.at(i); }
};

/// A strict little JSON parser (RFC 8259 without \u escapes above U+007F); throws
/// std::runtime_error naming the offset of the first error, or of trailing text.
class JsonReader {
 public:
  static JsonValue Parse(const std::string& text) {
    JsonReader reader(text);
    JsonValue value = reader.Value();
    reader.Space();
    if (reader.at_ != text.size()) reader.Fail("trailing text");
    return value;
  }

 private:
  explicit JsonReader(const std::string& text) : text_(text) {}

  [[noreturn]] void Fail(const std::string& what) const {
    throw std::runtime_error("JSON: " + what + " at offset " + std::to_string(at_));
  }
  void Space() {
    while (at_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[at_]))) ++at_;
  }
  bool Take(char c) {
    Space();
    if (at_ < text_.size() && text_[at_] == c) return ++at_, true;
    return false;
  }
  void Expect(char c) {
    if (!Take(c)) Fail(std::string("expected '") + c + "'");
  }
  bool Word(const char* word) {
    const std::string w = word;
    if (text_.compare(at_, w.size(), w) != 0) return false;
    at_ += w.size();
    return true;
  }

  JsonValue Value() {
    Space();
    JsonValue v;
    if (Take('{')) return Object();
    if (Take('[')) return Array();
    if (at_ < text_.size() && text_[at_] == '"') {
      v.type = JsonValue::Type::kString;
      v.text = String();
    } else if (Word("true")) {
      v.type = JsonValue::Type::kBool;
      v.boolean = true;
    } else if (Word("false")) {
      v.type = JsonValue::Type::kBool;
    } else if (!Word("null")) {
      v.type = JsonValue::Type::kNumber;
      v.number = Number();
    }
    return v;
  }

  double Number() {
    const char* start = text_.c_str() + at_;
    char* end = nullptr;
    const double number = std::strtod(start, &end);
    if (end == start || !(std::isdigit(static_cast<unsigned char>(*start)) || *start == '-'))
      Fail("expected a value");
    at_ += end - start;
    return number;
  }

  std::string String() {
    std::string out;
    ++at_;  // the opening quote
    while (at_ < text_.size() && text_[at_] != '"') {
      char c = text_[at_++];
      if (static_cast<unsigned char>(c) < 0x20) Fail("a raw control character in a string");
      if (c == '\\') {
        const char e = text_.at(at_++);
        if (e == 'u') {
          c = static_cast<char>(std::stoi(text_.substr(at_, 4), nullptr, 16));
          at_ += 4;
        } else {
          c = e == 'n' ? '\n' : e == 't' ? '\t' : e;
        }
      }
      out += c;
    }
    if (at_++ >= text_.size()) Fail("an unterminated string");
    return out;
  }

  JsonValue Array() {
    JsonValue v;
    v.type = JsonValue::Type::kArray;
    if (Take(']')) return v;
    do v.items.push_back(Value());
    while (Take(','));
    Expect(']');
    return v;
  }

  JsonValue Object() {
    JsonValue v;
    v.type = JsonValue::Type::kObject;
    if (Take('}')) return v;
    do {
      Space();
      if (at_ >= text_.size() || text_[at_] != '"') Fail("expected a key");
      const std::string key = String();
      Expect(':');
      v.members[key] = Value();
    } while (Take(','));
    Expect('}');
    return v;
  }

  const std::string& text_;
  size_t at_ = 0;
};

}  // namespace iac
