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
///    first), is drawn with constraint=false, so the forward path sets the left-to-right
///    order; every loop has one, an acyclic diagram none;
///  - the root's own inputs and outputs as plain nodes.
/// Every node and cluster has id = its block path (SVG element ids). Render with `dot -Tsvg`.
void WriteDot(const Block& root, std::ostream& out, const DotOptions& options = {});
std::string ToDot(const Block& root, const DotOptions& options = {});

}  // namespace iac
