#include "framework/dot_export.h"

#include <map>
#include <sstream>
#include <unordered_map>
#include <vector>

// Boost.Graph's edge iterator trips GCC 12's -Wmaybe-uninitialized (a false positive);
// clang has no such warning (and warns about the unknown name).
#pragma GCC diagnostic push
#if !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/graphviz.hpp>
#include <boost/graph/subgraph.hpp>
#pragma GCC diagnostic pop

#include "framework/diagram.h"
#include "framework/leaf_block.h"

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

/// Escapes the characters that are structure in a record label.
std::string RecordText(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (std::string("{}|<>\"\\ ").find(c) != std::string::npos) out += '\\';
    out += c;
  }
  return out;
}

std::string PortList(const Block& b, bool inputs) {
  std::string s;
  const int n = inputs ? b.num_inputs() : b.num_outputs();
  for (int i = 0; i < n; ++i) {
    const Port& p = inputs ? static_cast<const Port&>(b.input(i)) : b.output(i);
    s += (i ? "|<" : "<") + std::string(inputs ? "i" : "o") + std::to_string(i) + "> " +
         RecordText(p.name());
  }
  return s;
}

class DotWriter {
 public:
  explicit DotWriter(const Block& root) : root_(root) {
    boost::get_property(graph_, boost::graph_name) = "G";
    boost::get_property(graph_, boost::graph_graph_attribute)["rankdir"] = "LR";
    boost::get_property(graph_, boost::graph_vertex_attribute)["shape"] = "record";
    boost::get_property(graph_, boost::graph_vertex_attribute)["fontname"] = "Helvetica";
    boost::get_property(graph_, boost::graph_edge_attribute)["fontname"] = "Helvetica";
    boost::get_property(graph_, boost::graph_edge_attribute)["fontsize"] = "10";
    AddNodes(root, graph_);
    for (int k = 0; k < root.num_inputs(); ++k) {
      const Vertex v = Terminal("input " + root.input(k).name());
      for (const auto& [leaf_port, leaf] : ResolveInput(root.input(k))) {
        Edge(v, "", leaf, "i" + std::to_string(leaf_port->index()),
             root.input(k).name() + " -> " + leaf_port->name(), leaf_port->size());
      }
    }
    for (int k = 0; k < root.num_outputs(); ++k) {
      const Vertex v = Terminal("output " + root.output(k).name());
      const OutputPort& from = ResolveOutput(root.output(k));
      Edge(leaf_vertex_.at(&from.block()), "o" + std::to_string(from.index()), v, "",
           from.name() + " -> " + root.output(k).name(), from.size());
    }
    AddConnections(root);
  }

  void Write(std::ostream& out) { boost::write_graphviz(out, graph_); }

 private:
  void AddNodes(const Block& block, Subgraph& parent) {
    if (const auto* d = dynamic_cast<const Diagram*>(&block)) {
      Subgraph& sub = &block == &root_ ? parent : parent.create_subgraph();
      if (&sub != &parent) {
        boost::get_property(sub, boost::graph_name) = "cluster" + std::to_string(cluster_count_++);
        boost::get_property(sub, boost::graph_graph_attribute)["label"] = block.name();
      }
      for (int c = 0; c < d->num_children(); ++c) AddNodes(d->child(c), sub);
      return;
    }
    const Vertex global = boost::add_vertex(graph_);
    if (&parent != &graph_) boost::add_vertex(global, parent);
    std::string label = "{{" + PortList(block, true) + "}|" + RecordText(block.name()) + "|{" +
                        PortList(block, false) + "}}";
    boost::put(boost::get(boost::vertex_attribute, graph_), global, Attributes{{"label", label}});
    leaf_vertex_[&block] = global;
  }

  Vertex Terminal(const std::string& label) {
    const Vertex v = boost::add_vertex(graph_);
    boost::put(boost::get(boost::vertex_attribute, graph_), v,
               Attributes{{"label", label}, {"shape", "plaintext"}});
    return v;
  }

  void Edge(Vertex from, const std::string& tail, Vertex to, const std::string& head,
            const std::string& names, int width) {
    auto e = boost::add_edge(from, to, graph_).first;
    Attributes a{{"label", names + " [" + std::to_string(width) + "]"}};
    if (!tail.empty()) a["tailport"] = tail;
    if (!head.empty()) a["headport"] = head;
    boost::put(boost::get(boost::edge_attribute, graph_), e, a);
  }

  static const OutputPort& ResolveOutput(const OutputPort& port) {
    if (const auto* d = dynamic_cast<const Diagram*>(&port.block())) {
      return ResolveOutput(d->exported_output_source(port.index()));
    }
    return port;
  }

  /// The leaf inputs (with their vertices) that a port of a block receives into.
  std::vector<std::pair<const InputPort*, Vertex>> ResolveInput(const InputPort& port) const {
    if (const auto* d = dynamic_cast<const Diagram*>(&port.block())) {
      std::vector<std::pair<const InputPort*, Vertex>> all;
      for (const InputPort* target : d->exported_input_targets(port.index())) {
        auto sub = ResolveInput(*target);
        all.insert(all.end(), sub.begin(), sub.end());
      }
      return all;
    }
    return {{&port, leaf_vertex_.at(&port.block())}};
  }

  void AddConnections(const Block& block) {
    const auto* d = dynamic_cast<const Diagram*>(&block);
    if (d == nullptr) return;
    for (const auto& c : d->connections()) {
      const OutputPort& from = ResolveOutput(*c.from);
      for (const auto& [to, vertex] : ResolveInput(*c.to)) {
        Edge(leaf_vertex_.at(&from.block()), "o" + std::to_string(from.index()), vertex,
             "i" + std::to_string(to->index()), from.name() + " -> " + to->name(), from.size());
      }
    }
    for (int k = 0; k < d->num_children(); ++k) AddConnections(d->child(k));
  }

  const Block& root_;
  Subgraph graph_;
  std::unordered_map<const Block*, Vertex> leaf_vertex_;
  int cluster_count_ = 0;
};

}  // namespace

void WriteDot(const Block& root, std::ostream& out) { DotWriter(root).Write(out); }

std::string ToDot(const Block& root) {
  std::ostringstream out;
  WriteDot(root, out);
  return out.str();
}

}  // namespace iac
