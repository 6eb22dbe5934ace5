#include "diagrams/yaml/bounds.h"

#include "framework/number_text.h"

namespace iac {

Bounds Bounds::WithLower(double value, bool strict) {
  lower_ = End{value, strict};
  return *this;
}

Bounds Bounds::WithUpper(double value, bool strict) {
  upper_ = End{value, strict};
  return *this;
}

bool Bounds::Contains(double x) const {
  if (lower_ && (lower_->strict ? !(x > lower_->value) : !(x >= lower_->value))) return false;
  if (upper_ && (upper_->strict ? !(x < upper_->value) : !(x <= upper_->value))) return false;
  return true;
}

std::string Bounds::Text() const {
  std::string text;
  if (lower_) text = (lower_->strict ? "> " : ">= ") + NumberText(lower_->value);
  if (lower_ && upper_) text += " and ";
  if (upper_) text += (upper_->strict ? "< " : "<= ") + NumberText(upper_->value);
  return text;
}

}  // namespace iac
