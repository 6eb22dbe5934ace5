#include "framework/context.h"

#include <stdexcept>

#include "framework/diagram.h"
#include "framework/leaf_block.h"
#include "framework/number_text.h"
#include "framework/numerical_failure.h"
#include "framework/simulation_failure.h"
#include "framework/state_update.h"

namespace iac {

Context::Context(const Block& root) : root_(root) {
  EnumerateLeaves(root);
  continuous_ = Eigen::VectorXd::Zero(0);
  int nx = 0, nd = 0;
  for (auto& leaf : leaves_) {
    leaf.x_offset = nx;
    leaf.d_offset = nd;
    nx += leaf.x_size;
    nd += leaf.d_size;
  }
  continuous_.resize(nx);
  discrete_.resize(nd);
  for (auto& leaf : leaves_) {
    continuous_.segment(leaf.x_offset, leaf.x_size) = leaf.block->initial_continuous_state();
    discrete_.segment(leaf.d_offset, leaf.d_size) = leaf.block->initial_discrete_state();
  }
  next_continuous_ = continuous_;
  next_discrete_ = discrete_;
  derivative_scratch_.resize(nx);

  // The root's inputs are fixed by the user of this context.
  std::vector<InputSource> root_sources(root.num_inputs());
  for (int k = 0; k < root.num_inputs(); ++k) {
    fixed_values_.push_back(
        std::make_unique<Eigen::VectorXd>(Eigen::VectorXd::Zero(root.input(k).size())));
    root_inputs_.push_back(fixed_values_.back().get());
    root_sources[k].fixed = fixed_values_.back().get();
    root_sources[k].root_input = k;
  }
  root_input_set_.assign(root.num_inputs(), false);
  AssignSources(root, root_sources);

  for (int k = 0; k < root.num_outputs(); ++k)
    root_outputs_.push_back(ResolveOutput(root.output(k)));

  std::vector<bool> emitted(leaves_.size(), false);
  AppendOrder(root, emitted);

  for (int l = 0; l < static_cast<int>(leaves_.size()); ++l) {
    for (const Event& e : leaves_[l].block->events()) events_.push_back({l, &e});
  }
}

Context::~Context() = default;

void Context::EnumerateLeaves(const Block& block) {
  if (const auto* diagram = dynamic_cast<const Diagram*>(&block)) {
    for (int c = 0; c < diagram->num_children(); ++c) EnumerateLeaves(diagram->child(c));
    return;
  }
  const auto* leaf_block = dynamic_cast<const LeafBlock*>(&block);
  if (leaf_block == nullptr) {
    throw std::invalid_argument("block '" + block.path() +
                                "' is neither a Diagram nor a LeafBlock; derive from LeafBlock");
  }
  Leaf leaf;
  leaf.block = leaf_block;
  leaf.path = block.path();
  leaf.x_size = leaf_block->num_continuous_states();
  leaf.d_size = leaf_block->num_discrete_states();
  leaf.first_output = static_cast<int>(outputs_.size());
  for (int p = 0; p < leaf_block->num_parameters(); ++p) {
    leaf.parameters.push_back(leaf_block->parameter(p).default_value());
  }
  leaf.scratch = leaf_block->AllocateScratch();
  const int index = static_cast<int>(leaves_.size());
  leaf.view.reset(new BlockContext(this, index, leaf_block, leaf_block));
  for (int o = 0; o < block.num_outputs(); ++o) {
    outputs_.push_back({index, o, Eigen::VectorXd::Zero(block.output(o).size()), 0});
  }
  leaf_of_block_[&block] = index;
  leaves_.push_back(std::move(leaf));
}

int Context::ResolveOutput(const OutputPort& port) const {
  const Block& block = port.block();
  if (const auto* diagram = dynamic_cast<const Diagram*>(&block)) {
    return ResolveOutput(diagram->exported_output_source(port.index()));
  }
  return leaves_[leaf_index(block)].first_output + port.index();
}

void Context::AssignSources(const Block& block, const std::vector<InputSource>& sources) {
  const auto* diagram = dynamic_cast<const Diagram*>(&block);
  if (diagram == nullptr) {
    leaves_[leaf_index(block)].inputs = sources;
    return;
  }
  for (int c = 0; c < diagram->num_children(); ++c) {
    const Block& child = diagram->child(c);
    std::vector<InputSource> child_sources(child.num_inputs());
    for (int i = 0; i < child.num_inputs(); ++i) {
      const InputPort& in = child.input(i);
      if (const OutputPort* from = diagram->source_of(in)) {
        child_sources[i].output = ResolveOutput(*from);
      } else if (int k = diagram->exported_input_of(in); k >= 0) {
        child_sources[i] = sources[k];
      } else {
        fixed_values_.push_back(std::make_unique<Eigen::VectorXd>(*diagram->fixed_value_of(in)));
        child_sources[i].fixed = fixed_values_.back().get();
      }
    }
    AssignSources(child, child_sources);
  }
}

void Context::AppendOrder(const Block& block, std::vector<bool>& emitted) {
  const auto* diagram = dynamic_cast<const Diagram*>(&block);
  if (diagram == nullptr) {
    const int l = leaf_index(block);
    if (emitted[l]) return;
    emitted[l] = true;
    for (int o = 0; o < block.num_outputs(); ++o)
      evaluation_order_.push_back(leaves_[l].first_output + o);
    return;
  }
  for (const OutputPort* port : diagram->evaluation_order()) AppendOrder(port->block(), emitted);
  for (int c = 0; c < diagram->num_children(); ++c) AppendOrder(diagram->child(c), emitted);
}

int Context::leaf_index(const Block& leaf) const {
  auto it = leaf_of_block_.find(&leaf);
  if (it == leaf_of_block_.end()) {
    throw std::invalid_argument("block '" + leaf.path() +
                                "' is not a leaf block of the tree rooted at '" + root_.name() +
                                "'");
  }
  return it->second;
}

void Context::SetTime(double time) {
  time_ = time;
  ++epoch_;
}

Eigen::VectorXd& Context::mutable_continuous_state() {
  ++epoch_;
  return continuous_;
}

Eigen::VectorXd& Context::mutable_discrete_state() {
  ++epoch_;
  return discrete_;
}

Eigen::VectorBlock<const Eigen::VectorXd> Context::continuous_state(const Block& leaf) const {
  const Leaf& l = leaves_[leaf_index(leaf)];
  return continuous_.segment(l.x_offset, l.x_size);
}

Eigen::VectorBlock<Eigen::VectorXd> Context::mutable_continuous_state(const Block& leaf) {
  const Leaf& l = leaves_[leaf_index(leaf)];
  ++epoch_;
  return continuous_.segment(l.x_offset, l.x_size);
}

Eigen::VectorBlock<const Eigen::VectorXd> Context::discrete_state(const Block& leaf) const {
  const Leaf& l = leaves_[leaf_index(leaf)];
  return discrete_.segment(l.d_offset, l.d_size);
}

Eigen::VectorBlock<Eigen::VectorXd> Context::mutable_discrete_state(const Block& leaf) {
  const Leaf& l = leaves_[leaf_index(leaf)];
  ++epoch_;
  return discrete_.segment(l.d_offset, l.d_size);
}

const Eigen::VectorXd& Context::parameter(const Block& leaf, std::string_view name) const {
  const Leaf& l = leaves_[leaf_index(leaf)];
  return l.parameters[l.block->parameter(name).index()];
}

void Context::SetParameter(const Block& leaf, std::string_view name, const Eigen::VectorXd& value) {
  Leaf& l = leaves_[leaf_index(leaf)];
  const Parameter& parameter = l.block->parameter(name);
  parameter.Check(value);
  l.parameters[parameter.index()] = value;
  ++epoch_;
}

void Context::FixInput(int index, const Eigen::VectorXd& value) {
  const InputPort& port = root_.input(index);
  if (value.size() != port.size()) {
    throw std::invalid_argument("FixInput: input '" + port.path() + "' has size " +
                                std::to_string(port.size()) + " but the value has size " +
                                std::to_string(value.size()));
  }
  *root_inputs_[index] = value;
  root_input_set_[index] = true;
  ++epoch_;
}

void Context::FixInput(const InputPort& root_input, const Eigen::VectorXd& value) {
  if (&root_input.block() != &root_) {
    throw std::invalid_argument("FixInput: port '" + root_input.path() +
                                "' is not an input of the root block '" + root_.name() + "'");
  }
  FixInput(root_input.index(), value);
}

const Eigen::VectorXd& Context::Eval(const OutputPort& port) const {
  if (&port.block() == &root_) return EvalOutput(root_outputs_[port.index()]);
  return EvalOutput(ResolveOutput(port));
}

Eigen::Map<const Eigen::MatrixXd> Context::EvalMatrix(const OutputPort& port) const {
  return Eigen::Map<const Eigen::MatrixXd>(Eval(port).data(), port.rows(), port.cols());
}

void Context::EvalAllOutputs() const {
  for (int o : evaluation_order_) EvalOutput(o);
}

const BlockContext& Context::block_context(const Block& leaf) const {
  return *leaves_[leaf_index(leaf)].view;
}

void Context::ThrowFailure(SimulationOutcome outcome, const std::string& where,
                           const std::string& what) const {
  throw SimulationFailure(outcome, where, time_, what + " at t = " + NumberText(time_) + " s");
}

void Context::ThrowOutputFailure(int output, const char* failure) const {
  const OutputSlot& slot = outputs_[output];
  const Leaf& leaf = leaves_[slot.leaf];
  const std::string where = leaf.path + "." + leaf.block->output(slot.port).name();
  if (failure != nullptr) {
    ThrowFailure(SimulationOutcome::kNumericalFailure, where,
                 "output '" + where + "' failed: " + failure);
  }
  ThrowFailure(SimulationOutcome::kNonFinite, where, "output '" + where + "' is not finite");
}

const Eigen::VectorXd& Context::EvalOutput(int output) const {
  OutputSlot& slot = outputs_[output];
  if (slot.epoch == epoch_) return slot.value;
  const Leaf& leaf = leaves_[slot.leaf];
  try {
    leaf.block->CalcOutput(slot.port, *leaf.view, slot.value);
  } catch (const NumericalFailure& e) {
    ThrowOutputFailure(output, e.what());
  }
  if (!slot.value.allFinite()) ThrowOutputFailure(output, nullptr);
  slot.epoch = epoch_;
  return slot.value;
}

void Context::ThrowUnsetRootInput(int leaf, int input) const {
  const InputSource& s = leaves_[leaf].inputs[input];
  throw std::logic_error("input '" + root_.input(s.root_input).path() + "' (feeding '" +
                         leaves_[leaf].path + "." + leaves_[leaf].block->input(input).name() +
                         "') has no value; call Context::FixInput first");
}

void Context::SetTimeAndContinuousState(double time, const double* x) {
  time_ = time;
  continuous_ = Eigen::Map<const Eigen::VectorXd>(x, continuous_.size());
  ++epoch_;
}

void Context::CalcTimeDerivatives(Eigen::Ref<Eigen::VectorXd> xdot) const {
  for (const Leaf& leaf : leaves_) {
    if (leaf.x_size == 0) continue;
    auto segment = xdot.segment(leaf.x_offset, leaf.x_size);
    try {
      leaf.block->CalcTimeDerivatives(*leaf.view, segment);
    } catch (const NumericalFailure& e) {
      ThrowFailure(SimulationOutcome::kNumericalFailure, leaf.path,
                   "the time derivatives of block '" + leaf.path + "' failed: " + e.what());
    }
    if (!segment.allFinite()) {
      ThrowFailure(SimulationOutcome::kNonFinite, leaf.path,
                   "the time derivatives of block '" + leaf.path + "' are not finite");
    }
  }
}

bool Context::ApplyEvents(const std::vector<const EventRef*>& due) {
  next_continuous_ = continuous_;
  next_discrete_ = discrete_;
  for (const EventRef* e : due) {
    if (!e->event->handler) continue;
    const Leaf& leaf = leaves_[e->leaf];
    StateUpdate next(leaf.block, next_continuous_.data() + leaf.x_offset,
                     next_discrete_.data() + leaf.d_offset);
    const auto where = [&] { return leaf.path + ": event '" + e->event->name + "'"; };
    try {
      e->event->handler(*leaf.view, next);
    } catch (const NumericalFailure& failure) {
      ThrowFailure(
          SimulationOutcome::kNumericalFailure, where(),
          "event '" + e->event->name + "' of block '" + leaf.path + "' failed: " + failure.what());
    }
    if (!next_continuous_.segment(leaf.x_offset, leaf.x_size).allFinite() ||
        !next_discrete_.segment(leaf.d_offset, leaf.d_size).allFinite()) {
      ThrowFailure(SimulationOutcome::kNonFinite, where(),
                   "event '" + e->event->name + "' of block '" + leaf.path +
                       "' produced a non-finite state");
    }
  }
  const bool changed = next_continuous_ != continuous_ || next_discrete_ != discrete_;
  if (changed) {
    continuous_.swap(next_continuous_);
    discrete_.swap(next_discrete_);
    ++epoch_;
  }
  return changed;
}

void Context::CheckContinuousStateFinite() const {
  for (const Leaf& leaf : leaves_) {
    if (!continuous_.segment(leaf.x_offset, leaf.x_size).allFinite()) {
      ThrowFailure(SimulationOutcome::kNonFinite, leaf.path,
                   "the continuous state of block '" + leaf.path + "' is not finite");
    }
  }
}

}  // namespace iac
