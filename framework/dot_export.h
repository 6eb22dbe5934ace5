#pragma once

#include <iosfwd>
#include <string>

#include "framework/dot_options.h"

namespace iac {

class Block;

/// Writes `root`'s block graph in Graphviz DOT (Boost.Graph write_graphviz), left to right:
///  - one record node per drawn block, "{inputs | name | outputs}", its ports as record
///    fields i<k> / o<k>; a subdiagram below `options.depth` is one bold node showing its
///    exported ports; an opened subdiagram is a cluster labelled with its name;
///  - one edge per connection, resolved through opened subdiagram boundaries down to the
///    drawn ports, leaving an output's east side and entering an input's west side;
///  - a feedback connection, one in a loop of its diagram's children that goes to a child
///    added no later than its source (plant -> controller when the controller was added
///    first), is written reversed with dir=back: the arrow still points at the input, and
///    it ranks the input's block before the output's, so loops keep the order the blocks
///    were added in and dot has no cycle of its own to break; every loop has one such
///    connection, an acyclic diagram none;
///  - top-level blocks without inputs (the trajectory) on the leftmost rank (rank=source);
///  - the root's own inputs and outputs as plain nodes.
/// Every node and cluster has id = its block path (SVG element ids). Render with `dot -Tsvg`.
void WriteDot(const Block& root, std::ostream& out, const DotOptions& options = {});
std::string ToDot(const Block& root, const DotOptions& options = {});

}  // namespace iac
