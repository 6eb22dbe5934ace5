#pragma once

#include <string>

namespace iac {

/// `text` safe inside HTML or SVG (XML) text and double-quoted attribute values:
/// & < > " ' written as character references.
std::string MarkupText(const std::string& text);

}  // namespace iac
