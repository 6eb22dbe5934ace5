#include "framework/diagram_builder.h"

#include <algorithm>
#include <stdexcept>
#include <unordered_map>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/breadth_first_search.hpp>
#include <boost/graph/depth_first_search.hpp>
#include <boost/graph/topological_sort.hpp>

namespace iac {

namespace {

using PortGraph = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS>;
using Vertex = PortGraph::vertex_descriptor;

/// Port-level graph of a diagram's children: one vertex per child port.
struct PortIndex {
  std::vector<const Port*> ports;
  std::unordered_map<const Port*, Vertex> vertex;
  Vertex add(const Port* p) {
    vertex[p] = ports.size();
    ports.push_back(p);
    return ports.size() - 1;
  }
};

/// Records the DFS tree and throws with the whole cycle at the first back edge.
class LoopDetector : public boost::default_dfs_visitor {
 public:
  LoopDetector(const PortIndex& index, std::vector<Vertex>& parent)
      : index_(index), parent_(parent) {}
  void tree_edge(PortGraph::edge_descriptor e, const PortGraph& g) {
    parent_[boost::target(e, g)] = boost::source(e, g);
  }
  void back_edge(PortGraph::edge_descriptor e, const PortGraph& g) {
    const Vertex from = boost::source(e, g);
    const Vertex to = boost::target(e, g);
    std::vector<Vertex> cycle{from};
    for (Vertex v = from; v != to; v = parent_[v]) cycle.push_back(parent_[v]);
    std::reverse(cycle.begin(), cycle.end());  // to ... from, then back to `to`
    // Start the printout at an output port, so it reads like the wiring.
    auto first_output = std::find_if(cycle.begin(), cycle.end(), [&](Vertex v) {
      return index_.ports[v]->direction() == PortDirection::kOutput;
    });
    std::rotate(cycle.begin(), first_output, cycle.end());
    std::string text;
    for (Vertex v : cycle) text += index_.ports[v]->path() + " -> ";
    text += index_.ports[cycle.front()]->path();
    throw std::logic_error("algebraic loop: " + text +
                           " (break it with a block that has no direct feedthrough, e.g. a "
                           "ZeroOrderHold)");
  }

 private:
  const PortIndex& index_;
  std::vector<Vertex>& parent_;
};

/// "rows x cols" of a port, for messages.
std::string Shape(const Port& p) {
  return std::to_string(p.rows()) + " x " + std::to_string(p.cols());
}

/// Marks every vertex reached by a breadth-first search.
class ReachVisitor : public boost::default_bfs_visitor {
 public:
  explicit ReachVisitor(std::vector<bool>& reached) : reached_(reached) {}
  void discover_vertex(Vertex v, const PortGraph&) { reached_[v] = true; }

 private:
  std::vector<bool>& reached_;
};

}  // namespace

DiagramBuilder::DiagramBuilder(std::string name) : diagram_(new Diagram(std::move(name))) {}

void DiagramBuilder::ThrowIfBuilt() const {
  if (!diagram_) throw std::logic_error("DiagramBuilder: Build() was already called");
}

void DiagramBuilder::Adopt(std::unique_ptr<Block> block) {
  ThrowIfBuilt();
  if (!block) throw std::invalid_argument("DiagramBuilder '" + diagram_->name() + "': null block");
  if (block->parent_ != nullptr) {
    throw std::invalid_argument("block '" + block->name() + "' already belongs to a diagram");
  }
  for (const auto& c : diagram_->children_) {
    if (c->name() == block->name()) {
      throw std::invalid_argument("DiagramBuilder '" + diagram_->name() + "': a block named '" +
                                  block->name() + "' already exists; block names must be unique");
    }
  }
  block->parent_ = diagram_.get();
  diagram_->children_.push_back(std::move(block));
}

void DiagramBuilder::CheckOwned(const Port& port, const char* what) const {
  ThrowIfBuilt();
  if (port.block().parent() != diagram_.get()) {
    throw std::invalid_argument(std::string(what) + ": port '" + port.path() +
                                "' does not belong to a block of diagram '" + diagram_->name() +
                                "'");
  }
}

void DiagramBuilder::CheckInputFree(const InputPort& to) const {
  const char* how = diagram_->sources_.count(&to)           ? "connected to "
                    : diagram_->exported_inputs_.count(&to) ? "exported"
                    : diagram_->fixed_inputs_.count(&to)    ? "fixed"
                                                            : nullptr;
  if (how == nullptr) return;
  std::string detail = how;
  if (diagram_->sources_.count(&to)) detail += "'" + diagram_->sources_.at(&to)->path() + "'";
  throw std::invalid_argument("input port '" + to.path() + "' is already " + detail +
                              "; an input has exactly one source");
}

void DiagramBuilder::Connect(const OutputPort& from, const InputPort& to) {
  CheckOwned(from, "Connect");
  CheckOwned(to, "Connect");
  if (from.size() != to.size()) {
    throw std::invalid_argument("Connect: size mismatch: output '" + from.path() + "' has size " +
                                std::to_string(from.size()) + " but input '" + to.path() +
                                "' has size " + std::to_string(to.size()));
  }
  if (to.cols() != 1 && from.rows() != to.rows()) {
    throw std::invalid_argument("Connect: shape mismatch: output '" + from.path() + "' is " +
                                Shape(from) + " but input '" + to.path() + "' is " + Shape(to));
  }
  CheckInputFree(to);
  diagram_->sources_[&to] = &from;
  diagram_->connections_.push_back({&from, &to});
}

int DiagramBuilder::ExportInput(const InputPort& to, const std::string& name) {
  CheckOwned(to, "ExportInput");
  CheckInputFree(to);
  auto it = std::find(exported_input_names_.begin(), exported_input_names_.end(), name);
  int index;
  if (it == exported_input_names_.end()) {
    index = diagram_->AddInput(name, to.rows(), to.cols()).index();
    exported_input_names_.push_back(name);
    diagram_->exported_input_targets_.emplace_back();
  } else {
    index = static_cast<int>(it - exported_input_names_.begin());
    if (diagram_->input(index).size() != to.size()) {
      throw std::invalid_argument("ExportInput: size mismatch: diagram input '" +
                                  diagram_->input(index).path() + "' has size " +
                                  std::to_string(diagram_->input(index).size()) + " but input '" +
                                  to.path() + "' has size " + std::to_string(to.size()));
    }
  }
  diagram_->exported_inputs_[&to] = index;
  diagram_->exported_input_targets_[index].push_back(&to);
  return index;
}

int DiagramBuilder::ExportOutput(const OutputPort& from, const std::string& name) {
  CheckOwned(from, "ExportOutput");
  if (std::find(exported_output_names_.begin(), exported_output_names_.end(), name) !=
      exported_output_names_.end()) {
    throw std::invalid_argument("ExportOutput: diagram '" + diagram_->name() +
                                "' already has an output named '" + name + "'");
  }
  exported_output_names_.push_back(name);
  diagram_->exported_outputs_.push_back(&from);
  return diagram_->AddOutput(name, from.rows(), from.cols()).index();
}

void DiagramBuilder::FixInput(const InputPort& to, const Eigen::VectorXd& value) {
  CheckOwned(to, "FixInput");
  if (value.size() != to.size()) {
    throw std::invalid_argument("FixInput: input '" + to.path() + "' has size " +
                                std::to_string(to.size()) + " but the value has size " +
                                std::to_string(value.size()));
  }
  CheckInputFree(to);
  diagram_->fixed_inputs_[&to] = value;
}

std::unique_ptr<Diagram> DiagramBuilder::Build() {
  ThrowIfBuilt();
  Diagram& d = *diagram_;

  // Every input needs a source.
  for (const auto& c : d.children_) {
    for (int i = 0; i < c->num_inputs(); ++i) {
      const InputPort& in = c->input(i);
      if (!d.sources_.count(&in) && !d.exported_inputs_.count(&in) && !d.fixed_inputs_.count(&in)) {
        throw std::logic_error(
            "input port '" + in.path() + "' (size " + std::to_string(in.size()) +
            ") is not connected; connect it, export it, or fix it with FixInput");
      }
    }
  }

  // Port-level dependency graph.
  PortIndex index;
  for (const auto& c : d.children_) {
    for (int i = 0; i < c->num_inputs(); ++i) index.add(&c->input(i));
    for (int o = 0; o < c->num_outputs(); ++o) index.add(&c->output(o));
  }
  PortGraph graph(index.ports.size());
  for (const auto& c : d.children_) {
    for (int i = 0; i < c->num_inputs(); ++i) {
      for (int o = 0; o < c->num_outputs(); ++o) {
        if (c->HasDirectFeedthrough(i, o)) {
          boost::add_edge(index.vertex.at(&c->input(i)), index.vertex.at(&c->output(o)), graph);
        }
      }
    }
  }
  for (const auto& conn : d.connections_) {
    boost::add_edge(index.vertex.at(conn.from), index.vertex.at(conn.to), graph);
  }

  std::vector<Vertex> parent(index.ports.size());
  boost::depth_first_search(graph, boost::visitor(LoopDetector(index, parent)));

  std::vector<Vertex> reverse_order;
  boost::topological_sort(graph, std::back_inserter(reverse_order));
  for (auto it = reverse_order.rbegin(); it != reverse_order.rend(); ++it) {
    if (index.ports[*it]->direction() == PortDirection::kOutput) {
      d.evaluation_order_.push_back(static_cast<const OutputPort*>(index.ports[*it]));
    }
  }

  // The diagram's own feedthrough: exported input k reaches exported output j.
  d.feedthrough_.assign(d.num_inputs(), std::vector<bool>(d.num_outputs(), false));
  for (int k = 0; k < d.num_inputs(); ++k) {
    std::vector<bool> reached(index.ports.size(), false);
    for (const InputPort* target : d.exported_input_targets_[k]) {
      if (reached[index.vertex.at(target)]) continue;
      boost::breadth_first_search(graph, index.vertex.at(target),
                                  boost::visitor(ReachVisitor(reached)));
    }
    for (int j = 0; j < d.num_outputs(); ++j) {
      d.feedthrough_[k][j] = reached[index.vertex.at(d.exported_outputs_[j])];
    }
  }
  return std::move(diagram_);
}

}  // namespace iac
