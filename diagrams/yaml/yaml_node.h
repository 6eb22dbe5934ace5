#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>
#include <Eigen/Core>

#include "diagrams/yaml/bounds.h"
#include "diagrams/yaml/input_error.h"

namespace iac {

/// A read-only view of one node of a YAML document that knows where it came from: its file,
/// its key path from the root (`controller.gains.kp[1]`) and its line and column. Every
/// accessor checks the node's type and value and throws InputError at the node's position
/// on a mismatch, so a schema reader is a plain walk that stops at the first mistake:
///
///   Controller ReadController(const YamlNode& node) {
///     const YamlNode map = node.Map({"law", "gains", "sample_period"});  // no other keys
///     Controller c;
///     c.law = map.Required("law").Choice<Law>({{"paper", Law::kPaper},
///                                              {"extended", Law::kExtended}});
///     const YamlNode gains = map.Required("gains").Map({"kp", "kv"});
///     c.kp = gains.Required("kp").Vector(2, Bounds::Above(0));
///     c.kv = gains.Required("kv").Vector(2, Bounds::Above(0));
///     if (const auto period = map.Optional("sample_period"))  // else the default stays
///       c.sample_period = period->Number(Bounds::Above(0));
///     return c;
///   }
///
///   YAML::Node tree = YamlNode::ParseFile(path);  // syntax errors, duplicate keys
///   overrides.ApplyTo(tree);                      // --set values, checked like the file's
///   const YamlNode root = YamlNode(tree, path).Map({"controller", "duration"});
///   const Controller controller = ReadController(root.Required("controller"));
///
/// A node without a mark (created by YamlOverrides) is reported as `--set KEY.PATH`. An
/// empty value (`mass:`) is reported at its key: yaml-cpp marks it at the next token.
class YamlNode {
 public:
  /// The source name of nodes that have no position: values set by YamlOverrides.
  static constexpr const char* kUnpositionedSource = "--set";

  /// Reads and parses a file: exactly one document, not empty, no duplicate keys, no
  /// recursive aliases. Throws InputError naming the file (and the position, if any).
  static YAML::Node ParseFile(const std::string& path);
  /// The same for `text`, whose errors name `source`.
  static YAML::Node ParseText(const std::string& text, const std::string& source);

  /// The root of `tree` (from ParseFile or ParseText), read from `file`.
  YamlNode(const YAML::Node& tree, const std::string& file);

  /// The file, or kUnpositionedSource for a node without a mark.
  const std::string& file() const { return *source_; }
  /// The key path from the root, e.g. `payloads[0].mass`; empty at the root.
  const std::string& path() const { return path_; }
  /// 1-based; 0 for a node without a mark.
  int line() const { return line_; }
  int column() const { return column_; }
  /// The underlying node, for what this view does not cover.
  const YAML::Node& yaml() const { return node_; }

  /// An InputError at this node, for checks a schema makes itself: `throw node.Error(...)`.
  InputError Error(const std::string& message) const;

  /// Checks that this is a map whose keys are all among `keys` (`unknown key 'foo' in
  /// 'controller'; valid keys: ...` at the key); the returned view lists them when a
  /// required key is missing.
  YamlNode Map(std::vector<std::string> keys) const;
  /// The value of a key of this map; missing: an error at the map naming the key.
  YamlNode Required(const std::string& key) const;
  /// The value of a key of this map, if present (an empty value `key:` is present).
  std::optional<YamlNode> Optional(const std::string& key) const;
  /// Every key of this map with its value, in file order (for maps of user-chosen names).
  std::vector<std::pair<std::string, YamlNode>> Entries() const;

  /// The number of items of this sequence.
  int Size() const;
  /// Item `index` of this sequence, with path `...[index]`.
  YamlNode Item(int index) const;
  /// Every item of this sequence, which must have at least `min_size` items.
  std::vector<YamlNode> Items(int min_size = 0) const;

  /// A finite number within `bounds`: `expected a number > 0, got -3`.
  double Number(const Bounds& bounds = {}) const;
  /// A decimal integer within `bounds` (and within int).
  int Integer(const Bounds& bounds = {}) const;
  /// `true` or `false`, nothing else (not yes/no/on/off).
  bool Bool() const;
  /// Any scalar's text, quoted or not.
  std::string String() const;
  /// One of `names`: `expected one of paper, extended, got 'papr' (did you mean 'paper'?)`.
  std::string Choice(const std::vector<std::string>& names) const;
  /// The value paired with the name this scalar spells, e.g. an enum.
  template <typename T>
  T Choice(const std::vector<std::pair<std::string, T>>& choices) const;
  /// A sequence of exactly `size` numbers within `bounds`.
  Eigen::VectorXd Vector(Eigen::Index size, const Bounds& bounds = {}) const;
  /// A sequence of at least `min_size` numbers within `bounds`.
  Eigen::VectorXd VectorOfAtLeast(Eigen::Index min_size, const Bounds& bounds = {}) const;
  /// A sequence of 3 rows, each a sequence of 3 numbers within `bounds`.
  Eigen::Matrix3d Matrix3(const Bounds& bounds = {}) const;

 private:
  struct Member;  // a key of a map with its value

  YamlNode(const YAML::Node& node, std::shared_ptr<const std::string> file, std::string path,
           const YAML::Mark& mark);
  YamlNode Child(const YAML::Node& node, std::string path, const YAML::Mark& mark) const;
  std::vector<Member> Members() const;
  void CheckDeclared(const std::string& key) const;
  void RequireMap() const;
  void RequireSequence(const std::string& expected) const;
  std::string ScalarText(const std::string& expected) const;
  std::size_t ChoiceIndex(const std::vector<std::string>& names) const;
  Eigen::VectorXd Numbers(const Bounds& bounds) const;
  std::string Found() const;
  std::string FoundKind() const;
  std::string InPath() const;
  struct Walk;  // the state of CheckTree
  void CheckTree(Walk& walk) const;

  YAML::Node node_;
  std::shared_ptr<const std::string> file_;    // the document's file
  std::shared_ptr<const std::string> source_;  // file_, or kUnpositionedSource
  std::string path_;
  int line_ = 0;
  int column_ = 0;
  std::vector<std::string> keys_;  // declared by Map(); empty: not declared
};

template <typename T>
T YamlNode::Choice(const std::vector<std::pair<std::string, T>>& choices) const {
  std::vector<std::string> names;
  for (const auto& choice : choices) names.push_back(choice.first);
  return choices[ChoiceIndex(names)].second;
}

}  // namespace iac
