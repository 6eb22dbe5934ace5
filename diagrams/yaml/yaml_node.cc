#include "diagrams/yaml/yaml_node.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

namespace iac {
namespace {

const std::shared_ptr<const std::string>& UnpositionedSource() {
  static const auto source = std::make_shared<const std::string>(YamlNode::kUnpositionedSource);
  return source;
}

/// "1 number", "3 numbers".
std::string Count(std::size_t n, const std::string& noun) {
  return std::to_string(n) + ' ' + noun + (n == 1 ? "" : "s");
}

/// Text for a message: quoted, its first line only, at most 40 characters.
std::string Quoted(const std::string& text) {
  const std::size_t end = std::min<std::size_t>(text.find('\n'), 40);
  return '\'' + text.substr(0, end) + (end < text.size() ? "...'" : "'");
}

std::string JoinNames(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

std::size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
      diagonal = up;
    }
  }
  return row[b.size()];
}

/// " (did you mean 'paper'?)" for the closest name within two edits, else "".
std::string Suggestion(const std::string& text, const std::vector<std::string>& names) {
  const std::string* best = nullptr;
  std::size_t best_distance = std::min<std::size_t>(3, (text.size() + 1) / 2);
  for (const std::string& name : names) {
    const std::size_t distance = EditDistance(text, name);
    if (distance < best_distance) {
      best = &name;
      best_distance = distance;
    }
  }
  return best ? " (did you mean '" + *best + "'?)" : "";
}

enum class NumberKind { kNotANumber, kOutOfRange, kNonFinite, kFinite };

/// Reads a YAML 1.2 core-schema float: decimal with optional sign and exponent (1e5, +.5),
/// or .inf/.nan in their three spellings (reported as non-finite).
NumberKind ParseNumber(const std::string& text, double& value) {
  static const std::vector<std::string> kSpecials = {".inf", ".Inf", ".INF",
                                                     ".nan", ".NaN", ".NAN"};
  const bool sign = !text.empty() && (text[0] == '+' || text[0] == '-');
  const std::string magnitude = text.substr(sign ? 1 : 0);
  if (std::find(kSpecials.begin(), kSpecials.end(), magnitude) != kSpecials.end()) {
    return NumberKind::kNonFinite;
  }
  if (magnitude.empty() || magnitude[0] == '+' || magnitude[0] == '-') {
    return NumberKind::kNotANumber;
  }
  const char* begin = text.data() + (text[0] == '+' ? 1 : 0);  // from_chars takes no '+'
  const char* end = text.data() + text.size();
  const std::from_chars_result r = std::from_chars(begin, end, value);
  if (r.ptr != end || r.ec == std::errc::invalid_argument) return NumberKind::kNotANumber;
  if (r.ec == std::errc::result_out_of_range) return NumberKind::kOutOfRange;
  return std::isfinite(value) ? NumberKind::kFinite : NumberKind::kNonFinite;
}

/// The first tab in the indentation of lines 0..last_line (0-based line and column).
std::optional<std::pair<int, int>> FindIndentationTab(const std::string& text, int last_line) {
  int line = 0;
  bool in_indentation = true;
  int column = 0;
  for (const char c : text) {
    if (c == '\n') {
      if (++line > last_line) break;
      in_indentation = true;
      column = 0;
      continue;
    }
    if (in_indentation && c == '\t') return std::make_pair(line, column);
    in_indentation = in_indentation && c == ' ';
    ++column;
  }
  return std::nullopt;
}

/// Whether the quoted scalar starting at `pos` of `text` has its closing quote: yaml-cpp
/// 0.7 ends an unclosed quote at the end of the text without complaint. True for a scalar
/// that does not start with a quote there (a block scalar, a node made in code).
bool QuoteIsClosed(const std::string& text, int pos) {
  if (pos < 0 || static_cast<std::size_t>(pos) >= text.size()) return true;
  const char quote = text[static_cast<std::size_t>(pos)];
  if (quote != '"' && quote != '\'') return true;
  for (std::size_t i = static_cast<std::size_t>(pos) + 1; i < text.size(); ++i) {
    if (quote == '"' && text[i] == '\\') {
      ++i;  // an escaped character
    } else if (text[i] == quote) {
      if (quote == '"' || i + 1 == text.size() || text[i + 1] != '\'') return true;
      ++i;  // '' is a quote inside single quotes
    }
  }
  return false;
}

/// A plain-words hint for yaml-cpp's commonest syntax errors.
std::string SyntaxHint(const std::string& message) {
  static const std::map<std::string, std::string> kHints = {
      {YAML::ErrorMsg::END_OF_SEQ_FLOW, "a '[' is not closed by ']'"},
      {YAML::ErrorMsg::END_OF_MAP_FLOW, "a '{' is not closed by '}'"},
      {YAML::ErrorMsg::FLOW_END, "a ']' or '}' without its opening bracket"},
      {YAML::ErrorMsg::EOF_IN_SCALAR, "a quote is not closed"},
      {YAML::ErrorMsg::END_OF_MAP, "check the indentation"},
      {YAML::ErrorMsg::END_OF_SEQ, "check the indentation"},
      {YAML::ErrorMsg::MAP_VALUE, "check the indentation"},
      {YAML::ErrorMsg::MAP_KEY, "check the indentation"},
      {YAML::ErrorMsg::BLOCK_ENTRY, "check the indentation"},
  };
  const auto hint = kHints.find(message);
  return hint == kHints.end() ? "" : " (" + hint->second + ")";
}

InputError SyntaxError(const std::string& text, const std::string& source,
                       const YAML::Exception& e) {
  const int last_line = e.mark.is_null() ? std::numeric_limits<int>::max() : e.mark.line;
  if (const auto tab = FindIndentationTab(text, last_line)) {
    return InputError(source, tab->first + 1, tab->second + 1, "",
                      "tab character in the indentation; YAML indents with spaces");
  }
  const std::string message = "invalid YAML: " + e.msg + SyntaxHint(e.msg);
  if (e.mark.is_null()) return InputError(source, 0, 0, "", message);
  return InputError(source, e.mark.line + 1, e.mark.column + 1, "", message);
}

/// Where the documents of a YAML stream start, from yaml-cpp's parser events. yaml-cpp 0.7's
/// LoadAll never returns on some invalid text (a ',' where a value starts, e.g. ", 4]"):
/// its parser reports an empty document there, again and again, without consuming a token
/// (jbeder/yaml-cpp#1040, fixed upstream after 0.8 by #1319). So the documents are counted
/// first, at most two, and a document that starts where the one before it started is that
/// stuck parser.
class DocumentStarts : public YAML::EventHandler {
 public:
  /// Parses `text` up to its second document; throws what yaml-cpp throws.
  explicit DocumentStarts(const std::string& text) {
    std::istringstream stream(text);
    YAML::Parser parser(stream);
    while (starts_.size() < 2 && parser.HandleNextDocument(*this)) {
    }
  }
  std::size_t count() const { return starts_.size(); }
  /// Where the second document's value starts (where the document does, if it has none).
  const YAML::Mark& second() const { return second_value_ ? *second_value_ : starts_.at(1); }
  /// True if the parser stopped making progress (the second document starts at the first).
  bool stuck() const { return count() == 2 && starts_[0].pos == starts_[1].pos; }

  void OnDocumentStart(const YAML::Mark& mark) override { starts_.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { Value(mark); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { Value(mark); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                const std::string&) override {
    Value(mark);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    Value(mark);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    Value(mark);
  }
  void OnMapEnd() override {}

 private:
  void Value(const YAML::Mark& mark) {
    if (starts_.size() == 2 && !second_value_) second_value_ = mark;
  }

  std::vector<YAML::Mark> starts_;
  std::optional<YAML::Mark> second_value_;
};

/// The one document of `text`, or InputErrors naming `source` for none, two, or text that
/// yaml-cpp cannot parse.
YAML::Node LoadOneDocument(const std::string& text, const std::string& source) {
  try {
    const DocumentStarts documents(text);
    if (documents.stuck()) {
      const YAML::Mark& mark = documents.second();
      const std::size_t pos = static_cast<std::size_t>(mark.pos);
      throw InputError(source, mark.line + 1, mark.column + 1, "",
                       "invalid YAML: " + Quoted(text.substr(pos, 1)) + " cannot start a value");
    }
    if (documents.count() > 1) {
      const YAML::Mark& mark = documents.second();
      throw InputError(source, mark.line + 1, mark.column + 1, "",
                       "expected one YAML document, got a second one here");
    }
    const YAML::Node document = documents.count() == 0 ? YAML::Node() : YAML::Load(text);
    if (!document.IsDefined() || document.IsNull()) {
      throw InputError(source, 0, 0, "", "the document is empty: no YAML content");
    }
    return document;
  } catch (const YAML::Exception& e) {
    throw SyntaxError(text, source, e);
  }
}

std::string KeyPath(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + '.' + key;
}

}  // namespace

struct YamlNode::Member {
  std::string name;
  YamlNode key;
  YamlNode value;
};

struct YamlNode::Walk {
  const std::string& text;            // the parsed text
  std::vector<YAML::Node> visited;    // maps and sequences seen
  std::vector<YAML::Node> ancestors;  // of the node being checked
};

YAML::Node YamlNode::ParseFile(const std::string& path) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) {
    throw InputError(path, 0, 0, "", "cannot read the file: it is a directory");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(path, 0, 0, "", std::string("cannot open the file: ") + std::strerror(errno));
  }
  std::ostringstream text;
  text << in.rdbuf();
  return ParseText(text.str(), path);
}

YAML::Node YamlNode::ParseText(const std::string& text, const std::string& source) {
  const YAML::Node document = LoadOneDocument(text, source);
  Walk walk{text, {}, {}};
  YamlNode(document, source).CheckTree(walk);
  return document;
}

YamlNode::YamlNode(const YAML::Node& tree, const std::string& file)
    : YamlNode(tree, std::make_shared<const std::string>(file), "", tree.Mark()) {}

YamlNode::YamlNode(const YAML::Node& node, std::shared_ptr<const std::string> file,
                   std::string path, const YAML::Mark& mark)
    : node_(node), file_(std::move(file)), path_(std::move(path)) {
  source_ = mark.is_null() ? UnpositionedSource() : file_;
  if (!mark.is_null()) {
    line_ = mark.line + 1;
    column_ = mark.column + 1;
  }
}

YamlNode YamlNode::Child(const YAML::Node& node, std::string path, const YAML::Mark& mark) const {
  return YamlNode(node, file_, std::move(path), mark);
}

InputError YamlNode::Error(const std::string& message) const {
  return InputError(*source_, line_, column_, path_, message);
}

std::string YamlNode::InPath() const { return path_.empty() ? "" : " in '" + path_ + "'"; }

// ---- Maps.

std::vector<YamlNode::Member> YamlNode::Members() const {
  RequireMap();
  std::vector<Member> members;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (!it->first.IsScalar()) {
      const YamlNode key = Child(it->first, path_, it->first.Mark());
      throw key.Error("expected a key name, got " + key.FoundKind());
    }
    const std::string& name = it->first.Scalar();
    const std::string path = KeyPath(path_, name);
    // yaml-cpp marks an empty value at the next token: report it at its key instead.
    const YAML::Mark& mark = it->second.IsNull() ? it->first.Mark() : it->second.Mark();
    members.push_back(
        {name, Child(it->first, path, it->first.Mark()), Child(it->second, path, mark)});
  }
  return members;
}

YamlNode YamlNode::Map(std::vector<std::string> keys) const {
  for (const Member& member : Members()) {
    if (std::find(keys.begin(), keys.end(), member.name) == keys.end()) {
      throw member.key.Error("unknown key '" + member.name + "'" + InPath() +
                             Suggestion(member.name, keys) + "; valid keys: " + JoinNames(keys));
    }
  }
  YamlNode map = *this;
  map.keys_ = std::move(keys);
  return map;
}

void YamlNode::CheckDeclared(const std::string& key) const {
  if (!keys_.empty() && std::find(keys_.begin(), keys_.end(), key) == keys_.end()) {
    throw std::logic_error("YamlNode: key '" + key + "' of '" + path_ +
                           "' was not declared by Map()");
  }
}

YamlNode YamlNode::Required(const std::string& key) const {
  if (std::optional<YamlNode> value = Optional(key)) return *value;
  std::string message = "missing required key '" + key + "'";
  if (!keys_.empty()) message += "; valid keys: " + JoinNames(keys_);
  throw Error(message);
}

std::optional<YamlNode> YamlNode::Optional(const std::string& key) const {
  CheckDeclared(key);
  for (Member& member : Members()) {
    if (member.name == key) return std::move(member.value);
  }
  return std::nullopt;
}

std::vector<std::pair<std::string, YamlNode>> YamlNode::Entries() const {
  std::vector<std::pair<std::string, YamlNode>> entries;
  for (Member& member : Members()) entries.emplace_back(member.name, std::move(member.value));
  return entries;
}

// ---- Sequences.

int YamlNode::Size() const {
  RequireSequence("a sequence");
  return static_cast<int>(node_.size());
}

YamlNode YamlNode::Item(int index) const {
  const int size = Size();
  if (index < 0 || index >= size) {
    throw Error("expected at least " + Count(index + 1, "item") + ", got " + std::to_string(size));
  }
  const YAML::Node item = node_[index];
  return Child(item, path_ + '[' + std::to_string(index) + ']', item.Mark());
}

std::vector<YamlNode> YamlNode::Items(int min_size) const {
  const int size = Size();
  if (size < min_size) {
    throw Error("expected at least " + Count(min_size, "item") + ", got " + std::to_string(size));
  }
  std::vector<YamlNode> items;
  for (int i = 0; i < size; ++i) items.push_back(Item(i));
  return items;
}

// ---- Scalars.

double YamlNode::Number(const Bounds& bounds) const {
  const std::string within = bounds.Text().empty() ? "" : ' ' + bounds.Text();
  const std::string text = ScalarText("a number" + within);
  double value = 0.0;
  switch (ParseNumber(text, value)) {
    case NumberKind::kNotANumber:
      throw Error("expected a number" + within + ", got " + Found());
    case NumberKind::kOutOfRange:
      throw Error("expected a number within the range of a double, got " + text);
    case NumberKind::kNonFinite:
      throw Error("expected a finite number" + within + ", got " + text);
    case NumberKind::kFinite:
      break;
  }
  if (!bounds.Contains(value)) throw Error("expected a number" + within + ", got " + text);
  return value;
}

int YamlNode::Integer(const Bounds& bounds) const {
  const std::string within = bounds.Text().empty() ? "" : ' ' + bounds.Text();
  const std::string text = ScalarText("an integer" + within);
  const bool plus = !text.empty() && text[0] == '+' && text.size() > 1 && text[1] != '-';
  long long value = 0;
  const char* end = text.data() + text.size();
  const std::from_chars_result r = std::from_chars(text.data() + (plus ? 1 : 0), end, value);
  if (r.ptr != end || r.ec == std::errc::invalid_argument) {
    throw Error("expected an integer" + within + ", got " + Found());
  }
  if (r.ec == std::errc::result_out_of_range || value < std::numeric_limits<int>::min() ||
      value > std::numeric_limits<int>::max()) {
    throw Error("expected an integer between -2147483648 and 2147483647, got " + text);
  }
  if (!bounds.Contains(static_cast<double>(value))) {
    throw Error("expected an integer" + within + ", got " + text);
  }
  return static_cast<int>(value);
}

bool YamlNode::Bool() const {
  const std::string text = ScalarText("true or false");
  if (text != "true" && text != "false") throw Error("expected true or false, got " + Found());
  return text == "true";
}

std::string YamlNode::String() const {
  if (!node_.IsScalar()) throw Error("expected a string, got " + Found());
  return node_.Scalar();
}

std::string YamlNode::Choice(const std::vector<std::string>& names) const {
  return names[ChoiceIndex(names)];
}

std::size_t YamlNode::ChoiceIndex(const std::vector<std::string>& names) const {
  const std::string expected = "one of " + JoinNames(names);
  if (!node_.IsScalar()) throw Error("expected " + expected + ", got " + Found());
  const std::string& text = node_.Scalar();
  const auto found = std::find(names.begin(), names.end(), text);
  if (found == names.end()) {
    throw Error("expected " + expected + ", got " + Quoted(text) + Suggestion(text, names));
  }
  return static_cast<std::size_t>(found - names.begin());
}

Eigen::VectorXd YamlNode::Vector(Eigen::Index size, const Bounds& bounds) const {
  const std::string expected = Count(static_cast<std::size_t>(size), "number");
  RequireSequence("a sequence of " + expected);
  if (static_cast<Eigen::Index>(node_.size()) != size) {
    throw Error("expected " + expected + ", got " + std::to_string(node_.size()));
  }
  return Numbers(bounds);
}

Eigen::VectorXd YamlNode::VectorOfAtLeast(Eigen::Index min_size, const Bounds& bounds) const {
  const std::string expected = "at least " + Count(static_cast<std::size_t>(min_size), "number");
  RequireSequence("a sequence of " + expected);
  if (static_cast<Eigen::Index>(node_.size()) < min_size) {
    throw Error("expected " + expected + ", got " + std::to_string(node_.size()));
  }
  return Numbers(bounds);
}

Eigen::VectorXd YamlNode::Numbers(const Bounds& bounds) const {
  Eigen::VectorXd values(static_cast<Eigen::Index>(node_.size()));
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    values(i) = Item(static_cast<int>(i)).Number(bounds);
  }
  return values;
}

Eigen::Matrix3d YamlNode::Matrix3(const Bounds& bounds) const {
  const std::string expected = "a 3x3 matrix (3 rows of 3 numbers)";
  RequireSequence(expected);
  if (node_.size() != 3) {
    throw Error("expected " + expected + ", got " + Count(node_.size(), "item"));
  }
  Eigen::Matrix3d matrix;
  for (int i = 0; i < 3; ++i) matrix.row(i) = Item(i).Vector(3, bounds).transpose();
  return matrix;
}

// ---- Checks and descriptions.

void YamlNode::RequireMap() const {
  if (!node_.IsMap()) throw Error("expected a map, got " + FoundKind());
}

void YamlNode::RequireSequence(const std::string& expected) const {
  if (!node_.IsSequence()) throw Error("expected " + expected + ", got " + FoundKind());
}

std::string YamlNode::ScalarText(const std::string& expected) const {
  if (!node_.IsScalar()) throw Error("expected " + expected + ", got " + Found());
  if (node_.Tag() == "!") {
    throw Error("expected " + expected + ", got " + Found() + " (remove the quotes)");
  }
  return node_.Scalar();
}

std::string YamlNode::Found() const {
  if (!node_.IsScalar()) return FoundKind();
  const std::string& text = node_.Scalar();
  if (node_.Tag() == "!") return "the string " + Quoted(text);
  double value = 0.0;
  return ParseNumber(text, value) == NumberKind::kNotANumber ? Quoted(text) : text;
}

std::string YamlNode::FoundKind() const {
  if (node_.IsMap()) return "a map";
  if (node_.IsSequence()) return "a sequence";
  if (node_.IsScalar()) return "the scalar " + Found();
  return "an empty value";
}

/// Rejects what yaml-cpp 0.7 lets through: duplicate keys, recursive aliases, and a quote
/// left open at the end of the text. Visits a node shared by aliases once.
void YamlNode::CheckTree(Walk& walk) const {
  const YAML::Mark& mark = node_.Mark();
  if (node_.IsScalar() && node_.Tag() == "!" && !QuoteIsClosed(walk.text, mark.pos)) {
    throw Error("invalid YAML: a quote is not closed");
  }
  if (!node_.IsMap() && !node_.IsSequence()) return;
  const auto same = [this](const YAML::Node& other) { return other.is(node_); };
  if (std::any_of(walk.ancestors.begin(), walk.ancestors.end(), same)) {
    throw Error("an alias refers to a node that contains it (a recursive alias)");
  }
  if (std::any_of(walk.visited.begin(), walk.visited.end(), same)) return;
  walk.visited.push_back(node_);
  walk.ancestors.push_back(node_);
  if (node_.IsSequence()) {
    for (const YamlNode& item : Items()) item.CheckTree(walk);
  } else {
    const std::vector<Member> members = Members();
    for (std::size_t i = 0; i < members.size(); ++i) {
      for (std::size_t j = 0; j < i; ++j) {
        if (members[j].name != members[i].name) continue;
        const YamlNode& first = members[j].key;
        throw members[i].key.Error("duplicate key '" + members[i].name + "'" + InPath() +
                                   " (first at " + std::to_string(first.line()) + ':' +
                                   std::to_string(first.column()) + ')');
      }
      members[i].key.CheckTree(walk);
      members[i].value.CheckTree(walk);
    }
  }
  walk.ancestors.pop_back();
}

}  // namespace iac
