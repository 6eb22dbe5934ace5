#pragma once

#include <iosfwd>
#include <string>

namespace iac {

class Block;

/// Writes `root`'s block graph in Graphviz DOT (Boost.Graph write_graphviz): one record
/// node per leaf block labelled with its name and ports, one edge per connection
/// (resolved through subdiagram boundaries) labelled "out -> in [width]", each
/// subdiagram a cluster, and the root's own inputs and outputs as plain nodes.
/// Render with `dot -Tsvg`.
void WriteDot(const Block& root, std::ostream& out);
std::string ToDot(const Block& root);

}  // namespace iac
