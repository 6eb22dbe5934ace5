#include "framework/dot_export.h"

#include <map>
#include <set>
#include <sstream>
#include <unordered_map>
#include <unordered_set>
#include <vector>

// Boost.Graph's edge iterator trips GCC 12's -Wmaybe-uninitialized (a false positive);
// clang has no such warning (and warns about the unknown name).
#pragma GCC diagnostic push
#if !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/graphviz.hpp>
#include <boost/graph/strong_components.hpp>
#include <boost/graph/subgraph.hpp>
#pragma GCC diagnostic pop

#include "framework/diagram.h"

namespace iac {

namespace {

using Attributes = std::map<std::string, std::string>;
using Graph = boost::adjacency_list<
    boost::vecS, boost::vecS, boost::directedS,
    boost::property<boost::vertex_attribute_t, Attributes>,
    boost::property<boost::edge_index_t, int, boost::property<boost::edge_attribute_t, Attributes>>,
    boost::property<boost::graph_name_t, std::string,
                    boost::property<boost::graph_graph_attribute_t, Attributes,
                                    boost::property<boost::graph_vertex_attribute_t, Attributes,
                                                    boost::property<boost::graph_edge_attribute_t,
                                                                    Attributes>>>>>;
using Subgraph = boost::subgraph<Graph>;
using Vertex = Subgraph::vertex_descriptor;

/// Indices of the connections of `d` that close a loop: those between children of one
/// strongly connected component that go to a child added no later than their source.
/// Every loop has one; a connection on no loop is never one.
std::set<int> FeedbackConnections(const Diagram& d) {
  std::unordered_map<const Block*, int> index;
  for (int k = 0; k < d.num_children(); ++k) index[&d.child(k)] = k;
  boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS> g(d.num_children());
  for (const Diagram::Connection& link : d.connections()) {
    boost::add_edge(index.at(&link.from->block()), index.at(&link.to->block()), g);
  }
  std::vector<int> component(d.num_children());
  boost::strong_components(
      g, boost::make_iterator_property_map(component.begin(), boost::get(boost::vertex_index, g)));
  std::set<int> feedback;
  for (int c = 0; c < static_cast<int>(d.connections().size()); ++c) {
    const int from = index.at(&d.connections()[c].from->block());
    const int to = index.at(&d.connections()[c].to->block());
    if (component[from] == component[to] && to <= from) feedback.insert(c);
  }
  return feedback;
}

/// Escapes the characters that are structure in a record label.
std::string RecordText(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (std::string("{}|<>\"\\ ").find(c) != std::string::npos) out += '\\';
    out += c;
  }
  return out;
}

using PortSet = std::unordered_set<const Port*>;

/// "<i0> u|<i1> v" (or the outputs, "o0"...): the record fields of a block's ports, only
/// those in `shown` unless it is null. A field keeps its port's index as its name.
std::string PortFields(const Block& b, bool inputs, const PortSet* shown) {
  std::string s;
  const int n = inputs ? b.num_inputs() : b.num_outputs();
  for (int i = 0; i < n; ++i) {
    const Port& p = inputs ? static_cast<const Port&>(b.input(i)) : b.output(i);
    if (shown != nullptr && shown->count(&p) == 0) continue;
    s += (s.empty() ? "<" : "|<") + std::string(inputs ? "i" : "o") + std::to_string(i) + "> " +
         RecordText(p.name());
  }
  return s;
}

/// "{{inputs}|caption|{outputs}}", leaving out an empty side.
std::string RecordLabel(const Block& b, const std::string& caption,
                        const PortSet* shown = nullptr) {
  const std::string in = PortFields(b, true, shown), out = PortFields(b, false, shown);
  return "{" + (in.empty() ? "" : "{" + in + "}|") + RecordText(caption) +
         (out.empty() ? "" : "|{" + out + "}") + "}";
}

/// One end of an edge: a node, and the record port with its compass point (or none).
struct End {
  Vertex vertex;
  std::string port;
};

class DotWriter {
 public:
  DotWriter(const Block& root, const DotOptions& options) : root_(root), options_(options) {
    SetGraphAttributes();
    if (const auto* d = dynamic_cast<const Diagram*>(&root)) {
      expanded_.insert(d);
      AddChildren(*d, graph_, 0);
      AddConnections(*d);
    } else {
      AddNode(root, graph_, false);
    }
    AddRootInputs();
    AddRootOutputs();
    if (options_.connected_ports_only) LabelConnectedPortsOnly();
  }

  void Write(std::ostream& out) { boost::write_graphviz(out, graph_); }

 private:
  void SetGraphAttributes() {
    boost::get_property(graph_, boost::graph_name) = "G";
    boost::get_property(graph_, boost::graph_graph_attribute) = {{"rankdir", "LR"},
                                                                 {"fontname", "Helvetica"}};
    Attributes& node = boost::get_property(graph_, boost::graph_vertex_attribute);
    node = {{"shape", "record"}, {"fontname", "Helvetica"}, {"fontsize", "11"}};
    Attributes& edge = boost::get_property(graph_, boost::graph_edge_attribute);
    edge = {{"fontname", "Helvetica"}, {"fontsize", "10"}};
  }

  std::string Caption(const Block& b) const {
    auto it = options_.block_labels.find(b.path());
    return it == options_.block_labels.end() ? b.name() : it->second;
  }

  /// Draws the visible children of `d` into `parent`; `level` counts diagrams below the root.
  void AddChildren(const Diagram& d, Subgraph& parent, int level) {
    for (int c = 0; c < d.num_children(); ++c) {
      const Block& child = d.child(c);
      if (options_.hidden.count(child.path())) continue;
      const auto* sub = dynamic_cast<const Diagram*>(&child);
      if (sub == nullptr || (options_.depth >= 0 && level >= options_.depth)) {
        AddNode(child, parent, sub != nullptr);
        continue;
      }
      expanded_.insert(sub);
      Subgraph& cluster = parent.create_subgraph();
      boost::get_property(cluster, boost::graph_name) = "cluster" + std::to_string(clusters_++);
      boost::get_property(cluster, boost::graph_graph_attribute) = {
          {"label", Caption(child)}, {"id", child.path()}, {"style", "rounded"}};
      AddChildren(*sub, cluster, level + 1);
    }
  }

  /// A record node; a top-level block without inputs goes on the leftmost rank.
  void AddNode(const Block& block, Subgraph& parent, bool closed_diagram) {
    const Vertex v = boost::add_vertex(graph_);
    if (&parent != &graph_) boost::add_vertex(v, parent);
    if (&parent == &graph_ && block.num_inputs() == 0) boost::add_vertex(v, Sources());
    Attributes a{{"label", RecordLabel(block, Caption(block))}, {"id", block.path()}};
    if (closed_diagram) a["style"] = "bold";
    boost::put(boost::get(boost::vertex_attribute, graph_), v, a);
    drawn_[&block] = v;
  }

  /// Every node's label again, with only the ports an edge was drawn to or from.
  void LabelConnectedPortsOnly() {
    for (const auto& [block, vertex] : drawn_) {
      boost::get(boost::vertex_attribute, graph_)[vertex]["label"] =
          RecordLabel(*block, Caption(*block), &connected_);
    }
  }

  Subgraph& Sources() {
    if (sources_ == nullptr) {
      sources_ = &graph_.create_subgraph();
      boost::get_property(*sources_, boost::graph_name) = "sources";
      boost::get_property(*sources_, boost::graph_graph_attribute)["rank"] = "source";
    }
    return *sources_;
  }

  /// A plain node for a root port, made when its first edge is drawn.
  Vertex Terminal(const Port& port, const std::string& kind) {
    auto [it, added] = terminals_.emplace(&port, Vertex());
    if (!added) return it->second;
    it->second = boost::add_vertex(graph_);
    boost::put(boost::get(boost::vertex_attribute, graph_), it->second,
               Attributes{{"label", kind + " " + port.name()},
                          {"shape", "plaintext"},
                          {"id", kind + "." + port.name()}});
    return it->second;
  }

  /// The drawn output that `port` is (through opened diagram boundaries), or nullptr when
  /// it comes from a hidden block.
  const OutputPort* DrawnSource(const OutputPort& port) const {
    const OutputPort* p = &port;
    while (drawn_.count(&p->block()) == 0) {
      const auto* d = dynamic_cast<const Diagram*>(&p->block());
      if (d == nullptr || expanded_.count(d) == 0) return nullptr;
      p = &d->exported_output_source(p->index());
    }
    return p;
  }

  /// The output of `port`'s diagram that exports `port`, or nullptr.
  static const OutputPort* ExportOf(const OutputPort& port) {
    const Diagram* parent = port.block().parent();
    for (int k = 0; parent != nullptr && k < parent->num_outputs(); ++k) {
      if (&parent->exported_output_source(k) == &port) return &parent->output(k);
    }
    return nullptr;
  }

  /// The ports carrying the signal of a drawn output, nearest first: the port, the diagram
  /// outputs exporting it outwards, then (for a closed diagram) the outputs it exports.
  static std::vector<const Port*> LabelKeys(const OutputPort& port) {
    std::vector<const Port*> keys{&port};
    for (const OutputPort* p = ExportOf(port); p != nullptr; p = ExportOf(*p)) keys.push_back(p);
    const OutputPort* p = &port;
    while (const auto* d = dynamic_cast<const Diagram*>(&p->block())) {
      p = &d->exported_output_source(p->index());
      keys.push_back(p);
    }
    return keys;
  }

  /// The drawn inputs that `port` feeds (several when a diagram input fans out).
  void CollectTargets(const InputPort& port, std::vector<const InputPort*>& targets) const {
    if (drawn_.count(&port.block())) {
      targets.push_back(&port);
      return;
    }
    const auto* d = dynamic_cast<const Diagram*>(&port.block());
    if (d == nullptr || expanded_.count(d) == 0) return;
    for (const InputPort* t : d->exported_input_targets(port.index())) CollectTargets(*t, targets);
  }

  End From(const OutputPort& port) {
    connected_.insert(&port);
    return {drawn_.at(&port.block()), "o" + std::to_string(port.index()) + ":e"};
  }
  End To(const InputPort& port) {
    connected_.insert(&port);
    return {drawn_.at(&port.block()), "i" + std::to_string(port.index()) + ":w"};
  }

  /// The symbol of the first of `keys` in the label map, or the fallback names.
  std::string Label(const std::vector<const Port*>& keys, const Port& from,
                    const std::string& to_name) const {
    const std::string width = " [" + std::to_string(from.size()) + "]";
    for (const Port* key : keys) {
      auto it = options_.edge_labels.find(key->path());
      if (it != options_.edge_labels.end()) {
        return it->second + (options_.compact_labels ? "" : width);
      }
    }
    if (options_.compact_labels) return from.name();
    return from.name() + " -> " + to_name + width;
  }

  /// An edge from an output to an input; a feedback edge is written reversed with dir=back
  /// (same arrow), so that it ranks its input's block before its output's.
  void Edge(const End& from, const End& to, const std::string& label, bool feedback) {
    const End& tail = feedback ? to : from;
    const End& head = feedback ? from : to;
    auto e = boost::add_edge(tail.vertex, head.vertex, graph_).first;
    Attributes a{{"label", label}};
    if (!tail.port.empty()) a["tailport"] = tail.port;
    if (!head.port.empty()) a["headport"] = head.port;
    if (feedback) a["dir"] = "back";
    boost::put(boost::get(boost::edge_attribute, graph_), e, a);
  }

  /// The edges of every connection of `d` and of its opened subdiagrams.
  void AddConnections(const Diagram& d) {
    const std::set<int> feedback = FeedbackConnections(d);
    for (int c = 0; c < static_cast<int>(d.connections().size()); ++c) {
      const Diagram::Connection& link = d.connections()[c];
      const OutputPort* from = DrawnSource(*link.from);
      if (from == nullptr) continue;
      std::vector<const InputPort*> targets;
      CollectTargets(*link.to, targets);
      for (const InputPort* to : targets) {
        Edge(From(*from), To(*to), Label(LabelKeys(*from), *from, to->name()),
             feedback.count(c) > 0);
      }
    }
    for (int k = 0; k < d.num_children(); ++k) {
      const auto* sub = dynamic_cast<const Diagram*>(&d.child(k));
      if (sub != nullptr && expanded_.count(sub)) AddConnections(*sub);
    }
  }

  void AddRootInputs() {
    for (int k = 0; k < root_.num_inputs(); ++k) {
      const InputPort& input = root_.input(k);
      std::vector<const InputPort*> targets;
      CollectTargets(input, targets);
      for (const InputPort* to : targets) {
        Edge({Terminal(input, "input"), ""}, To(*to), Label({&input}, input, to->name()), false);
      }
    }
  }

  void AddRootOutputs() {
    for (int k = 0; k < root_.num_outputs(); ++k) {
      const OutputPort& output = root_.output(k);
      const OutputPort* from = DrawnSource(output);
      if (from == nullptr) continue;
      Edge(From(*from), {Terminal(output, "output"), ""},
           Label(LabelKeys(*from), *from, output.name()), false);
    }
  }

  const Block& root_;
  const DotOptions& options_;
  Subgraph graph_;
  std::unordered_map<const Block*, Vertex> drawn_;  // leaves and closed diagrams
  std::unordered_set<const Block*> expanded_;       // the root and the clusters
  std::unordered_map<const Port*, Vertex> terminals_;
  PortSet connected_;            // the ports of drawn nodes that an edge leaves or enters
  Subgraph* sources_ = nullptr;  // rank=source: the top-level blocks without inputs
  int clusters_ = 0;
};

}  // namespace

void WriteDot(const Block& root, std::ostream& out, const DotOptions& options) {
  DotWriter(root, options).Write(out);
}

std::string ToDot(const Block& root, const DotOptions& options) {
  std::ostringstream out;
  WriteDot(root, out, options);
  return out.str();
}

}  // namespace iac
