#pragma once

// Reads back the DOT that WriteDot writes (Boost.Graph's layout of it), for the tests.

#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

namespace iac::testing {

using DotAttributes = std::map<std::string, std::string>;

/// Nodes and clusters by their `id` attribute (block paths), edges as "a:o0 -> b:i1" from
/// output to input (node ids and record ports without the compass point; a plain node has
/// no port), an edge written reversed with dir=back turned round.
struct ParsedDot {
  std::set<std::string> clusters;
  std::map<std::string, std::string> cluster_of;  // node or cluster id -> enclosing cluster, or ""
  std::map<std::string, DotAttributes> nodes;
  std::map<std::string, DotAttributes> edges;

  std::set<std::string> node_ids() const {
    std::set<std::string> ids;
    for (const auto& entry : nodes) ids.insert(entry.first);
    return ids;
  }
  std::set<std::string> edge_keys() const {
    std::set<std::string> keys;
    for (const auto& entry : edges) keys.insert(entry.first);
    return keys;
  }
};

/// `key=value, key="quoted \" value"` -> map.
inline DotAttributes ParseDotAttributes(const std::string& text) {
  DotAttributes attributes;
  size_t i = 0;
  while (i < text.size()) {
    const size_t eq = text.find('=', i);
    const std::string key = text.substr(i, eq - i);
    std::string value;
    size_t j = eq + 1;
    if (text[j] == '"') {
      for (++j; text[j] != '"'; ++j) {
        if (text[j] == '\\' && text[j + 1] == '"') ++j;
        value += text[j];
      }
      ++j;
    } else {
      for (; j < text.size() && text[j] != ','; ++j) value += text[j];
    }
    attributes[key] = value;
    i = text.find_first_not_of(", ", j);
    if (i == std::string::npos) break;
  }
  return attributes;
}

inline std::string PortOf(const DotAttributes& a, const std::string& key) {
  auto it = a.find(key);
  return it == a.end() ? "" : ":" + it->second.substr(0, it->second.find(':'));
}

/// The innermost cluster read of `open`, or "".
inline std::string Enclosing(const std::vector<std::string>& open) {
  for (auto it = open.rbegin(); it != open.rend(); ++it) {
    if (*it != "-" && *it != "?") return *it;
  }
  return "";
}

inline ParsedDot ParseDot(const std::string& dot) {
  static const std::regex node(R"(^(\d+)\[(.*)\];$)"), edge(R"(^(\d+) -> (\d+)\[(.*)\];$)");
  ParsedDot parsed;
  std::map<std::string, std::string> id_of;  // Boost's vertex number -> id attribute
  std::vector<std::tuple<std::string, std::string, DotAttributes>> edges;
  std::vector<std::string> open;  // enclosing subgraphs: cluster ids ("?" until read), or "-"
  std::string line, previous;
  std::istringstream in(dot);
  for (; std::getline(in, line); previous = line) {
    std::smatch m;
    const std::string parent = Enclosing(open);
    if (line.rfind("subgraph", 0) == 0) {
      open.push_back(line.rfind("subgraph cluster", 0) == 0 ? "?" : "-");
    } else if (line == "}" && !open.empty()) {
      open.pop_back();
    } else if (previous == "graph [" && !open.empty() && open.back() == "?") {
      const std::string id = ParseDotAttributes(line.substr(0, line.size() - 2)).at("id");
      parsed.cluster_of[id] = parent;
      parsed.clusters.insert(open.back() = id);
    } else if (std::regex_match(line, m, edge)) {
      edges.emplace_back(m[1], m[2], ParseDotAttributes(m[3]));
    } else if (std::regex_match(line, m, node)) {
      const DotAttributes a = ParseDotAttributes(m[2]);
      id_of[m[1]] = a.at("id");
      parsed.nodes[a.at("id")] = a;
      parsed.cluster_of[a.at("id")] = parent;
    }
  }
  for (const auto& [tail, head, a] : edges) {
    const bool back = a.count("dir") && a.at("dir") == "back";
    const std::string from = id_of.at(tail) + PortOf(a, "tailport");
    const std::string to = id_of.at(head) + PortOf(a, "headport");
    parsed.edges[back ? to + " -> " + from : from + " -> " + to] = a;
  }
  return parsed;
}

}  // namespace iac::testing
