#pragma once

#include <string>

namespace iac {

class Block;

/// Whether a port carries values into or out of its block.
enum class PortDirection { kInput, kOutput };

/// A named, fixed-size vector port of a block. Ports are structure: they hold no values
/// (values live in a Context). A port is identified by its block and its index there.
class Port {
 public:
  Port(const Block* block, PortDirection direction, int index, std::string name, int size)
      : block_(block), direction_(direction), index_(index), name_(std::move(name)), size_(size) {}

  const Block& block() const { return *block_; }
  PortDirection direction() const { return direction_; }
  int index() const { return index_; }
  const std::string& name() const { return name_; }
  /// Number of scalar elements carried by the port.
  int size() const { return size_; }
  /// "block_path.port_name", e.g. "controller/estimator.z"; used in every error message.
  std::string path() const;

 private:
  const Block* block_;
  PortDirection direction_;
  int index_;
  std::string name_;
  int size_;
};

/// An input port: fed by exactly one output port, an exported diagram input, or a fixed value.
class InputPort : public Port {
 public:
  InputPort(const Block* block, int index, std::string name, int size)
      : Port(block, PortDirection::kInput, index, std::move(name), size) {}
};

/// An output port: computed by its block from the context, on demand and cached.
class OutputPort : public Port {
 public:
  OutputPort(const Block* block, int index, std::string name, int size)
      : Port(block, PortDirection::kOutput, index, std::move(name), size) {}
};

}  // namespace iac
