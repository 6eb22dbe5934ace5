#pragma once

#include <string>

namespace iac {

/// The shortest decimal text that reads back as exactly `value` (std::to_chars): 1e-12,
/// 0.1, 2.5e+20, -0; "nan", "inf", "-inf" for non-finite values. Every message and every
/// file this project writes formats doubles with it.
std::string NumberText(double value);

/// Appends NumberText(value) to `out` without a temporary string (for hot writers).
void AppendNumber(std::string& out, double value);

}  // namespace iac
