#pragma once

#include <map>
#include <set>
#include <string>

namespace iac {

/// What WriteDot draws. Blocks are named by Block::path() ("plant", "controller/pd"),
/// ports by Port::path() ("plant.q", "controller.u"); names that match nothing are ignored.
struct DotOptions {
  /// Levels of subdiagrams drawn as clusters below the root: 0 draws the root's children as
  /// boxes (a child diagram as one node with its exported ports), 1 opens those diagrams
  /// one level, -1 opens every level.
  int depth = -1;
  /// Blocks left out, with everything inside them and every edge to or from them.
  std::set<std::string> hidden;
  /// Edge symbols keyed by output port path. An edge takes the symbol of the port it
  /// leaves, or else of the nearest port carrying the same signal: a diagram output that
  /// exports it, or the port a closed diagram's output exports. Without one its label is
  /// "out -> in".
  std::map<std::string, std::string> edge_labels;
  /// Node and cluster captions keyed by block path, in place of the block's name.
  std::map<std::string, std::string> block_labels;
  /// Labels without the width: "q" rather than "q [2]", the output's name rather than
  /// "out -> in [2]".
  bool compact_labels = false;
  /// Draw on each node only the ports that carry a drawn edge (a plant's diagnostic outputs
  /// that nothing reads are left out), so that the picture reads like a block diagram of a
  /// paper; false draws every port.
  bool connected_ports_only = false;
};

}  // namespace iac
